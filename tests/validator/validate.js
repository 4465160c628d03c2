// Validates glTF / GLB files with the Khronos glTF validator (npm package gltf-validator,
// installed into ./node_modules by setup.sh). Prints one summary line per file and every issue
// (code, severity, pointer, message); exits 1 when any file has an error or a warning, 2 when
// the validator cannot run.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));
} catch (e) {
  console.error('validate.js: gltf-validator is not installed (run tests/validator/setup.sh): ' + e.message);
  process.exit(2);
}

const severities = ['error', 'warning', 'info', 'hint'];

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 0,  // no limit
  });
  const i = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}: ${i.numErrors} errors, ${i.numWarnings} warnings, ` +
              `${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages)
    console.log(`  ${severities[m.severity] || m.severity} ${m.code} ${m.pointer || ''}: ${m.message}`);
  return i.numErrors === 0 && i.numWarnings === 0;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate.js FILE.gltf|FILE.glb ...');
    process.exit(2);
  }
  let ok = true;
  for (const f of files) {
    try {
      ok = (await validate(f)) && ok;
    } catch (e) {
      console.log(`${f}: validator failed: ${e}`);
      ok = false;
    }
  }
  process.exit(ok ? 0 : 1);
})();
