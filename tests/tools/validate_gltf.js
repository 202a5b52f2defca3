// Khronos glTF-Validator (vendored in gltf-validator/, Apache-2.0) over one GLB: prints one JSON line.
const v = require('./gltf-validator');
const fs = require('fs');
v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[2]))).then((r) => {
  const worst = r.issues.messages.filter((m) => m.severity <= 1).slice(0, 10);
  console.log(JSON.stringify({errors: r.issues.numErrors, warnings: r.issues.numWarnings,
    messages: worst.map((m) => [m.severity, m.code, m.message, m.pointer])}));
}, (e) => { console.log(JSON.stringify({errors: -1, messages: [String(e)]})); });
