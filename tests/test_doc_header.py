"""docs/api.md's header table and the response schema name every key a morph's header has.

The keys come from real morphs through the service (a mesh and a skeleton with orientations,
ndjson), not from the code that writes them.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from app.schemas import MorphHeader

ROOT = Path(__file__).resolve().parents[1]
MESH = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
        "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 2, "format": "ndjson"}
SKELETON = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [1, 0, 0], [2, 0, 0]],
            "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0]], "rotations0": [[0, 0, 0, 1]] * 3,
            "rotations1": [[0, 0, 0, 1]] * 3, "frames": 2, "format": "ndjson"}


def documented_keys() -> set[str]:
    """The first column's names of the table that starts with the row for `type`, "header"."""
    text = (ROOT / "docs" / "api.md").read_text()
    table = re.search(r'^\| `type` \| `"header"` \|\n(?:\|.*\n)*', text, re.M)
    assert table is not None, "docs/api.md has no header table"
    return {name for row in table.group(0).splitlines() for name in re.findall(r"`(\w+)`", row.split("|")[1])}


def test_every_header_key_is_documented(client):
    keys = set()
    for path, body in (("/v1/meshes/morph", MESH), ("/v1/skeletons/morph", SKELETON)):
        r = client.post(path, json=body)
        assert r.status_code == 200, r.text
        keys |= set(json.loads(r.text.splitlines()[0]))
    assert {"cache", "faces", "orientations", "names"} <= keys  # both kinds were seen
    assert keys - documented_keys() == set()
    assert keys - set(MorphHeader.model_fields) == set()
