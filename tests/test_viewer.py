"""The viewer page (GET /), and /docs and /redoc, served from the package's own files.

Fast tests check the shipped build against its sources (the hashes the build recorded) and the
pages' HTML. The slow ones rebuild the assets and compare bytes (needs `npm ci --prefix
viewer`), and drive Debian's chromium with playwright against the live server: no request
leaves the origin, a mesh morph renders and the slider changes the picture, the frame on screen
is the JSON frame at that t (over NDJSON and f32), a BVH morph draws its bones, a bad file shows
the problem's detail next to its field. Screenshots of the main states go to tests/artifacts/.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import urlsplit

import httpx
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
STATIC = ROOT / "app" / "static"
VIEWER = ROOT / "viewer"
DATA = ROOT.parent / "shared" / "data"
HAND0 = DATA / "meshes" / "hand" / "0.off"
HAND10 = DATA / "meshes" / "hand" / "10.off"
BVH = DATA / "bvh" / "01_01.bvh"
ARTIFACTS = ROOT / "tests" / "artifacts"
CHROMIUM = os.environ.get("SHAPESPACE_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
FRAMES = 30


def manifest() -> dict:
    return json.loads((STATIC / "manifest.json").read_text())


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# -- the shipped build ------------------------------------------------------------------------


def test_the_shipped_assets_are_the_build_of_the_current_sources():
    m = manifest()
    stale = [p for p, digest in m["sources"].items() if not (ROOT / p).is_file() or sha256(ROOT / p) != digest]
    assert not stale, f"sources changed since the last build (run `npm run build --prefix viewer`): {stale}"
    for required in ("viewer/src/main.ts", "viewer/src/scene.ts", "viewer/src/index.html", "viewer/package-lock.json",
                     "clients/typescript/src/stream.ts", "clients/typescript/src/parsers.ts"):
        assert required in m["sources"], required
    unlisted = sorted(str(p.relative_to(ROOT)) for p in (VIEWER / "src").rglob("*") if p.is_file()
                      and str(p.relative_to(ROOT)) not in m["sources"])
    assert not unlisted, f"files in viewer/src the build did not read: {unlisted}"
    shipped = {str(p.relative_to(STATIC)) for p in STATIC.rglob("*") if p.is_file()}
    assert shipped == set(m["outputs"]) | {"manifest.json"}
    for path, out in m["outputs"].items():
        assert sha256(STATIC / path) == out["sha256"], f"app/static/{path} was edited after the build"
    assert m["packages"]["three"] == json.loads((VIEWER / "package.json").read_text())["devDependencies"]["three"]


def test_the_built_bundle_is_minified_and_small():
    sizes = {p: out["bytes"] for p, out in manifest()["outputs"].items()}
    assert sizes["viewer/viewer.js"] < 800_000
    js = (STATIC / "viewer" / "viewer.js").read_text()
    assert max(len(line) for line in js.splitlines()) > 10_000  # one long minified line, not a dev build
    assert not any(p.endswith(".map") for p in sizes)


def test_pages_come_from_the_package_and_name_no_other_origin(client):
    page = client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "default-src 'self'" in page.headers["content-security-policy"]
    html = page.text
    for hook in ('type="file" id="pose0" name="pose0"', 'type="file" id="pose1" name="pose1"',
                 'type="submit" id="morph" name="morph"', 'type="range" id="t" name="t"'):
        assert hook in html
    for path in ("/docs", "/redoc"):
        doc = client.get(path)
        assert doc.status_code == 200
        assert not re.search(r"""(src|href)=["']https?://""", doc.text), f"{path} loads from another origin"
        html += doc.text
    assets = set(re.findall(r"""(?:src|href)=["'](/static/[^"']+)""", html))
    assert {"/static/viewer/viewer.js", "/static/viewer/viewer.css", "/static/docs/swagger-ui-bundle.js",
            "/static/docs/swagger-ui.css", "/static/docs/redoc.standalone.js"} <= assets
    for asset in assets:
        response = client.get(asset)
        assert response.status_code == 200, asset
        assert response.content == (STATIC / asset.removeprefix("/static/")).read_bytes()
    assert client.get("/static/docs/../../main.py").status_code == 404
    assert client.get("/static/viewer/nothing.js").status_code == 404
    assert client.get("/docs/oauth2-redirect").status_code == 200
    assert not {"/", "/docs", "/redoc"} & set(client.get("/openapi.json").json()["paths"])


