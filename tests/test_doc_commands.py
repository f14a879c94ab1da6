"""Every command the README and the docs show runs, as written, against a real service.

The ```sh and ```python blocks of README.md, docs/*.md and the Python client's README are
extracted and run from a scratch copy of the repository's place (so ``../shared/data`` is the
sample data and files the examples write land in a temporary folder), with the service they
talk to, ``localhost:8000``, replaced by the session's live uvicorn. Every curl example carries
``--fail-with-body`` as written (a reader's copy exits non-zero on a problem instead of saving it
as the output file), so an example answered with a problem fails here too. Commands that a test
of their own runs are named in SKIPPED with that test; nothing else is skipped. What the
examples write is ignored by the repository's .gitignore, so following the docs from the
checkout leaves it clean.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "clients" / "python" / "README.md"]
SKIPPED = {  # first word(s) of a command -> the test that runs it
    "shapespace serve": "tests/test_cli.py::test_serve_runs_the_service (the examples use the live server)",
    "docker": "tests/test_docker.py (no Docker engine: hadolint and the image's CMD run outside Docker)",
    ".ci/run": "CI itself",
    "python3 -m venv": "tests/test_house.py::test_the_base_install_alone_morphs_and_encodes",
    "pip install": "tests/test_house.py::test_the_base_install_alone_morphs_and_encodes",
    "npm": "tests/test_ts_package.py and .ci/run",
    "(cd clients/typescript": "tests/test_ts_package.py",
}


def blocks(language: str) -> list[tuple[str, str]]:
    """(where, text) of every fenced block in that language."""
    found = []
    for path in DOCUMENTS:
        text = path.read_text()
        for match in re.finditer(rf"^```{language}\n(.*?)^```", text, re.S | re.M):
            line = text[:match.start()].count("\n") + 1
            found.append((f"{path.relative_to(ROOT)}:{line}", match.group(1)))
    return found


def commands(text: str) -> list[str]:
    """The shell commands of a block: continuation lines joined, comments and blank lines out."""
    joined = re.sub(r"\\\n\s*", " ", text)
    out, pending = [], ""
    for line in joined.splitlines():
        if pending:  # inside a quoted multi-line argument (curl -d '{...}')
            pending += "\n" + line
            if pending.count("'") % 2 == 0:
                out.append(pending)
                pending = ""
            continue
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if stripped.count("'") % 2:
            pending = stripped
        else:
            out.append(stripped)
    return out


def skipped(command: str) -> str | None:
    return next((why for start, why in SKIPPED.items() if command.startswith(start)), None)


SHELL = [(where, command) for where, text in blocks("sh") for command in commands(text)]
PYTHON = blocks("python")


@pytest.fixture(scope="module")
def place(tmp_path_factory, server) -> dict:
    """A scratch folder beside a link to ../shared, the environment for the examples."""
    base = tmp_path_factory.mktemp("docs")
    (base / "shared").symlink_to((ROOT.parent / "shared").resolve())
    work = base / "work"
    work.mkdir()
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
           "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "clients" / "python")])}
    return {"cwd": work, "env": env, "url": server}


def localised(command: str, url: str) -> str:
    return command.replace("http://localhost:8000", url).replace("localhost:8000", url)


def test_every_curl_example_fails_on_an_error_status():
    curls = [(where, command) for where, command in SHELL if command.startswith("curl ")]
    assert len(curls) >= 20
    assert [where for where, command in curls if "--fail-with-body" not in command.split()] == []


def test_the_docs_have_examples_of_every_kind():
    starts = {c.split()[0] for _, c in SHELL}
    assert {"curl", "shapespace", "D=../shared/data"} <= starts
    assert len(SHELL) >= 25 and len(PYTHON) >= 3


@pytest.mark.parametrize("where, command", SHELL, ids=[f"{w}:{c[:40]}" for w, c in SHELL])
def test_shell_example(place, where, command):
    why = skipped(command)
    if why is not None:
        assert why, f"{where}: {command}"  # every skip names the test that covers it
        return
    script = f"set -euo pipefail\nD=../shared/data\n{localised(command, place['url'])}\n"
    run = subprocess.run(["bash", "-c", script], cwd=place["cwd"], env=place["env"], capture_output=True,
                         timeout=300)
    assert run.returncode == 0, f"{where}: {command}\n{run.stderr.decode(errors='replace')[-2000:]}\n" \
                                f"{run.stdout.decode(errors='replace')[-2000:]}"


@pytest.mark.parametrize("where, code", PYTHON, ids=[w for w, _ in PYTHON])
def test_python_example(place, where, code):
    run = subprocess.run([sys.executable, "-c", code.replace("http://localhost:8000", place["url"])
                          .replace("http://127.0.0.1:8000", place["url"])],
                         cwd=place["cwd"], env=place["env"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, f"{where}\n{run.stderr[-3000:]}"


OUTPUT_LINE = re.compile(r"^# (?=[\[{\"])")
"""A comment line that shows what the command above it prints (JSON), ``...`` for what varies."""


def documented_outputs() -> list[tuple[str, str, list[str]]]:
    """(where, command, the lines the docs show it printing) for every command followed by them."""
    found = []
    for where, text in blocks("sh"):
        pending, shown = [], []
        for line in [*text.splitlines(), ""]:
            if OUTPUT_LINE.match(line):
                shown.append(OUTPUT_LINE.sub("", line))
                continue
            if shown:
                found.append((where, commands("\n".join(pending))[-1], shown))
                pending, shown = [], []
            pending.append(line)
    return found


def output_blocks() -> list[tuple[str, str, list[str]]]:
    """(where, command, lines) for every ```sh block followed at once by a plain ``` block: the
    lines its last command prints, some left out (shown in order, each ``...`` any text)."""
    found = []
    for path in DOCUMENTS:
        text = path.read_text()
        fences = list(re.finditer(r"^```(\w*)\n(.*?)^```\n", text, re.S | re.M))
        for first, second in zip(fences, fences[1:]):
            if first.group(1) == "sh" and second.group(1) == "" and not text[first.end():second.start()].strip():
                line = text[:second.start()].count("\n") + 1
                found.append((f"{path.relative_to(ROOT)}:{line}", commands(first.group(2))[-1],
                              second.group(2).splitlines()))
    return found


OUTPUTS = documented_outputs()
SHOWN_BLOCKS = output_blocks()


def shown_as(shown: str) -> re.Pattern:
    """The printed line `shown` stands for: itself, each ``...`` any text."""
    return re.compile(".*?".join(re.escape(part) for part in shown.split("...")))


def test_the_output_examples_are_found():
    assert {c.split()[0] for _, c, _ in OUTPUTS} == {"curl"} and len(OUTPUTS) >= 4
    assert shown_as('{"a":1,...}').fullmatch('{"a":1,"b":2}') and not shown_as('{"a":1}').fullmatch('{"a":1.0}')


@pytest.mark.parametrize("where, command, shown", OUTPUTS, ids=[f"{w}:{c[:40]}" for w, c, _ in OUTPUTS])
def test_documented_output_is_what_the_command_prints(place, where, command, shown):
    run = subprocess.run(["bash", "-c", f"set -euo pipefail\n{localised(command, place['url'])}\n"],
                         cwd=place["cwd"], env=place["env"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, f"{where}: {command}\n{run.stderr[-2000:]}"
    printed = run.stdout.splitlines()
    assert len(printed) == len(shown), f"{where}: {len(printed)} lines printed, {len(shown)} shown\n{run.stdout}"
    for line, expected in zip(printed, shown):
        assert shown_as(expected).fullmatch(line), f"{where}: shown\n  {expected}\nprinted\n  {line}"


def test_the_output_blocks_are_found():
    assert len(SHOWN_BLOCKS) >= 2 and all(c.startswith("curl ") for _, c, _ in SHOWN_BLOCKS)


def with_its_inputs(command: str) -> str:
    """`command` after the examples that write the files it sends (``-d @request.json``), so that
    it runs alone (``pytest -k``) as well as after them."""
    writers = [c for name in re.findall(r"@([\w.-]+\.json)\b", command) for _, c in SHELL
               if re.search(rf">\s*{re.escape(name)}\s*$", c)]
    return "\n".join([*writers, command])


@pytest.mark.parametrize("where, command, shown", SHOWN_BLOCKS, ids=[w for w, _, _ in SHOWN_BLOCKS])
def test_an_output_block_shows_lines_the_command_prints_in_order(place, where, command, shown):
    script = localised(with_its_inputs(command), place["url"])
    run = subprocess.run(["bash", "-c", f"set -euo pipefail\n{script}\n"],
                         cwd=place["cwd"], env=place["env"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, f"{where}: {command}\n{run.stderr[-2000:]}"
    printed = iter(run.stdout.splitlines())
    for expected in shown:
        pattern = shown_as(expected)
        assert any(pattern.fullmatch(line) for line in printed), \
            f"{where}: shown, but not printed (in this order):\n  {expected}\nprinted:\n{run.stdout[:3000]}"


def test_what_the_examples_write_is_ignored_by_git(place):
    """Run after the examples (this module's order): every file they left in their folder is one
    git ignores at the repository's root, where a reader runs them."""
    written = sorted(str(p.relative_to(place["cwd"])) for p in place["cwd"].rglob("*") if p.is_file())
    if not written:
        pytest.skip("the examples have not run in this session (run the whole module)")
    check = subprocess.run(["git", "check-ignore", "--no-index", "--verbose", "--non-matching", *written], cwd=ROOT,
                           capture_output=True, text=True)
    kept = [line.split("\t", 1)[1] for line in check.stdout.splitlines() if line.startswith("::")]
    assert kept == [], f"the examples leave files git would list: {kept}"
