// Drawings of the service's answers: the pitch components, the side view, line plots,
// bars and scatter plots, and the plots the service draws itself.

import {fmt, svg} from "./util.js";

export function drawComponents(answer) {
  const box = document.getElementById("components");
  box.replaceChildren();
  const rows = Object.entries(answer.pitch_components || {}).map(([k, v]) => [k, v * 180 / Math.PI]);
  rows.push(["pitch (sum)", answer.pitch * 180 / Math.PI]);
  const width = 480;
  const left = 130;
  const right = 70;
  const rowHeight = 24;
  box.setAttribute("viewBox", `0 0 ${width} ${rows.length * rowHeight + 8}`);
  const extent = Math.max(...rows.map(([, v]) => Math.abs(v)), 1e-12);
  const zero = left + (width - left - right) / 2;
  const scale = (width - left - right) / 2 / extent;
  box.append(svg("line", {x1: zero, x2: zero, y1: 0, y2: rows.length * rowHeight + 8, class: "axis"}));
  rows.forEach(([name, value], i) => {
    const y = 4 + i * rowHeight;
    const x = value < 0 ? zero + value * scale : zero;
    box.append(svg("text", {x: 4, y: y + 15, class: "label"}, name));
    box.append(svg("rect", {x, y: y + 3, width: Math.max(Math.abs(value) * scale, 0.5), height: 16,
      class: i === rows.length - 1 ? "bar total" : "bar"}));
    box.append(svg("text", {x: width - 4, y: y + 15, class: "value", "text-anchor": "end"},
      `${fmt(value)}°`));
  });
}

// Side view: x forward from the c.g., y up from the ground [m]. The body line is drawn
// lowered by the bounce Z and pitched by theta (eq. 1: a point x forward of the c.g.
// moves down by Z - x theta), both multiplied by the stated exaggeration.
export function drawSideView(answer, request) {
  const box = document.getElementById("side-view");
  box.replaceChildren();
  const v = request.vehicle || {};
  const s = request.suspension || {};
  const a = Number(v.a);
  const b = Number(v.b);
  const h = Number(v.cg_height);
  if (!(a > 0 && b > 0 && h > 0)) return;
  const L = a + b;
  const W = 480;
  const H = 200;
  const margin = 24;
  const below = 0.35;  // metres of drawing below the ground, for lines that go down
  const scale = Math.min((W - 2 * margin) / (L + 1.6), (H - 40) / (h + 0.5 + below));
  const X = (x) => W / 2 + (x - (a - b) / 2) * scale;
  const Y = (y) => H - 10 - (y + below) * scale;
  const Z = answer.bounce;
  const theta = answer.pitch;
  const drop = (x) => Z - x * theta;
  const ends = [a + 0.6, -b - 0.6];
  const largest = Math.max(...ends.map((x) => Math.abs(drop(x))), 1e-12);
  let factor = 1;
  for (const f of [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000]) if (f * largest <= 0.35 * h) factor = f;
  const radius = (axle) => (s[axle] && Number(s[axle].wheel_radius) > 0 ? Number(s[axle].wheel_radius) : 0.3);

  box.append(svg("line", {x1: 0, x2: W, y1: Y(0), y2: Y(0), class: "ground"}));
  for (const [axle, x] of [["front", a], ["rear", -b]]) {
    const r = radius(axle);
    box.append(svg("circle", {cx: X(x), cy: Y(r), r: r * scale, class: "wheel"}));
    const outside = axle === "front" ? 1 : -1;
    box.append(svg("text", {x: X(x + outside * r) + outside * 4, y: Y(0) + 14,
      "text-anchor": axle === "front" ? "start" : "end", class: "label"}, axle));
    geometryLine(box, axle, x, r, answer, s[axle] || {}, X, Y, L, below);
  }
  // body: static (dashed) and displaced
  box.append(svg("line", {x1: X(ends[1]), y1: Y(h), x2: X(ends[0]), y2: Y(h), class: "body static"}));
  box.append(svg("line", {x1: X(ends[1]), y1: Y(h - factor * drop(ends[1])),
    x2: X(ends[0]), y2: Y(h - factor * drop(ends[0])), class: "body moved"}));
  cgMark(box, X(0), Y(h), "static");
  cgMark(box, X(0), Y(h - factor * Z), "moved");
  // dimensions
  box.append(svg("line", {x1: X(0), x2: X(0), y1: Y(0), y2: Y(h), class: "dim"}));
  box.append(svg("text", {x: 6, y: 16, class: "label"},
    `a = ${fmt(a)} m, b = ${fmt(b)} m, L = ${fmt(L)} m, h = ${fmt(h)} m`));
  box.append(svg("text", {x: W - 6, y: 16, "text-anchor": "end", class: "label"}, "forward →"));
  document.getElementById("side-caption").textContent =
    `Side view, body line and c.g. lowered and pitched, displacements ×${factor}` +
    `${factor === 1 ? " (true scale)" : ""}; dashed: static. From each wheel: ` +
    `the line to its SVIC (instant_centre), else the line of its derivative dX/dZ.`;
  box.dataset.exaggeration = String(factor);
}

