// The pinned baseline: its steady state beside the current one, and its sweep and time
// response drawn over the current design's.

import {LINE_COLOURS, drawLines} from "./charts.js";
import {recomputeAll} from "./explorer.js";
import {form} from "./form.js";
import {call} from "./http.js";
import {failed, setStatus} from "./problems.js";
import {fieldUnit} from "./schema.js";
import {saveState} from "./state.js";
import {sweepBody} from "./sweep.js";
import {gridTable} from "./tables.js";
import {shownUnit, toShown} from "./units.js";
import {fmt, valueAt} from "./util.js";

export let baseline = null;  // {request, answer}: the pinned design and its steady state

// The baseline a restored page state names (an import is read-only to its importers).
export function setBaseline(value) { baseline = value; }

export async function pinBaseline() {
  const request = form.get();
  try {
    const answer = await call("v1/steady-state", {body: request, panel: "baseline"});
    baseline = {request, answer};
    document.getElementById("unpin").disabled = false;
    recomputeAll();
  } catch (error) {
    if (failed(error)) setStatus("The baseline was not pinned: the service rejected its design");
  }
}

export function unpinBaseline() {
  baseline = null;
  document.getElementById("unpin").disabled = true;
  document.getElementById("baseline").replaceChildren();
  for (const id of ["sweep-overlay", "response-overlay"]) document.getElementById(id).toggleAttribute("hidden", true);
  saveState();
}

const COMPARED = [["bounce", "m"], ["pitch_deg", "deg"], ["front.deflection", "m"], ["rear.deflection", "m"],
  ["front.anti_percent", "%"], ["rear.anti_percent", "%"], ["front.wheel_load", "N"], ["rear.wheel_load", "N"]];

export function showBaseline(answer) {
  const box = document.getElementById("baseline");
  box.replaceChildren();
  if (!baseline) return;
  const rows = [["output", "baseline", "current", "difference", "unit"]];
  for (const [path, unit] of COMPARED) {
    const was = valueAt(baseline.answer, path);
    const now = valueAt(answer, path);
    if (typeof was !== "number" || typeof now !== "number") continue;
    rows.push([path, toShown(was, unit), toShown(now, unit), toShown(now - was, unit), shownUnit(unit)]);
  }
  box.append(gridTable("baseline", "Pinned baseline beside the current design", rows));
}

// The sweep of the current design (solid) and of the baseline (dashed), from /v1/sweeps.
export async function overlaySweep() {
  const box = document.getElementById("sweep-overlay");
  if (!baseline || !document.getElementById("sweep-panel").open) { box.toggleAttribute("hidden", true); return; }
  const {base, axes, x, series, y} = sweepBody();
  try {
    const [now, was] = await Promise.all([
      call("v1/sweeps", {body: {base, axes}, panel: "sweep-now"}),
      call("v1/sweeps", {body: {base: baseline.request, axes}, panel: "sweep-was"})]);
    const lines = [];
    const xs = [];
    for (const [answer, dashed, who] of [[now, false, "current"], [was, true, "baseline"]]) {
      const c = answer.columns;
      const keys = series ? [...new Set(c[series])] : [null];
      keys.forEach((key, i) => {
        const rows = c[x].map((_, j) => j).filter((j) => key === null || c[series][j] === key);
        if (who === "current" && !xs.length) xs.push(...rows.map((j) => c[x][j]));
        lines.push({name: `${who}${key === null ? "" : `, ${series} = ${fmt(toShown(key, fieldUnit(series)))}`}`,
          values: rows.map((j) => c[y][j]), dashed, colour: LINE_COLOURS[i % LINE_COLOURS.length]});
      });
    }
    drawLines(box, xs.map((v) => toShown(v, fieldUnit(x))), lines, {xLabel: `${x} [${shownUnit(fieldUnit(x))}]`, yLabel: y});
  } catch (error) { box.toggleAttribute("hidden", true); }
}

// The time responses of both designs: bounce and pitch against time, from /v1/response.
export async function overlayResponse(answer, extra) {
  const box = document.getElementById("response-overlay");
  if (!baseline) { box.toggleAttribute("hidden", true); return; }
  try {
    const was = await call("v1/response", {body: {...baseline.request, ...extra}, panel: "response-was"});
    const shown = (values, unit) => values.map((v) => toShown(v, unit));
    drawLines(box, answer.time, [
      {name: `bounce, current [${shownUnit("m")}]`, values: shown(answer.bounce, "m")},
      {name: "bounce, baseline", values: shown(was.bounce, "m"), dashed: true, colour: LINE_COLOURS[0]},
      {name: `pitch, current [${shownUnit("rad")}]`, values: shown(answer.pitch, "rad"), colour: LINE_COLOURS[1]},
      {name: "pitch, baseline", values: shown(was.pitch, "rad"), dashed: true, colour: LINE_COLOURS[1]}],
    {xLabel: "time [s]", yLabel: "bounce and pitch"});
  } catch (error) { box.toggleAttribute("hidden", true); }
}
