"""docs/architecture.md stays true to the code: its drawing names every module of the core, the
file formats and the service, and every dotted name the page gives (`shapespace.jobs.mesh_job`,
`app.routes.bodies`) is a module or an attribute that exists."""

from __future__ import annotations

import ast
import importlib
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGE = (ROOT / "docs" / "architecture.md").read_text()
DRAWING = PAGE.split("```")[1]


def modules() -> list[Path]:
    return [p for folder in ("shapespace", "app") for p in sorted((ROOT / folder).rglob("*.py"))
            if p.name != "__init__.py" and "static" not in p.parts]


def test_the_drawing_names_every_module():
    words = set(re.findall(r"[A-Za-z_]+", DRAWING))
    missing = [str(p.relative_to(ROOT)) for p in modules() if p.stem not in words]
    assert not missing, f"docs/architecture.md's drawing does not name {missing}"


def resolves(dotted: str) -> bool:
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            target = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for name in parts[cut:]:
            if not hasattr(target, name):
                return False
            target = getattr(target, name)
        return True
    return False


def test_every_dotted_name_on_the_page_exists():
    names = set(re.findall(r"`((?:shapespace|app)(?:\.\w+)+)", PAGE))
    assert names, "the page names no module"
    assert not [n for n in sorted(names) if not resolves(n)]


def test_no_function_imports_a_module_of_the_house():
    """An import inside a function hides the module's dependencies (and can hide an import circle):
    the house's own modules are imported at the top. The exceptions load what an install may lack or
    what is slow to load, only where it is needed: the web layer for `shapespace serve`, and the
    third-party packages that the base install or a command does not always need."""
    found = []
    for path in modules():
        tree = ast.parse(path.read_text())
        for fn in ast.walk(tree):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.ImportFrom) and (node.level or (node.module or "").split(".")[0] in (
                        "shapespace", "app")):
                    found.append((str(path.relative_to(ROOT)), node.module, node.lineno))
    assert [(where, module) for where, module, _ in found] == [("shapespace/cli.py", "app.main")], found


def test_no_import_of_the_house_is_for_type_checking_only():
    """`if TYPE_CHECKING:` imports hide a dependency (and a circle) from the import system but not
    from the reader: a module that needs another's type imports it, or does without."""
    found = []
    for path in modules():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                found.append(str(path.relative_to(ROOT)))
    assert not found, found
