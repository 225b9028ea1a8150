// The explorer page of the Suspension Attitude Service.
//
// The request form is built from the service's own /openapi.json (no field is named
// here, so a field added to the schema appears with no edit), and every number shown
// comes from the public API: this script computes no physics. It only converts units
// for display (m -> mm, rad -> deg) and draws what the answers say.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const DEBOUNCE_MS = 300;
const PREFERRED_PRESET = "paper-conventional";
// Starting values for the time-response panel's own fields, applied where they exist.
const RESPONSE_START = {simulation: {duration: 3, time_step: 0.005, rise_time: 0.2}};

let doc = null;          // the OpenAPI document
let form = null;         // the steady-state request's form node
let responseExtra = null;  // form node of the fields /v1/response adds
let presets = [];
let outputs = [];        // [{path, unit}] numeric outputs of a steady state
const controllers = {};  // in-flight request of each panel

// ---------------------------------------------------------------- small helpers

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === null || value === false) continue;
    if (key === "text") node.textContent = value;
    else node.setAttribute(key, value === true ? "" : value);
  }
  for (const child of children) if (child != null) node.append(child);
  return node;
}

function svg(tag, attrs = {}, text) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [key, value] of Object.entries(attrs)) node.setAttribute(key, value);
  if (text !== undefined) node.textContent = text;
  return node;
}

function debounce(fn, ms = DEBOUNCE_MS) {
  let timer = null;
  return (...args) => { clearTimeout(timer); timer = setTimeout(() => fn(...args), ms); };
}

function idFor(prefix, path) { return prefix + "-" + (path || "root").replace(/[^A-Za-z0-9_-]/g, "-"); }

// "Effective spring stiffness ... [N/m]" -> {text: "Effective ...", unit: "N/m"}
function splitUnit(description) {
  const match = /^(.*?)\s*\[([^\]]*)\]\s*\.?\s*$/s.exec(description || "");
  return match ? {text: match[1], unit: match[2]} : {text: description || "", unit: ""};
}

function fmt(value, digits = 4) {
  if (value === null || value === undefined) return "null";
  if (typeof value !== "number") return String(value);
  if (value === 0) return "0";
  if (Math.abs(value) >= 10 ** digits) return value.toFixed(0);
  return Number(value.toPrecision(digits)).toString();
}

// Display unit: lengths in mm and angles in degrees; everything else as the API says.
function display(value, unit) {
  if (typeof value !== "number") return {text: fmt(value), unit};
  if (unit === "m") return {text: fmt(value * 1000), unit: "mm"};
  if (unit === "rad") return {text: fmt(value * 180 / Math.PI), unit: "deg"};
  return {text: fmt(value), unit};
}

// ---------------------------------------------------------------- HTTP

let apiKey = null;

