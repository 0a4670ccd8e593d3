// Runs Khronos' glTF-Validator (npm package `gltf-validator`) on one .gltf/.glb file and
// prints its report as JSON; exit 0 when the file has no errors (with --no-warnings: and no
// warnings either), 1 when it has, 2 when the validator could not run. The tests call it
// through test::run_gltf_validator (tests/support/test_support.h), which finds MODULE_DIR;
// tests/gui/workflow_test.sh calls it directly.
// Usage: node validate_gltf.js [--no-warnings] MODULE_DIR FILE
//   MODULE_DIR: the installed package, e.g. /tmp/geotext-tools/node_modules/gltf-validator
'use strict';
const fs = require('fs');
const path = require('path');

const args = process.argv.slice(2);
const noWarnings = args[0] === '--no-warnings';
if (noWarnings) args.shift();
const [moduleDir, file] = args;
if (!moduleDir || !file || args.length !== 2) {
  console.error('usage: node validate_gltf.js [--no-warnings] MODULE_DIR FILE');
  process.exit(2);
}
let validator;
try {
  validator = require(path.resolve(moduleDir));
} catch (e) {
  console.error('cannot load gltf-validator from ' + moduleDir + ': ' + e.message);
  process.exit(2);
}
const bytes = fs.readFileSync(file);
validator
  .validateBytes(new Uint8Array(bytes), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) => {
          if (err) reject(err.toString());
          else resolve(new Uint8Array(data));
        });
      }),
  })
  .then(
    (report) => {
      console.log(JSON.stringify(report, null, 1));
      const bad = report.issues.numErrors > 0 || (noWarnings && report.issues.numWarnings > 0);
      process.exit(bad ? 1 : 0);
    },
    (error) => {
      console.error('gltf-validator could not read ' + file + ': ' + error);
      process.exit(2);
    });
