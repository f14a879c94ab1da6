"""The shapespace HTTP service: FastAPI routers over the core in `shapespace`.

HTTP only: settings, routes, dependencies, schemas, streaming responses, admission and
observability. `app.main:app` is the ASGI app; `app.translate` turns request bodies into the
core's specs and jobs (`shapespace.jobs`, files read by `shapespace.io`), `app.streaming`
sends their frames, and `app.problems` maps every error to problem+json.
"""
