"""Named deliberate bugs that the tests must catch: each is applied, its tests run, the bug undone.

    python scripts/mutate.py            # every mutation; exit 1 if one survives
    python scripts/mutate.py NAME ...   # only these

A mutation is one exact text replacement in one file (the text must occur exactly once, so a
mutation that no longer applies fails loudly instead of passing) and the tests that should fail
with it (tests that select none fail loudly too). .ci/run runs this after the suite; the list grows
with every bug a test was written for.
"""

from __future__ import annotations

import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NO_TEST_RAN = (4, 5)
"""pytest's exit codes for a usage error and for no test collected: a mutation whose tests name no test
would otherwise count as caught"""


@dataclass(frozen=True)
class Mutation:
    name: str
    path: str
    old: str
    new: str
    tests: tuple[str, ...]


MUTATIONS = (
    Mutation("bvh-frame0-plus-one", "shapespace/io/inputs.py", 'frames = [params["frame0"]]',
             'frames = [params["frame0"] + 1]', ("tests/test_oracles.py", "-k", "bvh_upload_morph or cli_bvh_morph")),
    Mutation("metrics-radians", "shapespace/metrics.py",
             "angles = np.degrees(normal_angle_error(", "angles = (normal_angle_error(", ("tests/test_metrics.py",)),
    Mutation("metrics-rms-is-max", "shapespace/metrics.py", "return float(np.sqrt(np.mean(rel**2))), float(rel.max())",
             "return float(rel.max()), float(np.sqrt(np.mean(rel**2)))", ("tests/test_metrics.py",)),
    Mutation("quaternions-not-continuous", "shapespace/kinematics.py",
             'flip = np.einsum("ij,ij->i", out[k], before) < 0.0', 'flip = np.einsum("ij,ij->i", out[k], before) < -2.0',
             ("tests/test_kinematics.py",)),
    Mutation("mesh-options-dropped", "shapespace/jobs.py",
             "options = resolve_options({k: v for k, v in spec.options.items() if v is not None},\n"
             "                              None if method else spec.method)",
             "options = resolve_options({})", ("tests/test_house.py", "-k", "option")),
    Mutation("work-limit-off", "shapespace/jobs.py", "if work > limits.max_work:", "if work > 10 * limits.max_work:",
             ("tests/test_ops_admission.py", "-k", "work_over_the_budget")),
    Mutation("last-frame-dropped", "shapespace/jobs.py", "for k, t in enumerate(self.times.tolist()):",
             "for k, t in enumerate(self.times.tolist()[:-1]):", ("tests/test_api_meshes.py",)),
    Mutation("skeleton-step-frame-dropped", "shapespace/jobs.py", "times = self.times[start:start + self.batch]",
             "times = self.times[start:start + self.batch - 1]", ("tests/test_api_skeletons.py",)),
    Mutation("obj-indices-off-by-one", "shapespace/io/obj_stream.py", "index * self.count", "index * self.count + 1",
             ("tests/test_obj_stream.py",)),
    Mutation("upload-align-ignored", "app/translate.py", "replace(read_input(\"skeleton\", files, form.model_dump(), "
             "settings.job_limits), align=form.align)", "replace(read_input(\"skeleton\", files, form.model_dump(), "
             "settings.job_limits), align=True)", ("tests/test_house.py", "-k", "align")),
    Mutation("mesh-upload-align-ignored", "app/translate.py", "align=form.align, weld=form.weld",
             "align=True, weld=form.weld", ("tests/test_house.py", "-k", "align")),
    Mutation("output-limit-off", "shapespace/jobs.py", "if size > limits.max_output_bytes:",
             "if size > 10 * limits.max_output_bytes:", ("tests/test_api_errors.py", "-k", "output_limit")),
    # the four planted bugs that survived every test (issue 28)
    Mutation("skeleton-lengths-lerp-swapped", "shapespace/skeleton.py",
             "return (1.0 - t)[:, None] * self.point0.lengths + t[:, None] * self.point1.lengths",
             "return t[:, None] * self.point0.lengths + (1.0 - t)[:, None] * self.point1.lengths",
             ("tests/test_skeleton.py", "-k", "lengths_are")),
    Mutation("lsq-one-step-too-many", "shapespace/lsq.py", "for _ in range(iterations):",
             "for _ in range(iterations + 1):", ("tests/test_lsq.py", "-k", "local_global_steps")),
    Mutation("bvh-angles-not-unwrapped", "shapespace/io/bvh_writer.py",
             "angles = np.unwrap(local.as_euler(full, degrees=True), period=360.0, axis=0)",
             "angles = local.as_euler(full, degrees=True)", ("tests/test_bvh_output.py", "-k", "crosses_180")),
    Mutation("gltf-normal-deltas-turned-backwards", "shapespace/io/gltf_roundtrip.py",
             "turn(normals, start, frame_normals) - normals", "turn(normals, frame_normals, start) - normals",
             ("tests/test_roundtrip_gltf.py", "-k", "follow_that_frames_surface")),
    # where a wrong answer would reach a user without an error
    Mutation("gltf-tangent-deltas-turned-backwards", "shapespace/io/gltf_roundtrip.py",
             "turn(xyz, start, frame_normals) - xyz", "turn(xyz, frame_normals, start) - xyz",
             ("tests/test_roundtrip_gltf.py", "-k", "follow_that_frames_surface")),
    Mutation("lsq-unused-vertices-lerp-swapped", "shapespace/decoders/least_squares.py",
             "out = (1.0 - t) * m.start_pose + t * m.end_pose", "out = t * m.start_pose + (1.0 - t) * m.end_pose",
             ("tests/test_lsq.py", "-k", "vertex_in_no_face")),
    Mutation("rigid-parts-turn-backwards", "shapespace/rigid_parts.py",
             "per_part = np.where(self.fixed[:, None], self.rotations, arcs)",
             "per_part = np.where(self.fixed[:, None], -self.rotations, arcs)",
             ("tests/test_rigid_skeleton.py", "-k", "stay_rigid_at_every_t")),
    Mutation("rigid-parts-aligned-on-the-wrong-side", "shapespace/rigid_parts.py",
             "(alignment * Rotation.from_rotvec(rotations[self.fixed]))",
             "(Rotation.from_rotvec(rotations[self.fixed]) * alignment)",
             ("tests/test_rigid_skeleton.py", "-k", "stay_rigid_at_every_t")),
    Mutation("skeleton-root-part-turn-inverted", "shapespace/skeleton.py",
             "Rotation.from_rotvec(self.parts.rotations[part]).inv()",
             "Rotation.from_rotvec(self.parts.rotations[part])",
             ("tests/test_skeleton.py", "-k", "alignment_switch or thousand_joints")),
    Mutation("bvh-position-channels-in-world-axes", "shapespace/io/bvh_writer.py",
             "translation = world[p].inv().apply(pos[:, j] - pos[:, p])", "translation = pos[:, j] - pos[:, p]",
             ("tests/test_bvh_output.py", "-k", "round_trips_through_bvh")),
    Mutation("keyframe-tangents-not-scaled", "shapespace/keyframes.py",
             "points = [d1, exp_directions(d1, in1 * span / 3.0), exp_directions(d2, -in2 * span / 3.0), d2]",
             "points = [d1, exp_directions(d1, in1 / 3.0), exp_directions(d2, -in2 / 3.0), d2]",
             ("tests/test_twist_keyframes.py", "-k", "pass_through")),
    Mutation("morph-mesh-ignores-method", "shapespace/mesh.py",
             "return MeshMorph(faces, pose0, pose1, method=method, align=align, **options)(t)",
             "return MeshMorph(faces, pose0, pose1, align=align, **options)(t)",
             ("tests/test_mesh.py", "-k", "morph_mesh_function")),
    Mutation("q-is-a-mean", "shapespace/metrics.py", "return float(np.sum((edge_lengths(vertices, edges) - target) ** 2))",
             "return float(np.mean((edge_lengths(vertices, edges) - target) ** 2))", ("tests/test_mesh.py", "-k", "horse")),
    Mutation("first-edges-ignored", "shapespace/mesh.py", 'first_edges = self.options["first_edges"]', "first_edges = 1",
             ("tests/test_house.py", "-k", "options_reach_the_core_from_uploads")),
    Mutation("edge-lengths-lerped-geometrically", "shapespace/mesh.py",
             "return (1.0 - t) * self.point0.edge_lengths + t * self.point1.edge_lengths",
             "return self.point0.edge_lengths ** (1.0 - t) * self.point1.edge_lengths ** t",
             ("tests/test_api_meshes.py", "-k", "strip_is_isometric")),
)


