"""The benchmark commands the README lists run, in their quick forms, and print the README's
tables: every table they print has a header the README has, and on every row they print the
README's row with the same labels has the same quality figures (Q, the errors, continuity, the
distances to the captured gallop, order dependence). A change that moves a figure fails here
until the README's tables are rerun. Times are the machine's and are not compared; figures at
rounding level (a polygon's Q of 1e-29) differ from machine to machine and count as equal.

Two kinds of row are checked for their labels only: the synthetic tubes' and the averaging
method's. Perturbing every input coordinate by 4e-16 of itself (two ulps) moved their figures
(tube-10k averaging's Q from 418.9 to 1.28 and 133, its lsq Q from 2.405e-7 to 2.28e-7 and
2.36e-7, horse averaging's from 0.425 to 0.334) and none of the others': a tube is symmetric, so
its forest weights tie everywhere and a rounding difference breaks a tie the other way (another
spanning tree), and averaging's candidates drift along whichever tree it walks. Another CPU's
arithmetic could do the same (numpy runs some float64 functions in code chosen for the
instruction set, which may round the last bit otherwise). Five other perturbations of up to ten
ulps moved no figure this test compares.

`bench.assets` runs in full in tests/test_bench_tools.py.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()

QUICK = {  # the README's command -> the arguments run here (the same tables, the small meshes)
    "python -m bench.compare": ["--quick", "--no-peers"],
    "python -m bench.core": ["--quick"],
    "python -m bench.order": [],
    "python -m bench.skeletons": [],
    "python -m bench.contact": [],
    "python -m bench.stream": ["--quick"],
}
ELSEWHERE = {"python -m bench.assets"}
MACHINE_LINE = {"python -m bench.compare", "python -m bench.core", "python -m bench.skeletons",
                "python -m bench.contact", "python -m bench.stream"}
ROUNDING = 1e-12  # figures both below this are rounding, not results
# tables of which the README shows some rows: bench.core's first table there holds the polygons
# alone (the other meshes' rows are bench.compare's, with more columns)
EXCERPTS = {("mesh", "vertices", "method", "encode (s)", "frame (ms)", "Q", "RMS rel. edge error"):
            lambda row: row[0].startswith("strip-")}


def rounding_sensitive(header: tuple[str, ...], labels: tuple[str, ...]) -> bool:
    """A tube's row or the averaging method's (a row of the K table is averaging's too): its
    figures move with the last bits (module doc)."""
    return (any(name.startswith("K=") for name in header)
            or any(label.startswith("tube-") or "averaging" in label for label in labels))


def readme_commands() -> list[str]:
    return re.findall(r"^ {4}(python -m bench\.\w+)", README, re.M)


def tables(text: str) -> list[list[list[str]]]:
    """Every markdown table in text, as rows of cells (header first, the alignment row dropped)."""
    out, rows = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            rows.append([cell.strip() for cell in line.strip().strip("|").split("|")])
        elif rows:
            out.append([rows[0]] + rows[2:])
            rows = []
    return out


README_TABLES: dict[tuple[str, ...], list[list[list[str]]]] = {}  # header -> the README's tables with it
for _table in tables(README):
    README_TABLES.setdefault(tuple(_table[0]), []).append(_table)


def is_figure(column: str) -> bool:
    """A quality figure the code computes, the same on every machine (to rounding)."""
    return (column in {"Q", "RMS rel. edge error", "RMS normal error (deg)", "largest / median step", "default Q",
                       "best peer", "peer Q", "default / peer Q", "RMS difference / mean edge length", "Q at t=0.5",
                       "rigid-angle change (deg)", "spin at t=1/2 (deg)", "bone-length error"}
            or column.startswith(("t = ", "K=")))


def is_measured(column: str) -> bool:
    """A time or size the run measures on its machine."""
    return any(word in column for word in ("(s)", "(ms)", "(us)", "frames/s", "averaging's", "DifferentialCoords",
                                           "MB"))


def same_figure(got: str, want: str) -> bool:
    try:
        a, b = float(got), float(want)
    except ValueError:
        return got == want
    if abs(a) < ROUNDING and abs(b) < ROUNDING:
        return True
    return math.isclose(a, b, rel_tol=1e-3)


def test_every_benchmark_command_of_the_readme_is_run_by_a_test():
    listed = readme_commands()
    assert listed, "the README lists no benchmark commands"
    assert set(listed) == set(QUICK) | ELSEWHERE, listed


@pytest.mark.slow
@pytest.mark.parametrize("command", sorted(QUICK))
def test_a_benchmark_prints_the_readme_tables_with_the_same_figures(command):
    module = command.split()[-1]
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONPATH": str(ROOT)}
    run = subprocess.run([sys.executable, "-m", module, *QUICK[command]], cwd=ROOT, capture_output=True, text=True,
                         timeout=300, env=env)
    assert run.returncode == 0, run.stderr[-3000:]
    if command in MACHINE_LINE:
        assert run.stdout.startswith("Measured on: "), run.stdout[:200]
    printed = tables(run.stdout)
    assert printed, run.stdout[:2000]
    compared = 0
    for table in printed:
        header = tuple(table[0])
        assert header in README_TABLES, f"{command} prints a table the README does not have: {header}"
        labels = [i for i, name in enumerate(header) if not is_figure(name) and not is_measured(name)]
        figures = [i for i, name in enumerate(header) if is_figure(name)]
        known = {tuple(row[i] for i in labels): row for t in README_TABLES[header] for row in t[1:]}
        shown = EXCERPTS.get(header, lambda row: True)
        for row in filter(shown, table[1:]):
            key = tuple(row[i] for i in labels)
            assert key in known, f"{command}: the README's table {header[:3]} has no row {key}"
            for i in [] if rounding_sensitive(header, key) else figures:
                assert same_figure(row[i], known[key][i]), (
                    f"{command}: {key} {header[i]} is {row[i]}, the README says {known[key][i]}: rerun the README's "
                    "tables")
                compared += 1
    if command != "python -m bench.stream":  # the stream's table is all times
        assert compared > 0
