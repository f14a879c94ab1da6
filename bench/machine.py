"""What a benchmark table was measured on, printed above it: the CPU and the BLAS that CHOLMOD's
factorisation calls.

The same code reads differently on another machine, and one library makes the largest
difference: without the system's OpenBLAS (Debian's libopenblas0-pthread, which the Docker
image installs), CHOLMOD calls the reference BLAS its wheel bundles and a 166,000-vertex
factorisation takes about 2.7 times as long (`shapespace.blas`). A table that says which it
had can be compared with another.
"""

from __future__ import annotations

import os
from pathlib import Path

from shapespace import lsq


def cpu(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The first processor's model name, family and model as /proc/cpuinfo gives them (the
    name alone can be as vague as "AMD EPYC"), or "unknown CPU" where there is no such file."""
    try:
        text = cpuinfo.read_text()
    except OSError:
        return "unknown CPU"
    fields: dict[str, str] = {}
    for line in text.splitlines():
        if not line.strip():
            break  # the first processor's block ends here
        key, _, value = line.partition(":")
        fields.setdefault(key.strip(), value.strip())
    name = fields.get("model name", "unknown CPU")
    if "cpu family" in fields and "model" in fields:
        return f"{name} (family {fields['cpu family']}, model {fields['model']})"
    return name


def describe() -> str:
    """One line: the CPU count and model, the lsq backend and the BLAS it calls, and the
    BLAS thread cap, e.g. "2 CPUs, AMD EPYC (family 26, model 2); lsq: cholmod calling
    libopenblas.so.0, OPENBLAS_NUM_THREADS=1"."""
    backend = lsq.default_backend()
    solver = f"cholmod calling {lsq.BLAS}" if backend == "cholmod" else f"{backend} (scipy's SuperLU)"
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "unset")
    return f"{os.cpu_count()} CPUs, {cpu()}; lsq: {solver}, OPENBLAS_NUM_THREADS={threads}"
