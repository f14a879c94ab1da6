"""A glTF upload opened for reading: its container and the parts that read it, built together.

Each reader opens one `Document` and asks its parts; they share the container (the parsed
JSON, the buffers, the errors that name the file) and the accessors, each decoded once.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from .accessors import Accessors
from .animation import Animations
from .container import Container
from .meshes import Meshes
from .nodes import Nodes


class Document:
    """The parts of one upload: ``file`` (`Container`: JSON, model, buffers, errors),
    ``accessors``, ``meshes``, ``nodes`` (the scene graph and skins) and ``animations``.

    ``base_dir`` is where a .gltf's relative URIs are read from (a directory, or the uploaded
    resources by name; None: nowhere); ``max_vertices`` the vertex limit (None: none).
    """

    def __init__(self, data: bytes, filename: str | None, base_dir: str | Path | Mapping[str, bytes] | None,
                 max_vertices: int | None = None):
        self.file = Container(data, filename, base_dir)
        self.accessors = Accessors(self.file, max_vertices)
        self.meshes = Meshes(self.file, self.accessors, max_vertices)
        self.nodes = Nodes(self.file, self.accessors)
        self.animations = Animations(self.file, self.accessors, self.nodes)
