"""BVH clips read by `shapespace.io.read_bvh` and posed by `bvh_poses`: CMU's structure, bone
lengths equal to the offsets, forward kinematics against rotation matrices, position channels on any
joint, and bad files refused."""

from __future__ import annotations


import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from shapespace.io import FileFormatError, bvh_poses, read_bvh
from tests.shapes import DATA, load

BVH = DATA / "bvh" / "01_01.bvh"

pytestmark = pytest.mark.skipif(not DATA.is_dir(), reason="shared test data not present")


# -- BVH ----------------------------------------------------------------------------------------


def test_cmu_bvh_structure():
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    assert len(clip.names) == 38  # 31 joints and 7 end sites
    assert sum(not c for c in clip.channels) == 7
    assert clip.frame_count == 2752 and clip.motion.shape == (2752, 96)
    assert clip.frame_time == pytest.approx(1 / 120, rel=1e-3)
    assert clip.names[0] == "Hips" and clip.parents[0] == -1 and (clip.parents[1:] >= 0).all()
    assert "LeftToeBase_end" in clip.names and clip.names[clip.parents[clip.names.index("LeftToeBase_end")]] == "LeftToeBase"
    zero = [clip.names[j] for j in range(1, 38) if not np.linalg.norm(clip.offsets[j])]
    assert zero == ["LHipJoint", "RHipJoint", "LowerBack", "Neck", "LeftShoulder", "LeftFingerBase", "LThumb",
                    "RightShoulder", "RightFingerBase", "RThumb"]
    first = [float(x) for x in BVH.read_text().split("Frame Time:")[1].splitlines()[1].split()]
    np.testing.assert_array_equal(clip.motion[0], first)


def test_bvh_bone_lengths_equal_offsets_in_every_frame():
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    frames = list(range(0, 2752, 25)) + [2751]
    positions, rotations = bvh_poses(clip, frames)
    assert positions.shape == (len(frames), 38, 3) and rotations.shape == (len(frames), 38, 4)
    lengths = np.linalg.norm(positions[:, 1:] - positions[:, clip.parents[1:]], axis=2)
    np.testing.assert_allclose(lengths, np.broadcast_to(np.linalg.norm(clip.offsets[1:], axis=1), lengths.shape), atol=1e-9)
    np.testing.assert_allclose(positions[:, 0], clip.motion[frames, :3])
    assert np.ptp(positions[:, 0], axis=0).max() > 1.0


def test_bvh_forward_kinematics_against_matrices():
    """Intrinsic rotations in listed order: R = Rz @ Ry @ Rx for 'Zrotation Yrotation Xrotation'."""
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    frame = 1234
    positions, rotations = bvh_poses(clip, [frame])

    def axis_matrix(axis: str, degrees: float) -> np.ndarray:
        c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
        return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
                "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]

    world: dict[int, np.ndarray] = {}
    for j in range(len(clip.names)):
        local = np.eye(4)
        local[:3, 3] = clip.offsets[j]
        start = clip.channel_start(j)
        for c, channel in enumerate(clip.channels[j]):
            value = clip.motion[frame, start + c]
            if channel.endswith("position"):
                local[:3, 3]["XYZ".index(channel[0])] = value
            else:
                turn = np.eye(4)
                turn[:3, :3] = axis_matrix(channel[0], value)
                local = local @ turn
        world[j] = local if clip.parents[j] < 0 else world[int(clip.parents[j])] @ local
        np.testing.assert_allclose(positions[0, j], world[j][:3, 3], atol=1e-9)
        np.testing.assert_allclose(Rotation.from_quat(rotations[0, j]).as_matrix(), world[j][:3, :3], atol=1e-9)


def test_bvh_frame_range_and_bad_files():
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    for frame in (2752, -1, 1.5):
        with pytest.raises(FileFormatError, match=r"01_01.bvh: frame .* out of range: frames are numbered 0 to 2751"):
            bvh_poses(clip, [0, frame])
    text = load(BVH).decode()
    cases = {
        "nohier.bvh": (text.replace("HIERARCHY", "HIERARCHX", 1), r"line 1: not a BVH file"),
        "chan.bvh": (text.replace("Xrotation", "Wrotation", 1), r"line 5: unknown channel 'Wrotation'"),
        "offset.bvh": (text.replace("OFFSET 0 0 0", "OFFSET 0 zero 0", 1), r"line 8: OFFSET: 'zero' is not a number"),
        "frames.bvh": (
            text.replace("Frames: 2752", "Frames: 2753"),
            r"'Frames: 2753' but 2752 frame lines follow \(truncated file\?\)",
        ),
        "value.bvh": (text.replace("\n9.3722 ", "\n9.3722x ", 1), r"line 188: '9.3722x' is not a number"),
        "nan.bvh": (text.replace("\n9.3722 ", "\nnan ", 1), r"line 188: frame has non-finite values"),
        "brace.bvh": (text.replace("}", "", 1), r"is not closed before MOTION"),
        "width.bvh": (
            text.replace("\n9.3722 17.8693 ", "\n9.3722 ", 1),
            r"line 188: frame line has 95 values, the hierarchy has 96",
        ),
    }
    for name, (content, pattern) in cases.items():
        with pytest.raises(FileFormatError, match=pattern) as info:
            read_bvh(content.encode(), filename=name)
        assert str(info.value).startswith(name)


def test_bvh_position_channels_on_any_joint_and_end_sites():
    data = b"""HIERARCHY
ROOT base
{
  OFFSET 1 2 3
  CHANNELS 3 Xposition Yposition Zposition
  JOINT arm
  {
    OFFSET 0 1 0
    CHANNELS 4 Yposition Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 0 2
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
0 0 0 5 0 0 0
10 0 0 3 90 0 0
"""
    clip = read_bvh(data, filename="tiny.bvh")
    assert clip.names == ["base", "arm", "arm_end"]
    np.testing.assert_array_equal(clip.parents, [-1, 0, 1])
    positions, _ = bvh_poses(clip, [0, 1])
    np.testing.assert_allclose(positions[0], [[0, 0, 0], [0, 5, 0], [0, 5, 2]], atol=1e-12)
    np.testing.assert_allclose(positions[1], [[10, 0, 0], [10, 3, 0], [10, 1, 0]], atol=1e-12)
