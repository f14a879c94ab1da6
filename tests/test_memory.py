"""The worker keeps the memory it frees (`app.memory`, setting `retain_memory`): glibc's malloc
with one arena, no mmap and no trimming, set when the app starts."""

from __future__ import annotations

import platform
import subprocess
import sys
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

import app.memory
from app.main import create_app
from app.settings import Settings

ROOT = Path(__file__).resolve().parents[1]

FREE_64_MB = """
import sys
import numpy as np
from app.memory import retain_freed_memory

def resident():
    return int(open("/proc/self/statm").read().split()[1]) * 4096

if sys.argv[1] == "retain":
    assert retain_freed_memory()
block = np.ones(64 * 2**20 // 8)
before = resident()
del block
print(before - resident())
"""


def _released_bytes(mode: str) -> int:
    out = subprocess.run([sys.executable, "-c", FREE_64_MB, mode], cwd=ROOT, capture_output=True, text=True,
                         timeout=120, check=True)
    return int(out.stdout.strip())


@pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="the tuning is glibc's malloc's")
def test_a_freed_block_stays_resident_for_reuse_only_when_retained():
    """By default glibc maps a 64 MB block of its own and unmaps it on free; retained, it comes
    from the heap and stays there for the next request's arrays."""
    assert _released_bytes("default") > 48 * 2**20
    assert _released_bytes("retain") < 8 * 2**20


@pytest.mark.parametrize("retain", [True, False])
def test_the_app_tunes_the_allocator_at_startup_unless_told_not_to(monkeypatch, retain):
    calls = []
    monkeypatch.setattr(app.memory, "retain_freed_memory", lambda: calls.append(True) or True)
    with TestClient(create_app(Settings(retain_memory=retain))) as client:
        assert client.get("/healthz").status_code == 200
    assert calls == ([True] if retain else [])


def test_off_glibc_nothing_is_changed(monkeypatch):
    monkeypatch.setattr(app.memory.platform, "libc_ver", lambda: ("", ""))
    assert app.memory.retain_freed_memory() is False
