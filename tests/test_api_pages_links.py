"""/docs and /redoc point to the reference, and openapi.json lists every route a deployment probes.

The OpenAPI description links docs/api.md (served at /api.md from the source tree), the viewer and
the two pages; /readyz (its 200 and its 503 problem) and /metrics are in openapi.json.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_description_links_the_reference_and_it_is_served(client):
    description = client.get("/openapi.json").json()["info"]["description"]
    links = dict((target, text) for text, target in re.findall(r"\[([^\]]+)\]\(([^)]+)\)", description))
    assert links["/api.md"] == "docs/api.md" and {"/", "/docs", "/redoc", "/openapi.json"} <= set(links)
    for target in links:
        assert client.get(target).status_code == 200, target
    r = client.get("/api.md")
    assert r.headers["content-type"].startswith("text/markdown") and r.text == (ROOT / "docs" / "api.md").read_text()
    assert "See docs/api.md." not in description


def test_readyz_and_metrics_are_in_the_openapi_document(client):
    paths = client.get("/openapi.json").json()["paths"]
    ready = paths["/readyz"]["get"]["responses"]
    assert set(ready) == {"200", "503"} and "application/problem+json" in ready["503"]["content"]
    assert "Retry-After" in ready["503"]["headers"]
    assert "text/plain" in paths["/metrics"]["get"]["responses"]["200"]["content"]


def test_openapi_lists_metrics_only_when_they_are_on(make_client):
    assert "/metrics" not in make_client(metrics_enabled=False).get("/openapi.json").json()["paths"]