async function call(path, {body, accept = "application/json", panel} = {}) {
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

// ---------------------------------------------------------------- the schema walker

function lookup(ref) {
  if (!ref.startsWith("#/")) throw new Error("external $ref not supported: " + ref);
  return ref.slice(2).split("/").reduce(
    (node, key) => node[key.replace(/~1/g, "/").replace(/~0/g, "~")], doc);
}

// A schema with $ref followed and allOf merged; the referring schema's own keywords
// (description, default) win over the target's.
function resolve(schema, depth = 0) {
  if (!schema || typeof schema !== "object") return {};
  if (depth > 32) throw new Error("schema nesting too deep");
  let out = {...schema};
  if (out.$ref) {
    const target = resolve(lookup(out.$ref), depth + 1);
    delete out.$ref;
    out = {...target, ...out};
  }
  if (Array.isArray(out.allOf)) {
    const parts = out.allOf.map((part) => resolve(part, depth + 1));
    delete out.allOf;
    let merged = {};
    for (const part of parts) {
      merged = {...merged, ...part,
        properties: {...(merged.properties || {}), ...(part.properties || {})},
        required: [...(merged.required || []), ...(part.required || [])]};
    }
    out = {...merged, ...out,
      properties: {...merged.properties, ...(out.properties || {})},
      required: [...merged.required, ...(out.required || [])]};
  }
  return out;
}

function isNull(schema) {
  return schema.type === "null" || (Array.isArray(schema.type) && schema.type.length === 1
    && schema.type[0] === "null") || (schema.enum && schema.enum.length === 1 && schema.enum[0] === null);
}

// A field's kind and what the form needs to know about it.
function describe(schema) {
  let s = resolve(schema);
  const own = {description: s.description, title: s.title, default: s.default};
  let nullable = false;
  const alternatives = s.oneOf || s.anyOf;
  if (Array.isArray(alternatives)) {
    const refs = [];
    const options = [];
    for (const alternative of alternatives) {
      const resolved = resolve(alternative);
      if (isNull(resolved)) { nullable = true; continue; }
      options.push(resolved);
      refs.push(alternative.$ref);
    }
    if (options.length === 1) {
      s = {...options[0], description: own.description ?? options[0].description,
        title: own.title ?? options[0].title, default: own.default ?? options[0].default};
    } else if (options.length > 1) {
      const allObjects = options.every((o) => o.type === "object" || o.properties);
      return {...own, nullable, discriminator: s.discriminator, options, refs,
        kind: allObjects ? "choice" : "json"};
    }
  }
  let type = s.type;
  if (Array.isArray(type)) {
    nullable = nullable || type.includes("null");
    type = type.filter((t) => t !== "null");
    type = type.length === 1 ? type[0] : "json";
  }
  const base = {...own, description: s.description, default: s.default, nullable, schema: s,
    minimum: s.minimum ?? s.exclusiveMinimum, maximum: s.maximum ?? s.exclusiveMaximum};
  if (s.const !== undefined) return {...base, kind: "const", value: s.const};
  if (Array.isArray(s.enum)) {
    const values = s.enum.filter((v) => v !== null);
    if (values.length === 1) return {...base, kind: "const", value: values[0]};
    return {...base, kind: "enum", values};
  }
  if (type === "object" || s.properties) return {...base, kind: "object"};
  if (type === "number" || type === "integer") return {...base, kind: "number", integer: type === "integer"};
  if (type === "boolean") return {...base, kind: "boolean"};
  if (type === "string") return {...base, kind: "string"};
  if (type === "array") {
    const items = describe(s.items || {});
    return {...base, kind: items.kind === "number" ? "numbers" : "json"};
  }
  return {...base, kind: "json"};
}

// The discriminating value of each option of a choice (or its title).
function optionNames(info) {
  const prop = info.discriminator && info.discriminator.propertyName;
  const mapping = (info.discriminator && info.discriminator.mapping) || {};
  const byRef = {};
  for (const [name, ref] of Object.entries(mapping)) byRef[ref] = name;
  return info.options.map((option, i) => {
    if (info.refs[i] && byRef[info.refs[i]]) return byRef[info.refs[i]];
    for (const [name, sub] of Object.entries(option.properties || {})) {
      if (prop && name !== prop) continue;
      const d = describe(sub);
      if (d.kind === "const") return String(d.value);
    }
    return option.title || "option " + (i + 1);
  });
}

// ---------------------------------------------------------------- form nodes
// Each node: {el, get() -> value or undefined (left out), set(value)}.

function fieldShell(path, name, info, required) {
  const {text, unit} = splitUnit(info.description);
  const id = idFor("f", path);
  const label = el("label", {for: id}, name, unit ? el("span", {class: "unit", text: ` [${unit}]`}) : null,
    required ? null : el("span", {class: "optional", text: " optional"}));
  const help = text ? el("small", {class: "help", id: id + "-help", text}) : null;
  const error = el("div", {class: "error", id: id + "-error"});
  const wrapper = el("div", {class: "field", "data-path": path, "data-kind": info.kind}, label);
  return {id, wrapper, help, error, unit, describedBy: [help && help.id, error.id].filter(Boolean).join(" ")};
}

function parseNumber(text) {
  const t = text.trim();
  if (t === "") return undefined;
  if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return Number(t);
  return t;  // sent as written: the service says what is wrong with it
}

function leafNode(path, name, info, required, onChange) {
  const shell = fieldShell(path, name, info, required);
  let input;
  let get;
  let set;
  if (info.kind === "enum" || info.kind === "boolean") {
    const values = info.kind === "boolean" ? [true, false] : info.values;
    input = el("select", {id: shell.id});
    if (!required) input.append(el("option", {value: "", text: info.default !== undefined && info.default !== null
      ? `(default: ${info.default})` : "(none)"}));
    values.forEach((v, i) => input.append(el("option", {value: String(i), text: String(v)})));
    get = () => (input.value === "" ? undefined : values[Number(input.value)]);
    set = (v) => {
      const i = values.indexOf(v);
      input.value = i >= 0 ? String(i) : (required ? "0" : "");
    };
    input.addEventListener("change", onChange);
  } else if (info.kind === "const") {
    input = el("output", {id: shell.id, text: String(info.value)});
    get = () => info.value;
    set = () => {};
  } else if (info.kind === "json") {
    input = el("textarea", {id: shell.id, rows: 2, spellcheck: "false"});
    get = () => {
      const t = input.value.trim();
      if (t === "") return undefined;
      try { return JSON.parse(t); } catch (e) { return t; }
    };
    set = (v) => { input.value = v === undefined || v === null ? "" : JSON.stringify(v); };
    input.addEventListener("input", onChange);
  } else {
    const numeric = info.kind === "number" || info.kind === "numbers";
    input = el("input", {id: shell.id, type: "text", autocomplete: "off", spellcheck: "false",
      inputmode: info.kind === "number" ? (info.integer ? "numeric" : "decimal") : undefined,
      placeholder: info.kind === "numbers" ? "comma separated" :
        (info.default !== undefined && info.default !== null ? `default ${info.default}` : undefined)});
    if (info.kind === "number") {
      get = () => parseNumber(input.value);
    } else if (info.kind === "numbers") {
      get = () => (input.value.trim() === "" ? undefined
        : input.value.split(/[,;\s]+/).filter((t) => t !== "").map(parseNumber));
    } else {
      get = () => (input.value === "" ? undefined : input.value);
    }
    set = (v) => {
      input.value = v === undefined || v === null ? "" : Array.isArray(v) ? v.join(", ") : String(v);
    };
    input.addEventListener("input", onChange);
    if (numeric) input.dataset.numeric = "1";
  }
  if (input.setAttribute) input.setAttribute("aria-describedby", shell.describedBy);
  shell.wrapper.append(input, shell.help || "", shell.error);
  return {el: shell.wrapper, get, set, info};
}

// Properties in the order the schema requires them (the models' own order), then the rest.
function ordered(schema) {
  const entries = Object.entries(schema.properties || {});
  const required = schema.required || [];
  const rank = (key) => (required.includes(key) ? required.indexOf(key) : required.length);
  return entries.map((e, i) => [e, i]).sort((p, q) => rank(p[0][0]) - rank(q[0][0]) || p[1] - q[1])
    .map(([e]) => e);
}

function objectNode(path, name, info, required, onChange, bare = false) {
  const schema = info.schema;
  const {text, unit} = splitUnit(info.description);
  const box = el("fieldset", {class: bare ? "variant" : "group", "data-path": path, "data-kind": "object"});
  const error = el("div", {class: "error", id: idFor("f", path) + "-error"});
  const body = el("div", {class: "fields"});
  let toggle = null;
  if (path && !bare) {
    const legend = el("legend");
    if (required) legend.append(name);
    else {
      // an optional group: left out of the request until switched on
      toggle = el("input", {type: "checkbox", id: idFor("f", path) + "-on"});
      legend.append(el("label", {for: toggle.id}, toggle, " " + name));
    }
    if (text || unit) legend.append(el("small", {class: "help", text: " " + text + (unit ? ` [${unit}]` : "")}));
    box.append(legend);
  }
  box.append(error, body);
  let children = null;
  let kept = {};
  const build = () => {
    body.replaceChildren();
    children = {};
    const req = new Set(schema.required || []);
    for (const [key, sub] of ordered(schema)) {
      const child = makeNode(path ? path + "." + key : key, key, sub, req.has(key), onChange);
      children[key] = child;
      if (key === info.hideKey) child.el.hidden = true;  // a union's tag: its select shows it
      body.append(child.el);
      if (kept[key] !== undefined) child.set(kept[key]);
    }
  };
  const collect = () => {
    const value = {};
    for (const [key, child] of Object.entries(children || {})) {
      const v = child.get();
      if (v !== undefined) value[key] = v;
    }
    return value;
  };
  const drop = () => { kept = collect(); body.replaceChildren(); children = null; };
  const get = () => (children ? collect() : undefined);
  const set = (v) => {
    kept = v && typeof v === "object" ? {...v} : {};
    if (toggle) toggle.checked = v !== undefined && v !== null;
    if (!toggle || toggle.checked) build(); else drop();
  };
  if (toggle) {
    toggle.addEventListener("change", () => { if (toggle.checked) build(); else drop(); onChange(); });
  } else build();
  return {el: box, get, set, info};
}

function choiceNode(path, name, info, required, onChange) {
  const names = optionNames(info);
  const prop = info.discriminator && info.discriminator.propertyName;
  const id = idFor("f", path) + "-choice";
  const select = el("select", {id});
  if (!required || info.nullable) select.append(el("option", {value: "", text: "(none)"}));
  names.forEach((n, i) => select.append(el("option", {value: String(i), text: n})));
  const {text} = splitUnit(info.description);
  const box = el("fieldset", {class: "group", "data-path": path, "data-kind": "choice"},
    el("legend", {}, el("label", {for: id}, name + " "), select,
      text ? el("small", {class: "help", text: " " + text}) : null),
    el("div", {class: "error", id: idFor("f", path) + "-error"}));
  let current = null;
  const show = (index, value) => {
    if (current) current.el.remove();
    current = null;
    if (index === "") return;
    const option = info.options[Number(index)];
    current = objectNode(path, name, {...describe(option), schema: option, hideKey: prop}, true,
      onChange, true);
    current.set(value || {});
    box.append(current.el);
  };
  const pick = (value) => {
    if (value === undefined || value === null) return required ? "0" : "";
    if (prop && value[prop] !== undefined) {
      const i = names.indexOf(String(value[prop]));
      if (i >= 0) return String(i);
    }
    // no discriminator: the option whose properties hold the most of the value's keys
    let best = 0;
    let bestScore = -1;
    info.options.forEach((option, i) => {
      const keys = Object.keys(option.properties || {});
      const score = Object.keys(value).filter((k) => keys.includes(k)).length
        - Object.keys(value).filter((k) => !keys.includes(k)).length;
      if (score > bestScore) { best = i; bestScore = score; }
    });
    return String(best);
  };
  select.addEventListener("change", () => {
    const carried = current ? current.get() : {};
    if (carried && prop) delete carried[prop];
    show(select.value, carried);
    onChange();
  });
  return {
    el: box, info,
    get: () => (current ? current.get() : undefined),
    set: (value) => { select.value = pick(value); show(select.value, value); },
  };
}

function makeNode(path, name, schema, required, onChange) {
  const info = describe(schema);
  if (path.split(".").length > 12) return leafNode(path, name, {...info, kind: "json"}, required, onChange);
  if (info.kind === "object") return objectNode(path, name, info, required, onChange);
  if (info.kind === "choice") return choiceNode(path, name, info, required, onChange);
  return leafNode(path, name, info, required, onChange);
}

// ---------------------------------------------------------------- the API's schemas

function bodySchema(path) {
  const op = doc.paths[path] && doc.paths[path].post;
  return resolve(op.requestBody.content["application/json"].schema);
}

function answerSchema(path) {
  const content = doc.paths[path].post.responses["200"].content;
  return resolve(content["application/json"].schema);
}

// Every numeric leaf of a schema, by dotted path, with its unit.
function numericLeaves(schema, prefix = "", depth = 0, out = []) {
  if (depth > 8) return out;
  for (const [key, sub] of Object.entries(resolve(schema).properties || {})) {
    const path = prefix ? prefix + "." + key : key;
    const info = describe(sub);
    if (info.kind === "object") numericLeaves(info.schema, path, depth + 1, out);
    else if (info.kind === "number") out.push({path, unit: splitUnit(info.description).unit});
  }
  return out;
}

// A field's unit; "as named" (or none) takes the unit its enclosing object states.
function unitOf(schema, path) {
  let s = resolve(schema);
  let outer = "";
  for (const key of path.split(".")) {
    const sub = (s.properties || {})[key];
    if (!sub) return "";
    const info = describe(sub);
    const unit = splitUnit(info.description).unit;
    s = info.schema || {};
    if (info.kind !== "object") return unit && unit !== "as named" ? unit : outer || unit;
    if (unit && unit !== "as named") outer = unit;
  }
  return "";
}

// ---------------------------------------------------------------- errors beside fields

// Messages beside fields, kept per source (each panel's request), so that one
// panel's answer does not wipe another's messages.
function clearErrors(root, source) {
  for (const item of root.querySelectorAll(`.error-item[data-source="${source}"]`)) {
    const slot = item.parentElement;
    item.remove();
    tidy(slot);
  }
  for (const field of root.querySelectorAll(".has-error")) {
    if (field.querySelector(":scope > .error").childElementCount) continue;
    field.classList.remove("has-error");
    const input = field.querySelector(":scope > input, :scope > select, :scope > textarea");
    if (input) input.removeAttribute("aria-invalid");
  }
}

// The same message from several panels' requests is shown once.
function tidy(slot) {
  const seen = new Set();
  for (const item of slot.children) {
    item.hidden = seen.has(item.textContent);
    seen.add(item.textContent);
  }
}

// The element of `root` for a problem's `loc` (["body", "suspension", "front", ...]):
// the deepest field on the path; union tags and list indices not on the form are skipped.
function fieldFor(root, loc) {
  const parts = (loc || []).slice(loc && loc[0] === "body" ? 1 : 0).map(String);
  let path = [];
  let found = null;
  for (const part of parts) {
    const candidate = [...path, part].join(".");
    const hit = root.querySelector(`[data-path="${CSS.escape(candidate)}"]`);
    if (hit) { path = [...path, part]; found = hit; }
    else if (root.querySelector(`[data-path^="${CSS.escape(candidate + ".")}"]`)) path = [...path, part];
  }
  return found;
}

function showProblem(source, problem, box, roots) {
  box.hidden = false;
  box.replaceChildren(el("strong", {text: `${problem.status || ""} ${problem.title || "Error"}: `}),
    problem.detail || "");
  for (const root of roots) clearErrors(root, source);
  const unplaced = [];
  for (const item of problem.errors || []) {
    const root = roots.find((r) => fieldFor(r, item.loc));
    if (!root) unplaced.push(item);
    for (const root of roots) {
      const field = fieldFor(root, item.loc);
      if (!field) continue;
      const slot = field.querySelector(":scope > .error");
      slot.append(el("span", {class: "error-item", "data-source": source, text: item.msg}));
      tidy(slot);
      field.classList.add("has-error");
      const input = field.querySelector(":scope > input, :scope > select, :scope > textarea");
      if (input) input.setAttribute("aria-invalid", "true");
      break;
    }
  }
  // messages with no field on this page to stand beside
  if (unplaced.length > 1 || (unplaced.length === 1 && !(problem.detail || "").includes(unplaced[0].msg))) {
    box.append(el("ul", {}, ...unplaced.map((item) =>
      el("li", {text: `${(item.loc || []).join(".")}: ${item.msg}`}))));
  }
}

function hideProblem(source, box, roots) {
  box.hidden = true;
  box.replaceChildren();
  for (const root of roots) clearErrors(root, source);
}

function failed(error) { return error.name !== "AbortError"; }

// A panel's last picture and tables, dimmed while its latest request is rejected.
function stale(ids, yes) { for (const id of ids) document.getElementById(id).classList.toggle("stale", yes); }

// ---------------------------------------------------------------- steady state

function setStatus(text) { document.getElementById("status").textContent = text; }

async function recomputeSteady() {
  const body = form.get();
  document.getElementById("request-json").textContent = JSON.stringify(body, null, 2);
  const problemBox = document.getElementById("problem");
  const started = performance.now();
  try {
    const answer = await call("v1/steady-state", {body, panel: "steady"});
    hideProblem("steady", problemBox, [formRoot()]);
    document.getElementById("steady").classList.remove("stale");
    showSteady(answer, body);
    setStatus(`Computed by POST /v1/steady-state in ${Math.round(performance.now() - started)} ms`);
  } catch (error) {
    if (!failed(error)) return;
    showProblem("steady", error.problem || {detail: String(error)}, problemBox, [formRoot()]);
    document.getElementById("steady").classList.add("stale");
    setStatus("The service rejected the request: see the messages beside the fields");
  }
}

function formRoot() { return document.getElementById("request-form"); }

function showSteady(answer, request) {
  const schema = answerSchema("/v1/steady-state");
  const bounce = document.getElementById("bounce");
  const pitch = document.getElementById("pitch");
  bounce.dataset.value = String(answer.bounce);
  bounce.textContent = (answer.bounce * 1000).toFixed(3);
  const pitchDeg = answer.pitch_deg ?? answer.pitch * 180 / Math.PI;
  pitch.dataset.value = String(pitchDeg);
  pitch.textContent = pitchDeg.toFixed(4);
  drawComponents(answer);
  drawSideView(answer, request);

  const tables = document.getElementById("tables");
  tables.replaceChildren();
  const axles = ["front", "rear"].filter((k) => answer[k] && typeof answer[k] === "object");
  const done = new Set([...axles, "pitch_components"]);
  // objects of scalars, one table each (effectiveness, gradients, ...)
  for (const [key, value] of Object.entries(answer)) {
    if (done.has(key) || !value || typeof value !== "object" || Array.isArray(value)) continue;
    tables.append(keyValueTable(key, value, (k) => unitOf(schema, key + "." + k)));
    done.add(key);
  }
  if (axles.length) tables.append(axleTable(answer, axles, schema));
  const rest = Object.fromEntries(Object.entries(answer).filter(([k]) => !done.has(k)));
  tables.append(keyValueTable("more", rest, (k) => unitOf(schema, k)));
}

function keyValueTable(title, values, unit) {
  const table = el("table", {class: "kv", "data-key": title}, el("caption", {text: title}));
  for (const [key, value] of Object.entries(values)) {
    const shown = typeof value === "object" && value !== null
      ? {text: JSON.stringify(value), unit: ""} : display(value, unit(key));
    table.append(el("tr", {"data-key": key}, el("th", {scope: "row", text: key}),
      el("td", {text: shown.text}), el("td", {class: "unit", text: shown.unit})));
  }
  return table;
}

function axleTable(answer, axles, schema) {
  const keys = [];
  for (const axle of axles) for (const k of Object.keys(answer[axle])) if (!keys.includes(k)) keys.push(k);
  const table = el("table", {class: "axles", "data-key": "axles"}, el("caption", {text: "per axle"}),
    el("tr", {}, el("th", {scope: "col", text: ""}), ...axles.map((a) => el("th", {scope: "col", text: a})),
      el("th", {scope: "col", text: ""})));
  for (const key of keys) {
    const unit = unitOf(schema, axles[0] + "." + key);
    const cells = axles.map((axle) => display(answer[axle][key], unit));
    table.append(el("tr", {"data-key": key}, el("th", {scope: "row", text: key}),
      ...cells.map((c, i) => el("td", {"data-axle": axles[i], text: c.text})),
      el("td", {class: "unit", text: (cells.find((c) => c.unit) || {}).unit || ""})));
  }
  return table;
}

function drawComponents(answer) {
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
function drawSideView(answer, request) {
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

// ---------------------------------------------------------------- sweep panel

function numericFields() {
  return [...formRoot().querySelectorAll('[data-kind="number"]')].map((n) => n.dataset.path);
}

function fieldValue(path) {
  const node = formRoot().querySelector(`[data-path="${CSS.escape(path)}"] > input`);
  return node ? parseNumber(node.value) : undefined;
}

function fillSelect(select, values, keep, none) {
  const previous = keep ?? select.value;
  select.replaceChildren();
  if (none) select.append(el("option", {value: "", text: "(none)"}));
  for (const v of values) select.append(el("option", {value: v, text: v}));
  if ([...select.options].some((o) => o.value === previous)) select.value = previous;
}

function refreshSweepChoices() {
  const fields = numericFields();
  const x = document.getElementById("sweep-x");
  const series = document.getElementById("sweep-series");
  const firstTime = x.options.length === 0;
  fillSelect(x, fields, firstTime ? preferred(fields, "longitudinal.force_ratio") : undefined);
  fillSelect(series, fields.filter((f) => f !== x.value),
    firstTime ? preferred(fields, "suspension.rear.derivative", true) : undefined, true);
  fillSelect(document.getElementById("sweep-y"), outputs.map((o) => o.path),
    firstTime ? preferred(outputs.map((o) => o.path), "pitch_deg") : undefined);
  if (firstTime) { defaultRange(); defaultSeries(); }
}

function preferred(values, wanted, optional) {
  return values.includes(wanted) ? wanted : optional ? "" : values[0];
}

function defaultRange() {
  const path = document.getElementById("sweep-x").value;
  const info = fieldInfo(path);
  let v = fieldValue(path);
  if (typeof v !== "number") v = 0;
  let lo = v === 0 ? -1 : v * 0.5;
  let hi = v === 0 ? 1 : v * 1.5;
  if (lo > hi) [lo, hi] = [hi, lo];
  if (info && typeof info.minimum === "number") lo = Math.max(lo, info.minimum);
  if (info && typeof info.maximum === "number") hi = Math.min(hi, info.maximum);
  document.getElementById("sweep-start").value = fmt(lo);
  document.getElementById("sweep-stop").value = fmt(hi);
}

function defaultSeries() {
  const path = document.getElementById("sweep-series").value;
  const input = document.getElementById("sweep-values");
  if (!path) { input.value = ""; return; }
  const v = fieldValue(path);
  input.value = typeof v !== "number" ? "" : v === 0 ? "-0.5, 0, 0.5"
    : (path === "suspension.rear.derivative" ? "-0.5, 0, 0.5" : [v * 0.5, v, v * 1.5].map((t) => fmt(t)).join(", "));
}

const fieldInfos = {};
function fieldInfo(path) { return fieldInfos[path]; }

function sweepBody() {
  const x = document.getElementById("sweep-x").value;
  const series = document.getElementById("sweep-series").value;
  const axes = [{parameter: x, start: parseNumber(document.getElementById("sweep-start").value),
    stop: parseNumber(document.getElementById("sweep-stop").value),
    num: parseNumber(document.getElementById("sweep-num").value)}];
  if (series) {
    axes.push({parameter: series, values: document.getElementById("sweep-values").value
      .split(/[,;\s]+/).filter((t) => t !== "").map(parseNumber)});
  }
  return {base: form.get(), axes, x, series, y: document.getElementById("sweep-y").value};
}

function sweepRoots() { return [formRoot(), document.getElementById("sweep-form")]; }

async function recomputeSweep() {
  if (!document.getElementById("sweep-panel").open) return;
  const {base, axes, x, series, y} = sweepBody();
  const body = {base, axes, x, y};
  if (series) body.series = series;
  const img = document.getElementById("sweep-img");
  const box = document.getElementById("sweep-problem");
  try {
    const blob = await call("v1/sweeps/plot", {body, accept: "image/svg+xml", panel: "sweep"});
    hideProblem("sweep", box, sweepRoots());
    stale(["sweep-img"], false);
    showImage(img, blob, `${y} against ${x}` + (series ? `, one curve per ${series}` : ""));
  } catch (error) {
    if (!failed(error)) return;
    showProblem("sweep", error.problem || {detail: String(error)}, box, sweepRoots());
    stale(["sweep-img"], true);
  }
}

function showImage(img, blob, alt) {
  if (img.src) URL.revokeObjectURL(img.src);
  img.src = URL.createObjectURL(blob);
  img.alt = alt;
  img.hidden = false;
}

async function downloadCsv() {
  const {base, axes} = sweepBody();
  const box = document.getElementById("sweep-problem");
  try {
    const blob = await call("v1/sweeps", {body: {base, axes}, accept: "text/csv", panel: "csv"});
    hideProblem("sweep", box, sweepRoots());
    const link = el("a", {href: URL.createObjectURL(blob), download: "sweep.csv"});
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
  } catch (error) {
    if (failed(error)) showProblem("sweep", error.problem || {detail: String(error)}, box, sweepRoots());
  }
}

// ---------------------------------------------------------------- time response panel

function buildResponseForm() {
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

async function recomputeResponse() {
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
    for (const [key, value] of Object.entries(answer)) {
      if (value && typeof value === "object" && !Array.isArray(value)) {
        table.append(keyValueTable(key, value, (k) => unitOf(schema, key + "." + k)));
      } else if (!Array.isArray(value)) scalars[key] = value;
    }
    if (Object.keys(scalars).length) table.append(keyValueTable("more", scalars, (k) => unitOf(schema, k)));
    showImage(document.getElementById("response-img"), picture, "Bounce and pitch against time");
  } catch (error) {
    if (!failed(error)) return;
    showProblem("response", error.problem || {detail: String(error)}, box, roots);
    stale(["response-img", "response-table"], true);
  }
}

// ---------------------------------------------------------------- modes panel

async function recomputeModes() {
  if (!document.getElementById("modes-panel").open) return;
  const keys = Object.keys(bodySchema("/v1/modes").properties || {});
  const all = form.get();
  const body = Object.fromEntries(keys.filter((k) => all[k] !== undefined).map((k) => [k, all[k]]));
  const box = document.getElementById("modes-problem");
  try {
    const answer = await call("v1/modes", {body, panel: "modes"});
    hideProblem("modes", box, [formRoot()]);
    stale(["modes-table"], false);
    const schema = answerSchema("/v1/modes");
    const out = document.getElementById("modes-table");
    out.replaceChildren();
    const scalars = {};
    for (const [key, value] of Object.entries(answer)) {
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

// A list of objects as a table, one row each; nested objects written inline.
function listTable(title, rows, schema) {
  const keys = [];
  for (const row of rows) for (const k of Object.keys(row)) if (!keys.includes(k)) keys.push(k);
  const itemSchema = describe(resolve(schema).properties[title]).schema;
  const items = itemSchema && itemSchema.items ? resolve(itemSchema.items) : {};
  const units = keys.map((k) => unitOf(items, k));
  const table = el("table", {class: "list", "data-key": title}, el("caption", {text: title}),
    el("tr", {}, ...keys.map((k, i) => el("th", {scope: "col", text: units[i] ? `${k} [${display(1, units[i]).unit}]` : k}))));
  for (const row of rows) {
    table.append(el("tr", {}, ...keys.map((k, i) => {
      const v = row[k];
      const text = v && typeof v === "object"
        ? Object.entries(v).map(([n, x]) => `${n} ${fmt(x, 3)}`).join(", ") : display(v, units[i]).text;
      return el("td", {text});
    })));
  }
  return table;
}

// ---------------------------------------------------------------- start-up

function recomputeAll() {
  recomputeSteady();
  refreshSweepChoices();
  recomputeSweep();
  recomputeResponse();
  recomputeModes();
}

function loadPreset(id) {
  const preset = presets.find((p) => p.id === id);
  if (!preset) return;
  form.set(preset.request);
  document.getElementById("preset").title = preset.description || "";
  recomputeAll();
}

function indexFieldInfos(schema, prefix = "", depth = 0) {
  if (depth > 8) return;
  for (const [key, sub] of Object.entries(resolve(schema).properties || {})) {
    const path = prefix ? prefix + "." + key : key;
    const info = describe(sub);
    fieldInfos[path] = info;
    if (info.kind === "object") indexFieldInfos(info.schema, path, depth + 1);
    if (info.kind === "choice") for (const o of info.options) indexFieldInfos(o, path, depth + 1);
  }
}

async function start() {
  try {
    doc = await call("openapi.json");
  } catch (error) {
    setStatus("Could not load the API description: " + (error.message || error));
    return;
  }
  try {
    presets = await call("v1/presets");
  } catch (error) {
    const needsKey = error.problem && error.problem.status === 401;
    setStatus(needsKey ? "This service needs an API key: enter it above."
      : "Could not load the presets: " + (error.message || error));
    if (needsKey) afterKey = start;
    return;
  }
  afterKey = null;
  if (form) { recomputeAll(); return; }
  const schema = bodySchema("/v1/steady-state");
  indexFieldInfos(schema);
  const sweepSchema = bodySchema("/v1/sweeps/plot");
  const y = sweepSchema.properties && sweepSchema.properties.y ? describe(sweepSchema.properties.y) : {};
  outputs = y.kind === "enum" ? y.values.map((path) => ({path}))
    : numericLeaves(answerSchema("/v1/steady-state"));

  const onEdit = debounce(recomputeAll);
  form = objectNode("", "", {kind: "object", schema}, true, onEdit);
  formRoot().append(form.el);
  formRoot().addEventListener("submit", (e) => e.preventDefault());
  buildResponseForm();

  const select = document.getElementById("preset");
  for (const p of presets) select.append(el("option", {value: p.id, text: `${p.id}: ${p.title}`}));
  select.value = presets.some((p) => p.id === PREFERRED_PRESET) ? PREFERRED_PRESET : (presets[0] || {}).id;
  select.disabled = false;
  document.getElementById("reload-preset").disabled = false;
  select.addEventListener("change", () => loadPreset(select.value));
  document.getElementById("reload-preset").addEventListener("click", () => loadPreset(select.value));

  const sweepEdit = debounce(recomputeSweep);
  document.getElementById("sweep-x").addEventListener("change", () => {
    refreshSweepChoices(); defaultRange(); sweepEdit();
  });
  document.getElementById("sweep-series").addEventListener("change", () => { defaultSeries(); sweepEdit(); });
  document.getElementById("sweep-y").addEventListener("change", sweepEdit);
  for (const id of ["sweep-start", "sweep-stop", "sweep-num", "sweep-values"]) {
    document.getElementById(id).addEventListener("input", sweepEdit);
  }
  document.getElementById("sweep-form").addEventListener("submit", (e) => e.preventDefault());
  document.getElementById("sweep-plot").addEventListener("click", recomputeSweep);
  document.getElementById("sweep-csv").addEventListener("click", downloadCsv);
  document.getElementById("sweep-panel").addEventListener("toggle", () => recomputeSweep());
  document.getElementById("response-panel").addEventListener("toggle", () => recomputeResponse());
  document.getElementById("modes-panel").addEventListener("toggle", () => recomputeModes());
  loadPreset(select.value);
}

document.addEventListener("DOMContentLoaded", start);
