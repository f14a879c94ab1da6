"""Optional API keys and CORS.

With SHAPESPACE_API_KEYS set, every /v1 route needs ``Authorization: Bearer <key>`` (or
``X-API-Key``), else 401 problem+json with ``WWW-Authenticate: Bearer``; /healthz and /metrics
stay open. The key is compared with every configured key by hmac.compare_digest.
CORS headers appear only when origins are configured.
"""

from __future__ import annotations

import hmac

import pytest

import app.routes.dependencies

SKELETON = {"parents": [-1, 0], "pose0": [[0, 0, 0], [1, 0, 0]], "pose1": [[0, 0, 0], [0, 1, 0]], "frames": 3}
MESH = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
        "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 3}
PROTECTED = [("POST", "/v1/skeletons/morph", SKELETON), ("POST", "/v1/skeletons/encode", {**SKELETON, "frames": None}),
             ("POST", "/v1/meshes/morph", MESH), ("POST", "/v1/meshes/encode", {**MESH, "frames": None}),
             ("GET", "/v1/stats", None), ("GET", "/v1/info", None)]


def call(c, method, path, body, headers=None):
    if body is not None:
        body = {k: v for k, v in body.items() if v is not None}
    return c.request(method, path, json=body, headers=headers or {})


@pytest.fixture
def keyed(make_client):
    return make_client(api_keys=["key-one", "key-two"])


@pytest.mark.parametrize("method, path, body", PROTECTED)
def test_protected_routes_need_a_key(keyed, method, path, body):
    r = call(keyed, method, path, body)
    assert r.status_code == 401
    assert r.headers["content-type"] == "application/problem+json"
    assert r.headers["www-authenticate"].startswith("Bearer")
    assert r.json()["type"] == "urn:shapespace:problem:unauthorized"
    for headers in ({"Authorization": "Bearer key-one"}, {"Authorization": "bearer key-two"},
                    {"X-API-Key": "key-two"}):
        assert call(keyed, method, path, body, headers).status_code == 200, headers


@pytest.mark.parametrize("headers", [{"Authorization": "Bearer key-three"}, {"Authorization": "Bearer key-on"},
                                     {"Authorization": "Bearer key-one2"}, {"Authorization": "Basic a2V5LW9uZQ=="},
                                     {"Authorization": "Bearer "}, {"X-API-Key": ""}, {"X-API-Key": "KEY-ONE"},
                                     {"Authorization": "Bearer k\u00e9y".encode()}])
def test_wrong_keys_are_refused(keyed, headers):
    r = keyed.post("/v1/skeletons/morph", json=SKELETON, headers=headers)
    assert r.status_code == 401 and r.headers["www-authenticate"].startswith("Bearer")


def test_a_wrong_key_is_called_invalid(keyed):
    r = keyed.post("/v1/skeletons/morph", json=SKELETON, headers={"Authorization": "Bearer nope"})
    assert 'error="invalid_token"' in r.headers["www-authenticate"]
    assert "not valid" in r.json()["detail"]
    r = keyed.post("/v1/skeletons/morph", json=SKELETON)
    assert "error=" not in r.headers["www-authenticate"] and "required" in r.json()["detail"]


@pytest.mark.parametrize("path", ["/healthz", "/metrics"])
def test_open_routes_stay_open(keyed, path):
    assert keyed.get(path).status_code == 200


def test_no_keys_no_auth(client):
    for method, path, body in PROTECTED:
        assert call(client, method, path, body).status_code == 200, path


def test_every_key_is_compared_in_constant_time(make_client, monkeypatch):
    calls = []
    original = hmac.compare_digest

    def counting(a, b):
        calls.append((a, b))
        return original(a, b)

    monkeypatch.setattr(app.routes.dependencies.hmac, "compare_digest", counting)
    c = make_client(api_keys=["alpha", "beta", "gamma"])
    assert c.post("/v1/skeletons/morph", json=SKELETON, headers={"Authorization": "Bearer alpha"}).status_code == 200
    assert [b for _, b in calls] == [b"alpha", b"beta", b"gamma"], "a match must not stop the comparisons"
    calls.clear()
    assert c.post("/v1/skeletons/morph", json=SKELETON, headers={"Authorization": "Bearer zeta"}).status_code == 401
    assert len(calls) == 3


