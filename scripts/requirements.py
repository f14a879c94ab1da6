"""Print the requirements of the project and of the named extras, one per line, self-references
(`shapespace[service]` inside another extra) expanded: what `pip install -c constraints.txt -r`
takes before the project itself is installed with `--no-deps` (pip refuses a constrained install
of an extra that names its own project).

    python scripts/requirements.py test bench > requirements.txt
"""

from __future__ import annotations

import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def requirements(extras: list[str]) -> list[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    optional = project.get("optional-dependencies", {})
    out, seen, todo = list(project["dependencies"]), set(), list(extras)
    while todo:
        extra = todo.pop()
        if extra in seen:
            continue
        if extra not in optional:
            raise SystemExit(f"no extra {extra!r} in pyproject.toml; there are {', '.join(optional)}")
        seen.add(extra)
        for requirement in optional[extra]:
            own = re.fullmatch(rf"{project['name']}\[([\w,\s-]+)\]", requirement.strip())
            if own:
                todo.extend(e.strip() for e in own.group(1).split(","))
            else:
                out.append(requirement)
    return list(dict.fromkeys(out))


if __name__ == "__main__":
    print("\n".join(requirements(sys.argv[1:])))
