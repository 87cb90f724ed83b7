// Loads a GLB mien exported with three.js's GLTFLoader, as a web page would, and checks it against
// mien's own AU frames (`mien tracks SCRIPT --csv`, same fps and options):
//   - the morph targets three.js sees: their count and names, on every primitive;
//   - the animation's duration: the time of the CSV's last frame;
//   - the weights the AnimationMixer plays: at every frame, every target's influence equals
//     the intensity of the AU and side that drives it (AU12_L: left, AU12_R: right, AU12: the
//     larger side), within `tolerance` (+ the CSV's four decimals).
// usage: node load_in_three.mjs GLB CSV FPS TARGET_COUNT [TOLERANCE]
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { check, checkMorphTargets, loadGlb, outcome } from './three_checks.mjs';

const [glbPath, csvPath, fpsText, countText, toleranceText] = process.argv.slice(2);
const fps = Number(fpsText);
const expectedCount = Number(countText);
const tolerance = Number(toleranceText ?? 0) + 1e-4;

const gltf = await loadGlb(glbPath);

// The morph targets.
const { names, meshes } = checkMorphTargets(gltf, expectedCount);
check(names.every((n) => /^AU\d\d(_L|_R)?$/.test(n)), 'every target is named AUnn, AUnn_L or AUnn_R');

// mien's own frames.
const lines = (await readFile(csvPath, 'utf8')).trim().split('\n');
const header = lines[0].split(',').map((s) => s.trim());
const rows = lines.slice(1).map((l) => l.split(',').map(Number));
const column = Object.fromEntries(header.map((h, i) => [h, i]));
// The intensity (0..1) that drives a target in CSV row `row`.
function mienWeight(name, row) {
  const [, au, side] = name.match(/^(AU\d\d)(?:_([LR]))?$/);
  const sided = side && column[`${au}_r_${side === 'L' ? 'left' : 'right'}`];
  const index = sided ?? column[`${au}_r`];
  return index === undefined ? 0 : row[index] / 5;
}

// The animation.
check(gltf.animations.length === 1, `${gltf.animations.length} animation`);
const clip = gltf.animations[0];
const lastTime = (rows.length - 1) / fps;
check(Math.abs(clip.duration - lastTime) < 1e-4,
      `duration ${clip.duration.toFixed(4)} s = mien's last frame at ${lastTime.toFixed(4)} s`);

const mixer = new THREE.AnimationMixer(gltf.scene);
// Played once and held at its end, as a performance is (looping would wrap its last frame to 0).
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();
// Every frame: the influences the mixer plays against mien's frame; the worst is reported.
const activity = rows.map((row) => names.filter((n) => mienWeight(n, row) > 0.05).length);
const busiest = activity.indexOf(Math.max(...activity));
const mesh = meshes[0];
let worst = 0, worstWhat = '';
for (let frame = 0; frame < rows.length; frame++) {
  const t = frame / fps;
  action.paused = false;  // a clamped action pauses at its end
  mixer.setTime(t);
  for (const name of names) {
    const played = mesh.morphTargetInfluences[mesh.morphTargetDictionary[name]];
    const expected = mienWeight(name, rows[frame]);
    if (Math.abs(played - expected) > worst) {
      worst = Math.abs(played - expected);
      worstWhat = `${name} at ${t.toFixed(3)} s: played ${played.toFixed(4)}, mien ${expected.toFixed(4)}`;
    }
  }
}
check(worst <= tolerance,
      `${rows.length} frames x ${names.length} targets: every influence the mixer plays is within ` +
      `${tolerance.toExponential(1)} of mien's frame (worst ${worst.toExponential(2)}: ${worstWhat})`);
// The same mixer, sampled at the busiest frame, for a reader of the log.
action.paused = false;
mixer.setTime(busiest / fps);
const shown = names.filter((n) => mienWeight(n, rows[busiest]) > 0.05).slice(0, 6)
  .map((n) => `${n} ${mesh.morphTargetInfluences[mesh.morphTargetDictionary[n]].toFixed(3)}`);
console.log(`     at ${(busiest / fps).toFixed(3)} s: ${shown.join(', ')}, ...`);
check(activity[busiest] >= 3, `the busiest frame moves ${activity[busiest]} targets (a weight test that can fail)`);
process.exit(outcome.failures ? 1 : 0);
