// The studies panel: samples, sensitivity indices and Pareto fronts, run as jobs with
// their progress shown.

import {drawBars, drawScatter} from "./charts.js";
import {outputChoices} from "./design.js";
import {formRoot} from "./form.js";
import {jobHeaders} from "./http.js";
import {designPoint} from "./panel.js";
import {hideProblem, showProblem, showWarnings} from "./problems.js";
import {fieldUnit} from "./schema.js";
import {numericFields} from "./sweep.js";
import {choiceRow, gridTable} from "./tables.js";
import {fromShown} from "./units.js";
import {parseNumber} from "./util.js";

export let studyParts = null;
let studyJob = null;       // the running job's status URL
let studyTimer = null;

export function buildStudiesForm() {
  const fields = numericFields();
  const names = outputChoices("DesignTarget");
  const params = document.getElementById("study-parameters");
  const outs = document.getElementById("study-outputs");
  params.replaceChildren(); outs.replaceChildren();
  const starts = [{parameter: "suspension.front.derivative", min: -1, max: 1},
    {parameter: "suspension.rear.derivative", min: -1, max: 1}, {}];
  studyParts = {
    parameters: starts.map((s, i) => choiceRow(params, "study-parameter", i, fields,
      [{key: "parameter", label: "field", choices: true}, {key: "min", label: "from"}, {key: "max", label: "to"}],
      fields.includes(s.parameter) ? s : {})),
    outputs: [{output: "pitch_deg", kind: "minimize_abs"}, {output: "bounce", kind: "minimize_abs"}].map((s, i) =>
      choiceRow(outs, "study-output", i, names, [{key: "output", label: "output", choices: true},
        {key: "kind", label: "Pareto objective", options: ["minimize", "maximize", "minimize_abs"]}], s)),
  };
}

function studyRequest() {
  const kind = document.getElementById("study-kind").value;
  const base = designPoint(studyParts.outputs.map((r) => r.output.value));
  const parameters = studyParts.parameters.filter((r) => r.parameter.value).map((r) => {
    const unit = fieldUnit(r.parameter.value);
    return {parameter: r.parameter.value, min: fromShown(parseNumber(r.min.value), unit),
      max: fromShown(parseNumber(r.max.value), unit)};
  });
  const chosen = studyParts.outputs.filter((r) => r.output.value);
  const count = parseNumber(document.getElementById("study-count").value);
  if (kind === "samples") {
    return {kind, path: "v1/samples", body: {base, parameters, sampling: {method: "sobol", count, seed: 1},
      outputs: chosen.map((r) => r.output.value)}};
  }
  if (kind === "sensitivity") {
    return {kind, path: "v1/sensitivity", body: {base, parameters, outputs: chosen.map((r) => r.output.value),
      samples: count, seed: 1}};
  }
  return {kind, path: "v1/design", body: {base, free: parameters, targets: [],
    objectives: chosen.map((r) => ({[r.kind.value]: r.output.value})), seed: 1}};
}

function studyRoots() { return [document.getElementById("studies-form"), formRoot()]; }

function setProgress(percent, text) {
  const bar = document.getElementById("study-progress");
  bar.setAttribute("aria-valuenow", String(Math.round(percent)));
  bar.querySelector(".done").style.width = `${Math.max(0, Math.min(100, percent))}%`;
  document.getElementById("study-status").textContent = text;
}