def test_an_unauthorised_request_takes_no_morph_slot(make_client):
    c = make_client(api_keys=["k"], max_concurrent_morphs=1, morph_queue_size=0)
    for _ in range(5):
        assert c.post("/v1/meshes/morph", json=MESH).status_code == 401
    assert c.app.state.admission.running == 0
    assert c.post("/v1/meshes/morph", json=MESH, headers={"X-API-Key": "k"}).status_code == 200


def test_openapi_declares_the_key_schemes_on_protected_operations(keyed):
    doc = keyed.get("/openapi.json").json()
    assert doc["components"]["securitySchemes"] == {
        "Bearer": {"type": "http", "scheme": "bearer"},
        "ApiKey": {"type": "apiKey", "in": "header", "name": "X-API-Key"}}
    open_paths = {"/healthz", "/readyz", "/metrics"}  # probes and scrapes: no key (tested below by asking)
    for path, operations in doc["paths"].items():
        for method, operation in operations.items():
            if path in open_paths:
                assert "security" not in operation, path
                assert keyed.request(method.upper(), path).status_code != 401, path
            else:
                assert operation["security"] == [{"Bearer": []}, {"ApiKey": []}], path


# -- CORS -------------------------------------------------------------------------------------


def preflight(c, origin, headers="authorization, content-type"):
    return c.options("/v1/meshes/morph", headers={"Origin": origin, "Access-Control-Request-Method": "POST",
                                                  "Access-Control-Request-Headers": headers})


def test_cors_is_off_without_origins(client):
    r = client.get("/healthz", headers={"Origin": "https://a.example"})
    assert "access-control-allow-origin" not in r.headers
    assert preflight(client, "https://a.example").status_code == 405


def test_cors_with_origins(make_client):
    c = make_client(cors_origins=["https://a.example"], api_keys=["k"])
    r = preflight(c, "https://a.example")
    assert r.status_code == 200
    assert r.headers["access-control-allow-origin"] == "https://a.example"
    assert "authorization" in r.headers["access-control-allow-headers"].lower()
    assert "POST" in r.headers["access-control-allow-methods"]
    assert preflight(c, "https://evil.example").status_code == 400
    r = c.post("/v1/skeletons/morph", json=SKELETON, headers={"Origin": "https://a.example", "Authorization": "Bearer k"})
    assert r.status_code == 200 and r.headers["access-control-allow-origin"] == "https://a.example"
    exposed = r.headers["access-control-expose-headers"].lower()
    assert "x-request-id" in exposed and "retry-after" in exposed
    # a refusal is readable by the page too
    r = c.post("/v1/skeletons/morph", json=SKELETON, headers={"Origin": "https://a.example"})
    assert r.status_code == 401 and r.headers["access-control-allow-origin"] == "https://a.example"
    r = c.get("/healthz", headers={"Origin": "https://evil.example"})
    assert "access-control-allow-origin" not in r.headers


def test_cors_allows_storing_topologies(make_client):
    """A page may PUT faces (the TypeScript client's putTopology): before, its preflight was a 400."""
    c = make_client(cors_origins=["https://a.example"], api_keys=["k"])
    r = c.options("/v1/meshes/topologies", headers={
        "Origin": "https://a.example", "Access-Control-Request-Method": "PUT",
        "Access-Control-Request-Headers": "authorization, content-type"})
    assert r.status_code == 200 and "PUT" in r.headers["access-control-allow-methods"], r.text
    r = c.put("/v1/meshes/topologies", json={"faces": [[0, 1, 2]]},
              headers={"Origin": "https://a.example", "Authorization": "Bearer k"})
    assert r.status_code in (200, 201) and r.headers["access-control-allow-origin"] == "https://a.example"
    assert "location" in r.headers["access-control-expose-headers"].lower()
