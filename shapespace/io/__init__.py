"""Readers for uploaded shape files: triangle meshes, glTF morph targets and skins, BVH motion.

Everything is read from bytes in memory (an upload) plus a file name or an explicit format, so
the service never writes uploads to disk.  Every problem with the input raises
``FileFormatError`` (a ``ValueError``) whose message names the file, what is wrong and where.
"""

from .bvh import BVHClip, bvh_poses, read_bvh
from .errors import FileFormatError
from .gltf import SkinPoses, animation_info, read_morph_targets, read_skin_poses, skin_mesh
from .meshes import MESH_FORMATS, read_mesh

__all__ = [
    "BVHClip",
    "FileFormatError",
    "MESH_FORMATS",
    "SkinPoses",
    "animation_info",
    "bvh_poses",
    "read_bvh",
    "read_mesh",
    "read_morph_targets",
    "read_skin_poses",
    "skin_mesh",
]