function cgMark(box, cx, cy, kind) {
  box.append(svg("circle", {cx, cy, r: 7, class: "cg " + kind}));
  box.append(svg("path", {d: `M${cx - 7},${cy} A7,7 0 0,1 ${cx},${cy - 7} L${cx},${cy} Z ` +
    `M${cx + 7},${cy} A7,7 0 0,1 ${cx},${cy + 7} L${cx},${cy} Z`, class: "cg-fill " + kind}));
}

// The line from the wheel to its SVIC (instant_centre given), else the line of the
// derivative the service says it used (+tan(phi) front, -tan(phi) rear).
function geometryLine(box, axle, x, r, answer, spec, X, Y, L, below) {
  const towardsCg = axle === "front" ? -1 : 1;
  const ic = spec.instant_centre;
  if (ic && Number(ic.distance) > 0 && Number.isFinite(Number(ic.height))) {
    const startY = spec.torque_reaction === "inboard" ? r : 0;
    const px = x + towardsCg * Number(ic.distance);
    const py = Number(ic.height);
    box.append(svg("line", {x1: X(x), y1: Y(startY), x2: X(px), y2: Y(py), class: "svic " + axle}));
    box.append(svg("circle", {cx: X(px), cy: Y(py), r: 4, class: "svic-point " + axle}));
    box.append(svg("text", {x: X(px), y: Y(py) - 8, "text-anchor": "middle", class: "label"},
      `${axle} SVIC`));
    return;
  }
  const derivative = answer[axle] && typeof answer[axle].derivative === "number"
    ? answer[axle].derivative : Number(spec.derivative);
  if (!Number.isFinite(derivative)) return;
  const slope = axle === "front" ? derivative : -derivative;  // rise per metre towards the c.g.
  const run = Math.min(0.45 * L, (slope < 0 ? 0.9 * below : 1.5) / Math.max(Math.abs(slope), 1e-9));
  box.append(svg("line", {x1: X(x), y1: Y(0), x2: X(x + towardsCg * run), y2: Y(slope * run),
    class: "svic derivative " + axle}));
  box.append(svg("text", {x: X(x + towardsCg * run), y: Y(slope * run) - 6, "text-anchor": "middle",
    class: "label"}, `dX/dZ = ${fmt(derivative, 3)}`));
}

export function showImage(img, blob, alt) {
  if (img.src) URL.revokeObjectURL(img.src);
  img.src = URL.createObjectURL(blob);
  img.alt = alt;
  img.hidden = false;
}

// A line plot of the answer's own numbers: x and named series, log axes where asked.
// Nothing is computed but the drawing's coordinates.
export const LINE_COLOURS = ["#1f5fa8", "#b5471b", "#2a7a3b", "#7a3b9a", "#8a6d00", "#444444"];

