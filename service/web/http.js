// Requests to the service: one in flight per panel, the API key when the service asks for
// one, and the service's problem details thrown as errors.

import {recomputeAll} from "./explorer.js";
import {el} from "./util.js";

const controllers = {};  // in-flight request of each panel

let apiKey = null;

export async function call(path, {body, accept = "application/json", panel} = {}) {
  if (panel) {
    if (controllers[panel]) controllers[panel].abort();
    controllers[panel] = new AbortController();
  }
  const headers = {Accept: accept};
  if (body !== undefined) headers["Content-Type"] = "application/json";
  if (apiKey) headers.Authorization = "Bearer " + apiKey;
  const response = await fetch(path, {
    method: body === undefined ? "GET" : "POST", headers,
    body: body === undefined ? undefined : JSON.stringify(body),
    signal: panel ? controllers[panel].signal : undefined,
  });
  if (response.status === 401) askForKey();
  if (!response.ok) {
    let problem;
    try { problem = await response.json(); } catch (e) { problem = {detail: response.statusText}; }
    problem.status = problem.status || response.status;
    throw Object.assign(new Error(problem.detail || "error"), {problem});
  }
  return accept === "application/json" ? response.json() : response.blob();
}

// A service started with ATTITUDE_API_KEY answers /v1/* with 401 until the key is sent.
let afterKey = null;
function askForKey() {
  if (document.getElementById("api-key")) return;
  const input = el("input", {id: "api-key", type: "password", autocomplete: "off"});
  const box = el("div", {class: "preset"}, el("label", {for: "api-key", text: "API key"}), input);
  input.addEventListener("change", () => {
    apiKey = input.value.trim() || null;
    (afterKey || recomputeAll)();
  });
  document.querySelector("header.top").append(box);
  input.focus();
}

// What runs once the key is given (by default, every panel's request again).
export function setAfterKey(next) { afterKey = next; }

export function jobHeaders() {
  const headers = {Accept: "application/json"};
  if (apiKey) headers.Authorization = "Bearer " + apiKey;
  return headers;
}
