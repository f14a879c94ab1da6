"""Read morph targets, skeleton poses and skinned mesh poses from glTF 2.0 uploads (GLB or glTF JSON).

The service morphs between two poses, and glTF files carry poses in three ways, one reader each:

* ``read_morph_targets``: a mesh and one of its morph targets (base = pose 0, base plus the
  target's POSITION displacement = pose 1);
* ``read_skin_poses``: the joints of a skin at two animation times, as a skeleton (world
  positions, world rotations, parent indices);
* ``skin_mesh``: the skinned mesh itself at any number of animation times, by linear blend
  skinning on the CPU.

``animation_info`` lists the animations so that callers can pick one and a time range;
``read_scene_mesh`` is the mesh a scene draws (the GLB and glTF mesh files), and ``read_source``
the input document that a glb or gltf output writes back with the morph added.

Every problem raises ``FileFormatError`` naming the file and the offending object (``accessor
7``, ``animation 'Walk' channel 3``, ...), and sizes are bounded before anything is allocated: at
most `MAX_NODES` nodes; with ``max_vertices`` (the readers' argument, from the job limits) every
POSITION accessor and the sum over the primitives read, and an accessor without a bufferView to a
few values per allowed vertex; with ``max_joints`` a skin's joints.

The readers (`morph_targets`, `skins`, `scene_mesh`, `source`) open a `document.Document`, made
of the parts that read a file, one concern each:

* `container`: the GLB chunks or the JSON, the buffers and bufferViews, with `model` (the JSON
  checked against gltflib's model types, then decoded) and `resources` (a .gltf's external files,
  read only from the ``base_dir`` given: a directory, or the uploaded resources by `resource_name`);
* `accessors`: typed reads of accessors (byte strides, matrix padding, sparse, normalized ints);
* `meshes`: primitives' positions and triangles, held to the vertex limit;
* `nodes`: the scene graph (parents, world transforms, the default scene) and the skins;
* `animation`: samplers and channels, interpolated at given times.
"""

from .container import MAX_NODES
from .morph_targets import read_morph_targets
from .resources import resource_name
from .scene_mesh import read_scene_mesh
from .skins import SkinPoses, animation_info, read_skin_poses, skin_mesh
from .source import FIRST_MORPHED, SourceDocument, read_source

__all__ = [
    "SkinPoses",
    "read_morph_targets",
    "read_skin_poses",
    "skin_mesh",
    "animation_info",
    "read_scene_mesh",
]
