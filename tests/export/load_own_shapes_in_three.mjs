// Loads a GLB that mien exported with a face's OWN morph targets (`mien export --face FACE.glb`)
// with three.js's GLTFLoader, as a web page would, and checks it against what mien says
// elsewhere:
//   - the morph targets three.js sees: their count (the one `mien export` printed) and names, on
//     every primitive; the face's own ones first, each a target of the face's GLB, as many as the
//     mapping uses (`mien export` printed "N of its N names"), then the carried rig's (AUnn, AUnn_L,
//     AUnn_R) for the AUs the shapes leave it;
//   - the animation's duration: the time of the CSVs' last frame;
//   - the weights the AnimationMixer plays, at every frame: each own target's influence equals its
//     ARKit weight from `mien tracks --arkit` (the same mapping, through src/perform rather than
//     src/export; ICT's browInnerUp_L and _R are ARKit's one BrowInnerUp, the larger of the two),
//     and each rig target's the intensity of its AU and side from `mien tracks --csv`.
// usage: node load_own_shapes_in_three.mjs GLB FACE_GLB ARKIT_CSV AU_CSV FPS TARGET_COUNT OWN_COUNT
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { check, checkMorphTargets, loadGlb, outcome } from './three_checks.mjs';

const [glbPath, facePath, arkitPath, auPath, fpsText, countText, ownText] = process.argv.slice(2);
const fps = Number(fpsText);
const expectedCount = Number(countText);
const expectedOwn = Number(ownText);
const tolerance = 1e-4;  // the CSVs' six decimals, and float weights

const gltf = await loadGlb(glbPath);
const face = await loadGlb(facePath);

// The morph targets.
const { names, meshes } = checkMorphTargets(gltf, expectedCount);
const isRig = (n) => /^AU\d\d(_L|_R)?$/.test(n);
const own = names.filter((n) => !isRig(n));
const faceNames = new Set(face.parser.json.meshes.flatMap((m) => m.extras?.targetNames ?? []));
check(own.length === expectedOwn && names.slice(0, own.length).every((n) => !isRig(n)),
      `the first ${own.length} targets are the face's own (mien's mapping uses ${expectedOwn})`);
check(own.every((n) => faceNames.has(n)),
      `every own target is one of the ${faceNames.size} targets of ${facePath}`);
check(names.length - own.length > 0, `${names.length - own.length} targets of the carried rig, named AUnn[_L|_R]`);

// mien's own frames: the ARKit weights and the AU intensities.
async function table(path) {
  const lines = (await readFile(path, 'utf8')).trim().split('\n');
  const header = lines[0].split(',').map((s) => s.trim());
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  return { column: Object.fromEntries(header.map((h, i) => [h, i])), rows };
}
const arkit = await table(arkitPath);
const aus = await table(auPath);
check(arkit.rows.length === aus.rows.length, `${arkit.rows.length} frames in both CSVs`);
// A name as arkit_shape_index reads it: case and the _L/_R spelling do not matter.
const key = (n) => n.toLowerCase().replace(/_l$/, 'left').replace(/_r$/, 'right');
const arkitColumn = Object.fromEntries(Object.entries(arkit.column).map(([h, i]) => [key(h), i]));
// An own target's ARKit column, and whether ARKit keeps one shape for both of its sides.
function arkitOf(name) {
  if (arkitColumn[key(name)] !== undefined) return { index: arkitColumn[key(name)], pair: null };
  const base = name.replace(/_[LR]$/, '');
  if (base !== name && arkitColumn[key(base)] !== undefined)
    return { index: arkitColumn[key(base)], pair: [`${base}_L`, `${base}_R`] };
  return null;
}
const unmatched = own.filter((n) => !arkitOf(n));
check(unmatched.length === 0, `every own target has its ARKit column (${unmatched.join(' ') || 'none missing'})`);
function auWeight(name, row) {
  const [, au, side] = name.match(/^(AU\d\d)(?:_([LR]))?$/);
  const sided = side && aus.column[`${au}_r_${side === 'L' ? 'left' : 'right'}`];
  const index = sided ?? aus.column[`${au}_r`];
  return index === undefined ? 0 : row[index] / 5;
}

// The animation.
check(gltf.animations.length === 1, `${gltf.animations.length} animation`);
const clip = gltf.animations[0];
const lastTime = (aus.rows.length - 1) / fps;
check(Math.abs(clip.duration - lastTime) < 1e-4,
      `duration ${clip.duration.toFixed(4)} s = mien's last frame at ${lastTime.toFixed(4)} s`);
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();
const mesh = meshes[0];
const influence = (n) => mesh.morphTargetInfluences[mesh.morphTargetDictionary[n]];
let worst = 0, worstWhat = '', moving = 0;
function compare(name, played, expected, t) {
  if (expected > 0.05) moving++;
  if (Math.abs(played - expected) > worst) {
    worst = Math.abs(played - expected);
    worstWhat = `${name} at ${t.toFixed(3)} s: played ${played.toFixed(4)}, mien ${expected.toFixed(4)}`;
  }
}
for (let frame = 0; frame < aus.rows.length; frame++) {
  const t = frame / fps;
  action.paused = false;  // a clamped action pauses at its end
  mixer.setTime(t);
  for (const name of own) {
    const { index, pair } = arkitOf(name);
    const played = pair ? Math.max(...pair.map((n) => (n in mesh.morphTargetDictionary ? influence(n) : 0)))
                        : influence(name);
    compare(name, Math.min(1, played), arkit.rows[frame][index], t);
  }
  for (const name of names.filter(isRig)) compare(name, influence(name), auWeight(name, aus.rows[frame]), t);
}
check(worst <= tolerance,
      `${aus.rows.length} frames x ${names.length} targets: every influence the mixer plays is within ` +
      `${tolerance.toExponential(1)} of mien's ARKit or AU frame (worst ${worst.toExponential(2)}: ${worstWhat})`);
check(moving > 1000, `${moving} (frame, target) pairs above 0.05 (a weight test that can fail)`);
process.exit(outcome.failures ? 1 : 0);
