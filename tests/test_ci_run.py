"""`.ci/run` runs under `set -e` on a machine without apt-get: every apt-get it calls is behind a
`command -v apt-get` test, so a missing apt skips the Debian packages instead of aborting CI.

Read from the script's text: each line that runs apt-get must sit inside an `if` whose condition
(or an enclosing one) checks `command -v apt-get`; and the script says it skips them.
"""

from __future__ import annotations

import re
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[1] / ".ci" / "run"
GUARD = "command -v apt-get"


def unguarded_apt_lines(text: str) -> list[str]:
    conditions: list[str] = []
    bad = []
    for line in re.sub(r"\\\n", " ", text).splitlines():  # continuation lines joined
        code = re.sub(r'"[^"]*"', '""', line.split("#", 1)[0]).strip()  # comments and quoted text out
        if re.match(r"if\b", code):
            conditions.append(code)
        if re.search(r"\bapt-get\b", code.replace(GUARD, "")) and not any(GUARD in c for c in conditions):
            bad.append(code)
        if re.match(r"fi\b", code) or code.endswith("; fi"):
            conditions.pop()
    return bad


def test_every_apt_get_is_behind_a_check_for_apt_get():
    assert unguarded_apt_lines(SCRIPT.read_text()) == []


def test_the_check_catches_an_unguarded_call():
    assert unguarded_apt_lines('set -e\n[ -x /x ] || { apt-get install -y x; }\n') == [
        "[ -x /x ] || { apt-get install -y x; }"]
    assert unguarded_apt_lines('if [ -x /x ] \\\n    && command -v apt-get >/dev/null; then\n  apt-get install x\nfi\n') == []
    assert unguarded_apt_lines('echo "no apt-get here"\n') == []


def test_without_apt_the_script_says_so():
    assert 'command -v apt-get >/dev/null || echo "== no apt-get' in SCRIPT.read_text()