@pytest.mark.slow
def test_a_fresh_build_is_byte_identical_to_the_shipped_one():
    node = shutil.which("node")
    assert node is not None, "Node.js is not on the PATH"
    assert (VIEWER / "node_modules" / "esbuild").is_dir(), "run `npm ci --prefix viewer` first"
    proc = subprocess.run([node, "build.mjs", "--check"], cwd=VIEWER, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr + proc.stdout


# -- in a real browser ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    assert Path(CHROMIUM).exists(), f"{CHROMIUM} is missing: apt-get install -y chromium"
    ARTIFACTS.mkdir(exist_ok=True)
    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


class Page:
    """One tab on the viewer, recording every request and every uncaught page error."""

    def __init__(self, browser, base: str, width: int = 1280, height: int = 720):
        self.base = base
        self.context = browser.new_context(viewport={"width": width, "height": height}, accept_downloads=True)
        self.page = self.context.new_page()
        self.requests: list = []
        self.errors: list[str] = []
        self.page.on("request", self.requests.append)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        # (not "requestfailed": chromium reports a fetch body read to its end by a script as
        # net::ERR_ABORTED, a plain fetch as well as the page's streams)

    def open(self, path: str = "/") -> Page:
        self.page.goto(self.base + path)
        if path == "/":
            self.page.wait_for_function("() => window.shapespace && window.shapespace.state().ready", timeout=20_000)
        return self

    def state(self) -> dict:
        return self.page.evaluate("() => window.shapespace.state()")

    def frame(self) -> dict:
        return self.page.evaluate("() => window.shapespace.frame()")

    def morph(self, *, done: str = "complete") -> dict:
        """Press Morph and wait for this new run's frames (`done` names what must be true)."""
        before = self.state()["runs"]
        self.page.click("button[name=morph]")
        self.page.wait_for_function(f"() => window.shapespace.state().runs > {before} "
                                    f"&& window.shapespace.state().{done}", timeout=60_000)
        return self.state()

    def upload_hand(self) -> None:
        self.page.set_input_files("input[name=pose0]", str(HAND0))
        self.page.set_input_files("input[name=pose1]", str(HAND10))

    def move_slider(self, steps: int) -> None:
        self.page.focus("input[name=t]")
        self.page.keyboard.press("Home")
        for _ in range(steps):
            self.page.keyboard.press("ArrowRight")
        self.page.wait_for_function(f"() => window.shapespace.frame() && window.shapespace.frame().index === {steps}")

    def picture(self) -> np.ndarray:
        """The WebGL canvas as drawn, scaled to 160 x 90 RGB (read back through a 2D canvas)."""
        self.page.wait_for_timeout(150)  # the view draws on the next animation frame
        pixels = self.page.evaluate("""() => {
            const source = document.getElementById("canvas");
            const small = document.createElement("canvas");
            small.width = 160; small.height = 90;
            const g = small.getContext("2d");
            g.drawImage(source, 0, 0, 160, 90);
            return Array.from(g.getImageData(0, 0, 160, 90).data);
        }""")
        return np.array(pixels, dtype=np.float64).reshape(90, 160, 4)[:, :, :3]

    def shot(self, name: str) -> None:
        self.page.screenshot(path=str(ARTIFACTS / f"{name}.png"))

    def foreign_requests(self) -> list[str]:
        origin = urlsplit(self.base)[:2]
        return [r.url for r in self.requests if urlsplit(r.url)[:2] != origin and not r.url.startswith(("data:", "blob:"))]

    def shown_errors(self) -> list[str]:
        return [t for t in self.page.locator(".error").all_inner_texts() if t.strip()]

    def close(self) -> None:
        self.context.close()


@pytest.fixture
def tab(browser, server):
    made: list[Page] = []

    def make(**size) -> Page:
        made.append(Page(browser, server, **size))
        return made[-1]

    yield make
    for page in made:
        page.close()


def covered(picture: np.ndarray) -> float:
    """Share of pixels that differ from the background (the top-left corner's colour)."""
    background = picture[2, 2]
    return float(np.mean(np.abs(picture - background).sum(axis=2) > 30))


def json_morph(server: str, path: str, files: dict, data: dict) -> dict:
    response = httpx.post(server + path, files=files, data={**data, "format": "json"}, timeout=120)
    assert response.status_code == 200, response.text
    return response.json()


@pytest.mark.slow
def test_the_page_and_the_docs_load_with_no_request_leaving_the_origin(tab, server):
    page = tab().open("/")
    assert page.page.title() == "shapespace viewer"
    page.shot("empty")
    page.page.goto(server + "/docs")
    page.page.wait_for_selector(".swagger-ui .opblock", timeout=30_000)
    assert page.page.locator(".swagger-ui .opblock").count() >= 5
    page.shot("docs")
    page.page.goto(server + "/redoc")
    page.page.wait_for_selector("[role=menuitem], .menu-content li", timeout=30_000)
    assert "/v1/meshes/morph" in page.page.content()
    page.shot("redoc")
    assert page.requests, "no requests were recorded"
    assert page.foreign_requests() == []
    assert page.errors == []


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["ndjson", "f32"])
def test_a_mesh_morph_renders_and_the_frame_on_screen_is_the_json_frame(tab, server, fmt):
    page = tab().open()
    blank = page.picture()
    page.upload_hand()
    page.page.select_option("select[name=format]", fmt)
    state = page.morph(done="complete && window.shapespace.state().linearComplete")
    assert state["kind"] == "mesh" and state["method"] == "lsq" and state["received"] == FRAMES
    first = page.picture()
    assert covered(blank) < 0.01 and covered(first) > 0.03, "the canvas stays blank after the morph"
    page.shot(f"mesh-{fmt}-t0")

    page.move_slider(14)
    moved = page.picture()
    assert np.abs(moved - first).mean() > 0.5, "moving the slider did not change the picture"
    page.shot(f"mesh-{fmt}-t14")
    shown = page.frame()
    assert shown["index"] == 14 and shown["kind"] == "mesh"

    with HAND0.open("rb") as a, HAND10.open("rb") as b:
        doc = json_morph(server, "/v1/meshes/morph", {"pose0": ("0.off", a), "pose1": ("10.off", b)},
                         {"frames": str(FRAMES)})
    expected = np.array(doc["frames"][14]["positions"])
    assert shown["t"] == pytest.approx(doc["frames"][14]["t"])
    got = np.array(shown["positions"]).reshape(-1, 3)
    assert got.shape == expected.shape
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-5 * np.abs(expected).max())
    other = np.array(doc["frames"][15]["positions"])
    assert np.abs(got - other).max() > 1e-3  # a neighbouring frame would not pass
    q = state_q = page.state()["q"]
    assert state_q["shape"] < state_q["linear"] / 10, q  # shape space keeps the edge lengths, linear does not
    assert page.foreign_requests() == [] and page.errors == [] and page.shown_errors() == []


