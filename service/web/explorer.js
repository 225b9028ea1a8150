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
let units = "SI";

function conversion(unit) { return units === "Engineering" ? ENGINEERING[unit] : undefined; }

function shownUnit(unit) { const c = conversion(unit); return c ? c.unit : unit; }

// An SI number as shown (12 significant digits, so that 0.3 m is 300 mm, not 300.00000000000006).
function toShown(value, unit) {
  const c = conversion(unit);
  if (!c || typeof value !== "number") return value;
  return Number((value * c.mul / c.div).toPrecision(12));
}

function fromShown(value, unit) {
  const c = conversion(unit);
  if (!c || typeof value !== "number") return value;
  return value * c.div / c.mul;
}

function display(value, unit) {
  if (typeof value !== "number") return {text: fmt(value), unit: shownUnit(unit)};
  return {text: fmt(toShown(value, unit)), unit: shownUnit(unit)};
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
  const label = el("label", {for: id}, words(name),
    unit ? el("span", {class: "unit", "data-si": unit, text: ` [${shownUnit(unit)}]`}) : null,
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
      get = () => fromShown(parseNumber(input.value), shell.unit);
    } else if (info.kind === "numbers") {
      get = () => (input.value.trim() === "" ? undefined
        : input.value.split(/[,;\s]+/).filter((t) => t !== "").map((t) => fromShown(parseNumber(t), shell.unit)));
    } else {
      get = () => (input.value === "" ? undefined : input.value);
    }
    set = (v) => {
      const shown = (x) => (numeric ? toShown(x, shell.unit) : x);
      input.value = v === undefined || v === null ? "" : Array.isArray(v) ? v.map(shown).join(", ") : String(shown(v));
    };
    input.addEventListener("input", onChange);
    if (numeric) input.dataset.numeric = "1";
  }
  if (input.setAttribute) input.setAttribute("aria-describedby", shell.describedBy);
  shell.wrapper.append(input, shell.help || "", shell.error);
  return {el: shell.wrapper, get, set, info};
}

// Fields in a working order: the geometry and the springs first, then the other required
// fields in the schema's order, the optional numbers, and the optional groups (folded:
// each is left out until switched on) last. Names not listed keep the schema's order.
const FIRST = ["type", "weight", "mass", "a", "b", "wheelbase", "cg_height", "pitch_inertia",
  "front", "rear", "coupling_stiffness", "stiffness", "damping", "derivative", "anti_percent",
  "instant_centre", "tyre_stiffness", "unsprung_mass", "tyre_damping",
  "acceleration_g", "force", "force_ratio", "front_fraction", "front_force", "rear_force"];

function ordered(schema) {
  const entries = Object.entries(schema.properties || {});
  const required = schema.required || [];
  const rank = ([key, sub]) => {
    if (FIRST.includes(key)) return FIRST.indexOf(key);
    if (required.includes(key)) return 100 + required.indexOf(key);
    const kind = describe(sub).kind;
    return kind === "object" || kind === "choice" || kind === "json" ? 300 : 200;
  };
  return entries.map((e, i) => [e, i]).sort((p, q) => rank(p[0]) - rank(q[0]) || p[1] - q[1]).map(([e]) => e);
}

// A field's name in words: "cg_height" -> "c.g. height".
const WORDS = {a: "a, c.g. to front axle", b: "b, c.g. to rear axle", cg_height: "c.g. height",
  acceleration_g: "acceleration in g", force_ratio: "force ratio Fx1/Fx2", front_fraction: "front fraction Fx1/Fx",
  anti_percent: "anti %", instant_centre: "instant centre", derivative: "derivative dX/dZ",
  grade_percent: "grade %", drag_area: "drag area CdA", lift_area: "lift area ClA"};

