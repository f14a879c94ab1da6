"""The benchmarks' own instruments: bench.stream's frame clock reads every frame's t from a real
stream however its bytes are chunked, bench.assets prints its table from real GLB answers, and
the line above each table names the CPU and the BLAS it was measured with."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bench.stream import FrameClock, request

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("fmt", ["ndjson", "f32"])
def test_the_frame_clock_reads_every_frame_whatever_the_chunks(client, fmt):
    kwargs = request(12, 10, 7, fmt, "npy")
    r = client.post("/v1/meshes/morph", **kwargs)
    assert r.status_code == 200, r.text
    payload = r.content
    rng = np.random.default_rng(3)
    for sizes in ([len(payload)], [1] * 64 + [len(payload)], list(rng.integers(1, 5000, size=400)) + [len(payload)]):
        clock, at = FrameClock(fmt, 0.0), 0
        for size in sizes:
            clock.feed(payload[at:at + int(size)])
            at += int(size)
            if at >= len(payload):
                break
        assert clock.header
        assert [t for t, _ in clock.times] == pytest.approx(np.linspace(0.0, 1.0, 7).tolist(), abs=1e-15)


@pytest.mark.slow
def test_bench_assets_prints_what_each_glb_answer_keeps():
    out = subprocess.run([sys.executable, "-m", "bench.assets"], cwd=ROOT, capture_output=True, text=True,
                         timeout=300, check=True).stdout.splitlines()
    rows = {line.split(" | ")[0].lstrip("| "): line.split(" | ") for line in out[2:]}
    assert len(out) == 8 and set(rows) == {"skinned glTF", "morph-target glTF (.gltf + .bin)", "OBJ", "PLY", "OFF",
                                           "BVH"}
    skinned = rows["skinned glTF"]
    assert "TEXCOORD_0" in skinned[4] and skinned[6:9] == ["1", "1", "1"] and skinned[11].endswith("shapespace-morph |")
    assert "Globe, shapespace-morph" in rows["morph-target glTF (.gltf + .bin)"][11]
    assert rows["OFF"][5] == "NORMAL, POSITION"


def test_the_machine_line_names_the_cpu_and_the_blas(tmp_path, monkeypatch):
    from bench import machine
    from shapespace import lsq

    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 26\nmodel\t\t: 2\n"
                    "model name\t: AMD EPYC\n\nprocessor\t: 1\nmodel name\t: other\n")
    assert machine.cpu(info) == "AMD EPYC (family 26, model 2)"
    assert machine.cpu(tmp_path / "missing") == "unknown CPU"
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "1")
    line = machine.describe()
    assert line.startswith(f"{os.cpu_count()} CPUs, ")
    assert line.endswith(", OPENBLAS_NUM_THREADS=1")
    assert (f"cholmod calling {lsq.BLAS}" if lsq.default_backend() == "cholmod" else "colamd") in line
