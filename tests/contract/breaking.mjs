// The breaking changes between two OpenAPI documents, as api-smart-diff classifies
// them: `node breaking.mjs <before.json> <after.json>` prints a JSON array of
// {action, path, description}, one per breaking difference under `paths` (the
// components' own differences repeat those of the operations that use them).
import fs from "node:fs";
import { apiCompare } from "api-smart-diff";

const [before, after] = process.argv.slice(2).map((file) => JSON.parse(fs.readFileSync(file, "utf8")));
if (!before || !after) throw new Error("usage: breaking.mjs <before.json> <after.json>");
const { diffs } = apiCompare(before, after);
const breaking = diffs
  .filter((diff) => diff.type === "breaking" && diff.path[0] === "paths")
  .map(({ action, path, description }) => ({ action, path, description: description ?? "" }));
process.stdout.write(JSON.stringify(breaking));
