"""A .gltf upload with its external files, against the live server.

The external buffers and images of a .gltf come as repeated ``resources`` parts, each named by
the URI the document refers to, or the .gltf and its files come as one zip in ``model``. URIs are
resolved against the uploaded names only (never the server's disk). The Python client (and so
``shapespace --server``) sends a .gltf's relative external files by itself.
"""

from __future__ import annotations

import io
import json
import struct
import sys
import time
import tracemalloc
import zipfile
from pathlib import Path

import httpx
import numpy as np
import pytest

from shapespace.errors import LimitExceededError
from shapespace.io.errors import FileFormatError
from shapespace.io.inputs import MAX_RESOURCES, Upload, unpack_archive
from tests import oracles
from tests.shapes import DATA
from tests.test_cli import same_records, ok, records

ROOT = Path(__file__).resolve().parents[1]

sys.path.insert(0, str(ROOT / "clients" / "python"))  # this checkout's client, even if another is installed
import shapespace_client  # noqa: E402

if not Path(shapespace_client.__file__).resolve().is_relative_to(ROOT):
    for _name in [m for m in sys.modules if m == "shapespace_client" or m.startswith("shapespace_client.")]:
        del sys.modules[_name]
    import shapespace_client  # noqa: E402

CUBE = DATA / "gltf" / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf"
CUBE_BIN = CUBE.with_suffix(".bin")
SPHERE = DATA / "gltf" / "AnimatedMorphSphere" / "glTF" / "AnimatedMorphSphere.gltf"
MESHES = "/v1/meshes/morph"
PNG = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000") + b"shapespace-test-image"


def post(server: str, files: list, **fields: object) -> httpx.Response:
    data = {"frames": "5", "format": "ndjson", **{k: str(v) for k, v in fields.items()}}
    return httpx.post(server + MESHES, files=files, data=data, timeout=120)


def cube_parts() -> list:
    return [("model", (CUBE.name, CUBE.read_bytes())), ("resources", (CUBE_BIN.name, CUBE_BIN.read_bytes()))]


def problem(r: httpx.Response, status: int = 422) -> dict:
    assert r.status_code == status, (r.status_code, r.text[:500])
    return r.json()


def zipped(members: dict[str, bytes], method: int = zipfile.ZIP_DEFLATED) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", method) as archive:
        for name, content in members.items():
            archive.writestr(name, content)
    return out.getvalue()


def declare_size(archive: bytes, size: int) -> bytes:
    """The zip with every member's declared uncompressed size (local header and central
    directory) replaced by `size`: what a zip bomb, or a lying one, says about itself."""
    data = bytearray(archive)
    for signature, offset in ((b"PK\x03\x04", 22), (b"PK\x01\x02", 24)):
        at = data.find(signature)
        while at >= 0:
            data[at + offset:at + offset + 4] = struct.pack("<I", size)
            at = data.find(signature, at + 4)
    return bytes(data)


def test_parts_equal_the_cli_on_disk_and_the_oracle(server):
    local = ok("morph", CUBE, "--target", 1, "--frames", 5)
    r = post(server, cube_parts(), target=1)
    assert r.status_code == 200, r.text[:500]
    header, frames, _ = records(r.content)
    local_header, local_frames, _ = records(local)
    assert header["faces"] == local_header["faces"]
    np.testing.assert_array_equal(frames, local_frames)
    faces, base, moved = oracles.read_gltf(CUBE).morph_target(1)
    assert header["faces"] == faces.tolist()
    np.testing.assert_allclose(frames[0], base, atol=1e-6)
    np.testing.assert_allclose(frames[-1], moved, atol=1e-6)
    assert not np.allclose(frames[0], frames[-1])


def test_zip_of_the_folder_equals_the_parts(server):
    parts = post(server, cube_parts(), target=1)
    archive = zipped({"cube/AnimatedMorphCube.gltf": CUBE.read_bytes(), "cube/AnimatedMorphCube.bin":
                      CUBE_BIN.read_bytes(), "cube/LICENSE.md": b"CC-BY 4.0", "README.txt": b"outside the folder"})
    r = post(server, [("model", ("cube.zip", archive))], target=1)
    assert r.status_code == 200 and parts.status_code == 200, r.text[:500]
    assert records(r.content)[0]["faces"] == records(parts.content)[0]["faces"]
    np.testing.assert_array_equal(records(r.content)[1], records(parts.content)[1])
    stored = zipped({"AnimatedMorphCube.gltf": CUBE.read_bytes(), "AnimatedMorphCube.bin": CUBE_BIN.read_bytes()},
                    zipfile.ZIP_STORED)
    flat = post(server, [("model", ("cube.zip", stored))], target=1)
    np.testing.assert_array_equal(records(flat.content)[1], records(parts.content)[1])