def run(mutation: Mutation) -> tuple[bool, float]:
    """(caught, seconds): apply, run its tests, restore."""
    path = ROOT / mutation.path
    original = path.read_text()
    if original.count(mutation.old) != 1:
        raise SystemExit(f"{mutation.name}: the text to mutate occurs {original.count(mutation.old)} times in "
                         f"{mutation.path}; update the mutation")
    start = time.monotonic()
    try:
        path.write_text(original.replace(mutation.old, mutation.new))
        result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                                 *mutation.tests], cwd=ROOT, capture_output=True, text=True)
    finally:
        path.write_text(original)
    if result.returncode in NO_TEST_RAN:
        raise SystemExit(f"{mutation.name}: pytest ran no test of {' '.join(mutation.tests)} (exit "
                         f"{result.returncode}); update the mutation")
    return result.returncode != 0, time.monotonic() - start


def main(names: list[str]) -> int:
    chosen = [m for m in MUTATIONS if not names or m.name in names]
    unknown = set(names) - {m.name for m in MUTATIONS}
    if unknown:
        raise SystemExit(f"unknown mutations: {', '.join(sorted(unknown))}")
    survivors = []
    for mutation in chosen:
        caught, seconds = run(mutation)
        print(f"{'caught  ' if caught else 'SURVIVED'} {mutation.name} ({seconds:.0f} s)", flush=True)
        if not caught:
            survivors.append(mutation.name)
    print(f"mutations: {len(chosen) - len(survivors)} of {len(chosen)} caught")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