export function drawLines(box, x, series, {logX = false, logY = false, xLabel = "", yLabel = ""} = {}) {
  box.replaceChildren();
  const W = 480;
  const H = 260;
  const left = 56;
  const right = 10;
  const top = 22;
  const bottom = 36;
  const tx = (v) => (logX ? Math.log10(v) : v);
  const ty = (v) => (logY ? Math.log10(v) : v);
  const ok = (v, log) => typeof v === "number" && Number.isFinite(v) && (!log || v > 0);
  const xs = x.filter((v) => ok(v, logX)).map(tx);
  const ys = series.flatMap((s) => s.values.filter((v) => ok(v, logY)).map(ty));
  if (!xs.length || !ys.length) { box.toggleAttribute("hidden", true); return; }
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  let [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  if (y1 === y0) { y0 -= 1; y1 += 1; }
  const X = (v) => left + (tx(v) - x0) / (x1 - x0 || 1) * (W - left - right);
  const Y = (v) => H - bottom - (ty(v) - y0) / (y1 - y0) * (H - top - bottom);
  box.setAttribute("viewBox", `0 0 ${W} ${H}`);
  box.append(svg("line", {x1: left, x2: W - right, y1: H - bottom, y2: H - bottom, class: "axis"}));
  box.append(svg("line", {x1: left, x2: left, y1: top, y2: H - bottom, class: "axis"}));
  const tick = (v, log) => fmt(log ? 10 ** v : v, 3);
  for (const [v, anchor] of [[x0, "start"], [x1, "end"]]) {
    box.append(svg("text", {x: left + (v - x0) / (x1 - x0 || 1) * (W - left - right), y: H - bottom + 14,
      "text-anchor": anchor, class: "label"}, tick(v, logX)));
  }
  for (const v of [y0, y1]) {
    box.append(svg("text", {x: left - 4, y: H - bottom - (v - y0) / (y1 - y0) * (H - top - bottom) + 4,
      "text-anchor": "end", class: "label"}, tick(v, logY)));
  }
  box.append(svg("text", {x: (left + W - right) / 2, y: H - 6, "text-anchor": "middle", class: "label"}, xLabel));
  box.append(svg("text", {x: 4, y: 12, class: "label"}, yLabel));
  series.forEach((s, i) => {
    const colour = s.colour || LINE_COLOURS[i % LINE_COLOURS.length];
    const points = x.map((xv, j) => [xv, s.values[j]]).filter(([a, b]) => ok(a, logX) && ok(b, logY));
    box.append(svg("polyline", {points: points.map(([a, b]) => `${X(a).toFixed(1)},${Y(b).toFixed(1)}`).join(" "),
      fill: "none", stroke: colour, "stroke-width": 1.6, "stroke-dasharray": s.dashed ? "5 3" : "none",
      "data-series": s.name}));
    box.append(svg("text", {x: W - right - 4, y: top + 12 + 13 * i, "text-anchor": "end", class: "label",
      fill: colour}, s.name));
  });
  box.toggleAttribute("hidden", false);
}

// Horizontal bars of each (output, parameter)'s S1 and ST, on [0, 1].
export function drawBars(box, rows) {
  box.replaceChildren();
  const rowHeight = 30;
  const left = 260;
  const width = 480;
  box.setAttribute("viewBox", `0 0 ${width} ${rows.length * rowHeight + 20}`);
  box.setAttribute("aria-label", "Sensitivity indices as bars");
  const X = (v) => left + Math.max(0, Math.min(1, v)) * (width - left - 10);
  box.append(svg("line", {x1: X(0), x2: X(0), y1: 0, y2: rows.length * rowHeight, class: "axis"}));
  rows.forEach(([label, , first, total], i) => {
    const y = i * rowHeight;
    box.append(svg("text", {x: 4, y: y + 18, class: "label"}, label.length > 40 ? "…" + label.slice(-39) : label));
    box.append(svg("rect", {x: X(0), y: y + 3, width: X(total) - X(0) + 0.5, height: 11, class: "bar total"}));
    box.append(svg("rect", {x: X(0), y: y + 15, width: X(first) - X(0) + 0.5, height: 11, class: "bar"}));
  });
  box.append(svg("text", {x: 4, y: rows.length * rowHeight + 15, class: "label"},
    "dark: total ST, blue: first order S1, on 0 to 1"));
  box.toggleAttribute("hidden", false);
}

// The Pareto front's first two objectives, one dot per design.
export function drawScatter(box, points, names) {
  box.replaceChildren();
  box.setAttribute("viewBox", "0 0 480 240");
  box.setAttribute("aria-label", `Pareto front: ${names[1]} against ${names[0]}`);
  const xs = points.map((p) => p[0]);
  const ys = points.map((p) => p[1]);
  const span = (v) => { const lo = Math.min(...v); const hi = Math.max(...v); return hi > lo ? [lo, hi] : [lo - 1, lo + 1]; };
  const [x0, x1] = span(xs);
  const [y0, y1] = span(ys);
  const X = (v) => 60 + (v - x0) / (x1 - x0) * 400;
  const Y = (v) => 200 - (v - y0) / (y1 - y0) * 180;
  box.append(svg("line", {x1: 60, x2: 460, y1: 200, y2: 200, class: "axis"}));
  box.append(svg("line", {x1: 60, x2: 60, y1: 20, y2: 200, class: "axis"}));
  for (const p of points) box.append(svg("circle", {cx: X(p[0]), cy: Y(p[1]), r: 4, class: "dot"}));
  box.append(svg("text", {x: 260, y: 225, "text-anchor": "middle", class: "label"}, `${names[0]} (${fmt(x0)} to ${fmt(x1)})`));
  box.append(svg("text", {x: 4, y: 14, class: "label"}, `${names[1]} (${fmt(y0)} to ${fmt(y1)})`));
  box.toggleAttribute("hidden", false);
}