def test_zip_refusals(server):
    both = post(server, [("model", ("cube.zip", zipped({"a.gltf": CUBE.read_bytes()}))),
                         ("resources", (CUBE_BIN.name, CUBE_BIN.read_bytes()))])
    assert problem(both)["errors"][0]["field"] == "resources"
    two = post(server, [("model", ("two.zip", zipped({"a.gltf": CUBE.read_bytes(), "b.glb": b"glTF"})))])
    assert "exactly one .gltf or .glb" in problem(two)["detail"]
    escaping = post(server, [("model", ("evil.zip", zipped({"../AnimatedMorphCube.gltf": CUBE.read_bytes()})))])
    assert "'..'" in problem(escaping)["detail"] and problem(escaping)["errors"][0]["field"] == "model"
    missing = post(server, [("model", ("cube.zip", zipped({"AnimatedMorphCube.gltf": CUBE.read_bytes()})))])
    assert "'AnimatedMorphCube.bin', which was not uploaded" in problem(missing)["detail"]
    garbage = post(server, [("model", ("cube.zip", b"PK\x03\x04 not really a zip"))])
    assert "not a readable zip" in problem(garbage)["detail"]


def test_missing_resource_is_422_naming_it(server):
    body = problem(post(server, [("model", (CUBE.name, CUBE.read_bytes()))]))
    assert body["errors"][0]["field"] == "model"
    assert "'AnimatedMorphCube.bin', which was not uploaded" in body["detail"]
    assert "resources=@AnimatedMorphCube.bin" in body["detail"]
    wrong = problem(post(server, [("model", (CUBE.name, CUBE.read_bytes())), ("resources", ("other.bin", b"x" * 64))]))
    assert "'AnimatedMorphCube.bin', which was not uploaded (resources given: other.bin)" in wrong["detail"]


@pytest.mark.parametrize("uri", ["../AnimatedMorphCube.bin", "a/../../AnimatedMorphCube.bin", "/etc/passwd",
                                 "C:/AnimatedMorphCube.bin", "file:///etc/passwd"])
def test_escaping_uris_are_refused(server, uri):
    document = json.loads(CUBE.read_bytes())
    document["buffers"][0]["uri"] = uri
    parts = [("model", (CUBE.name, json.dumps(document).encode())),
             ("resources", (CUBE_BIN.name, CUBE_BIN.read_bytes()))]
    body = problem(post(server, parts))
    assert body["errors"][0]["field"] == "model"
    assert any(words in body["detail"] for words in ("contains '..'", "is absolute", "remote resource")), body


def test_resource_part_names_are_checked(server):
    for name in ("../AnimatedMorphCube.bin", "/tmp/AnimatedMorphCube.bin"):
        body = problem(post(server, [cube_parts()[0], ("resources", (name, CUBE_BIN.read_bytes()))]))
        assert body["errors"][0]["field"] == "resources", body
    twice = problem(post(server, cube_parts() + cube_parts()[1:]))
    assert "is given twice" in twice["detail"] and twice["errors"][0]["field"] == "resources"
    text = problem(httpx.post(server + MESHES, files=[cube_parts()[0]], data={"resources": "AnimatedMorphCube.bin"}))
    assert "must be file uploads" in text["detail"]
    # model is still a field given once
    assert "given twice" in problem(post(server, cube_parts()[:1] * 2))["detail"]


def test_too_many_parts(server):
    extra = [("resources", (f"r{i}.bin", b"x")) for i in range(MAX_RESOURCES + 1)]
    body = problem(post(server, cube_parts() + extra))
    assert body["errors"][0]["field"] == "resources" and f"more than {MAX_RESOURCES}" in body["detail"]
    within = [("resources", (f"r{i}.bin", b"x")) for i in range(MAX_RESOURCES - 1)]
    assert post(server, cube_parts() + within, target=1).status_code == 200


