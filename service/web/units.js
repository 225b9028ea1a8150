// The page's display units: conversions between the API's SI numbers and the numbers shown.

import {fmt} from "./util.js";

// Display units. "SI" shows every number in the unit the API states; "Engineering"
// shows (and reads) lengths in mm, rates in N/mm and N s/mm, speeds in km/h and angles
// in degrees. Each conversion is shown = si * mul / div, read back as si = shown * div / mul
// (so that 42 N/mm is 42000 N/m exactly). Requests are always sent in SI.
const ENGINEERING = {
  "m": {unit: "mm", mul: 1000, div: 1},
  "N/m": {unit: "N/mm", mul: 1, div: 1000},
  "N s/m": {unit: "N s/mm", mul: 1, div: 1000},
  "m/s": {unit: "km/h", mul: 36, div: 10},
  "rad": {unit: "deg", mul: 180, div: Math.PI},
  "m/g": {unit: "mm/g", mul: 1000, div: 1},
};
export let units = "SI";

// The units a switch or a restored page state names (an import is read-only to its importers).
export function setUnits(next) { units = next; }

function conversion(unit) { return units === "Engineering" ? ENGINEERING[unit] : undefined; }

export function shownUnit(unit) { const c = conversion(unit); return c ? c.unit : unit; }

// An SI number as shown (12 significant digits, so that 0.3 m is 300 mm, not 300.00000000000006).
export function toShown(value, unit) {
  const c = conversion(unit);
  if (!c || typeof value !== "number") return value;
  return Number((value * c.mul / c.div).toPrecision(12));
}

export function fromShown(value, unit) {
  const c = conversion(unit);
  if (!c || typeof value !== "number") return value;
  return value * c.div / c.mul;
}

export function display(value, unit) {
  if (typeof value !== "number") return {text: fmt(value), unit: shownUnit(unit)};
  return {text: fmt(toShown(value, unit)), unit: shownUnit(unit)};
}
