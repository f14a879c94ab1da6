"""The documentation matches the code: the registry tables are fresh, and the README's layout
names every module of the core, the formats and the web layer (and nothing that is gone)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_registry_tables_are_fresh():
    proc = subprocess.run([sys.executable, "docs/tables.py", "--check"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def layout() -> str:
    text = (ROOT / "README.md").read_text()
    return text[text.index("## Layout"):text.index("## Data")]


def test_the_readme_layout_matches_the_tree():
    text = layout()
    rooms = {"shapespace/": ROOT / "shapespace", "shapespace/io/": ROOT / "shapespace" / "io", "app/": ROOT / "app"}
    blocks = re.split(r"\n    (?=\S)", text)
    for prefix, folder in rooms.items():
        block = next(b for b in blocks if b.startswith(prefix + " "))
        modules = {p.stem for p in folder.glob("*.py") if p.stem != "__init__"}
        named = set(re.findall(r"\b([a-z_]+)\b", block))
        assert modules <= named, f"{prefix} modules missing from the README layout: {sorted(modules - named)}"
    for path in re.findall(r"^    ([\w./-]+)", text, re.M):
        for part in path.split(", "):
            assert (ROOT / part.rstrip("/")).exists(), part