@pytest.mark.slow
def test_overlay_side_by_side_and_wireframe_change_the_picture(tab):
    page = tab().open()
    page.upload_hand()
    page.morph(done="complete && window.shapespace.state().linearComplete")
    page.move_slider(20)
    overlay = page.picture()
    page.shot("mesh-overlay")
    page.page.select_option("select[name=compare]", "side")
    side = page.picture()
    page.shot("mesh-side-by-side")
    assert np.abs(side - overlay).mean() > 0.5
    page.page.check("input[name=wireframe]")
    wire = page.picture()
    page.shot("mesh-side-by-side-wireframe")
    assert np.abs(wire - side).mean() > 0.5
    assert covered(wire) > 0.01


@pytest.mark.slow
def test_a_bvh_morph_draws_bones(tab, server):
    page = tab().open()
    page.page.check("input[name=mode][value=bvh]")
    page.page.set_input_files("input[name=bvh]", str(BVH))
    page.page.wait_for_function("() => document.getElementById('bvh-frames').textContent !== ''")
    page.page.fill("input[name=frame0]", "0")
    page.page.fill("input[name=frame1]", "600")
    state = page.morph()
    assert state["kind"] == "skeleton"
    page.move_slider(10)
    shown = page.frame()
    with BVH.open("rb") as f:
        doc = json_morph(server, "/v1/skeletons/morph", {"bvh": ("01_01.bvh", f)},
                         {"frames": str(FRAMES), "frame0": "0", "frame1": "600"})
    parents = doc["header"]["parents"]
    positions = np.array(doc["frames"][10]["positions"])
    np.testing.assert_allclose(np.array(shown["positions"]).reshape(-1, 3), positions, atol=1e-4)
    bones = sum(1 for c, p in enumerate(parents) if p >= 0 and np.linalg.norm(positions[c] - positions[p]) > 1e-9)
    assert bones > 20 and page.state()["bones"] == bones
    assert covered(page.picture()) > 0.01
    page.shot("bvh-bones")
    assert page.foreign_requests() == [] and page.errors == [] and page.shown_errors() == []


