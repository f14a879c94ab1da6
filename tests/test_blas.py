"""Which BLAS CHOLMOD's factorisation calls (`shapespace.blas`), asked of the dynamic loader
itself: with LD_DEBUG=bindings it reports, for every BLAS function the binding's extension
calls, the library that symbol was bound to. The system's OpenBLAS when it is installed, the
wheel's bundled BLAS when it is not; the factor solves its system either way."""

from __future__ import annotations

import ctypes.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from shapespace import blas, lsq

ROOT = Path(__file__).resolve().parents[1]
FUNCTIONS = ("dpotrf_", "dgemm_", "dtrsm_", "dsyrk_")

FACTOR = """
import ctypes.util, sys
if sys.argv[1] == "hidden":  # as on a machine without OpenBLAS
    ctypes.util.find_library = lambda name: None
import numpy as np
from bench.cases import tube
from shapespace import lsq
faces, pose, _ = tube(60, 60)
solver = lsq.LeastSquaresSolver(faces, np.ones(len(faces), bool), pose.shape[0], "cholmod")
fit = solver.fit([pose[faces]])
print("BLAS:", lsq.BLAS)
print("error:", float(np.abs(fit - pose).max()))
"""


def bindings(mode: str) -> tuple[dict[str, str], str]:
    """{BLAS function: the library the binding's extension bound it to}, and the stdout."""
    env = {**os.environ, "LD_DEBUG": "bindings",
           "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    out = subprocess.run([sys.executable, "-c", FACTOR, mode], cwd=ROOT, env=env, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    bound = {}
    for line in out.stderr.splitlines():
        found = re.search(r"binding file (\S+) \[\d+\] to (\S+) \[\d+\]: normal symbol `(\w+)'", line)
        if found and "_cholespy_core" in found.group(1) and found.group(3) in FUNCTIONS:
            bound[found.group(3)] = found.group(2)
    return bound, out.stdout


needs_linux = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="LD_DEBUG is glibc's")


@needs_linux
@pytest.mark.skipif(ctypes.util.find_library("openblas") is None, reason="no system OpenBLAS on this machine")
def test_cholmod_calls_the_system_openblas_when_it_is_installed():
    assert lsq.BLAS == ctypes.util.find_library("openblas")
    bound, stdout = bindings("system")
    assert set(bound) == set(FUNCTIONS), bound
    assert all("libopenblas" in library for library in bound.values()), bound
    assert f"BLAS: {lsq.BLAS}" in stdout
    assert float(stdout.split("error:")[1]) < 1e-9


@needs_linux
def test_without_openblas_cholmod_calls_the_bundled_blas_and_still_solves():
    bound, stdout = bindings("hidden")
    assert set(bound) == set(FUNCTIONS), bound
    assert all("sksparse_minimal" in library and "libopenblas" not in library for library in bound.values()), bound
    assert f"BLAS: {blas.BUNDLED}" in stdout
    assert float(stdout.split("error:")[1]) < 1e-9


def test_ci_installs_the_openblas_version_the_image_pins():
    """.ci/run tests the image's configuration: the same Debian OpenBLAS, first by its version."""
    pin = re.compile(r"libopenblas0-pthread=(\S+)")
    image = pin.findall((ROOT / "docker" / "Dockerfile").read_text())
    ci = pin.findall((ROOT / ".ci" / "run").read_text())
    assert len(image) == 1 and ci == image, (image, ci)
