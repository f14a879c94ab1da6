"""The shapespace HTTP service: FastAPI routers over the numpy core in `shapespace`.

`app.main:app` is the ASGI app; `shapespace.io` reads uploads, `shapespace.io.gltf_writer` writes glTF,
`app.morphing` turns requests into core morphs and `app.streaming` writes their frames.
"""
