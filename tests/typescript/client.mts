// A TypeScript client of the service: types from openapi-typescript (default options),
// calls through openapi-fetch. Type-checked with `tsc --strict`, then run against a
// live server: `node build/client.mjs <base URL>`. Exits non-zero on the first mismatch.
import createClient from "openapi-fetch";
import type { components, paths } from "./schema.d.mts";

type Schemas = components["schemas"];

const baseUrl = process.argv[2];
if (!baseUrl) throw new Error("usage: client.mjs <base URL>");
// JSON only: the CSV, NPZ and image answers are asked for by Accept, not by this client.
const client = createClient<paths, "application/json" | "application/problem+json">({ baseUrl });

function check(condition: boolean, what: string): asserts condition {
  if (!condition) throw new Error(`check failed: ${what}`);
}

function close(actual: number | null | undefined, expected: number, tolerance: number,
               what: string): void {
  check(typeof actual === "number" && Math.abs(actual - expected) <= tolerance,
        `${what}: ${actual} is not ${expected} +- ${tolerance}`);
}

function data<T>(result: { data?: T; error?: unknown; response: Response }, what: string): T {
  check(result.response.status === 200 && result.data !== undefined,
        `${what}: status ${result.response.status} ${JSON.stringify(result.error)}`);
  return result.data;
}

// Probes
const health = data(await client.GET("/healthz"), "healthz");
check(health.status === "ok", "healthz says ok");
const ready = data(await client.GET("/readyz"), "readyz");
check(ready.status === "ready", "readyz says ready");

// Presets: the two Table 1 vehicles, each a ready-to-post request
const presets: Schemas["PresetList"] = data(await client.GET("/v1/presets"), "list_presets");
check(presets.map((p) => p.id).join() === "paper-conventional,paper-coupled", "preset ids");
const preset = data(await client.GET("/v1/presets/{preset_id}",
                                     { params: { path: { preset_id: "paper-conventional" } } }),
                    "get_preset");
const request: Schemas["SteadyStateRequest"] = preset.request;

// Steady state (the paper's conventional vehicle: pitch -0.068597 rad, front
// anti-dive effectiveness 76.47 %, as in the Python client test)
const single = data(await client.POST("/v1/steady-state", { body: request }), "steady_state_single");
close(single.pitch, -0.068597, 5e-7, "pitch");
close(single.effectiveness.front_percent, 76.47, 5e-3, "front effectiveness");

// Batch: both presets; the coupled one bounces down too
const batch = data(await client.POST("/v1/steady-state/batch",
                                     { body: { items: presets.map((p) => p.request) } }),
                   "steady_state_batch");
check(batch.results.length === 2, "two batch results");
close(batch.results[0]?.pitch, single.pitch, 1e-12, "batch row 0 is the single answer");
check((batch.results[1]?.bounce ?? 0) > 0, "coupled bounce is positive (down)");

// Columns: the same vehicle at two force ratios; row 0 (ratio 1.5) is the single answer
const columnsBody: Schemas["ColumnsSteadyStateRequest"] = {
  ...request, longitudinal: { ...request.longitudinal, force_ratio: [1.5, 1.0] } };
const columns: Schemas["ColumnsResponse"] = data(
  await client.POST("/v1/steady-state/columns", { body: columnsBody }),
  "steady_state_columns") as Schemas["ColumnsResponse"];  // 200: no Prefer: respond-async
check(columns.size === 2, "two column rows");
close(columns.columns["pitch"]?.[0], single.pitch, 1e-12, "columns row 0 is the single answer");

// Sweeps: 5 force ratios x 3 rear derivatives = 15 grid points
const sweep: Schemas["ColumnsResponse"] = data(await client.POST("/v1/sweeps", { body: {
  base: request,
  axes: [{ parameter: "longitudinal.force_ratio", values: [1.0, 1.2, 1.4, 1.5, 1.7] },
         { parameter: "suspension.rear.derivative", start: -0.5, stop: 0.5, num: 3 }],
  outputs: ["pitch"],
} }), "sweep") as Schemas["ColumnsResponse"];  // 200: no Prefer: respond-async
check(sweep.size === 15, "15 grid points");
check(sweep.columns["pitch"]?.length === 15, "a pitch per grid point");

// Modes and time response of the same vehicle: a steady-state suspension is a modal
// suspension as it is (the modal axle takes every field of the steady state's)
const modal = data(await client.POST("/v1/modes", { body: {
  vehicle: request.vehicle, suspension: request.suspension } }), "vibration_modes");
check(modal.model === "2-dof", "the body on its springs");
const names: Array<Schemas["ModeResult"]["name"]> = modal.modes.map((m) => m.name);
check(names.slice().sort().join() === "bounce,pitch", "a bounce and a pitch mode");
const run = data(await client.POST("/v1/response", { body: {
  vehicle: request.vehicle, suspension: request.suspension, longitudinal: request.longitudinal,
  simulation: { duration: 1.0, time_step: 0.01, rise_time: 0.2 } } }),
  "time_response");
check(run.time[0] === 0 && run.time.length === run.pitch.length, "time and pitch align");
close(run.time[run.time.length - 1], 1.0, 1e-9, "the run ends at its duration");
close(run.steady_state.pitch, single.pitch, 1e-9, "the run settles toward the steady state");

// Paper study: 90 cases of the two Table 1 systems
const studied = data(await client.GET("/v1/paper/study"), "paper_study");
check(studied.cases.length === 90, "90 cases");
const systems = new Set<"conventional" | "coupled">(studied.cases.map((c) => c.system));
check(systems.size === 2, "both systems studied");

// A 422 problem, typed: a negative c.g. distance is refused, naming the field
const bad = await client.POST("/v1/steady-state", {
  body: { ...request, vehicle: { ...request.vehicle, a: -1.0 } } });
check(bad.response.status === 422 && bad.error !== undefined, "422 for a < 0");
const problem: Schemas["Problem"] = bad.error;
check(problem.status === 422, "problem status");
check(JSON.stringify(problem.errors?.[0]?.loc) === JSON.stringify(["body", "vehicle", "a"]),
      `problem names body.vehicle.a: ${JSON.stringify(problem.errors)}`);

console.log("ok: 11 JSON operations and a 422 problem");
