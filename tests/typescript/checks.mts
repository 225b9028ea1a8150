// What the three TypeScript clients check of the service's answers, whatever client
// fetched them: numbers worked out here or in the Python tests, and the CSV, NPZ,
// SVG and PNG bytes read back. No generated type is named here.

export function check(condition: boolean, what: string): asserts condition {
  if (!condition) throw new Error(`check failed: ${what}`);
}

export function close(actual: number | null | undefined, expected: number, tolerance: number,
                      what: string): void {
  check(typeof actual === "number" && Math.abs(actual - expected) <= tolerance,
        `${what}: ${actual} is not ${expected} +- ${tolerance}`);
}

/** The operations a client called, by operation id. */
export const called = new Set<string>();

export function done(client: string): void {
  console.log(`ok ${client}: ${called.size} operations: ${[...called].sort().join(",")}`);
}

// The paper's conventional vehicle (Table 1 at force ratio 1.5): pitch -0.068597 rad,
// front anti-dive effectiveness 76.47 % (README; tests/model).
export const PAPER_PITCH = -0.068597;
export const PAPER_FRONT_EFFECTIVENESS = 76.47;

/** The braking example: 70 % front on a = 1.2, b = 1.4, h = 0.6 m meets the ideal
 * distribution (b + z h) / L at z* = (0.7 L - b) / h = 0.7. */
export const BRAKING_VEHICLE = { weight: 15000.0, a: 1.2, b: 1.4, cg_height: 0.6 };
export const CRITICAL_DECELERATION = (0.7 * 2.6 - 1.4) / 0.6;

export const PNG_MAGIC = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

export async function bytes(blob: Blob): Promise<Uint8Array> {
  return new Uint8Array(await blob.arrayBuffer());
}

export function isPng(data: Uint8Array): boolean {
  return PNG_MAGIC.every((value, index) => data[index] === value);
}

export function isSvg(text: string): boolean {
  return text.includes("<svg") && text.trimEnd().endsWith("</svg>");
}

/** A column of a CSV answer by its header name, empty cells as NaN. */
export function csvColumn(text: string, name: string): number[] {
  const [header, ...rows] = text.trimEnd().split("\n");
  const index = (header ?? "").split(",").indexOf(name);
  check(index >= 0, `CSV has a column ${name}`);
  return rows.map((row) => {
    const cell = row.split(",")[index] ?? "";
    return cell === "" ? Number.NaN : Number(cell);
  });
}

/** One float64 array of an uncompressed .npz (a zip of .npy files): found by its
 * local file header's name, then read from its .npy header's shape. */
export function npzArray(data: Uint8Array, name: string): number[] {
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const wanted = `${name}.npy`;
  for (let at = 0; at + 30 <= data.length; at += 1) {
    if (view.getUint32(at, true) !== 0x04034b50) continue;      // local file header
    check(view.getUint16(at + 8, true) === 0, "npz members are stored, not compressed");
    const nameLength = view.getUint16(at + 26, true);
    const extraLength = view.getUint16(at + 28, true);
    const member = new TextDecoder().decode(data.subarray(at + 30, at + 30 + nameLength));
    if (member !== wanted) continue;
    const npy = at + 30 + nameLength + extraLength;
    check(data[npy] === 0x93 && new TextDecoder().decode(data.subarray(npy + 1, npy + 6)) === "NUMPY",
          `${wanted} is a .npy`);
    const major = data[npy + 6];
    const headerLength = major === 1 ? view.getUint16(npy + 8, true) : view.getUint32(npy + 8, true);
    const start = npy + (major === 1 ? 10 : 12);
    const header = new TextDecoder().decode(data.subarray(start, start + headerLength));
    check(header.includes("'descr': '<f8'"), `${wanted} holds little-endian float64`);
    const shape = /'shape': \((\d+),\)/.exec(header);
    const size = Number(shape?.[1]);
    check(Number.isInteger(size), `${wanted} is one-dimensional: ${header}`);
    const values: number[] = [];
    for (let i = 0; i < size; i += 1) values.push(view.getFloat64(start + headerLength + 8 * i, true));
    return values;
  }
  throw new Error(`check failed: the npz has no ${wanted}`);
}

/** Two series equal to 1e-12 relative, NaN matching NaN or null. */
export function sameSeries(actual: number[], expected: Array<number | null>, what: string): void {
  check(actual.length === expected.length, `${what}: ${actual.length} values, not ${expected.length}`);
  actual.forEach((value, index) => {
    const wanted = expected[index];
    if (wanted === null || wanted === undefined || Number.isNaN(wanted)) {
      check(Number.isNaN(value), `${what}[${index}] is undefined`);
    } else {
      close(value, wanted, 1e-12 * Math.max(1, Math.abs(wanted)), `${what}[${index}]`);
    }
  });
}

/** A Parquet file: it begins and ends with "PAR1". */
export function isParquet(data: Uint8Array): boolean {
  const magic = [0x50, 0x41, 0x52, 0x31];
  return data.length >= 8 && magic.every((value, index) =>
    data[index] === value && data[data.length - 4 + index] === value);
}

/** The mean of a column's defined values. */
export function meanOf(values: Array<number | null>): number {
  const defined = values.filter((value): value is number => value !== null);
  return defined.reduce((sum, value) => sum + value, 0) / defined.length;
}

/** Waits a little (the polling of a job's status). */
export function pause(milliseconds: number): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, milliseconds));
}

/** The bodies of the studies and the jobs, the same for the three clients. */
export const SAMPLED_STIFFNESS = { parameter: "suspension.front.stiffness", min: 38000, max: 46000 };
export const SENSITIVITY_PARAMETERS = [
  { parameter: "suspension.front.derivative", min: -0.5, max: 0.5 },
  { parameter: "suspension.rear.derivative", min: -0.5, max: 0.5 }];
