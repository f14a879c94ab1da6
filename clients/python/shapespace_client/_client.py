"""`Client`: the synchronous client, on `httpx.Client`."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import httpx

from ._base import BaseClient, FileSource, MorphRequest
from ._errors import APIError, TransportError
from ._streams import FrameStream
from ._wire import loads

__all__ = ["Client"]


class Client(BaseClient):
    """Synchronous client of a shapespace service.

    ``Client(base_url, api_key=None, timeout=60.0, ...)``; see `BaseClient` for every option
    (idle timeout, retries and backoff, extra headers, transport). Use it as a context manager
    or call `close`::

        with Client("http://127.0.0.1:8000") as client:
            with client.morph_mesh(faces, pose0, pose1, frames=30) as frames:
                for frame in frames:
                    print(frame.index, frame.t, frame.positions.shape)

    Morph calls return a lazy `FrameStream`; nothing is sent until it is entered or iterated.
    Errors: `APIError` (the service refused the request), `TransportError` (not reachable
    after the retries), `StreamError` (a stream that did not reach its end record), all
    `ShapespaceError`.
    """

    def __init__(self, base_url: str, api_key: str | None = None, **options: Any):
        super().__init__(base_url, api_key, **options)
        self._http = httpx.Client(**self._http_options())
        self._sleep = time.sleep

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def close(self) -> None:
        """Close the connection pool."""
        self._http.close()

    # -- I/O ---------------------------------------------------------------------------------

    def _send(self, arguments: dict[str, Any], *, stream: bool = False) -> httpx.Response:
        """Send with retries; an error status becomes `APIError`, no answer `TransportError`.

        With ``stream=True`` the response body is left unread for the caller (who must close
        it); otherwise it is read and the response closed.
        """
        attempt = 0
        while True:
            attempt += 1
            request = self._http.build_request(**arguments)
            try:
                response = self._http.send(request, stream=True)
            except httpx.HTTPError as exc:
                if self._retriable_error(exc) and attempt <= self.retries:
                    self._sleep(self._retry_delay(attempt - 1))
                    continue
                raise TransportError(f"{request.method} {request.url}: {type(exc).__name__}: {exc} "
                                     f"(after {attempt} attempt{'s' * (attempt > 1)})", attempts=attempt,
                                     url=str(request.url), cause=exc) from exc
            if self._retriable_status(response.status_code) and attempt <= self.retries:
                delay = self._retry_delay(attempt - 1, response)
                response.close()
                self._sleep(delay)
                continue
            if response.is_error or not stream:
                try:
                    body = response.read()
                except httpx.HTTPError as exc:
                    raise TransportError(f"{request.method} {request.url}: the answer broke off: {exc}",
                                         attempts=attempt, url=str(request.url), cause=exc) from exc
                finally:
                    response.close()
                if response.is_error:
                    raise self._api_error(response, body)
            return response

    def _get_json(self, path: str) -> Any:
        return loads(self._send({"method": "GET", "url": path}).content)

    def _post_json(self, path: str, body: bytes) -> Any:
        return loads(self._send({"method": "POST", "url": path, "content": body,
                                 "headers": {"Content-Type": "application/json"}}).content)

    def _document(self, request: MorphRequest, fmt: str, timeout: float | None = None) -> bytes:
        return self._send_request(request, fmt, timeout=timeout).content

    def _send_request(self, request: MorphRequest, fmt: str | None, *, stream: bool = False,
                            timeout: float | None = None) -> httpx.Response:
        """Send a prepared request (`_send`), a mesh's faces named by their topology id when the
        service has taken them before; a 404 for the id is answered by sending the faces once
        more (see `reuse_topologies`)."""
        def arguments(by_id: bool) -> dict[str, Any]:
            out = request.http_arguments(fmt, by_id=by_id)
            if timeout is not None:
                out["timeout"] = self._timeout(timeout)
            return out

        by_id = self._by_id(request.topology)
        try:
            response = self._send(arguments(by_id), stream=stream)
        except APIError as exc:
            if not (by_id and self._unknown_topology(exc)):
                raise
            self._missed(request.topology)
            response = self._send(arguments(False), stream=stream)
        self._remember(request.topology)
        return response

    # -- endpoints ---------------------------------------------------------------------------

    def health(self) -> dict[str, Any]:
        """``GET /healthz``: ``{"status": "ok"}`` when the service is up."""
        return self._get_json("/healthz")

    def info(self) -> dict[str, Any]:
        """``GET /v1/info``: version, mesh methods, formats, upload formats, limits, settings."""
        return self._get_json("/v1/info")

    def stats(self) -> dict[str, Any]:
        """``GET /v1/stats``: counters of the worker process that answers."""
        return self._get_json("/v1/stats")

    def put_topology(self, faces: Any) -> dict[str, Any]:
        """``PUT /v1/meshes/topologies``: store `faces` (m, 3) on the worker that answers, ahead of
        the morphs that will name them; ``{"id": ..., "face_count": m}``. Optional: mesh calls
        send the faces once by themselves (see `reuse_topologies`); the id is `topology_id(faces)`."""
        key, arguments = self._put_topology_arguments(faces)
        answer = loads((self._send(arguments)).content)
        self._remember(key)
        return answer

    def morph_skeleton(self, parents: Sequence[int], pose0: Any, pose1: Any, *, frames: int | None = None,
                       times: Sequence[float] | None = None, names: Sequence[str] | None = None, align: bool = True,
                       fps: float = 30.0, rotations0: Any = None, rotations1: Any = None,
                       format: str | None = None, timeline: str | None = None,
                   interpolation: str | None = None, name: str | None = None) -> FrameStream:
        """Morph a skeleton between two poses: a stream of `Frame` (joint positions).

        Parameters
        ----------
        parents : (n,) ints
            Parent joint of each joint, -1 for the one root.
        pose0, pose1 : (n, 3) arrays
            Joint positions of the two poses.
        frames, times
            Exactly one: ``frames`` k >= 2 at t = i / (k - 1), or explicit ``times`` in [0, 1].
        names : n strings, optional
            Joint names (default ``joint_<i>``), used in glTF output.
        align : bool
            Rigidly align pose1 onto pose0 first (frame 0 is pose0 and the last pose1 either way).
        fps : float
            glTF output only: frame i plays at i / fps seconds.
        rotations0, rotations1 : (n, 4) quaternions (x, y, z, w), optional
            World joint orientations, sent only when given; a service without orientation
            support refuses them (422, `APIError.field` ``"rotations0"``).
        format : {None, "auto", "ndjson", "f32", "sse", "json"}
            Stream format; auto (None) is NDJSON for skeletons.
        timeline : {None, "uniform", "times"}
            Where frame i sits on the clip: ``uniform`` at i / fps, ``times`` at
            ``times[i] * (k - 1) / fps``; None: the service's default (uniform).
        interpolation : {None, "STEP", "LINEAR"}
            Between frames in glTF output; None: STEP for meshes, LINEAR for skeletons.
        name : str, optional
            The animation's name in glTF output and in every header (default ``shapespace-morph``).

            These three are sent only when given.

        Returns
        -------
        FrameStream
            Lazy; iterate it, ideally in a ``with`` block. ``.download("glb")`` / ``.write(path)``
            fetch the same morph as a glTF animation.
        """
        return FrameStream(self, self._skeleton_request(
            parents, pose0, pose1, frames=frames, times=times, names=names, align=align, fps=fps,
            rotations0=rotations0, rotations1=rotations1, format=format,
            clip=dict(timeline=timeline, interpolation=interpolation, name=name)))

    def morph_mesh(self, faces: Any, pose0: Any, pose1: Any, *, frames: int | None = None,
                   times: Sequence[float] | None = None, method: str = "auto", align: bool = True,
                   weld: bool | float = True, candidates: int | None = None,
                   iterations: int | None = None, first_edges: int | None = None, budget: int | None = None,
                   fps: float = 30.0, format: str | None = None, timeline: str | None = None,
                   interpolation: str | None = None, name: str | None = None, intersections: bool = False,
                   avoid_intersections: bool = False) -> FrameStream:
        """Morph a triangle mesh between two poses: a stream of `Frame` (vertex positions).

        Parameters
        ----------
        faces : (m, 3) ints
            Triangles, 0-based vertex indices.
        pose0, pose1 : (n, 3) arrays
            Vertex positions of the two poses (one connectivity).
        frames, times
            Exactly one: ``frames`` k >= 2, or explicit ``times`` in [0, 1].
        method : str
            ``auto`` (polygon for a triangulated polygon, else lsq), ``polygon``, ``lsq``,
            ``averaging``, ``exponential``, ``linear``; `info` lists the service's.
        align : bool
            Rigidly align pose1 onto pose0 first.
        weld : bool or float
            Merge vertices that coincide in both poses (UV seams); a number is the tolerance.
        candidates : int, optional
            Averaging budget K of method ``averaging``: candidates kept per vertex and paired
            per arc.
        iterations : int, optional
            Local/global refinement iterations of the least-squares fit (methods ``lsq`` and
            ``auto`` on a non-polygon); 0 is the plain fit.
        first_edges : int, optional
            Root faces per component, chosen by farthest-point sampling, whose decodings are
            averaged (every method but ``linear``).
        budget : int, optional
            Most candidate coordinates method ``exponential`` may compute before it refuses the
            mesh (a 422 `APIError`).

            Each of these four is sent only when given (None: the service's default); they are
            the names in ``MESH_OPTIONS``, and ``info()["method_options"]`` lists each method's
            options with their default, minimum and maximum. A value out of range is a 422
            `APIError` whose ``field`` is the option's name.
        fps : float
            glTF output only.
        format : {None, "auto", "ndjson", "f32", "sse", "json"}
            Stream format; auto (None) is f32 above `F32_THRESHOLD` (5,000) vertices (float32
            positions, about 7 digits), NDJSON (exact float64) otherwise.
        timeline : {None, "uniform", "times"}
            Where frame i sits on the clip: ``uniform`` at i / fps, ``times`` at
            ``times[i] * (k - 1) / fps``; None: the service's default (uniform).
        interpolation : {None, "STEP", "LINEAR"}
            Between frames in glTF output; None: STEP for meshes, LINEAR for skeletons.
        name : str, optional
            The animation's name in glTF output and in every header (default ``shapespace-morph``).

            These three are sent only when given.
        intersections : bool
            Report self-intersections: every `Frame` gets a ``report`` (face pairs through each
            other, and those neither pose has), the stream's ``intersections`` the summary at its
            end, a glTF document the counts in its animation's extras; the auto format is then
            NDJSON (f32 cannot carry them). Sent only when True.
        avoid_intersections : bool
            Blend each frame toward linear interpolation around the faces where it passes through
            itself and linear interpolation does not, by the least amount that clears them. Sent
            only when True.

        Returns
        -------
        FrameStream
        """
        return FrameStream(self, self._mesh_request(
            faces, pose0, pose1, frames=frames, times=times, method=method, align=align, weld=weld,
            fps=fps, format=format, options=dict(candidates=candidates, iterations=iterations,
                                                 first_edges=first_edges, budget=budget),
            clip=dict(timeline=timeline, interpolation=interpolation, name=name), intersections=intersections,
            avoid_intersections=avoid_intersections))

    def morph_mesh_files(self, path0: FileSource, path1: FileSource | None = None, *, frames: int | None = None,
                         times: Sequence[float] | None = None, method: str = "auto", align: bool = True,
                         weld: bool | float = True, candidates: int | None = None,
                         iterations: int | None = None, first_edges: int | None = None, budget: int | None = None,
                         fps: float = 30.0, target: str | int | None = None, mesh: str | int | None = None,
                         file_type: str | None = None,
                         format: str | None = None, timeline: str | None = None,
                   interpolation: str | None = None, name: str | None = None, intersections: bool = False,
                   avoid_intersections: bool = False) -> FrameStream:
        """Morph a mesh given as files: two poses (OBJ, PLY, OFF, STL, GLB, glTF), or one
        glTF/GLB with morph targets.

        Two files go up as the multipart files ``pose0`` and ``pose1`` and must be one mesh in
        two poses (same vertex count and faces; otherwise 422 with ``field == "pose1"``). With
        ``path1=None``, ``path0`` is a glTF/GLB whose mesh has morph targets: pose1 is the base
        plus ``target`` (a name or 0-based index, default 0). A source is a path or
        ``(filename, data)``; the format comes from the file name unless ``file_type`` is given.
        ``weld`` defaults to True, as everywhere (exported files split vertices at seams).

        Parameters
        ----------
        path0, path1 : path or (filename, bytes)
            The two poses; ``path1=None`` for one glTF/GLB with morph targets.
        frames, times
            Exactly one: ``frames`` k >= 2, or explicit ``times`` in [0, 1].
        method : str
            As in `morph_mesh`.
        align : bool
            Rigidly align pose1 onto pose0 first.
        weld : bool or float
            Merge vertices that coincide in both poses; True by default here.
        candidates : int, optional
            Averaging budget K of method ``averaging``: candidates kept per vertex and paired
            per arc.
        iterations : int, optional
            Local/global refinement iterations of the least-squares fit (methods ``lsq`` and
            ``auto`` on a non-polygon); 0 is the plain fit.
        first_edges : int, optional
            Root faces per component, chosen by farthest-point sampling, whose decodings are
            averaged (every method but ``linear``).
        budget : int, optional
            Most candidate coordinates method ``exponential`` may compute before it refuses the
            mesh (a 422 `APIError`).

            Each of these four is sent only when given (None: the service's default); they are
            the names in ``MESH_OPTIONS``, and ``info()["method_options"]`` lists each method's
            options with their default, minimum and maximum. A value out of range is a 422
            `APIError` whose ``field`` is the option's name.
        fps : float
            glTF output only.
        target : str or int, optional
            With ``path1=None``: the morph target (name or 0-based index, default 0).
        mesh : str or int, optional
            With ``path1=None``: which mesh of the glTF has the morph targets (a name or 0-based
            index; default: the first with morph targets).
        file_type : str, optional
            The mesh format of the uploads when their names do not tell it.
        format : {None, "auto", "ndjson", "f32", "sse", "json"}
            Stream format; auto counts the vertices in the file's header (f32 above
            `F32_THRESHOLD`, else NDJSON).
        timeline : {None, "uniform", "times"}
            Where frame i sits on the clip: ``uniform`` at i / fps, ``times`` at
            ``times[i] * (k - 1) / fps``; None: the service's default (uniform).
        interpolation : {None, "STEP", "LINEAR"}
            Between frames in glTF output; None: STEP for meshes, LINEAR for skeletons.
        name : str, optional
            The animation's name in glTF output and in every header (default ``shapespace-morph``).

            These three are sent only when given.
        intersections : bool
            Report self-intersections: every `Frame` gets a ``report`` (face pairs through each
            other, and those neither pose has), the stream's ``intersections`` the summary at its
            end, a glTF document the counts in its animation's extras; the auto format is then
            NDJSON (f32 cannot carry them). Sent only when True.
        avoid_intersections : bool
            Blend each frame toward linear interpolation around the faces where it passes through
            itself and linear interpolation does not, by the least amount that clears them. Sent
            only when True.

        Returns
        -------
        FrameStream
        """
        return FrameStream(self, self._mesh_files_request(
            path0, path1, target=target, mesh=mesh, file_type=file_type, frames=frames, times=times, method=method,
            align=align, weld=weld, fps=fps, format=format,
            options=dict(candidates=candidates, iterations=iterations, first_edges=first_edges, budget=budget),
            clip=dict(timeline=timeline, interpolation=interpolation, name=name), intersections=intersections,
            avoid_intersections=avoid_intersections))

    def morph_skeleton_file(self, path: FileSource, *, frame0: int | None = None, frame1: int | None = None,
                            time0: float | None = None, time1: float | None = None,
                            animation: str | int | None = None, frames: int | None = None,
                            times: Sequence[float] | None = None, align: bool = True, fps: float = 30.0,
                            format: str | None = None, timeline: str | None = None,
                   interpolation: str | None = None, name: str | None = None) -> FrameStream:
        """Morph a skeleton given as a file: a BVH clip between its 0-based frames ``frame0``
        and ``frame1``, or a skinned glTF/GLB between the times ``time0`` and ``time1``
        (seconds) of ``animation`` (name or index, default 0). Other parameters (``timeline``,
        ``interpolation``, ``name`` among them) as in `morph_skeleton`.
        """
        return FrameStream(self, self._skeleton_file_request(
            path, frame0=frame0, frame1=frame1, time0=time0, time1=time1, animation=animation, frames=frames,
            times=times, align=align, fps=fps, format=format,
            clip=dict(timeline=timeline, interpolation=interpolation, name=name)))

    def encode_skeleton(self, parents: Sequence[int], pose0: Any, pose1: Any = None, *,
                        names: Sequence[str] | None = None, align: bool = True) -> dict[str, Any]:
        """``POST /v1/skeletons/encode``: the shape-space point of pose0 (and of pose1 aligned
        onto it), as the service's JSON: ``root``, ``bones``, ``bone_parents``, ``names``,
        ``point0``/``point1`` (``root``, ``lengths``, ``directions``, ``spherical``), ``alignment``."""
        return self._post_json("/v1/skeletons/encode", self._encode_skeleton_body(parents, pose0, pose1, names, align))

    def encode_mesh(self, faces: Any, pose0: Any, pose1: Any = None, *, align: bool = True,
                    weld: bool | float = True) -> dict[str, Any]:
        """``POST /v1/meshes/encode``: the shape-space point of pose0 (and of pose1 aligned onto
        it), as the service's JSON: ``edges``, ``first_edges``, ``point0``/``point1``
        (edge lengths, normals, first vertices and directions), ``alignment``, ``diagnostics``."""
        request = self._encode_mesh_request(faces, pose0, pose1, align, weld)
        return loads(self._send_request(request, None).content)
