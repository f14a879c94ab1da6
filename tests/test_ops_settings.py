"""Operations settings: every SHAPESPACE_ variable is documented in the README's one
table with its real default and shows in /v1/info; `python -m app.main` hands uvicorn the
graceful shutdown timeout, JSON logging, no uvicorn access log, and (with several workers) a
fresh prometheus multiprocess directory."""

from __future__ import annotations

import logging
import os
import re
from pathlib import Path

import pytest

import app.main
from app import observability
from app.settings import Settings

DOC = Path(__file__).resolve().parents[1] / "README.md"
NEW = {"max_work": 200_000_000, "max_concurrent_morphs": 2, "morph_queue_size": 32, "queue_timeout_seconds": 30.0,
       "shutdown_timeout_seconds": 25, "access_log": True, "metrics_enabled": True}


def settings_table() -> dict[str, str]:
    """{variable: default cell} of the settings table in the README."""
    rows = {}
    for line in DOC.read_text().splitlines():
        m = re.match(r"\|\s*`(SHAPESPACE_[A-Z_]+)`\s*\|([^|]*)\|([^|]*)\|", line)
        if m:
            assert m.group(1) not in rows, f"{m.group(1)} is in the table twice"
            rows[m.group(1)] = m.group(2).strip()
    return rows


def rendered(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list):
        return "none" if not value else ",".join(map(str, value))
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def test_new_settings_have_their_defaults():
    s = Settings()
    for name, default in NEW.items():
        assert getattr(s, name) == default, name


def test_every_setting_is_in_the_one_table_with_its_default():
    table = settings_table()
    fields = {f"SHAPESPACE_{name.upper()}": info.default for name, info in Settings.model_fields.items()}
    assert set(table) == set(fields), (set(table) ^ set(fields))
    for variable, default in fields.items():
        cell = re.sub(r"\(.*?\)", "", table[variable]).replace("`", "").strip()
        assert cell == rendered(default), f"{variable}: the table says {table[variable]!r}, the default is {default!r}"


def test_settings_from_the_environment(monkeypatch):
    monkeypatch.setenv("SHAPESPACE_MAX_CONCURRENT_MORPHS", "3")
    monkeypatch.setenv("SHAPESPACE_MORPH_QUEUE_SIZE", "0")
    monkeypatch.setenv("SHAPESPACE_QUEUE_TIMEOUT_SECONDS", "2.5")
    monkeypatch.setenv("SHAPESPACE_MAX_WORK", "1000")
    monkeypatch.setenv("SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS", "7")
    monkeypatch.setenv("SHAPESPACE_ACCESS_LOG", "false")
    monkeypatch.setenv("SHAPESPACE_METRICS_ENABLED", "0")
    monkeypatch.setenv("SHAPESPACE_API_KEYS", "k1, k2")
    s = Settings()
    assert (s.max_concurrent_morphs, s.morph_queue_size, s.queue_timeout_seconds, s.max_work) == (3, 0, 2.5, 1000)
    assert (s.shutdown_timeout_seconds, s.access_log, s.metrics_enabled) == (7, False, False)
    assert [k.get_secret_value() for k in s.api_keys] == ["k1", "k2"]


@pytest.mark.parametrize("name, value", [("MAX_CONCURRENT_MORPHS", "0"), ("MORPH_QUEUE_SIZE", "-1"),
                                         ("QUEUE_TIMEOUT_SECONDS", "0"), ("MAX_WORK", "0"),
                                         ("SHUTDOWN_TIMEOUT_SECONDS", "-1"), ("ACCESS_LOG", "maybe")])
def test_bad_operations_settings_are_refused(monkeypatch, name, value):
    monkeypatch.setenv(f"SHAPESPACE_{name}", value)
    with pytest.raises(ValueError, match=name.lower()):
        Settings()


def test_info_shows_every_setting_with_keys_masked(make_client):
    c = make_client(api_keys=["s3cret-key"], max_concurrent_morphs=4, max_work=123)
    r = c.get("/v1/info", headers={"Authorization": "Bearer s3cret-key"})
    assert r.status_code == 200 and "s3cret-key" not in r.text
    shown = r.json()["settings"]
    assert set(shown) == set(Settings.model_fields)
    assert shown["api_keys"] == ["********"]
    assert shown["max_concurrent_morphs"] == 4 and shown["max_work"] == 123
    for name, default in NEW.items():
        if name not in ("max_concurrent_morphs", "max_work"):
            assert shown[name] == default


def run_with(monkeypatch, **env) -> dict:
    """app.main.run() with uvicorn.run replaced: the keyword arguments it got."""
    import uvicorn

    for key in [k for k in os.environ if k.startswith("SHAPESPACE_")]:
        monkeypatch.delenv(key)
    monkeypatch.delenv("PROMETHEUS_MULTIPROC_DIR", raising=False)
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    seen = {}

    def fake_run(target, **kwargs):
        seen.update(kwargs, target=target, multiproc_dir=os.environ.get("PROMETHEUS_MULTIPROC_DIR"))
        if seen["multiproc_dir"]:
            seen["dir_existed"] = Path(seen["multiproc_dir"]).is_dir()

    monkeypatch.setattr(uvicorn, "run", fake_run)
    app.main.run()
    return seen


def test_run_passes_the_shutdown_timeout_and_json_logging(monkeypatch):
    seen = run_with(monkeypatch, SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS="9", SHAPESPACE_LOG_LEVEL="warning")
    assert seen["target"] == "app.main:app"
    assert seen["timeout_graceful_shutdown"] == 9
    assert seen["access_log"] is False  # ours is on
    assert seen["log_level"] == "warning" and seen["workers"] == 1
    config = seen["log_config"]
    assert config["formatters"]["json"]["()"] == "app.observability.JsonFormatter"
    for name in ("uvicorn", "uvicorn.access", "app"):
        assert config["loggers"][name]["handlers"] == ["stderr"]
    assert seen["multiproc_dir"] is None  # one worker: plain metrics


def test_run_keeps_uvicorns_access_log_when_ours_is_off(monkeypatch):
    assert run_with(monkeypatch, SHAPESPACE_ACCESS_LOG="false")["access_log"] is True


def test_run_with_workers_uses_a_fresh_multiprocess_directory(monkeypatch):
    seen = run_with(monkeypatch, SHAPESPACE_WORKERS="2")
    assert seen["workers"] == 2 and seen["multiproc_dir"] and seen["dir_existed"]
    assert not Path(seen["multiproc_dir"]).exists(), "the directory is removed when the server stops"
    assert run_with(monkeypatch, SHAPESPACE_WORKERS="2", SHAPESPACE_METRICS_ENABLED="false")["multiproc_dir"] is None


def test_json_formatter_writes_one_object_per_line():
    formatter = observability.JsonFormatter()
    try:
        raise ValueError("boom\nsecond line")
    except ValueError:
        import sys

        record = logging.LogRecord("app", logging.ERROR, __file__, 1, "failed: %s", ("x",), sys.exc_info())
    line = formatter.format(record)
    assert "\n" not in line
    import json

    out = json.loads(line)
    assert out["level"] == "error" and out["logger"] == "app" and out["message"] == "failed: x"
    assert "ValueError: boom" in out["exc"] and out["ts"].endswith("Z")
