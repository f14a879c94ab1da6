"""The HTTP routes: one router per resource, and the modules they share.

Routers: `health` (/healthz, /readyz, /v1/info, /v1/stats), `skeletons` and `meshes` (under
/v1), `pages` (the viewer and the API docs); `app.main` mounts them. What they share:
`dependencies` (the API key, the admission slot, the morph jobs), `bodies` (reading a JSON or
multipart body within its limits) and `openapi` (request bodies and responses in the OpenAPI
document, and the components `app.main` adds to it).
"""
