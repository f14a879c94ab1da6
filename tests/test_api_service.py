"""GET /healthz, /v1/info, /v1/stats, the OpenAPI document and `Settings` from the environment."""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

import shapespace
from app.main import create_app
from app.schemas import FORMATS
from app.settings import Settings


def test_healthz(client):
    r = client.get("/healthz")
    assert r.status_code == 200 and r.json() == {"status": "ok"}


def test_info_reports_methods_formats_limits_and_masks_secrets(make_client):
    c = make_client(api_keys=["very-secret"], max_frames=77)
    assert c.get("/v1/info").status_code == 401
    r = c.get("/v1/info", headers={"Authorization": "Bearer very-secret"})
    assert r.status_code == 200
    info = r.json()
    assert info["version"] == shapespace.__version__
    assert info["methods"] == ["auto", "polygon", "lsq", "averaging", "exponential", "linear"]
    assert info["method_options"]["lsq"] == {
        "iterations": {"default": 0, "minimum": 0, "maximum": 50, "help": shapespace.methods.ITERATIONS.help},
        "first_edges": {"default": 1, "minimum": 1, "maximum": 64, "help": shapespace.methods.FIRST_EDGES.help}}
    assert set(info["method_options"]["averaging"]) == {"candidates", "first_edges"}
    assert info["method_options"]["linear"] == {}
    assert info["formats"] == {"json": "application/json", "ndjson": "application/x-ndjson",
                               "sse": "text/event-stream", "f32": "application/octet-stream",
                               "glb": "model/gltf-binary", "gltf": "model/gltf+json", "obj": "model/obj",
                               "bvh": "text/plain"}
    assert info["limits"] == {"max_body_bytes": 128 << 20, "max_vertices": 250_000, "max_joints": 10_000,
                              "max_frames": 77, "max_output_bytes": 2 << 30, "max_work": 200_000_000,
                              "max_document_bytes": 128 << 20}
    assert info["settings"]["api_keys"] == ["********"] and "very-secret" not in r.text
    assert info["settings"]["max_frames"] == 77 and info["settings"]["cors_origins"] == []
    assert "obj" in info["upload_formats"]["meshes.pose0"] and info["upload_formats"]["skeletons.bvh"] == ["bvh"]


def test_stats_count_frames_and_streams(client):
    before = client.get("/v1/stats").json()
    body = {"parents": [-1, 0], "pose0": [[0, 0, 0], [1, 0, 0]], "pose1": [[0, 0, 0], [0, 1, 0]], "frames": 7}
    streamed = client.post("/v1/skeletons/morph", json=body)
    assert streamed.status_code == 200 and streamed.headers["content-type"] == "application/json"
    doc = streamed.json()  # the counted frames are the ones in the body
    assert [f["index"] for f in doc["frames"]] == list(range(7)) and "error" not in doc
    assert doc["frames"][0]["positions"] == body["pose0"]
    np.testing.assert_allclose(doc["frames"][-1]["positions"], body["pose1"], atol=1e-12)
    document = client.post("/v1/skeletons/morph", json={**body, "format": "glb"})
    assert document.status_code == 200 and document.headers["content-type"] == "model/gltf-binary"
    glb = document.content
    assert glb[:4] == b"glTF" and struct.unpack_from("<I", glb, 8)[0] == len(glb)
    gltf = json.loads(glb[20:20 + struct.unpack_from("<I", glb, 12)[0]])
    times = gltf["accessors"][gltf["animations"][0]["samplers"][0]["input"]]
    assert times["count"] == 8  # one key per decoded frame, and the closing key at frames / fps (the loop)
    after = client.get("/v1/stats").json()
    assert after["frames_decoded"] - before["frames_decoded"] == 14
    assert after["streams_started"] - before["streams_started"] == 1
    assert after["streams_completed"] - before["streams_completed"] == 1
    assert after["documents"] - before["documents"] == 1


def test_openapi_documents_both_body_kinds_and_every_format(client):
    doc = client.get("/openapi.json").json()
    assert set(doc["paths"]) == {"/healthz", "/readyz", "/metrics", "/v1/info", "/v1/stats", "/v1/skeletons/morph",
                                 "/v1/skeletons/encode", "/v1/meshes/morph", "/v1/meshes/encode", "/v1/meshes/topologies",
                                 "/v1/meshes/topologies/{topology}"}
    morph = doc["paths"]["/v1/meshes/morph"]["post"]
    assert set(morph["requestBody"]["content"]) == {"application/json", "multipart/form-data"}
    assert set(morph["responses"]["200"]["content"]) == set(FORMATS.values())
    assert morph["responses"]["422"]["content"] == {
        "application/problem+json": {"schema": {"$ref": "#/components/schemas/Problem"}}}
    schemas = doc["components"]["schemas"]
    assert schemas["MeshMorphRequest"]["properties"]["method"]["enum"] == list(shapespace.methods.METHODS)
    upload = schemas["MeshMorphUpload"]["properties"]
    assert upload["pose0"] == {"type": "string", "format": "binary", "description": upload["pose0"]["description"]}
    assert upload["weld"]["default"] is True
    assert "securitySchemes" not in doc["components"]


def test_settings_from_environment(monkeypatch):
    monkeypatch.setenv("SHAPESPACE_MAX_FRAMES", "12")
    monkeypatch.setenv("SHAPESPACE_CORS_ORIGINS", "https://a.example, https://b.example")
    monkeypatch.setenv("SHAPESPACE_API_KEYS", '["k1", "k2"]')
    monkeypatch.setenv("SHAPESPACE_PORT", "9001")
    settings = Settings()
    assert settings.max_frames == 12 and settings.port == 9001
    assert settings.cors_origins == ["https://a.example", "https://b.example"]
    assert [k.get_secret_value() for k in settings.api_keys] == ["k1", "k2"]
    assert "k1" not in repr(settings)
    app = create_app()
    assert app.state.settings.max_frames == 12


def test_bad_settings_are_refused(monkeypatch):
    monkeypatch.setenv("SHAPESPACE_MAX_FRAMES", "1")
    with pytest.raises(ValueError, match="max_frames"):
        Settings()
