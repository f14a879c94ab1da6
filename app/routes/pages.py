"""Pages for people: the viewer at GET /, Swagger UI at /docs and ReDoc at /redoc, all from
files shipped in the package (app/static, built by `npm run build --prefix viewer`), so that
they work with no network beyond this service and no Node.js on the machine; and the reference
they link to, docs/api.md, at /api.md when the service runs from a source tree.

Only the files the build's manifest lists are served (no path from the URL reaches the disk).
The viewer page carries a Content-Security-Policy that keeps every request on this origin.
"""

from __future__ import annotations

import json
import mimetypes
from functools import cache
from pathlib import Path

from fastapi import APIRouter, Request
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html, get_swagger_ui_oauth2_redirect_html
from fastapi.responses import FileResponse, HTMLResponse, Response

from app.problems import Problem

STATIC = Path(__file__).resolve().parents[1] / "static"
REFERENCE = Path(__file__).resolve().parents[2] / "docs" / "api.md"
VIEWER_CSP = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; "
              "connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'; frame-ancestors 'self'")
# Swagger UI and ReDoc start from an inline script and style with inline styles; ReDoc's sidebar
# would also fetch its logo from cdn.redoc.ly: the policy keeps that request from being sent.
DOCS_CSP = ("default-src 'self'; script-src 'self' 'unsafe-inline' blob:; worker-src 'self' blob:; "
            "style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self'; font-src 'self' data:; "
            "object-src 'none'; base-uri 'none'; frame-ancestors 'self'")
MEDIA_TYPES = {".js": "text/javascript; charset=utf-8", ".css": "text/css; charset=utf-8",
               ".html": "text/html; charset=utf-8", ".json": "application/json", ".txt": "text/plain; charset=utf-8"}

router = APIRouter(include_in_schema=False)


@cache
def shipped() -> frozenset[str]:
    """The files under app/static that the build wrote (its manifest's outputs)."""
    try:
        manifest = json.loads((STATIC / "manifest.json").read_text())
    except (OSError, ValueError):
        return frozenset()
    return frozenset(manifest.get("outputs", {}))


def _not_found(path: str) -> Problem:
    return Problem(404, "Not Found", f"{path} is not a file of this service", slug="not-found")


@router.get("/")
async def viewer() -> Response:
    if "viewer/index.html" not in shipped():
        raise _not_found("/")
    return FileResponse(STATIC / "viewer" / "index.html", media_type=MEDIA_TYPES[".html"],
                        headers={"Content-Security-Policy": VIEWER_CSP, "Cache-Control": "no-cache"})


@router.get("/static/{path:path}")
async def static(path: str) -> Response:
    if path not in shipped():
        raise _not_found(f"/static/{path}")
    suffix = Path(path).suffix
    media = MEDIA_TYPES.get(suffix) or mimetypes.guess_type(path)[0] or "application/octet-stream"
    return FileResponse(STATIC / path, media_type=media, headers={"Cache-Control": "no-cache"})


@router.get("/docs")
async def swagger_ui(request: Request) -> HTMLResponse:
    app = request.app
    return _docs(get_swagger_ui_html(openapi_url=app.openapi_url, title=f"{app.title} - Swagger UI",
                               swagger_js_url="/static/docs/swagger-ui-bundle.js",
                               swagger_css_url="/static/docs/swagger-ui.css",
                               swagger_favicon_url="/static/docs/favicon-32x32.png",
                               oauth2_redirect_url="/docs/oauth2-redirect"))


@router.get("/docs/oauth2-redirect")
async def swagger_ui_redirect() -> HTMLResponse:
    return _docs(get_swagger_ui_oauth2_redirect_html())


@router.get("/api.md")
async def reference() -> Response:
    """docs/api.md, the reference /docs and /redoc link to, when the service runs from a source tree
    (an install from it with -e, the README's); elsewhere a 404 saying where it is."""
    if not REFERENCE.is_file():
        raise Problem(404, "Not Found", "this install has no docs/api.md: read it in the shapespace source tree, "
                      "docs/api.md", slug="not-found")
    return FileResponse(REFERENCE, media_type="text/markdown; charset=utf-8", headers={"Cache-Control": "no-cache"})


@router.get("/redoc")
async def redoc(request: Request) -> HTMLResponse:
    app = request.app
    return _docs(get_redoc_html(openapi_url=app.openapi_url, title=f"{app.title} - ReDoc",
                                redoc_js_url="/static/docs/redoc.standalone.js",
                                redoc_favicon_url="/static/docs/favicon-32x32.png", with_google_fonts=False))


def _docs(page: HTMLResponse) -> HTMLResponse:
    page.headers["Content-Security-Policy"] = DOCS_CSP
    return page
