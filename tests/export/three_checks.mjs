// What the three.js checks of mien's GLBs share (load_in_three.mjs, load_own_shapes_in_three.mjs):
// a counted check, a GLB loaded with GLTFLoader as a web page loads it, and the morph targets
// every primitive must carry.
import { readFile } from 'node:fs/promises';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

export const outcome = { failures: 0 };

export function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) outcome.failures++;
}

export async function loadGlb(path) {
  const bytes = await readFile(path);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

// Every mesh has `expectedCount` morph targets, named as the first mesh's extras.targetNames;
// returns those names and the meshes.
export function checkMorphTargets(gltf, expectedCount) {
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh) meshes.push(o); });
  check(meshes.length > 0, `${meshes.length} meshes (one per part)`);
  const names = gltf.parser.json.meshes[0].extras.targetNames;
  for (const mesh of meshes) {
    const count = mesh.geometry.morphAttributes.position?.length ?? 0;
    const dictionary = mesh.morphTargetDictionary ?? {};
    check(count === expectedCount && Object.keys(dictionary).length === expectedCount &&
          names.every((n, i) => dictionary[n] === i),
          `${mesh.name}: ${count} morph targets named as targetNames (mien wrote ${expectedCount})`);
  }
  return { names, meshes };
}
