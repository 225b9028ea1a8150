// The ride panel: comfort on a road at a speed, and at the seats.

import {drawLines} from "./charts.js";
import {formRoot} from "./form.js";
import {designNow, runPanel} from "./panel.js";
import {answerSchema, unitOf} from "./schema.js";
import {gridTable, keyValueTable} from "./tables.js";
import {fromShown, toShown} from "./units.js";
import {fmt, only, parseNumber} from "./util.js";

export const KMH = 3.6;  // km/h per m/s

export function rideBody() {
  const design = designNow();
  const road = {speed: parseNumber(document.getElementById("ride-speed").value)};
  if (typeof road.speed === "number") road.speed /= KMH;
  const cls = document.getElementById("ride-class").value;
  if (cls) road.class = cls;
  else road.roughness = parseNumber(document.getElementById("ride-roughness").value);
  const seats = rideSeats();
  const body = {...only(design, ["vehicle", "suspension"]), road};
  if (seats.length) body.seats = seats;
  return body;
}

// "driver 0.3; rear -0.6": each seat's name and position, read in the shown unit.
export function rideSeats() {
  return document.getElementById("ride-seats").value.split(";").map((t) => t.trim()).filter(Boolean)
    .map((t) => { const m = /^(.*\S)\s+(\S+)$/.exec(t); return m ? {name: m[1], x: fromShown(parseNumber(m[2]), "m")} : {name: t}; });
}

export function writeSeats(seats) {
  document.getElementById("ride-seats").value = seats.map((seat) => (seat.x === undefined ? seat.name
    : `${seat.name} ${typeof seat.x === "number" ? fmt(toShown(seat.x, "m"), 12) : seat.x}`)).join("; ");
}

function rideRoots() { return [document.getElementById("ride-form"), formRoot()]; }

export async function recomputeRide() {
  if (!document.getElementById("ride-panel").open) return;
  await runPanel("ride", "v1/ride", rideBody(), rideRoots(), showRide);
}

function showRide(answer) {
  const out = document.getElementById("ride-tables");
  out.replaceChildren();
  const comfort = answer.comfort || {};
  const rows = [["where", "vertical [m/s^2]", "total [m/s^2]", "ISO 2631-1 reaction"],
    ["body at the c.g.", comfort.vertical, comfort.total, (comfort.reaction || []).join(", ")]];
  for (const [name, seat] of Object.entries(comfort.seats || {})) {
    rows.push([name, seat.vertical, seat.total, (seat.reaction || []).join(", ")]);
  }
  out.append(gridTable("comfort", `Comfort (${answer.model}; weighted rms, pitch ${fmt(comfort.pitch)} rad/s^2)`, rows));
  const schema = answerSchema("/v1/ride");
  out.append(keyValueTable("rms", answer.rms || {}, (k) => unitOf(schema, "rms." + k)));
  const t = answer.transmissibility || {};
  const series = [{name: "bounce (c.g.)", values: t.bounce_acceleration || []},
    ...Object.entries(t.seats || {}).map(([name, values]) => ({name, values}))];
  drawLines(document.getElementById("ride-plot"), answer.frequency || [], series,
    {logX: true, logY: true, xLabel: "frequency [Hz]", yLabel: "vertical acceleration per m of road [m/s^2 per m]"});
}
