// Runs the Khronos glTF validator on one asset and prints its report as JSON.
//
// Usage: node validate.mjs NAME < asset.glb
// The asset (GLB or glTF JSON, detected from its first bytes) is read from
// standard input; NAME is copied into the report as its uri. Exit status is 0
// whenever a report was printed, whatever it contains, so that the caller
// decides what counts as a failure; 2 on a usage error or when the validator
// rejects the input outright.
import { readFileSync } from "node:fs";

const name = process.argv[2];
if (!name || process.argv.length > 3) {
  process.stderr.write("usage: node validate.mjs NAME < asset\n");
  process.exit(2);
}

let validator;
try {
  validator = await import("gltf-validator");
} catch (err) {
  process.stderr.write(
    `cannot load gltf-validator (${err.code ?? err.message}); run: npm ci --prefix tests/node\n`,
  );
  process.exit(2);
}

const data = new Uint8Array(readFileSync(0));
try {
  const report = await validator.validateBytes(data, {
    uri: name,
    maxIssues: 0,
    writeTimestamp: false,
  });
  process.stdout.write(JSON.stringify(report) + "\n");
} catch (err) {
  process.stderr.write(`validator rejected ${name}: ${err}\n`);
  process.exit(2);
}
