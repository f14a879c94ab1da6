"""The ``shapespace`` command: serve the API, morph files, print shape-space points.

::

    shapespace serve [--host H] [--port P] [--workers N] [--log-level L]
    shapespace morph POSE0 [POSE1] [--frames N | --times T,T,...] [--format glb|gltf|ndjson|obj] [-o OUT]
                     [--method M] [--weld/--no-weld] [--align/--no-align] [--fps F] [--server URL] ...
    shapespace encode POSE0 [POSE1] [--align/--no-align] [--weld/--no-weld] [--server URL] ...

`morph` runs the core in this process, or, with ``--server URL``, sends the files to a
service through the Python client (``shapespace_client``); the flags, the checks and the
output are the same either way. Locally the input goes through the service's own request
code (`app.morphing`: the file readers of `shapespace.io`, the same defaults, checks and limits,
the header the service would send), the frames through the core and the glTF through
`shapespace.io.gltf_writer`.

Which input is which:

* two files: one mesh in two poses (OBJ, PLY, OFF, STL, GLB, glTF), same vertices and faces;
* one ``.bvh``: a skeleton between the frames ``--frame0`` (default 0) and ``--frame1``;
* one ``.glb``/``.gltf`` with ``--time1`` (and ``--time0``, default 0; ``--animation``): a
  skinned skeleton between two animation times, in seconds;
* one ``.glb``/``.gltf`` otherwise: a mesh with morph targets, pose1 = ``--target`` (default 0).

Exit status: 0 on success, 2 on bad input (a one-line message on stderr: missing or unreadable
file, meshes that do not correspond, bad flags, a 4xx from the service), 1 otherwise
(service unreachable, a stream cut short, an unexpected failure). Never a traceback, unless
``SHAPESPACE_DEBUG=1``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

PROG = "shapespace"
DEFAULT_FRAMES = 30
MESH_SUFFIXES = ("obj", "ply", "off", "stl", "glb", "gltf")
GLTF_SUFFIXES = ("glb", "gltf")
OUTPUT_SUFFIXES = {".glb": "glb", ".gltf": "gltf", ".ndjson": "ndjson", ".jsonl": "ndjson"}
TRANSPORTS = ("auto", "ndjson", "f32", "sse", "json")


class CLIError(Exception):
    """A failure to report in one line, with the exit status (2: bad input, 1: anything else)."""

    def __init__(self, message: str, code: int = 2):
        super().__init__(message)
        self.code = code


# -- argument parsing ---------------------------------------------------------------------------


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (exit status 2) instead of usage plus message."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


class _Version(argparse.Action):
    """--version, importing the core only when asked (the core's import compiles kernels)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        from shapespace import __version__

        print(f"{parser.prog} {__version__}")
        parser.exit(0)


def _times(text: str) -> list[float]:
    """``0,0.5,1`` (or a JSON-ish ``[0, 0.5, 1]``) as numbers in [0, 1]."""
    items = [item.strip() for item in text.strip().strip("[]").split(",")]
    if not items or any(not item for item in items):
        raise argparse.ArgumentTypeError(f"{text!r}: give comma-separated numbers in [0, 1], e.g. 0,0.5,1")
    values = []
    for item in items:
        try:
            value = float(item)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{item!r} is not a number") from None
        if not (math.isfinite(value) and 0.0 <= value <= 1.0):
            raise argparse.ArgumentTypeError(f"{item} is outside [0, 1]")
        values.append(value)
    return values


def _positive_int(minimum: int) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{value} is less than {minimum}")
        return value
    return parse


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError(f"{text} is not a time >= 0")
    return value


def _fps(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and 0 < value <= 1000):
        raise argparse.ArgumentTypeError(f"{text} is not in (0, 1000]")
    return value


def _add_input_flags(p: argparse.ArgumentParser, *, encode: bool) -> None:
    p.add_argument("pose0", metavar="POSE0", help="mesh file (pose 0), or one .bvh / .glb / .gltf file")
    p.add_argument("pose1", metavar="POSE1", nargs="?",
                   help="the same mesh in pose 1 (omit for a .bvh, a skinned glTF or a glTF with morph targets"
                   + ("; or to encode one pose" if encode else "") + ")")
    g = p.add_argument_group("skeleton files")
    g.add_argument("--frame0", type=_positive_int(0), help="BVH: 0-based frame of pose 0 (default 0)")
    g.add_argument("--frame1", type=_positive_int(0), help="BVH: 0-based frame of pose 1"
                   + (" (omit to encode one pose)" if encode else " (required)"))
    g.add_argument("--time0", type=_seconds, help="skinned glTF/GLB: animation time of pose 0, seconds (default 0)")
    g.add_argument("--time1", type=_seconds, help="skinned glTF/GLB: animation time of pose 1, seconds; "
                   "giving it (or --time0) reads a glTF as a skeleton")
    g.add_argument("--animation", help="skinned glTF/GLB: animation name or 0-based index (default 0)")
    m = p.add_argument_group("mesh files")
    m.add_argument("--target", help="one glTF/GLB with morph targets: target name or 0-based index "
                   "(pose 1 = base + target" + ("" if encode else "; default 0") + ")")
    m.add_argument("--file-type", choices=MESH_SUFFIXES, help="mesh format of both files when the names do not tell")
    m.add_argument("--weld", action=argparse.BooleanOptionalAction, default=None,
                   help="merge vertices that coincide in both poses, e.g. UV seams (default: "
                   + ("off, as the encode endpoint)" if encode else "on, as for uploads)"))
    p.add_argument("--align", action=argparse.BooleanOptionalAction, default=True,
                   help="rigidly align pose 1 onto pose 0 first (default: on)")
    s = p.add_argument_group("service")
    s.add_argument("--server", metavar="URL", help="run on this shapespace service (e.g. http://127.0.0.1:8000) "
                   "instead of locally")
    s.add_argument("--api-key", default=os.environ.get("SHAPESPACE_API_KEY"),
                   help="API key for --server (default: $SHAPESPACE_API_KEY)")
    s.add_argument("--timeout", type=float, default=120.0, help="--server idle timeout, seconds (default 120)")


def build_parser() -> argparse.ArgumentParser:
    """The ``shapespace`` argument parser (subcommands serve, morph, encode)."""
    parser = _Parser(prog=PROG, description="Isometric in-betweens of skeletons and triangle meshes in shape space "
                     "(Wuhrer et al. 2008): run the HTTP service, or morph and encode files locally or on a service.")
    parser.add_argument("--version", action=_Version, help="print the version and exit")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    serve = commands.add_parser("serve", help="run the HTTP service (uvicorn, app.main:app)",
                                description="Run the HTTP service with uvicorn. Flags override the SHAPESPACE_HOST, "
                                "SHAPESPACE_PORT, SHAPESPACE_WORKERS and SHAPESPACE_LOG_LEVEL settings.")
    serve.add_argument("--host", help="address to bind (default 127.0.0.1)")
    serve.add_argument("--port", type=_positive_int(1), help="port (default 8000)")
    serve.add_argument("--workers", type=_positive_int(1), help="worker processes (default 1)")
    serve.add_argument("--log-level", choices=("critical", "error", "warning", "info", "debug", "trace"))
    serve.set_defaults(run=cmd_serve)

    morph = commands.add_parser(
        "morph", help="morph a mesh or a skeleton between two poses",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Morph between two poses and write the in-betweens.\n\n"
        "Inputs: two mesh files (OBJ, PLY, OFF, STL, GLB, glTF) of one mesh in two poses; or one .bvh\n"
        "with --frame1 (and --frame0); or one skinned .glb/.gltf with --time1 (and --time0, --animation);\n"
        "or one .glb/.gltf with morph targets (--target).\n\n"
        "Outputs (--format, else from -o's suffix: .glb, .gltf, .ndjson/.jsonl, anything else a folder):\n"
        "  ndjson  the service's NDJSON records (header, frames, end), to -o or to stdout\n"
        "  glb     a glTF 2.0 animation (GLB); gltf the same as JSON with an embedded buffer\n"
        "  obj     one OBJ per frame in the folder -o (skeletons as points and bone lines)\n\n"
        "Runs locally unless --server URL is given; the output is the same either way (over --transport\n"
        "f32, the service's default above 5,000 vertices, positions are float32).",
        epilog="examples:\n"
        "  shapespace morph hand/0.off hand/10.off --frames 60 -o hand.glb\n"
        "  shapespace morph hand/0.off hand/10.off --times 0,0.5,1 --format obj -o frames/\n"
        "  shapespace morph walk.bvh --frame0 0 --frame1 600 --frames 60 > walk.ndjson\n"
        "  shapespace morph Fox.glb --animation Walk --time0 0 --time1 0.5 -o fox.glb --server http://127.0.0.1:8000")
    _add_input_flags(morph, encode=False)
    timing = morph.add_mutually_exclusive_group()
    timing.add_argument("--frames", type=_positive_int(2),
                        help=f"k frames at t = i / (k - 1) (default {DEFAULT_FRAMES})")
    timing.add_argument("--times", type=_times, help="explicit morph times in [0, 1], comma-separated: 0,0.25,1")
    morph.add_argument("--method", default="auto", help="mesh method: auto (default), polygon, lsq, averaging, "
                       "exponential, linear")
    morph.add_argument("--candidates", type=_positive_int(1), help="averaging budget K (method averaging)")
    morph.add_argument("--fps", type=_fps, default=30.0, help="glTF playback rate: frame i at i / fps s (default 30)")
    morph.add_argument("--format", choices=("glb", "gltf", "ndjson", "obj"), help="output format (see above)")
    morph.add_argument("-o", "--output", metavar="OUT", help="output file (glb, gltf, ndjson) or folder (obj); "
                       "ndjson goes to stdout without it")
    morph.add_argument("--transport", choices=TRANSPORTS, default="auto",
                       help="--server stream format: auto (f32 above 5,000 vertices, else ndjson), ndjson, f32, "
                       "sse, json")
    morph.add_argument("-q", "--quiet", action="store_true", help="no progress bar (it shows only on a terminal)")
    morph.set_defaults(run=cmd_morph)

    encode = commands.add_parser(
        "encode", help="print the shape-space point of a pose (or two) as JSON",
        description="Print the shape-space point of pose 0 (and of pose 1 aligned onto it) as the JSON of the "
        "service's /v1/meshes/encode or /v1/skeletons/encode. Inputs as for morph; POSE1 (or --frame1, --time1, "
        "--target) may be omitted to encode one pose.")
    _add_input_flags(encode, encode=True)
    encode.add_argument("-o", "--output", metavar="OUT", help="write the JSON here instead of stdout")
    encode.add_argument("--pretty", action="store_true", help="indent the JSON")
    encode.set_defaults(run=cmd_encode)
    return parser


# -- inputs -------------------------------------------------------------------------------------


@dataclass
class Inputs:
    """What the positional files and flags describe, for the local code and the client alike.

    ``kind`` is mesh or skeleton; ``source`` one of pair (two mesh files), targets (one glTF
    with morph targets), bvh, skin; ``fields`` the multipart form fields a service upload would
    carry (strings, as the service reads them).
    """

    kind: str
    source: str
    paths: list[Path]
    fields: dict[str, str] = field(default_factory=dict)

    def files(self) -> dict[str, tuple[str, bytes]]:
        """The uploads by form field, read from disk."""
        names = {"pair": ("pose0", "pose1"), "targets": ("model",), "bvh": ("bvh",), "skin": ("model",)}[self.source]
        return {name: (path.name, path.read_bytes()) for name, path in zip(names, self.paths)}


def _suffix(path: Path, file_type: str | None = None) -> str:
    return (file_type or path.suffix.lower().lstrip(".")).lower()


def _existing(name: str, label: str) -> Path:
    path = Path(name)
    if not path.exists():
        raise CLIError(f"{label} {name}: no such file")
    if not path.is_file():
        raise CLIError(f"{label} {name}: not a file")
    return path


def _form(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def classify(args: argparse.Namespace, *, encode: bool = False) -> Inputs:
    """Which input the files and flags describe (see the module docstring); CLIError if unclear."""
    p0 = _existing(args.pose0, "POSE0")
    p1 = _existing(args.pose1, "POSE1") if args.pose1 else None
    skeleton_frames = args.frame0 is not None or args.frame1 is not None
    skeleton_times = args.time0 is not None or args.time1 is not None or args.animation is not None
    fields: dict[str, str] = {"align": _form(bool(args.align))}
    s0 = _suffix(p0, args.file_type)
    if p1 is not None:
        if skeleton_frames or skeleton_times or args.target is not None:
            raise CLIError("two files are one mesh in two poses: --frame0/--frame1, --time0/--time1, --animation "
                           "and --target go with a single file")
        for path in (p0, p1):
            if _suffix(path, args.file_type) not in MESH_SUFFIXES:
                raise CLIError(f"{path}: not a mesh file (give {', '.join(MESH_SUFFIXES)}, or --file-type)")
        if args.file_type:
            fields["file_type"] = args.file_type
        if args.weld is not None:
            fields["weld"] = _form(args.weld)
        return Inputs("mesh", "pair", [p0, p1], fields)
    if s0 == "bvh":
        if skeleton_times or args.target is not None:
            raise CLIError(f"{p0}: a BVH takes --frame0/--frame1, not --time0/--time1/--animation/--target")
        if args.frame1 is None and not encode:
            raise CLIError(f"{p0}: give --frame1 (and --frame0, default 0): the BVH frames of the two poses")
        fields["frame0"] = str(args.frame0 or 0)
        if args.frame1 is not None:
            fields["frame1"] = str(args.frame1)
        return Inputs("skeleton", "bvh", [p0], fields)
    if s0 in GLTF_SUFFIXES:
        if skeleton_frames:
            raise CLIError(f"{p0}: --frame0/--frame1 are BVH frames; a skinned glTF takes --time0/--time1 (seconds)")
        if skeleton_times:
            if args.target is not None:
                raise CLIError(f"{p0}: --target (morph targets) and --time0/--time1 (a skin) exclude each other")
            if args.time1 is None and not encode:
                raise CLIError(f"{p0}: give --time1 (and --time0, default 0): the animation times of the two poses")
            fields["time0"] = _form(float(args.time0 or 0.0))
            if args.time1 is not None:
                fields["time1"] = _form(float(args.time1))
            if args.animation is not None:
                fields["animation"] = args.animation
            return Inputs("skeleton", "skin", [p0], fields)
        if args.weld is not None:
            fields["weld"] = _form(args.weld)
        if encode and args.target is None:
            return Inputs("mesh", "single", [p0], fields)
        fields["target"] = args.target if args.target is not None else "0"
        return Inputs("mesh", "targets", [p0], fields)
    if s0 in MESH_SUFFIXES:
        if encode and not (skeleton_frames or skeleton_times or args.target is not None):
            if args.weld is not None:
                fields["weld"] = _form(args.weld)
            return Inputs("mesh", "single", [p0], fields)
        raise CLIError(f"{p0}: one mesh file is one pose; give POSE1 too (or a .glb/.gltf with morph targets)")
    raise CLIError(f"{p0}: cannot tell what this is from its name; give a mesh ({', '.join(MESH_SUFFIXES)}, or "
                   "--file-type), a .bvh, or a .glb/.gltf")


# -- progress -----------------------------------------------------------------------------------


class Progress:
    """A one-line progress bar on stderr: only on a terminal, and only after `delay` seconds."""

    def __init__(self, total: int, label: str, *, enabled: bool | None = None, delay: float = 0.5,
                 stream: Any = None):
        self.stream = stream if stream is not None else sys.stderr
        if enabled is None:
            enabled = bool(getattr(self.stream, "isatty", lambda: False)())
        self.enabled = enabled
        self.total = max(int(total), 1)
        self.label = label
        self.done = 0
        self.start = time.monotonic()
        self.delay = delay
        self._drawn = False
        self._last = 0.0

    def update(self, amount: int = 1) -> None:
        """Count `amount` more units of work and redraw (at most ten times a second)."""
        self.done += amount
        if not self.enabled:
            return
        now = time.monotonic()
        if now - self.start < self.delay or (now - self._last < 0.1 and self.done < self.total):
            return
        self._last = now
        width = 30
        filled = int(width * min(self.done, self.total) / self.total)
        rate = self.done / max(now - self.start, 1e-9)
        line = f"\r{self.label} [{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} {rate:.1f}/s"
        self.stream.write(line)
        self.stream.flush()
        self._drawn = True

    def close(self) -> None:
        """Erase the bar (if it was drawn)."""
        if self._drawn:
            self.stream.write("\r\033[K")
            self.stream.flush()
            self._drawn = False


# -- running a morph --------------------------------------------------------------------------


@dataclass
class FrameData:
    """One frame as the writers take it: index, t, (n, 3) positions, optional (n, 4) orientations."""

    index: int
    t: float
    positions: np.ndarray
    orientations: np.ndarray | None = None


class LocalMorph:
    """A morph run in this process by the service's own request code (`app.morphing`)."""

    def __init__(self, inputs: Inputs, fields: dict[str, str], fmt: str):
        from app import morphing
        from app.settings import Settings

        uploads = {name: morphing.Upload(name, filename, data) for name, (filename, data) in inputs.files().items()}
        build = morphing.mesh_job_from_upload if inputs.kind == "mesh" else morphing.skeleton_job_from_upload
        self.job = build({**fields, "format": fmt}, uploads, None, Settings())
        self.header = self.job.header()

    def frames(self) -> Iterator[FrameData]:
        """Decode every frame, one step (a mesh frame, or a batch of skeleton frames) at a time."""
        job, times = self.job, self.job.times
        decode_frames = getattr(job, "decode_frames", None)
        previous = None
        for start in range(0, times.size, job.batch):
            stop = min(start + job.batch, times.size)
            if decode_frames is not None:
                positions, rotations = decode_frames(times[start:stop], previous)
                if rotations is not None and rotations.shape[0]:
                    previous = rotations[-1]
            else:
                positions, rotations = job.decode(times[start:stop]), None
            for i in range(start, stop):
                yield FrameData(i, float(times[i]), positions[i - start],
                                None if rotations is None else rotations[i - start])

    def document(self, fmt: str, progress: Progress) -> bytes:
        """The glTF animation: every frame decoded here, then written by `shapespace.io.gltf_writer`."""
        frames = []
        rotations = []
        for frame in self.frames():
            frames.append(frame.positions)
            if frame.orientations is not None:
                rotations.append(frame.orientations)
            progress.update()
        positions = np.stack(frames)
        if rotations:
            return self.job.document(positions, np.stack(rotations))
        return self.job.document(positions)


def _client_module():
    """`shapespace_client`, installed, or from this checkout's clients/python."""
    try:
        import shapespace_client
    except ImportError:
        checkout = Path(__file__).resolve().parents[1] / "clients" / "python"
        if not (checkout / "shapespace_client" / "__init__.py").is_file():
            raise CLIError("--server needs the Python client: pip install -e clients/python", 1) from None
        sys.path.insert(0, str(checkout))
        import shapespace_client
    return shapespace_client


def _client_call(client: Any, inputs: Inputs, fields: dict[str, str], transport: str):
    """The client's morph stream for the inputs (the same form fields the local run uses)."""
    timing: dict[str, Any] = ({"frames": int(fields["frames"])} if "frames" in fields
                              else {"times": [float(t) for t in fields["times"].split(",")]})
    common = {"align": fields["align"] == "true", "fps": float(fields["fps"]), "format": transport, **timing}
    if inputs.kind == "mesh":
        mesh = {"method": fields.get("method", "auto"), "weld": fields.get("weld", "true") == "true",
                "candidates": int(fields["candidates"]) if "candidates" in fields else None,
                "file_type": fields.get("file_type"), **common}
        if inputs.source == "pair":
            return client.morph_mesh_files(inputs.paths[0], inputs.paths[1], **mesh)
        return client.morph_mesh_files(inputs.paths[0], target=fields["target"], **mesh)
    if inputs.source == "bvh":
        return client.morph_skeleton_file(inputs.paths[0], frame0=int(fields["frame0"]), frame1=int(fields["frame1"]),
                                          **common)
    return client.morph_skeleton_file(inputs.paths[0], time0=float(fields["time0"]), time1=float(fields["time1"]),
                                      animation=fields.get("animation"), **common)


def _output_format(args: argparse.Namespace) -> str:
    if args.format:
        return args.format
    if args.output is None:
        return "ndjson"
    out = Path(args.output)
    suffix = out.suffix.lower()
    if suffix in OUTPUT_SUFFIXES:
        return OUTPUT_SUFFIXES[suffix]
    if out.is_dir() or not suffix or args.output.endswith(("/", os.sep)):
        return "obj"
    raise CLIError(f"-o {args.output}: cannot tell the format from the suffix {suffix}; give --format "
                   "(glb, gltf, ndjson, obj)")


def cmd_morph(args: argparse.Namespace) -> int:
    """``shapespace morph``: see the module docstring."""
    inputs = classify(args)
    fmt = _output_format(args)
    if fmt == "obj" and not args.output:
        raise CLIError("--format obj writes one file per frame: give the folder with -o")
    if fmt in ("glb", "gltf") and not args.output and sys.stdout.isatty():
        raise CLIError(f"{fmt} is a binary/large document: give -o FILE (or redirect stdout)")
    fields = dict(inputs.fields)
    if args.times is not None:
        fields["times"] = ",".join(repr(t) for t in args.times)
    else:
        fields["frames"] = str(args.frames if args.frames is not None else DEFAULT_FRAMES)
    fields["fps"] = _form(float(args.fps))
    if inputs.kind == "mesh":
        fields["method"] = args.method
        if args.candidates is not None:
            fields["candidates"] = str(args.candidates)
    elif args.method != "auto" or args.candidates is not None or args.weld is not None or args.file_type:
        raise CLIError("--method, --candidates, --weld and --file-type are mesh options; the input is a skeleton")
    total = int(fields["frames"]) if "frames" in fields else len(args.times)
    progress = Progress(total, "morph", enabled=False if args.quiet else None)
    try:
        if args.server:
            _morph_remote(args, inputs, fields, fmt, progress)
        else:
            _morph_local(args, inputs, fields, fmt, progress)
    finally:
        progress.close()
    return 0


def _morph_local(args, inputs: Inputs, fields: dict[str, str], fmt: str, progress: Progress) -> None:
    job_format = fmt if fmt in ("glb", "gltf") else "ndjson"
    morph = LocalMorph(inputs, fields, job_format)
    if fmt in ("glb", "gltf"):
        _write_bytes(args.output, morph.document(fmt, progress))
        return
    _write_frames(fmt, args.output, morph.header, _counted(morph.frames(), progress))


def _morph_remote(args, inputs: Inputs, fields: dict[str, str], fmt: str, progress: Progress) -> None:
    client_module = _client_module()
    with client_module.Client(args.server, args.api_key, timeout=args.timeout) as client:
        stream = _client_call(client, inputs, fields, args.transport)
        if fmt in ("glb", "gltf"):
            _write_bytes(args.output, stream.download(fmt))
            return
        with stream:
            frames = (FrameData(f.index, f.t, f.positions, f.orientations) for f in stream)
            _write_frames(fmt, args.output, stream.header, _counted(frames, progress))


def _counted(frames: Iterator[FrameData], progress: Progress) -> Iterator[FrameData]:
    for frame in frames:
        yield frame
        progress.update()


# -- writers ------------------------------------------------------------------------------------


def _json_bytes(value: Any) -> bytes:
    import orjson

    return orjson.dumps(value, option=orjson.OPT_SERIALIZE_NUMPY)


def _write_bytes(output: str | None, data: bytes) -> None:
    if output is None:
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return
    Path(output).write_bytes(data)


def _write_frames(fmt: str, output: str | None, header: dict, frames: Iterator[FrameData]) -> None:
    if fmt == "ndjson":
        _write_ndjson(output, header, frames)
    else:
        _write_obj_folder(Path(output), header, frames)


def _write_ndjson(output: str | None, header: dict, frames: Iterator[FrameData]) -> None:
    """The records of the service's NDJSON stream: header, one frame per line, end."""
    stream = sys.stdout.buffer if output is None else open(output, "wb")
    try:
        stream.write(_json_bytes(header) + b"\n")
        count = 0
        for frame in frames:
            record: dict[str, Any] = {"type": "frame", "index": frame.index, "t": frame.t,
                                      "positions": frame.positions}
            if frame.orientations is not None:
                record["orientations"] = frame.orientations
            stream.write(_json_bytes(record) + b"\n")
            count += 1
        stream.write(_json_bytes({"type": "end", "frames": count}) + b"\n")
        stream.flush()
    finally:
        if output is not None:
            stream.close()


def _obj_numbers(positions: np.ndarray) -> list[str]:
    if positions.dtype == np.float32:
        return [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in positions.tolist()]
    return [f"v {x!r} {y!r} {z!r}" for x, y, z in positions.tolist()]


def _write_obj_folder(folder: Path, header: dict, frames: Iterator[FrameData]) -> None:
    """One OBJ per frame, ``frame_0000.obj``...: vertices and faces (a mesh), or joints and bone
    lines (a skeleton), 1-based as OBJ wants."""
    if folder.exists() and not folder.is_dir():
        raise CLIError(f"-o {folder}: exists and is not a folder (obj output writes one file per frame)")
    folder.mkdir(parents=True, exist_ok=True)
    if header.get("kind") == "mesh":
        faces = np.asarray(header["faces"], dtype=np.int64).reshape(-1, 3) + 1
        tail = [f"f {a} {b} {c}" for a, b, c in faces.tolist()]
    else:
        parents = np.asarray(header.get("parents", []), dtype=np.int64).reshape(-1).tolist()
        tail = [f"l {p + 1} {j + 1}" for j, p in enumerate(parents) if p >= 0]
    width = max(4, len(str(max(int(header.get("frames", 1)) - 1, 0))))
    for frame in frames:
        lines = [f"# shapespace morph frame {frame.index} t={frame.t!r}", *_obj_numbers(frame.positions), *tail, ""]
        (folder / f"frame_{frame.index:0{width}d}.obj").write_text("\n".join(lines))


# -- encode -------------------------------------------------------------------------------------


def _encode_inputs(inputs: Inputs, args: argparse.Namespace) -> tuple[str, dict[str, Any]]:
    """The endpoint (mesh or skeleton) and the JSON body of the encode request, read with shapespace.io."""
    from shapespace.io import bvh_poses, read_bvh, read_mesh, read_morph_targets, read_skin_poses

    f = inputs.fields
    files = inputs.files()
    align = f["align"] == "true"
    weld = f.get("weld", "false") == "true"
    if inputs.source in ("pair", "single"):
        name0, data0 = files.get("pose0") or files.get("model") or next(iter(files.values()))
        v0, f0 = read_mesh(data0, filename=name0, file_type=args.file_type)
        body: dict[str, Any] = {"faces": f0, "pose0": v0, "align": align, "weld": weld}
        if inputs.source == "pair":
            name1, data1 = files["pose1"]
            v1, f1 = read_mesh(data1, filename=name1, file_type=args.file_type)
            if len(v0) != len(v1) or f0.shape != f1.shape or not np.array_equal(f0, f1):
                raise CLIError(f"{name0} ({len(v0):,} vertices, {len(f0):,} triangles) and {name1} ({len(v1):,} "
                               f"vertices, {len(f1):,} triangles) are not one mesh in two poses")
            body["pose1"] = v1
        return "mesh", body
    if inputs.source == "targets":
        name, data = files["model"]
        faces, v0, v1, _ = read_morph_targets(data, filename=name, target=f["target"])
        return "mesh", {"faces": faces, "pose0": v0, "pose1": v1, "align": align, "weld": weld}
    if inputs.source == "bvh":
        name, data = files["bvh"]
        clip = read_bvh(data, filename=name)
        picked = [int(f["frame0"])] + ([int(f["frame1"])] if "frame1" in f else [])
        positions, _ = bvh_poses(clip, picked)
        parents, names = np.asarray(clip.parents), list(clip.names)
    else:
        name, data = files["model"]
        t0 = float(f["time0"])
        t1 = float(f["time1"]) if "time1" in f else t0
        poses = read_skin_poses(data, filename=name, times=(t0, t1), animation=f.get("animation", 0))
        positions, parents, names = poses.positions, np.asarray(poses.parents), list(poses.names)
        if "time1" not in f:
            positions = positions[:1]
    body = {"parents": parents, "names": names, "pose0": positions[0], "align": align}
    if len(positions) > 1:
        body["pose1"] = positions[1]
    return "skeleton", body


def cmd_encode(args: argparse.Namespace) -> int:
    """``shapespace encode``: the shape-space point as the service's encode JSON."""
    inputs = classify(args, encode=True)
    kind, body = _encode_inputs(inputs, args)
    if args.server:
        client_module = _client_module()
        with client_module.Client(args.server, args.api_key, timeout=args.timeout) as client:
            if kind == "mesh":
                result = client.encode_mesh(body["faces"], body["pose0"], body.get("pose1"), align=body["align"],
                                            weld=body["weld"])
            else:
                result = client.encode_skeleton(body["parents"], body["pose0"], body.get("pose1"), names=body["names"],
                                                align=body["align"])
    else:
        from app import morphing
        from app.settings import Settings

        encode = morphing.mesh_encoding if kind == "mesh" else morphing.skeleton_encoding
        result = encode(_json_bytes(body), Settings())
    if args.pretty:
        import json

        text = json.dumps(json_ready(result), indent=2).encode() + b"\n"
    else:
        text = _json_bytes(result) + b"\n"
    _write_bytes(args.output, text)
    return 0


def json_ready(value: Any) -> Any:
    """numpy arrays and scalars inside `value` as plain lists and numbers."""
    if isinstance(value, dict):
        return {k: json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


# -- serve --------------------------------------------------------------------------------------


def cmd_serve(args: argparse.Namespace) -> int:
    """``shapespace serve``: `app.main.run` with the flags as SHAPESPACE_* settings."""
    for flag, variable in (("host", "SHAPESPACE_HOST"), ("port", "SHAPESPACE_PORT"),
                           ("workers", "SHAPESPACE_WORKERS"), ("log_level", "SHAPESPACE_LOG_LEVEL")):
        value = getattr(args, flag)
        if value is not None:
            os.environ[variable] = str(value)
    from app.main import run

    run()
    return 0


# -- errors and the entry point -------------------------------------------------------------------


def _one_line(text: str) -> str:
    return " ".join(str(text).split()) or "failed"


def exit_status(exc: BaseException) -> tuple[int, str]:
    """(exit status, one-line message) for an exception: 2 for bad input, 1 otherwise."""
    if isinstance(exc, CLIError):
        return exc.code, str(exc)
    if isinstance(exc, FileNotFoundError):
        return 2, f"{exc.filename}: no such file"
    core = sys.modules.get("shapespace.errors")
    if core is not None and isinstance(exc, core.ShapeSpaceError):
        return 2, str(exc)
    files = sys.modules.get("shapespace.io.errors")
    if files is not None and isinstance(exc, files.FileFormatError):
        return 2, str(exc)
    problems = sys.modules.get("app.problems")
    if problems is not None and isinstance(exc, problems.Problem):
        return (2 if 400 <= exc.status < 500 else 1), exc.detail or exc.title
    client = sys.modules.get("shapespace_client")
    if client is not None and isinstance(exc, client.APIError):
        where = "" if exc.is_client_error else f"the service answered {exc.status} {exc.title}: "
        return (2 if exc.is_client_error else 1), where + (exc.detail or exc.title)
    if client is not None and isinstance(exc, client.ShapespaceError):
        return 1, str(exc)
    if isinstance(exc, OSError):
        return 1, f"{exc.filename + ': ' if getattr(exc, 'filename', None) else ''}{exc.strerror or exc}"
    return 1, f"unexpected {type(exc).__name__}: {exc}"


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``shapespace`` command; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    label = f"{PROG} {args.command}"
    try:
        return args.run(args)
    except KeyboardInterrupt:
        print(f"{label}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # stdout closed early (`... | head`): not an error of ours.
        try:
            sys.stdout = open(os.devnull, "w")
        except OSError:
            pass
        return 0
    except Exception as exc:  # noqa: BLE001 - every failure ends in one line and an exit status
        if os.environ.get("SHAPESPACE_DEBUG"):
            raise
        code, message = exit_status(exc)
        print(f"{label}: error: {_one_line(message)}", file=sys.stderr)
        return code


if __name__ == "__main__":
    sys.exit(main())
