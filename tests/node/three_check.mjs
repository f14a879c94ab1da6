// Loads a GLB written by the shapespace service with three.js's GLTFLoader (no browser) and
// prints what a three.js app would show at given animation times, as JSON on stdout.
//
// Usage: node three_check.mjs mesh|skeleton TIME... < asset.glb
//
// The first clip plays once and holds its last pose (no looping), as a timeline scrubber does.
// mesh:     the AnimationMixer is set to each TIME; the vertex positions are the base
//           POSITION plus the morph target displacements weighted by
//           mesh.morphTargetInfluences (glTF targets are relative), in world space.
// skeleton: the mixer is set to each TIME and the world position of every joint of the
//           first skin (in skin.joints order) is read from the animated scene graph.
//
// Prints {"frames": [[[x, y, z], ...], ...]}, one entry per TIME. Exit status 2 on a usage
// error or when the loader rejects the file.
import { readFileSync } from "node:fs";
import { AnimationMixer, LoopOnce, Vector3 } from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const [kind, ...timeArgs] = process.argv.slice(2);
if (!["mesh", "skeleton"].includes(kind) || timeArgs.length === 0) {
  process.stderr.write("usage: node three_check.mjs mesh|skeleton TIME... < asset.glb\n");
  process.exit(2);
}
const times = timeArgs.map(Number);

const bytes = readFileSync(0);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);

let gltf;
try {
  gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
} catch (err) {
  process.stderr.write(`GLTFLoader rejected the file: ${err?.message ?? err}\n`);
  process.exit(2);
}

const mixer = new AnimationMixer(gltf.scene);
const action = mixer.clipAction(gltf.animations[0]);
action.setLoop(LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

function meshPositions() {
  let mesh = null;
  gltf.scene.traverse((object) => {
    if (object.isMesh && mesh === null) mesh = object;
  });
  const base = mesh.geometry.attributes.position;
  const targets = mesh.geometry.morphAttributes.position ?? [];
  const influences = mesh.morphTargetInfluences ?? [];
  const out = [];
  const v = new Vector3();
  for (let i = 0; i < base.count; i++) {
    let x = base.getX(i);
    let y = base.getY(i);
    let z = base.getZ(i);
    for (let j = 0; j < targets.length; j++) {
      const w = influences[j];
      if (w !== 0) {
        x += w * targets[j].getX(i);
        y += w * targets[j].getY(i);
        z += w * targets[j].getZ(i);
      }
    }
    v.set(x, y, z).applyMatrix4(mesh.matrixWorld);
    out.push([v.x, v.y, v.z]);
  }
  return out;
}

const jointNodes = kind === "skeleton" ? await Promise.all(
  gltf.parser.json.skins[0].joints.map((index) => gltf.parser.getDependency("node", index)),
) : [];

function jointPositions() {
  const v = new Vector3();
  return jointNodes.map((node) => {
    node.getWorldPosition(v);
    return [v.x, v.y, v.z];
  });
}

const frames = [];
for (const t of times) {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  frames.push(kind === "mesh" ? meshPositions() : jointPositions());
}
process.stdout.write(JSON.stringify({ frames }) + "\n");
