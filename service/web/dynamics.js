// The time response and modes panels.

import {overlayResponse} from "./baseline.js";
import {showImage} from "./charts.js";
import {form, formRoot, objectNode} from "./form.js";
import {call} from "./http.js";
import {designNow} from "./panel.js";
import {failed, hideProblem, showProblem, showWarnings, stale} from "./problems.js";
import {answerSchema, bodySchema, unitOf} from "./schema.js";
import {keyValueTable, listTable} from "./tables.js";
import {debounce, saveBlob} from "./util.js";

// Starting values for the time-response panel's own fields, applied where they exist.
const RESPONSE_START = {simulation: {duration: 3, time_step: 0.005, rise_time: 0.2}};

export let responseExtra = null;  // form node of the fields /v1/response adds

export function buildResponseForm() {
  const steadyKeys = Object.keys(bodySchema("/v1/steady-state").properties || {});
  const full = bodySchema("/v1/response");
  const extra = {type: "object", properties: {}, required: []};
  for (const [key, sub] of Object.entries(full.properties || {})) {
    if (steadyKeys.includes(key)) continue;
    extra.properties[key] = sub;
    if ((full.required || []).includes(key)) extra.required.push(key);
  }
  const root = document.getElementById("response-form");
  responseExtra = objectNode("", "", {kind: "object", schema: extra}, true, debounce(recomputeResponse));
  responseExtra.set(RESPONSE_START);
  root.append(responseExtra.el);
}

export async function recomputeResponse() {
  if (!document.getElementById("response-panel").open) return;
  const body = {...form.get(), ...responseExtra.get()};
  const box = document.getElementById("response-problem");
  const roots = [document.getElementById("response-form"), formRoot()];
  try {
    const [answer, picture] = await Promise.all([
      call("v1/response", {body, panel: "response"}),
      call("v1/response", {body, accept: "image/svg+xml", panel: "response-svg"}),
    ]);
    hideProblem("response", box, roots);
    stale(["response-img", "response-table"], false);
    const schema = answerSchema("/v1/response");
    const table = document.getElementById("response-table");
    table.replaceChildren();
    const scalars = {};
    showWarnings("response", answer.warnings, document.getElementById("response-warnings"), roots);
    for (const [key, value] of Object.entries(answer)) {
      if (key === "warnings") continue;
      if (value && typeof value === "object" && !Array.isArray(value)) {
        // series (arrays) belong in the plot and the download, never in text
        const scalarsOnly = Object.fromEntries(Object.entries(value).filter(([, x]) => !Array.isArray(x)));
        if (Object.keys(scalarsOnly).length) {
          table.append(keyValueTable(key, scalarsOnly, (k) => unitOf(schema, key + "." + k)));
        }
      } else if (!Array.isArray(value)) scalars[key] = value;
    }
    if (Object.keys(scalars).length) table.append(keyValueTable("more", scalars, (k) => unitOf(schema, k)));
    showImage(document.getElementById("response-img"), picture, "Bounce and pitch against time");
    overlayResponse(answer, responseExtra.get());
  } catch (error) {
    if (!failed(error)) return;
    showProblem("response", error.problem || {detail: String(error)}, box, roots);
    stale(["response-img", "response-table"], true);
  }
}

export async function recomputeModes() {
  if (!document.getElementById("modes-panel").open) return;
  const keys = Object.keys(bodySchema("/v1/modes").properties || {});
  const all = form.get();
  const body = Object.fromEntries(keys.filter((k) => all[k] !== undefined).map((k) => [k, all[k]]));
  const box = document.getElementById("modes-problem");
  try {
    const answer = await call("v1/modes", {body, panel: "modes"});
    hideProblem("modes", box, [formRoot()]);
    showWarnings("modes", answer.warnings, document.getElementById("modes-warnings"), [formRoot()]);
    stale(["modes-table"], false);
    const schema = answerSchema("/v1/modes");
    const out = document.getElementById("modes-table");
    out.replaceChildren();
    const scalars = {};
    for (const [key, value] of Object.entries(answer)) {
      if (key === "warnings") continue;
      if (Array.isArray(value)) out.append(listTable(key, value, schema));
      else if (value && typeof value === "object") {
        out.append(keyValueTable(key, value, (k) => unitOf(schema, key + "." + k)));
      } else scalars[key] = value;
    }
    if (Object.keys(scalars).length) out.append(keyValueTable("more", scalars, (k) => unitOf(schema, k)));
  } catch (error) {
    if (!failed(error)) return;
    showProblem("modes", error.problem || {detail: String(error)}, box, [formRoot()]);
    stale(["modes-table"], true);
  }
}

export async function downloadResponse() {
  const body = {...designNow(), ...responseExtra.get()};
  try {
    const answer = await call("v1/response", {body, panel: "response-json"});
    saveBlob(new Blob([JSON.stringify(answer)], {type: "application/json"}), "response.json");
  } catch (error) {
    if (failed(error)) showProblem("response", error.problem || {detail: String(error)},
      document.getElementById("response-problem"), [document.getElementById("response-form"), formRoot()]);
  }
}
