"""The viewer on a laptop screen: Morph in sight, and the selects say they are loading.

At 1400 x 900 the Morph button is on screen and not clipped by the scrolling form, with the
longest method options shown; before /v1/info answers, the Method and Stream selects say
"loading..." and Morph waits, instead of empty selects and a button that sends nothing useful.
Real chromium against the session's live server (tests/test_viewer.py's fixtures).
"""

from __future__ import annotations

import pytest

from tests.test_viewer import browser, tab  # noqa: F401 - the fixtures

pytestmark = pytest.mark.slow

VISIBLE = """(name) => {
    const button = document.querySelector(`button[name=${name}]`);
    const box = button.getBoundingClientRect();
    const x = box.left + box.width / 2, y = box.top + box.height / 2;
    return y > 0 && y < innerHeight && x > 0 && x < innerWidth && document.elementFromPoint(x, y) === button;
}"""


def test_morph_is_in_sight_at_1400_by_900_whatever_the_method(tab):  # noqa: F811
    page = tab(width=1400, height=900).open()
    for method in ("auto", "averaging", "exponential", "lsq"):
        page.page.select_option("select[name=method]", method)
        assert page.page.evaluate(VISIBLE, "morph"), f"Morph is out of sight with method {method}"
        assert page.page.evaluate(VISIBLE, "download")


def test_the_selects_say_loading_until_the_service_answers(tab):  # noqa: F811
    page = tab(width=1400, height=900)
    held = []
    page.page.route("**/v1/info", held.append)
    page.page.goto(page.base + "/")
    page.page.wait_for_function("() => document.querySelector('select[name=method]') !== null")
    page.page.wait_for_timeout(300)
    assert held, "the page did not ask for /v1/info"
    texts = page.page.evaluate("""() => ['method', 'format'].map((n) =>
        Array.from(document.querySelector(`select[name=${n}]`).options).map((o) => o.text))""")
    assert texts == [["loading…"], ["loading…"]]
    assert page.page.is_disabled("button[name=morph]") and page.page.is_disabled("button[name=download]")
    held[0].continue_()
    page.page.wait_for_function("() => window.shapespace.state().ready", timeout=20_000)
    assert "lsq" in page.page.evaluate("() => Array.from(document.querySelector('select[name=method]').options)"
                                       ".map((o) => o.value)")
    assert not page.page.is_disabled("button[name=morph]")