@pytest.mark.slow
def test_a_bad_file_shows_the_problems_detail_next_to_its_field(tab, server, tmp_path):
    bad = tmp_path / "broken.off"
    bad.write_bytes(b"OFF\nthis is not a mesh\n")
    with bad.open("rb") as a, HAND10.open("rb") as b:
        problem = httpx.post(server + "/v1/meshes/morph", files={"pose0": ("broken.off", a), "pose1": ("10.off", b)},
                             data={"frames": str(FRAMES), "format": "ndjson"}, timeout=60).json()
    assert problem["errors"][0]["field"] == "pose0"
    page = tab().open()
    page.page.set_input_files("input[name=pose0]", str(bad))
    page.page.set_input_files("input[name=pose1]", str(HAND10))
    page.page.click("button[name=morph]")
    slot = page.page.locator("#error-pose0")
    slot.wait_for(state="visible")
    assert slot.inner_text() == problem["detail"]
    assert page.page.get_attribute("input[name=pose0]", "aria-invalid") == "true"
    assert page.page.locator("#error-pose1").inner_text() == ""
    page.shot("bad-file")

    # an option out of range: the detail goes next to that option's input
    page.upload_hand()
    page.page.select_option("select[name=method]", "averaging")
    page.page.fill("input[name=candidates]", "100")
    page.page.click("button[name=morph]")
    option = page.page.locator("#error-option-candidates")
    option.wait_for(state="visible")
    assert "candidates" in option.inner_text() and "64" in option.inner_text()
    assert page.page.locator("#error-pose0").inner_text() == ""
    assert page.errors == []


@pytest.mark.slow
def test_the_api_key_is_kept_in_session_storage_and_sent(tab):
    page = tab().open()
    page.page.fill("input[name=api_key]", "s3cret-key")
    page.page.press("input[name=api_key]", "Tab")
    page.page.wait_for_function("() => sessionStorage.getItem('shapespace.apiKey') === 's3cret-key'")
    page.upload_hand()
    page.morph()
    morphs = [r for r in page.requests if r.url.endswith("/v1/meshes/morph")]
    assert morphs and all(r.headers.get("x-api-key") == "s3cret-key" for r in morphs)
    page.page.reload()
    page.page.wait_for_function("() => window.shapespace.state().ready")
    assert page.page.input_value("input[name=api_key]") == "s3cret-key"


@pytest.mark.slow
def test_keyboard_only_morph_and_glb_download_on_a_phone_sized_screen(tab):
    page = tab(width=390, height=844).open()
    page.upload_hand()
    assert page.page.evaluate("() => document.documentElement.scrollWidth") <= 390
    page.page.focus("input[name=frames]")
    page.page.fill("input[name=frames]", "12")
    page.page.keyboard.press("Enter")  # submits the form
    page.page.wait_for_function("() => window.shapespace.state().runs === 1 && window.shapespace.state().complete",
                                timeout=60_000)
    assert page.state()["frames"] == 12
    page.page.focus("button[name=play]")
    page.page.keyboard.press("Enter")
    page.page.wait_for_function("() => window.shapespace.frame().index > 0", timeout=10_000)
    page.page.keyboard.press("Enter")
    assert page.state()["playing"] is False
    page.page.evaluate("() => window.scrollTo(0, 0)")
    page.shot("phone")
    with page.page.expect_download() as download:
        page.page.focus("button[name=download]")
        page.page.keyboard.press("Enter")
    data = Path(download.value.path()).read_bytes()
    assert data[:4] == b"glTF" and download.value.suggested_filename == "0-morph.glb"
    assert page.foreign_requests() == [] and page.errors == [] and page.shown_errors() == []