def test_nested_uris_and_images_come_from_the_parts(server):
    document = json.loads(CUBE.read_bytes())
    document["buffers"][0]["uri"] = "data/Animated%20Cube.bin"
    document["images"] = [{"uri": "textures/tex.png"}]
    gltf = ("cube.gltf", json.dumps(document).encode())
    named = [("model", gltf), ("resources", ("data/Animated Cube.bin", CUBE_BIN.read_bytes())),
             ("resources", ("textures/tex.png", PNG))]
    r = post(server, named, target=1, format="glb")
    assert r.status_code == 200 and r.content[:4] == b"glTF", r.text[:500]
    assert PNG in r.content  # the image is embedded in the output document
    # base names (what browsers and curl send) are found when they are unambiguous
    based = [("model", gltf), ("resources", ("Animated Cube.bin", CUBE_BIN.read_bytes())),
             ("resources", ("tex.png", PNG))]
    assert post(server, based, target=1, format="glb").content == r.content
    no_image = problem(post(server, named[:2], target=1, format="glb"))
    assert "'textures/tex.png', which was not uploaded" in no_image["detail"]


def test_zip_bomb_is_refused_quickly_with_bounded_memory(server):
    bomb = declare_size(zipped({"m.gltf": CUBE.read_bytes(), "huge.bin": b"\0" * 1024}), 0xFFFFFFF0)
    assert len(bomb) < 4096
    start = time.monotonic()
    body = problem(post(server, [("model", ("bomb.zip", bomb))]))
    assert time.monotonic() - start < 5
    assert body["type"].endswith("limit-exceeded") and "uncompressed" in body["detail"], body

    # A zip that declares little but inflates to 64 MiB: only the declared bytes are read.
    liar = declare_size(zipped({"m.gltf": b"\0" * (64 << 20)}), 1000)
    assert len(liar) < 256 << 10
    body = problem(post(server, [("model", ("liar.zip", liar))]))
    assert "cannot inflate" in body["detail"], body
    upload = Upload("model", "liar.zip", liar)
    tracemalloc.start()
    try:
        with pytest.raises(FileFormatError, match="cannot inflate"):
            unpack_archive(upload, 128 << 20)
        with pytest.raises(LimitExceededError, match="uncompressed"):
            unpack_archive(Upload("model", "bomb.zip", bomb), 128 << 20)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 8 << 20, peak
    # honest sizes over the budget are counted while inflating too
    honest = zipped({"m.gltf": b"\0" * (4 << 20)})
    with pytest.raises(LimitExceededError):
        unpack_archive(Upload("model", "big.zip", honest), 1 << 20)
    many = zipped({f"f{i}": b"" for i in range(MAX_RESOURCES + 2)})
    with pytest.raises(LimitExceededError, match="entries"):
        unpack_archive(Upload("model", "many.zip", many), 1 << 20)


def test_client_sends_the_resources_itself(server):
    local = records(ok("morph", SPHERE, "--target", 0, "--frames", 4))
    with shapespace_client.Client(server) as client:
        with client.morph_mesh_files(SPHERE, target=0, frames=4, format="ndjson") as stream:
            got = np.array([frame.positions for frame in stream])
        assert stream.header["faces"] == local[0]["faces"]
        np.testing.assert_array_equal(got, local[1])
        # the same file as bytes in memory has no folder: the service names the missing .bin
        with pytest.raises(shapespace_client.APIError, match="AnimatedMorphSphere.bin"):
            with client.morph_mesh_files(("AnimatedMorphSphere.gltf", SPHERE.read_bytes()), target=0,
                                         frames=4) as stream:
                list(stream)
    remote = ok("morph", SPHERE, "--target", 0, "--frames", 4, "--server", server)
    assert same_records(remote, ok("morph", SPHERE, "--target", 0, "--frames", 4))


def test_openapi_names_the_resources_part(server):
    schemas = httpx.get(server + "/openapi.json").json()["components"]["schemas"]
    for name in ("MeshMorphUpload", "SkeletonMorphUpload"):
        part = schemas[name]["properties"]["resources"]
        assert part["format"] == "binary" and "repeat the part" in part["description"]
