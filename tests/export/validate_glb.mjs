// Validates GLB files with the Khronos glTF-Validator; fails on any error or warning.
// usage: node validate_glb.mjs FILE.glb...
import { readFile } from 'node:fs/promises';
import validator from 'gltf-validator';

let failed = false;
for (const path of process.argv.slice(2)) {
  const bytes = new Uint8Array(await readFile(path));
  const report = await validator.validateBytes(bytes, { uri: path, maxIssues: 200 });
  const issues = report.issues;
  console.log(`${path}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints ` +
              `(morph targets: ${report.info.hasMorphTargets}, ` +
              `${report.info.animationCount} animations, ${report.info.totalVertexCount} vertices)`);
  for (const m of issues.messages) {
    // severity: 0 error, 1 warning, 2 info, 3 hint
    const kind = ['error', 'warning', 'info', 'hint'][m.severity];
    console.log(`  ${kind}: ${m.code} at ${m.pointer ?? m.offset ?? ''}: ${m.message}`);
  }
  if (issues.numErrors > 0 || issues.numWarnings > 0)
    failed = true;
}
process.exit(failed ? 1 : 0);