@pytest.mark.slow
def test_dropping_two_mesh_files_on_the_view_fills_the_poses_and_a_skinned_gltf_morphs(tab):
    page = tab().open()
    page.page.check("input[name=mode][value=bvh]")
    files = [{"name": p.name, "text": p.read_text()} for p in (HAND10, HAND0)]  # dropped out of order
    page.page.evaluate("""(files) => {
        const transfer = new DataTransfer();
        for (const f of files) transfer.items.add(new File([f.text], f.name));
        const view = document.getElementById("viewport");
        view.dispatchEvent(new DragEvent("dragover", { dataTransfer: transfer, bubbles: true, cancelable: true }));
        view.dispatchEvent(new DragEvent("drop", { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }""", files)
    assert page.page.is_checked("input[name=mode][value=mesh-files]")
    names = page.page.evaluate("() => ['pose0', 'pose1'].map((id) => document.getElementById(id).files[0].name)")
    assert names == ["0.off", "10.off"]
    assert page.morph()["kind"] == "mesh"

    page.page.check("input[name=mode][value=skeleton-model]")
    page.page.set_input_files("#skeleton-model", str(DATA / "gltf" / "CesiumMan.glb"))
    page.page.fill("input[name=time1]", "1")
    state = page.morph()
    assert state["kind"] == "skeleton" and state["bones"] > 10
    assert covered(page.picture()) > 0.005
    page.shot("skinned-gltf")
    assert page.foreign_requests() == [] and page.errors == [] and page.shown_errors() == []


@pytest.fixture(scope="module")
def keyed_server():
    """A second uvicorn with an API key configured (the session server has none)."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
    env["SHAPESPACE_API_KEYS"] = "viewer-key"
    proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1", "--port",
                             str(port), "--log-level", "warning"], cwd=ROOT, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            assert proc.poll() is None, "the keyed uvicorn exited"
            try:
                if httpx.get(base + "/healthz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline, "the keyed uvicorn did not start"
            time.sleep(0.1)
        yield base
    finally:
        proc.terminate()
        proc.wait(timeout=10)


@pytest.mark.slow
def test_with_api_keys_the_page_asks_for_the_key_next_to_its_field_then_works(browser, keyed_server):
    page = Page(browser, keyed_server)
    try:
        page.page.goto(keyed_server + "/")
        slot = page.page.locator("#error-api_key")
        slot.wait_for(state="visible")
        assert "API key is required" in slot.inner_text()
        assert page.page.is_disabled("button[name=morph]")
        page.page.fill("input[name=api_key]", "wrong")
        page.page.press("input[name=api_key]", "Tab")
        page.page.wait_for_function("() => document.getElementById('error-api_key').textContent.includes('not valid')")
        page.page.fill("input[name=api_key]", "viewer-key")
        page.page.press("input[name=api_key]", "Tab")
        page.page.wait_for_function("() => window.shapespace.state().ready")
        assert slot.inner_text() == ""
        assert page.page.locator("select[name=method] option").count() >= 2  # read from /v1/info
        page.upload_hand()
        assert page.morph()["received"] == FRAMES
        assert page.foreign_requests() == [] and page.errors == [] and page.shown_errors() == []
    finally:
        page.close()


@pytest.mark.slow
def test_self_intersections_mark_the_frames_and_the_faces_the_service_reports(tab, server):
    """With the box ticked, each frame's tick under the slider is red exactly where the service's
    NDJSON says the frame has face pairs neither pose has, and on such a frame the red faces are
    the faces of those pairs."""
    page = tab().open()
    page.upload_hand()
    page.page.fill("input[name=frames]", "5")
    page.page.check("input[name=intersections]")
    state = page.morph()
    with HAND0.open("rb") as a, HAND10.open("rb") as b:
        answer = httpx.post(server + "/v1/meshes/morph", files={"pose0": ("0.off", a), "pose1": ("10.off", b)},
                            data={"frames": "5", "intersections": "true", "format": "ndjson"}, timeout=120)
    records = [json.loads(line) for line in answer.content.splitlines()][1:-1]
    expected = [r["new_intersections"] for r in records]
    assert state["newIntersections"] == expected and max(expected) > 0, (state, expected)
    ticks = page.page.eval_on_selector_all("#contact-marks span", "spans => spans.map(s => s.className)")
    assert [c == "new" for c in ticks] == [k > 0 for k in expected]
    for index, record in enumerate(records):
        page.move_slider(index)
        assert page.state()["markedFaces"] == len({f for pair in record["new_pairs"] for f in pair}), index
        assert f"{record['new_intersections']} new intersecting face pairs" in page.page.inner_text("#t-readout")
    page.move_slider(expected.index(max(expected)))
    page.shot("mesh-intersections")
    assert page.errors == [] and page.shown_errors() == []
