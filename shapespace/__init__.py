"""shapespace: morphing skeletons and triangle meshes in shape space (Wuhrer et al. 2008)."""

from .errors import (
    BudgetExceededError,
    IndexRangeError,
    InputShapeError,
    NonFiniteError,
    ShapeSpaceError,
    TimeRangeError,
    TopologyError,
    UnknownMethodError,
)
from .skeleton import SkeletonMorph, SkeletonPoint, SkeletonTopology, decode_skeleton, encode_skeleton, morph_skeleton

__version__ = "0.1.0"
from .mesh import MeshMorph, MeshPoint, MeshSpace, morph_mesh
from . import metrics
from .keyframes import KeyframeMorph
