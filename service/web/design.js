// The design panel: fields set free within bounds to meet targets on the outputs.

import {outputs, recomputeAll} from "./explorer.js";
import {form, formRoot} from "./form.js";
import {designNow, designPoint, runPanel} from "./panel.js";
import {describe, doc, fieldUnit} from "./schema.js";
import {numericFields} from "./sweep.js";
import {choiceRow, gridTable} from "./tables.js";
import {fromShown, shownUnit, toShown} from "./units.js";
import {el, parseNumber, setAt, valueAt} from "./util.js";

export let designAnswer = null;
export let lastDesignBody = null;
export let designParts = null;

export function outputChoices(schemaName) {
  const s = doc.components.schemas[schemaName];
  const info = s && s.properties && s.properties.output ? describe(s.properties.output) : {};
  return info.kind === "enum" ? info.values : outputs.map((o) => o.path);
}

export function buildDesignForm() {
  const fields = numericFields();
  const free = document.getElementById("design-free");
  const targets = document.getElementById("design-targets");
  const objective = document.getElementById("design-objective");
  const names = outputChoices("DesignTarget");
  free.replaceChildren(); targets.replaceChildren(); objective.replaceChildren();
  const freeControls = [{key: "parameter", label: "field", choices: true},
    {key: "min", label: "from"}, {key: "max", label: "to"}];
  const starts = [{parameter: "suspension.front.derivative", min: -1, max: 1},
    {parameter: "suspension.rear.derivative", min: -1, max: 1}, {}];
  designParts = {
    free: starts.map((s, i) => choiceRow(free, "design-free", i, fields, freeControls,
      fields.includes(s.parameter) ? s : {})),
    targets: [{output: "pitch_deg", kind: "equals", value: 0}, {}].map((s, i) => choiceRow(targets,
      "design-target", i, names, [{key: "output", label: "output", choices: true},
        {key: "kind", label: "kind", options: ["equals", "min", "max"]}, {key: "value", label: "value"}], s)),
    objective: choiceRow(objective, "design-objective", 0, names,
      [{key: "kind", label: "kind", options: ["", "minimize", "maximize", "minimize_abs"]},
        {key: "output", label: "output", choices: true}], {kind: "minimize_abs", output: "bounce"}),
  };
}

function designBody() {
  const body = {base: null, free: [], targets: []};
  for (const row of designParts.free) {
    if (!row.parameter.value) continue;
    const unit = fieldUnit(row.parameter.value);
    body.free.push({parameter: row.parameter.value, min: fromShown(parseNumber(row.min.value), unit),
      max: fromShown(parseNumber(row.max.value), unit)});
  }
  for (const row of designParts.targets) {
    if (!row.output.value) continue;
    body.targets.push({output: row.output.value, [row.kind.value]: parseNumber(row.value.value)});
  }
  const o = designParts.objective;
  if (o.kind.value && o.output.value) body.objective = {[o.kind.value]: o.output.value};
  body.base = designPoint([...body.targets.map((t) => t.output), o.output.value]);
  return body;
}

function designRoots() { return [document.getElementById("design-form"), formRoot()]; }

export async function recomputeDesign() {
  const body = designBody();
  lastDesignBody = body;
  designAnswer = await runPanel("design", "v1/design", body, designRoots(), showDesign);
  document.getElementById("design-apply").disabled = !designAnswer;
}

export function showDesign(answer, body) {
  const out = document.getElementById("design-tables");
  out.replaceChildren();
  out.append(el("p", {class: "verdict " + (answer.met ? "pass" : "fail"), "data-key": "met",
    text: (answer.met ? "Every target met" : "Not every target can be met: the closest design") +
      ` (${answer.method || ""}, ${answer.evaluations} evaluations)`}));
  out.append(gridTable("values", "The design", [["field", "now", "solved", "unit"],
    ...Object.entries(answer.values || {}).map(([path, v]) => [path, toShown(valueAt(body.base, path), fieldUnit(path)),
      toShown(v, fieldUnit(path)), shownUnit(fieldUnit(path))])]));
  out.append(gridTable("targets", "Targets", [["output", "value", "met", "violation"],
    ...(answer.targets || []).map((t) => [t.output, t.value, t.met ? "yes" : "no", t.violation])]));
  const result = answer.result || {};
  out.append(gridTable("result", "At the solution", [["output", "value", "unit"],
    ["bounce", toShown(result.bounce, "m"), shownUnit("m")], ["pitch_deg", result.pitch_deg, "deg"]]));
}

export function applyDesign() {
  if (!designAnswer) return;
  const request = designNow();
  for (const [path, value] of Object.entries(designAnswer.values || {})) setAt(request, path, value);
  form.set(request);
  recomputeAll();
}
