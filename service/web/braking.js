// The brake balance panel: the braking rates with no axle locked, against UN ECE R13.

import {formRoot} from "./form.js";
import {designNow, runPanel} from "./panel.js";
import {gridTable} from "./tables.js";
import {el, fmt, numbersIn, only, parseNumber} from "./util.js";

export function brakingBody() {
  const design = designNow();
  const body = only(design, ["vehicle", "suspension"]);
  const share = parseNumber(document.getElementById("braking-front").value);
  const lon = design.longitudinal || {};
  if (share !== undefined) body.distribution = {front_fraction: share};
  else if (lon.force_ratio !== undefined) body.distribution = {force_ratio: lon.force_ratio};
  else if (lon.front_fraction !== undefined) body.distribution = {front_fraction: lon.front_fraction};
  else body.distribution = {front_fraction: 0.7};
  const adhesion = numbersIn(document.getElementById("braking-adhesion").value);
  if (adhesion.length) body.adhesion = adhesion;
  body.category = document.getElementById("braking-category").value;
  return body;
}

function brakingRoots() { return [document.getElementById("braking-form"), formRoot()]; }

export async function recomputeBraking() {
  if (!document.getElementById("braking-panel").open) return;
  await runPanel("braking", "v1/braking", brakingBody(), brakingRoots(), showBraking,
    {picture: "v1/braking/plot"});
}

function showBraking(answer) {
  const out = document.getElementById("braking-tables");
  out.replaceChildren();
  const regulation = answer.regulation || {};
  const verdict = el("p", {class: "verdict " + (regulation.passes ? "pass" : "fail"), "data-key": "passes",
    text: `UN ECE R13 (${regulation.category || ""}): ${regulation.passes ? "passes" : "fails"}` +
      (answer.critical_deceleration == null ? "; no critical deceleration"
        : `; both axles lock together at z* = ${fmt(answer.critical_deceleration)} g`)});
  out.append(verdict);
  if ((regulation.failures || []).length) {
    out.append(gridTable("failures", "Where the regulation is not met",
      [["rule", "from [g]", "to [g]"], ...regulation.failures.map((f) => [f.rule, f.from, f.to])]));
  }
  out.append(gridTable("max_deceleration", "Largest braking rate with no axle locked",
    [["adhesion [-]", "deceleration [g]", "locks first"],
      ...(answer.max_deceleration || []).map((m) => [m.adhesion, m.deceleration, m.locks])]));
}
