"""What a glb answer keeps of its input, per input kind: one example each from ../shared/data.

    python -m bench.assets

Each row runs `shapespace morph ... --frames 10 -o out.glb` (the command line, in this
interpreter) and reads the GLB's JSON chunk back: input and output sizes, the mesh attributes and
the morph targets' attributes, materials, textures, images, skins, nodes and the animations by
name (the input's own clips come back beside `shapespace-morph`).
"""

from __future__ import annotations

import json
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"

CASES = (
    ("skinned glTF", "CesiumMan.glb, --time1 1", ["gltf/CesiumMan.glb", "--time1", "1"]),
    ("morph-target glTF (.gltf + .bin)", "AnimatedMorphSphere, --target 1",
     ["gltf/AnimatedMorphSphere/glTF/AnimatedMorphSphere.gltf", "--target", "1"]),
    ("OBJ", "horse-gallop 0001 -> 0006", ["meshes/horse-gallop/0001.obj", "meshes/horse-gallop/0006.obj"]),
    ("PLY", "cactus0 -> cactus10", ["meshes/cactus/cactus0.ply", "meshes/cactus/cactus10.ply"]),
    ("OFF", "hand 0 -> 10", ["meshes/hand/0.off", "meshes/hand/10.off"]),
    ("BVH", "01_01, frames 0 -> 60", ["bvh/01_01.bvh", "--frame1", "60"]),
)


def _input_bytes(path: Path) -> int:
    """The file, and for a .gltf the buffers and images beside it."""
    if path.suffix != ".gltf":
        return path.stat().st_size
    return sum(p.stat().st_size for p in path.parent.iterdir() if p.is_file())


def _glb_json(data: bytes) -> dict:
    (length,) = struct.unpack_from("<I", data, 12)
    return json.loads(data[20:20 + length])


def main() -> None:
    print("| input | example | input (kB) | glb (kB) | attributes | target attributes | materials | textures | "
          "images | skins | nodes | animations |")
    print("|---|---|---:|---:|---|---|---:|---:|---:|---:|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out.glb"
        for kind, example, args in CASES:
            files = [str(DATA / a) if "/" in a else a for a in args]
            subprocess.run([sys.executable, "-m", "shapespace.cli", "morph", *files, "--frames", "10", "-o", str(out),
                            "-q"], check=True)
            doc = _glb_json(out.read_bytes())
            prims = [p for m in doc.get("meshes", []) for p in m["primitives"]]
            attributes = sorted({a for p in prims for a in p["attributes"]})
            targets = sorted({a for p in prims for t in p.get("targets", []) for a in t})
            names = [a.get("name", "(unnamed)") for a in doc.get("animations", [])]
            counts = " | ".join(str(len(doc.get(k, []))) for k in ("materials", "textures", "images", "skins", "nodes"))
            print(f"| {kind} | {example} | {_input_bytes(Path(files[0])) / 1e3:,.0f} | {out.stat().st_size / 1e3:,.0f} | "
                  f"{', '.join(attributes)} | {', '.join(targets) or '-'} | {counts} | {', '.join(names)} |", flush=True)


if __name__ == "__main__":
    main()