function words(name) {
  if (!name) return name;
  return WORDS[name] || name.replace(/_/g, " ");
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
    if (required) legend.append(words(name));
    else {
      // an optional group: left out of the request until switched on
      toggle = el("input", {type: "checkbox", id: idFor("f", path) + "-on"});
      legend.append(el("label", {for: toggle.id}, toggle, " " + words(name)));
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
    el("legend", {}, el("label", {for: id}, words(name) + " "), select,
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
    showWarnings("steady", answer.warnings, document.getElementById("steady-warnings"), [formRoot()]);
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
  bounce.textContent = units === "Engineering" ? toShown(answer.bounce, "m").toFixed(3) : answer.bounce.toFixed(6);
  document.getElementById("bounce-unit").textContent = shownUnit("m");
  const pitchDeg = answer.pitch_deg ?? answer.pitch * 180 / Math.PI;
  pitch.dataset.value = String(pitchDeg);
  pitch.textContent = pitchDeg.toFixed(4);
  drawComponents(answer);
  drawSideView(answer, request);
  showBaseline(answer);

  const tables = document.getElementById("tables");
  tables.replaceChildren();
  const axles = ["front", "rear"].filter((k) => answer[k] && typeof answer[k] === "object");
  const done = new Set([...axles, "pitch_components", "warnings"]);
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
    const shown = Array.isArray(value) && value.length > 6 ? {text: `${value.length} values`, unit: ""}
      : typeof value === "object" && value !== null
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
  if (info && typeof info.minimum === "number") lo = Math.max(lo, toShown(info.minimum, fieldUnit(path)));
  if (info && typeof info.maximum === "number") hi = Math.min(hi, toShown(info.maximum, fieldUnit(path)));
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
function fieldUnit(path) { const info = fieldInfos[path]; return info ? splitUnit(info.description).unit : ""; }

function sweepBody() {
  const x = document.getElementById("sweep-x").value;
  const series = document.getElementById("sweep-series").value;
  const axes = [{parameter: x, start: fromShown(parseNumber(document.getElementById("sweep-start").value), fieldUnit(x)),
    stop: fromShown(parseNumber(document.getElementById("sweep-stop").value), fieldUnit(x)),
    num: parseNumber(document.getElementById("sweep-num").value)}];
  if (series) {
    axes.push({parameter: series, values: document.getElementById("sweep-values").value
      .split(/[,;\s]+/).filter((t) => t !== "").map((t) => fromShown(parseNumber(t), fieldUnit(series)))});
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
    overlaySweep();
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

// ---------------------------------------------------------------- shared by the analyses' panels

function designNow() { return form.get() || {}; }

// The design as a design point for outputs of other analyses: the ride and brake balance
// panels' own inputs go with it where an output needs them.
function designPoint(names) {
  const base = designNow();
  if (names.some((n) => String(n).startsWith("ride."))) {
    const ride = rideBody();
    base.ride = only(ride, ["road", "seats"]);
  }
  if (names.some((n) => String(n).startsWith("braking."))) {
    const braking = brakingBody();
    base.braking = {adhesion: (braking.adhesion || [])[0], category: braking.category};
  }
  return base;
}

function only(request, keys) {
  return Object.fromEntries(keys.filter((k) => request[k] !== undefined).map((k) => [k, request[k]]));
}

function numbersIn(text) {
  return String(text || "").split(/[,;\s]+/).filter((t) => t !== "").map(parseNumber);
}

function saveBlob(blob, name) {
  const link = el("a", {href: URL.createObjectURL(blob), download: name});
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}

// The service's warnings ({code, message, loc}) beside the fields their loc names, the
// others in the panel's own box.
function showWarnings(source, warnings, box, roots) {
  for (const root of roots) {
    for (const item of root.querySelectorAll(`.warning-item[data-source="${source}"]`)) item.remove();
  }
  box.replaceChildren();
  const loose = [];
  for (const warning of warnings || []) {
    let placed = false;
    for (const root of roots) {
      const field = fieldFor(root, warning.loc);
      if (!field) continue;
      const slot = field.querySelector(":scope > .error") || field;
      slot.append(el("span", {class: "warning-item", "data-source": source, "data-code": warning.code,
        text: warning.message}));
      placed = true;
      break;
    }
    if (!placed) loose.push(warning);
  }
  box.hidden = loose.length === 0;
  if (loose.length) {
    box.append(el("strong", {text: "Warnings: "}),
      el("ul", {}, ...loose.map((w) => el("li", {"data-code": w.code, text: w.message}))));
  }
}

// A panel's request: the problem beside its fields, or the answer to `show`.
async function runPanel(name, path, body, roots, show, {picture} = {}) {
  const box = document.getElementById(name + "-problem");
  const ids = [name + "-tables", picture ? name + "-img" : null].filter(Boolean);
  try {
    const calls = [call(path, {body, panel: name})];
    if (picture) calls.push(call(picture, {body, accept: "image/svg+xml", panel: name + "-svg"}));
    const [answer, image] = await Promise.all(calls);
    hideProblem(name, box, roots);
    stale(ids, false);
    showWarnings(name, answer.warnings, document.getElementById(name + "-warnings"), roots);
    show(answer, body);
    if (image) showImage(document.getElementById(name + "-img"), image, document.getElementById(name + "-img").alt);
    return answer;
  } catch (error) {
    if (!failed(error)) return null;
    showProblem(name, error.problem || {detail: String(error)}, box, roots);
    stale(ids, true);
    return null;
  }
}

// A table of rows (arrays of cells); the first row is the header.
function gridTable(key, caption, rows) {
  const table = el("table", {class: "grid", "data-key": key}, el("caption", {text: caption}));
  rows.forEach((cells, i) => {
    const tr = el("tr", i === 0 ? {} : {"data-key": String(cells[0])});
    cells.forEach((cell, j) => {
      const tag = i === 0 ? "th" : j === 0 ? "th" : "td";
      const attrs = i === 0 ? {scope: "col"} : j === 0 ? {scope: "row"} : {};
      tr.append(el(tag, {...attrs, text: typeof cell === "number" ? fmt(cell) : String(cell ?? "")}));
    });
    table.append(tr);
  });
  return table;
}

// A row of a list editor: a select of fields or outputs and number inputs, each labelled.
function choiceRow(container, prefix, index, choices, controls, start = {}) {
  const row = el("div", {class: "row", "data-index": String(index)});
  const parts = {};
  for (const control of controls) {
    const id = `${prefix}-${index}-${control.key}`;
    let input;
    if (control.options) {
      input = el("select", {id});
      for (const option of control.options) input.append(el("option", {value: option, text: option || "(none)"}));
    } else if (control.choices) {
      input = el("select", {id});
      input.append(el("option", {value: "", text: "(none)"}));
      for (const choice of choices) input.append(el("option", {value: choice, text: choice}));
    } else {
      input = el("input", {id, inputmode: "decimal", autocomplete: "off"});
    }
    if (start[control.key] !== undefined) input.value = String(start[control.key]);
    parts[control.key] = input;
    row.append(el("div", {class: "field", "data-path": `${prefix}.${index}.${control.key}`},
      el("label", {for: id, text: control.label}), input, el("div", {class: "error"})));
  }
  container.append(row);
  return parts;
}

// ---------------------------------------------------------------- time response download

async function downloadResponse() {
  const body = {...designNow(), ...responseExtra.get()};
  try {
    const answer = await call("v1/response", {body, panel: "response-json"});
    saveBlob(new Blob([JSON.stringify(answer)], {type: "application/json"}), "response.json");
  } catch (error) {
    if (failed(error)) showProblem("response", error.problem || {detail: String(error)},
      document.getElementById("response-problem"), [document.getElementById("response-form"), formRoot()]);
  }
}


// A line plot of the answer's own numbers: x and named series, log axes where asked.
// Nothing is computed but the drawing's coordinates.
const LINE_COLOURS = ["#1f5fa8", "#b5471b", "#2a7a3b", "#7a3b9a", "#8a6d00", "#444444"];

function drawLines(box, x, series, {logX = false, logY = false, xLabel = "", yLabel = ""} = {}) {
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

// ---------------------------------------------------------------- ride panel

const KMH = 3.6;  // km/h per m/s

function rideBody() {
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
function rideSeats() {
  return document.getElementById("ride-seats").value.split(";").map((t) => t.trim()).filter(Boolean)
    .map((t) => { const m = /^(.*\S)\s+(\S+)$/.exec(t); return m ? {name: m[1], x: fromShown(parseNumber(m[2]), "m")} : {name: t}; });
}

function writeSeats(seats) {
  document.getElementById("ride-seats").value = seats.map((seat) => (seat.x === undefined ? seat.name
    : `${seat.name} ${typeof seat.x === "number" ? fmt(toShown(seat.x, "m"), 12) : seat.x}`)).join("; ");
}

function rideRoots() { return [document.getElementById("ride-form"), formRoot()]; }

async function recomputeRide() {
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

// ---------------------------------------------------------------- brake balance panel

function brakingBody() {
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

async function recomputeBraking() {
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

// ---------------------------------------------------------------- design panel

let designAnswer = null;
let lastDesignBody = null;
let designParts = null;

function outputChoices(schemaName) {
  const s = doc.components.schemas[schemaName];
  const info = s && s.properties && s.properties.output ? describe(s.properties.output) : {};
  return info.kind === "enum" ? info.values : outputs.map((o) => o.path);
}

function buildDesignForm() {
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

async function recomputeDesign() {
  const body = designBody();
  lastDesignBody = body;
  designAnswer = await runPanel("design", "v1/design", body, designRoots(), showDesign);
  document.getElementById("design-apply").disabled = !designAnswer;
}

function valueAt(request, path) {
  return path.split(".").reduce((node, key) => (node == null ? undefined : node[key]), request);
}

function setAt(request, path, value) {
  const keys = path.split(".");
  let node = request;
  for (const key of keys.slice(0, -1)) node = node[key] = node[key] && typeof node[key] === "object" ? node[key] : {};
  node[keys[keys.length - 1]] = value;
}

function showDesign(answer, body) {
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

function applyDesign() {
  if (!designAnswer) return;
  const request = designNow();
  for (const [path, value] of Object.entries(designAnswer.values || {})) setAt(request, path, value);
  form.set(request);
  recomputeAll();
}

// ---------------------------------------------------------------- studies panel (jobs)

let studyParts = null;
let studyJob = null;       // the running job's status URL
let studyTimer = null;

function buildStudiesForm() {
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

function jobHeaders() {
  const headers = {Accept: "application/json"};
  if (apiKey) headers.Authorization = "Bearer " + apiKey;
  return headers;
}

async function runStudy() {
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

async function cancelStudy() {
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

// Horizontal bars of each (output, parameter)'s S1 and ST, on [0, 1].
function drawBars(box, rows) {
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
function drawScatter(box, points, names) {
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

// ---------------------------------------------------------------- units, baseline, state

let formSchema = null;
let onEdit = null;
let baseline = null;        // {request, answer}: the pinned design and its steady state
let restoring = false;

function rebuildForm(request) {
  form = objectNode("", "", {kind: "object", schema: formSchema}, true, onEdit);
  formRoot().replaceChildren(form.el);
  if (request) form.set(request);
}

// Panel inputs typed in the fields' shown units, as SI numbers (or the text as typed).
const UNIT_INPUTS = () => {
  const pairs = [["sweep-start", document.getElementById("sweep-x").value],
    ["sweep-stop", document.getElementById("sweep-x").value],
    ["sweep-values", document.getElementById("sweep-series").value]];
  for (const parts of [...(designParts ? designParts.free : []), ...(studyParts ? studyParts.parameters : [])]) {
    pairs.push([parts.min.id, parts.parameter.value], [parts.max.id, parts.parameter.value]);
  }
  return pairs;
};

function switchUnits(next) {
  if (next === units) return;
  const request = form.get();
  const seats = rideSeats();
  const typed = UNIT_INPUTS().map(([id, path]) => {
    const input = document.getElementById(id);
    return [input, fieldUnit(path), numbersIn(input.value).map((v) => fromShown(v, fieldUnit(path)))];
  });
  units = next;
  document.getElementById("units").value = next;
  rebuildForm(request);
  writeSeats(seats);
  for (const [input, unit, values] of typed) {
    if (values.length) input.value = values.map((v) => (typeof v === "number" ? fmt(toShown(v, unit), 12) : v)).join(", ");
  }
  for (const span of document.querySelectorAll("span[data-si]")) span.textContent = ` [${shownUnit(span.dataset.si)}]`;
  if (designAnswer && lastDesignBody) showDesign(designAnswer, lastDesignBody);
  recomputeAll();
}

// ---- baseline

async function pinBaseline() {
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

function unpinBaseline() {
  baseline = null;
  document.getElementById("unpin").disabled = true;
  document.getElementById("baseline").replaceChildren();
  for (const id of ["sweep-overlay", "response-overlay"]) document.getElementById(id).toggleAttribute("hidden", true);
  saveState();
}

const COMPARED = [["bounce", "m"], ["pitch_deg", "deg"], ["front.deflection", "m"], ["rear.deflection", "m"],
  ["front.anti_percent", "%"], ["rear.anti_percent", "%"], ["front.wheel_load", "N"], ["rear.wheel_load", "N"]];

function showBaseline(answer) {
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
async function overlaySweep() {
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
async function overlayResponse(answer, extra) {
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

// ---- export and import

function exportDesign() {
  saveBlob(new Blob([JSON.stringify(form.get(), null, 2) + "\n"], {type: "application/json"}), "design.json");
}

async function importDesign(file) {
  try {
    const parsed = JSON.parse(await file.text());
    const request = parsed && parsed.request && typeof parsed.request === "object" ? parsed.request : parsed;
    if (!request || typeof request !== "object" || Array.isArray(request)) throw new Error("not a design");
    form.set(request);
    recomputeAll();
    setStatus(`Imported ${file.name}`);
  } catch (error) {
    setStatus(`Could not import ${file.name}: ${error.message || error}`);
  }
}

// ---- the whole state in the URL fragment

function panelInputs() {
  const values = {};
  for (const node of document.querySelectorAll(".panel-form input[id], .panel-form select[id]")) {
    if (node.closest("#response-form")) continue;      // schema-built: kept as `response`
    values[node.id] = node.value;
  }
  return values;
}

function pageState() {
  return {units, preset: document.getElementById("preset").value, design: form.get(),
    response: responseExtra ? responseExtra.get() : undefined, inputs: panelInputs(),
    open: [...document.querySelectorAll("details.panel[open]")].map((d) => d.id),
    baseline: baseline ? baseline.request : null};
}

const saveState = debounce(() => {
  if (restoring || !form) return;
  history.replaceState(null, "", "#" + encodeURIComponent(JSON.stringify(pageState())));
}, 150);

function stateFromUrl() {
  const hash = location.hash.slice(1);
  if (!hash.startsWith("%7B") && !hash.startsWith("{")) return null;
  try { return JSON.parse(decodeURIComponent(hash)); } catch (error) { return null; }
}

async function restoreState(state) {
  restoring = true;
  try {
    if (state.units && state.units !== units) {
      units = state.units;
      document.getElementById("units").value = units;
      rebuildForm();
    }
    if (state.preset) document.getElementById("preset").value = state.preset;
    form.set(state.design || {});
    if (state.response && responseExtra) responseExtra.set(state.response);
    buildDesignForm();
    buildStudiesForm();
    refreshSweepChoices();
    const inputs = state.inputs || {};
    // the sweep's choices depend on each other: x first, then the rest
    for (const id of ["sweep-x", "sweep-series", ...Object.keys(inputs)]) {
      const node = document.getElementById(id);
      if (node && inputs[id] !== undefined) {
        node.value = inputs[id];
        if (id === "sweep-x") refreshSweepChoices();
      }
    }
    for (const id of state.open || []) {
      const node = document.getElementById(id);
      if (node && node.tagName === "DETAILS") node.open = true;
    }
    if (state.baseline) {
      try {
        baseline = {request: state.baseline, answer: await call("v1/steady-state", {body: state.baseline})};
        document.getElementById("unpin").disabled = false;
      } catch (error) { baseline = null; }
    }
  } finally {
    restoring = false;
  }
  recomputeAll();
}

// ---------------------------------------------------------------- start-up

function recomputeAll() {
  recomputeSteady();
  refreshSweepChoices();
  recomputeSweep();
  recomputeResponse();
  recomputeModes();
  recomputeRide();
  recomputeBraking();
  saveState();
}

function loadPreset(id) {
  const preset = presets.find((p) => p.id === id);
  if (!preset) return;
  form.set(preset.request);
  if (!designParts) { buildDesignForm(); buildStudiesForm(); }
  document.getElementById("preset").title = preset.description || "";
  recomputeAll();
  presetBodies(id);
}

// A preset's ready body per endpoint (`bodies`, where the service gives them): the
// panels' own inputs are taken from them.
async function presetBodies(id) {
  let detail;
  try { detail = await call(`v1/presets/${encodeURIComponent(id)}`); } catch (error) { return; }
  const bodies = detail && detail.bodies;
  if (!bodies || document.getElementById("preset").value !== id) return;
  const setValue = (elId, value) => { if (value !== undefined && value !== null) document.getElementById(elId).value = String(value); };
  const ride = bodies.ride || {};
  if (ride.road) {
    setValue("ride-class", ride.road.class ?? "");
    setValue("ride-roughness", ride.road.roughness);
    if (typeof ride.road.speed === "number") setValue("ride-speed", fmt(ride.road.speed * KMH, 12));
  }
  if (Array.isArray(ride.seats)) writeSeats(ride.seats);
  const braking = bodies.braking || {};
  if (braking.distribution && braking.distribution.front_fraction !== undefined) {
    setValue("braking-front", braking.distribution.front_fraction);
  }
  if (Array.isArray(braking.adhesion)) setValue("braking-adhesion", braking.adhesion.join(", "));
  setValue("braking-category", braking.category);
  const design = bodies.design || {};
  if (Array.isArray(design.free) && designParts) {
    designParts.free.forEach((row, i) => {
      const free = design.free[i] || {};
      const unit = fieldUnit(free.parameter || "");
      row.parameter.value = free.parameter && [...row.parameter.options].some((o) => o.value === free.parameter)
        ? free.parameter : "";
      row.min.value = free.min === undefined ? "" : fmt(toShown(free.min, unit), 12);
      row.max.value = free.max === undefined ? "" : fmt(toShown(free.max, unit), 12);
    });
  }
  if (Array.isArray(design.targets) && designParts) {
    designParts.targets.forEach((row, i) => {
      const target = design.targets[i] || {};
      const kind = ["equals", "min", "max"].find((k) => target[k] !== undefined && target[k] !== null);
      row.output.value = target.output || "";
      row.kind.value = kind || "equals";
      row.value.value = kind ? String(target[kind]) : "";
    });
  }
  if (design.objective && designParts) {
    const [kind, output] = Object.entries(design.objective)[0] || [];
    designParts.objective.kind.value = kind || "";
    designParts.objective.output.value = output || "";
  }
  recomputeRide();
  recomputeBraking();
  saveState();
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

  onEdit = debounce(recomputeAll);
  formSchema = schema;
  rebuildForm();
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
  document.getElementById("response-json").addEventListener("click", downloadResponse);
  const rideEdit = debounce(recomputeRide);
  for (const id of ["ride-class", "ride-roughness", "ride-speed", "ride-seats"]) {
    document.getElementById(id).addEventListener("input", rideEdit);
  }
  document.getElementById("ride-run").addEventListener("click", recomputeRide);
  document.getElementById("ride-panel").addEventListener("toggle", () => recomputeRide());
  const brakingEdit = debounce(recomputeBraking);
  for (const id of ["braking-front", "braking-adhesion", "braking-category"]) {
    document.getElementById(id).addEventListener("input", brakingEdit);
  }
  document.getElementById("braking-run").addEventListener("click", recomputeBraking);
  document.getElementById("braking-panel").addEventListener("toggle", () => recomputeBraking());
  document.getElementById("design-run").addEventListener("click", recomputeDesign);
  document.getElementById("design-apply").addEventListener("click", applyDesign);
  document.getElementById("study-run").addEventListener("click", runStudy);
  document.getElementById("study-cancel").addEventListener("click", cancelStudy);
  for (const id of ["ride-form", "braking-form", "design-form", "studies-form"]) {
    document.getElementById(id).addEventListener("submit", (e) => e.preventDefault());
  }
  document.getElementById("units").addEventListener("change", (e) => switchUnits(e.target.value));
  document.getElementById("pin").addEventListener("click", pinBaseline);
  document.getElementById("unpin").addEventListener("click", unpinBaseline);
  document.getElementById("export").addEventListener("click", exportDesign);
  document.getElementById("import").addEventListener("change", (e) => {
    if (e.target.files && e.target.files[0]) importDesign(e.target.files[0]);
    e.target.value = "";
  });
  for (const details of document.querySelectorAll("details.panel")) details.addEventListener("toggle", saveState);
  for (const id of ["sweep-form", "ride-form", "braking-form", "design-form", "studies-form", "response-form"]) {
    document.getElementById(id).addEventListener("input", saveState);
    document.getElementById(id).addEventListener("change", saveState);
  }
  // in-page links scroll without replacing the state in the fragment
  for (const link of document.querySelectorAll('nav.links a[href^="#"]')) {
    link.addEventListener("click", (e) => {
      e.preventDefault();
      document.getElementById(link.getAttribute("href").slice(1)).scrollIntoView();
    });
  }
  const state = stateFromUrl();
  if (state) {
    select.value = state.preset || select.value;
    await restoreState(state);
  } else loadPreset(select.value);
}

document.addEventListener("DOMContentLoaded", start);
