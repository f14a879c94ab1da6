// Plays a round-tripped GLB (an input glTF with a shapespace morph added) the way a three.js app
// does, looping, and prints what it shows at given times, as JSON on stdout.
//
// Usage: node three_roundtrip.mjs mesh|skeleton CLIP TIME... < asset.glb
//
// The clip named CLIP plays with LoopRepeat (a game's idle loop); the mixer is set to each TIME
// from the start, so a TIME at or past the clip's length wraps around.
// mesh:     the first mesh that has morph targets: base POSITION plus every morph target
//           weighted by morphTargetInfluences, in the geometry's own coordinates.
// skeleton: the world position of every joint of the first skin, in skin.joints order.
// Also prints the names of the loaded materials (sorted), the number of images whose bytes are
// really a PNG or JPEG (the input's textures arrived) and the number of animation clips.
//
// mesh also prints that mesh's TEXCOORD_0 as three.js holds it (geometry.attributes.uv), or null.
//
// Prints {"frames": [...], "uvs": [...] | null, "materials": [...], "images": n, "clips": n}. Exit
// status 2 on a usage error, when the loader rejects the file or when CLIP is missing.
import { readFileSync } from "node:fs";
import { AnimationMixer, LoopRepeat, Texture, Vector3 } from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const [kind, clipName, ...timeArgs] = process.argv.slice(2);
if (!["mesh", "skeleton"].includes(kind) || !clipName || timeArgs.length === 0) {
  process.stderr.write("usage: node three_roundtrip.mjs mesh|skeleton CLIP TIME... < asset.glb\n");
  process.exit(2);
}
const times = timeArgs.map(Number);
const bytes = readFileSync(0);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);

// No DOM here: textures cannot be decoded, so a plugin gives every texture an empty Texture
// (the material still gets its map); the images' bytes are checked below instead.
const loader = new GLTFLoader();
loader.register(() => ({ name: "no-dom-textures", loadTexture: () => Promise.resolve(new Texture()) }));
let gltf;
try {
  const quiet = console.error;
  console.error = () => {};
  gltf = await new Promise((resolve, reject) => loader.parse(buffer, "", resolve, reject));
  console.error = quiet;
} catch (err) {
  process.stderr.write(`GLTFLoader rejected the file: ${err?.message ?? err}\n`);
  process.exit(2);
}
const clip = gltf.animations.find((a) => a.name === clipName);
if (!clip) {
  process.stderr.write(`no clip named ${clipName}; the clips are ${gltf.animations.map((a) => a.name)}\n`);
  process.exit(2);
}
const mixer = new AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(LoopRepeat, Infinity);
action.play();

let mesh = null;
gltf.scene.traverse((object) => {
  if (object.isMesh && mesh === null && object.geometry.morphAttributes.position) mesh = object;
});

function meshPositions() {
  const base = mesh.geometry.attributes.position;
  const targets = mesh.geometry.morphAttributes.position;
  const influences = mesh.morphTargetInfluences;
  const out = [];
  for (let i = 0; i < base.count; i++) {
    let x = base.getX(i), y = base.getY(i), z = base.getZ(i);
    for (let j = 0; j < targets.length; j++) {
      const w = influences[j];
      if (w !== 0) {
        x += w * targets[j].getX(i);
        y += w * targets[j].getY(i);
        z += w * targets[j].getZ(i);
      }
    }
    out.push([x, y, z]);
  }
  return out;
}

const json = gltf.parser.json;
const jointNodes = kind === "skeleton"
  ? await Promise.all(json.skins[0].joints.map((index) => gltf.parser.getDependency("node", index)))
  : [];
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

const materials = (await gltf.parser.getDependencies("material")).map((m) => m.name).sort();
const MAGIC = { "image/png": [0x89, 0x50, 0x4e, 0x47], "image/jpeg": [0xff, 0xd8, 0xff] };
let images = 0;
for (const image of json.images ?? []) {
  if (image.bufferView === undefined) continue;
  const view = new Uint8Array(await gltf.parser.getDependency("bufferView", image.bufferView));
  const magic = MAGIC[image.mimeType];
  if (magic && magic.every((b, i) => view[i] === b)) images += 1;
}
const uv = kind === "mesh" ? mesh.geometry.attributes.uv : undefined;
const uvs = uv ? Array.from({ length: uv.count }, (_, i) => [uv.getX(i), uv.getY(i)]) : null;
process.stdout.write(JSON.stringify({ frames, uvs, materials, images, clips: gltf.animations.length }) + "\n");
