"""Invalid input raises a specific ShapeSpaceError whose message names the offending index."""

import numpy as np
import pytest

import shapespace
from shapespace import (
    IndexRangeError,
    InputShapeError,
    MeshMorph,
    NonFiniteError,
    ShapeSpaceError,
    SkeletonMorph,
    TimeRangeError,
    TopologyError,
    UnknownMethodError,
)

TRI = [[0, 1, 2], [0, 2, 3]]
QUAD = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]


def test_tree_of_errors():
    for cls in (IndexRangeError, InputShapeError, NonFiniteError, TimeRangeError, TopologyError,
                UnknownMethodError, shapespace.BudgetExceededError):
        assert issubclass(cls, ShapeSpaceError)
    assert issubclass(ShapeSpaceError, ValueError)


@pytest.mark.parametrize(
    "kwargs, cls, pattern, field, index",
    [
        (dict(pose1=QUAD[:3]), InputShapeError, "4 points", "pose1", None),
        (dict(pose0=[[0, 0], [1, 0], [1, 1], [0, 1]]), InputShapeError, r"shape \(n, 3\)", "pose0", None),
        (dict(faces=[[0, 1, 2], [0, 2, 4]]), IndexRangeError, r"faces\[1\]", "faces", 1),
        (dict(faces=[[0, 1, -1]]), IndexRangeError, r"faces\[0\]", "faces", 0),
        (dict(faces=[[0, 1]]), InputShapeError, "faces", "faces", None),
        (dict(faces=[[0, 1, 2.5]]), InputShapeError, "non-integer", "faces", 0),
        (dict(pose1=[[0, 0, 0], [1, 0, 0], [np.nan, 1, 0], [0, 1, 0]]), NonFiniteError, r"pose1\[2\]", "pose1", 2),
        (dict(pose0=[[0, 0, 0], [1, 0, np.inf], [1, 1, 0], [0, 1, 0]]), NonFiniteError, r"pose0\[1\]", "pose0", 1),
        (dict(pose0="abc"), InputShapeError, "numeric", "pose0", None),
        (dict(method="magic"), UnknownMethodError, "magic", "method", None),
    ],
)
def test_mesh_input_errors(kwargs, cls, pattern, field, index):
    args = dict(faces=TRI, pose0=QUAD, pose1=QUAD)
    args.update(kwargs)
    with pytest.raises(cls, match=pattern) as info:
        MeshMorph(args.pop("faces"), args.pop("pose0"), args.pop("pose1"), **args)
    assert info.value.field == field
    assert info.value.index == index


@pytest.mark.parametrize(
    "parents, cls, pattern, index",
    [
        ([-1, 0, 5], IndexRangeError, r"parents\[2\]", 2),
        ([-1, 2, 1], TopologyError, "cycle", 1),
        ([1, 2, 0], TopologyError, "exactly one root", None),
        ([-1, -1, 0], TopologyError, "got 2", 1),
        ([-1, 1, 0], TopologyError, "own parent", 1),
        ([[-1, 0, 1]], InputShapeError, "shape", None),
    ],
)
def test_skeleton_parent_errors(parents, cls, pattern, index):
    pose = np.zeros((3, 3))
    with pytest.raises(cls, match=pattern) as info:
        SkeletonMorph(parents, pose, pose)
    assert info.value.index == index


def test_skeleton_pose_count_mismatch():
    with pytest.raises(InputShapeError, match="3 joints"):
        SkeletonMorph([-1, 0, 1], np.zeros((2, 3)), np.zeros((2, 3)))


@pytest.mark.parametrize("times, index", [([0.0, 1.5], 1), ([-0.1], 0), ([0.5, np.nan], 1), (2.0, 0)])
def test_times_outside_unit_interval(times, index):
    m = SkeletonMorph([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]])
    with pytest.raises(TimeRangeError, match=rf"times\[{index}\]") as info:
        m(times)
    assert info.value.index == index
    with pytest.raises(TimeRangeError, match=rf"times\[{index}\] = .* is outside \[0, 1\]") as info:
        MeshMorph(TRI, QUAD, QUAD)(times)
    assert info.value.field == "times"
    assert info.value.index == index


def test_times_must_be_numbers():
    with pytest.raises(InputShapeError, match="times"):
        shapespace.morph_skeleton([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]], ["a"])
