"""Run the Khronos glTF validator (tests/node/validate.mjs) on GLB or glTF bytes.

Tests use it to check that what shapespace/io/gltf_writer.py writes is valid glTF 2.0;
the validator is the reference implementation of the spec's rules.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

NODE_DIR = Path(__file__).resolve().parent / "node"
SCRIPT = NODE_DIR / "validate.mjs"
PACKAGE = NODE_DIR / "node_modules" / "gltf-validator"

SEVERITIES = {0: "error", 1: "warning", 2: "info", 3: "hint"}


def node_available() -> bool:
    return shutil.which("node") is not None


def validate(data: bytes, *, name: str, timeout: float = 120.0) -> dict:
    """Return the validator's report for one asset (see report['issues'])."""
    node = shutil.which("node")
    if node is None:
        raise RuntimeError("node is not on PATH; the glTF validator needs Node.js")
    if not PACKAGE.is_dir():
        raise RuntimeError(
            f"{PACKAGE} is missing: run `npm ci --prefix tests/node` to install the glTF validator"
        )
    proc = subprocess.run(
        [node, str(SCRIPT), name],
        input=bytes(data),
        capture_output=True,
        timeout=timeout,
        check=False,
    )
    if proc.returncode != 0:
        raise RuntimeError(
            f"validate.mjs failed on {name} (exit {proc.returncode}): "
            f"{proc.stderr.decode(errors='replace').strip()}"
        )
    return json.loads(proc.stdout)


def messages(report: dict, severity: str | None = None) -> list[dict]:
    """The report's issue messages, optionally only those of one severity name."""
    found = report["issues"]["messages"]
    if severity is None:
        return list(found)
    return [m for m in found if SEVERITIES.get(m["severity"]) == severity]


def summary(report: dict) -> str:
    """One line per issue, for assertion messages."""
    return "\n".join(
        f"{SEVERITIES.get(m['severity'], m['severity'])} {m['code']} at {m.get('pointer', m.get('offset', ''))}: "
        f"{m['message']}"
        for m in report["issues"]["messages"]
    )
