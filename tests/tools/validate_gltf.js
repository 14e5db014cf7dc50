// Validate glTF files with the Khronos glTF-Validator; print one JSON report per file.
// Usage: node tests/tools/validate_gltf.js FILE...   (install the validator with `npm ci`)
"use strict";
const fs = require("fs");
const path = require("path");

let validator;
try {
  validator = require("gltf-validator");
} catch (err) {
  process.stderr.write("gltf-validator is not installed: run `npm ci` in the repository root\n");
  process.exit(3);
}

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 0, // no limit
    // Exports are self-contained: any reference to another file is a failure.
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
  });
  const issues = report.issues;
  return {
    file,
    validatorVersion: report.validatorVersion,
    numErrors: issues.numErrors,
    numWarnings: issues.numWarnings,
    numInfos: issues.numInfos,
    numHints: issues.numHints,
    messages: issues.messages.map((m) => ({
      code: m.code, severity: m.severity, pointer: m.pointer, message: m.message,
    })),
    info: report.info,
  };
}

(async () => {
  const reports = [];
  for (const file of process.argv.slice(2)) reports.push(await validate(file));
  process.stdout.write(JSON.stringify(reports) + "\n");
})().catch((err) => {
  process.stderr.write(`validation failed: ${err && err.stack ? err.stack : err}\n`);
  process.exit(2);
});
