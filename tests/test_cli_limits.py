"""Local command-line runs are the user's own machine: no service limit unless one is set.

Locally `shapespace morph` and `encode` hold a run to the limits set in the environment as the
service's settings (SHAPESPACE_MAX_FRAMES, SHAPESPACE_MAX_VERTICES, ...) and to none otherwise;
a run over a limit set, or over the service's with --server, exits 2 with one line that names
the variable to change.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import serve
from tests.test_cli import bad_input, cli_env, records

ROOT = Path(__file__).resolve().parents[1]
SQUARE = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"
FOLDED = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n"


def run(*args: object, **settings: str) -> subprocess.CompletedProcess:
    """``python -m shapespace.cli ARGS`` with the SHAPESPACE_* `settings` in its environment."""
    proc = subprocess.run([sys.executable, "-m", "shapespace.cli", *map(str, args)], cwd=ROOT,
                          env=cli_env() | settings, capture_output=True, timeout=300, check=False)
    proc.stderr = proc.stderr.decode(errors="replace")
    return proc


@pytest.fixture
def square(tmp_path) -> tuple[Path, Path]:
    (tmp_path / "a.off").write_text(SQUARE)
    (tmp_path / "b.off").write_text(FOLDED)
    return tmp_path / "a.off", tmp_path / "b.off"


def test_local_runs_have_no_frame_limit_by_default(square):
    proc = run("morph", *square, "--frames", 3000)
    assert proc.returncode == 0, proc.stderr
    header, frames, _ = records(proc.stdout)
    assert header["frames"] == 3000 and frames.shape == (3000, 4, 3)


@pytest.mark.parametrize(("flags", "settings", "variable"), [
    (("--frames", 11), {"SHAPESPACE_MAX_FRAMES": "10"}, "SHAPESPACE_MAX_FRAMES"),
    (("--frames", 3), {"SHAPESPACE_MAX_VERTICES": "3"}, "SHAPESPACE_MAX_VERTICES"),
    (("--frames", 30, "--format", "glb", "-o", os.devnull), {"SHAPESPACE_MAX_DOCUMENT_BYTES": "1000"},
     "SHAPESPACE_MAX_DOCUMENT_BYTES"),
    (("--frames", 30), {"SHAPESPACE_MAX_WORK": "100"}, "SHAPESPACE_MAX_WORK"),
])
def test_a_limit_set_in_the_environment_holds_and_is_named(square, flags, settings, variable):
    bad_input(run("morph", *square, *flags, **settings), f"raise or unset {variable}")
    assert run("morph", *square, *flags).returncode == 0


def test_encode_holds_a_limit_set_too(square):
    bad_input(run("encode", *square, SHAPESPACE_MAX_VERTICES="3"), "raise or unset SHAPESPACE_MAX_VERTICES")
    assert run("encode", *square).returncode == 0


def test_a_bad_setting_is_named(square):
    bad_input(run("morph", *square, SHAPESPACE_MAX_FRAMES="many"), "SHAPESPACE_MAX_FRAMES='many'")


def test_the_services_limit_is_named_as_the_services(square):
    with serve({"SHAPESPACE_MAX_FRAMES": "10"}) as base:
        bad_input(run("morph", *square, "--frames", 11, "--server", base),
                  "the service's limit: raise SHAPESPACE_MAX_FRAMES where it runs, or run without --server")
        assert run("morph", *square, "--frames", 10, "--server", base).returncode == 0
