"""Every long run shows progress on a terminal, --server with a document output too.

A document (glb, gltf) from the service arrives whole once the service has decoded every frame,
so no frame can be counted on the way: the command line says what it awaits and for how long,
redrawn while it waits, and erases the line when the document is in. Off a terminal it prints
nothing (tests/test_cli.py checks stderr is empty there).
"""

from __future__ import annotations

import io
import os
import pty
import subprocess
import sys
import time

from shapespace.cli import Progress
from tests.test_cli import HAND0, HAND10, ROOT, cli_env


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_waiting_redraws_what_it_awaits_on_a_terminal_only():
    tty, pipe = Terminal(), io.StringIO()
    for stream in (tty, pipe):
        bar = Progress(400, "morph", stream=stream, delay=0.0)
        with bar.waiting("the document", tick=0.02):
            time.sleep(0.2)
    drawn = tty.getvalue()
    assert drawn.count("morph: the document ... ") >= 3, drawn
    assert drawn.endswith("\r\033[K")
    assert pipe.getvalue() == ""


def test_a_document_from_the_service_shows_progress_on_a_terminal(server, tmp_path):
    main, child = pty.openpty()
    proc = subprocess.Popen([sys.executable, "-m", "shapespace.cli", "morph", HAND0, HAND10, "--frames", "200",
                             "--iterations", "5", "-o", tmp_path / "hand.glb", "--server", server], cwd=ROOT,
                            env=cli_env(), stdout=subprocess.DEVNULL, stderr=child)
    os.close(child)
    seen = b""
    while True:
        try:
            chunk = os.read(main, 4096)
        except OSError:  # the child closed its end
            break
        if not chunk:
            break
        seen += chunk
    assert proc.wait(timeout=300) == 0, seen.decode(errors="replace")
    os.close(main)
    text = seen.decode()
    assert "morph: the service decodes 200 frames into a glb document ... " in text, text
    assert text.endswith("\r\033[K"), text
    assert (tmp_path / "hand.glb").read_bytes()[:4] == b"glTF"