export async function runStudy() {
  stopPolling();
  const {kind, path, body} = studyRequest();
  const box = document.getElementById("study-problem");
  document.getElementById("study-tables").replaceChildren();
  document.getElementById("study-plot").toggleAttribute("hidden", true);
  setProgress(0, "sending");
  let response;
  try {
    response = await fetch(path, {method: "POST", body: JSON.stringify(body),
      headers: {...jobHeaders(), "Content-Type": "application/json", Prefer: "respond-async"}});
  } catch (error) { setProgress(0, String(error)); return; }
  const answer = await response.json().catch(() => ({detail: response.statusText}));
  if (!response.ok) {
    showProblem("study", {status: response.status, ...answer}, box, studyRoots());
    setProgress(0, "refused");
    return;
  }
  hideProblem("study", box, studyRoots());
  if (response.status !== 201) { finishStudy(kind, answer, body); return; }   // answered at once
  studyJob = response.headers.get("Location") || `/v1/jobs/${answer.jobID}`;
  document.getElementById("study-cancel").disabled = false;
  showJob(answer);
  poll(kind, body);
}

function showJob(status) {
  setProgress(Number(status.progress) || 0, `${status.status}: ${status.message || ""}` +
    (status.points ? ` (${status.points.done} of ${status.points.total} points)` : ""));
  document.getElementById("study-progress").dataset.status = status.status;
}

function stopPolling() { clearTimeout(studyTimer); studyTimer = null; }

function poll(kind, body) {
  studyTimer = setTimeout(async () => {
    if (!studyJob) return;
    const url = studyJob;
    const status = await fetch(url, {headers: jobHeaders()}).then((r) => r.json()).catch(() => null);
    if (!status || url !== studyJob) return;
    showJob(status);
    if (status.status === "successful") {
      const results = await fetch(url + "/results", {headers: jobHeaders()}).then((r) => r.json());
      endJob();
      finishStudy(kind, results, body);
    } else if (status.status === "failed") {
      endJob();
      showProblem("study", status.problem || {detail: status.message}, document.getElementById("study-problem"),
        studyRoots());
    } else if (status.status === "dismissed") {
      endJob();
    } else poll(kind, body);
  }, 250);
}

function endJob() {
  stopPolling();
  studyJob = null;
  document.getElementById("study-cancel").disabled = true;
}

export async function cancelStudy() {
  if (!studyJob) return;
  const url = studyJob;
  endJob();
  const response = await fetch(url, {method: "DELETE", headers: jobHeaders()});
  const status = await response.json().catch(() => ({status: "dismissed"}));
  showJob({...status, progress: status.progress ?? 0, message: status.message || "cancelled"});
}

function finishStudy(kind, answer, body) {
  setProgress(100, "done");
  showWarnings("study", answer.warnings, document.getElementById("study-warnings"), studyRoots());
  const out = document.getElementById("study-tables");
  out.replaceChildren();
  const plot = document.getElementById("study-plot");
  if (kind === "samples") {
    const summary = answer.summary || {};
    const keys = ["mean", "std", "min", "p05", "p50", "p95", "max"];
    out.append(gridTable("summary", `Summary of ${answer.size ?? ""} samples` +
      (summary.invalid ? `, ${summary.invalid} invalid` : ""), [["output", ...keys],
      ...Object.entries(summary).filter(([, s]) => s && typeof s === "object").map(([name, s]) =>
        [name, ...keys.map((k) => s[k])])]));
    plot.toggleAttribute("hidden", true);
  } else if (kind === "sensitivity") {
    const rows = [["output", "parameter", "first order S1", "total ST"]];
    for (const [name, s] of Object.entries(answer.outputs || {})) {
      for (const p of Object.keys(s.total || {})) rows.push([name + " / " + p, p, s.first_order[p], s.total[p]]);
    }
    out.append(gridTable("indices", `Sobol' indices (${answer.evaluations} evaluations)`, rows));
    drawBars(plot, rows.slice(1));
  } else {
    const names = body.objectives.map((o) => Object.values(o)[0]);
    const points = (answer.pareto || []).map((p) => names.map((n) => p.outputs[n]));
    out.append(gridTable("pareto", `Pareto front (${answer.method}, ${answer.evaluations} evaluations)`,
      [["point", ...names], ...points.map((p, i) => [i + 1, ...p])]));
    drawScatter(plot, points, names);
  }
}
