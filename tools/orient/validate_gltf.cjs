// Validates glTF files with the Khronos glTF-Validator and prints one line per file:
// "<file>: N errors, N warnings, N infos", then each error. Exits 1 if any file has errors.
// Usage: node validate_gltf.cjs MODULE_DIR FILE... (orient gltf validate runs it; so do the tests)
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(process.argv[2], 'node_modules', 'gltf-validator'));

async function main() {
  let failed = false;
  for (const file of process.argv.slice(3)) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
            err ? reject(err.toString()) : resolve(new Uint8Array(data)));
        }),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
    for (const m of i.messages) if (m.severity === 0) console.log(`  error ${m.code} at ${m.pointer}: ${m.message}`);
    for (const m of i.messages) if (m.severity === 1) console.log(`  warning ${m.code} at ${m.pointer}: ${m.message}`);
    if (i.numErrors > 0) failed = true;
  }
  process.exit(failed ? 1 : 0);
}
main().catch((e) => { console.error(String(e)); process.exit(2); });
