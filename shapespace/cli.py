"""The ``shapespace`` command: serve the API, morph files, print shape-space points.

::

    shapespace serve [--host H] [--port P] [--workers N] [--log-level L]
    shapespace morph POSE0 [POSE1] [--frames N | --times T,T,...] [--format glb|gltf|ndjson|obj] [-o OUT]
                     [--method M] [--weld/--no-weld] [--align/--no-align] [--fps F] [--server URL] ...
    shapespace encode POSE0 [POSE1] [--align/--no-align] [--weld/--no-weld] [--server URL] ...
    shapespace warmup

`morph` runs the core in this process, or, with ``--server URL``, sends the files to a
service through the Python client (``shapespace_client``); the flags, the checks and the
output are the same either way. Locally the files go through the file inputs of
`shapespace.io.inputs` and the job layer `shapespace.jobs` (the same readers, defaults,
checks and limits, and the header the service would send). The registries give the choices
of ``--method``, the method options' flags and ``--format`` (`shapespace.methods`,
`shapespace.io.registry`), the input flags (``--frame0`` ... ``--file-type``: the file inputs'
parameters) and which input the files are (`shapespace.io.inputs.choose_input`). Nothing here
needs the web layer; ``serve`` imports it when run.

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
import contextlib
import json
import math
import os
import re
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from types import ModuleType
from typing import Any, NoReturn

import numpy as np
import orjson

from shapespace import __version__
from shapespace.errors import LimitExceededError, ShapeSpaceError
from shapespace.io.entries import Input, Parameter, whole_number
from shapespace.io.errors import FileFormatError
from shapespace.io.gltf.container import Container
from shapespace.io.inputs import FILE_TYPE, Upload, choose_input, read_with
from shapespace.io.meshes import read_textured_mesh
from shapespace.io.obj_stream import frame_text
from shapespace.io.registry import INPUTS, MESH_FORMATS, OUTPUTS, parameters
from shapespace.jobs import Batch, mesh_encoding, mesh_job, skeleton_encoding, skeleton_job, stream_bytes
from shapespace.mesh import WELD_DEFAULT
from shapespace.methods import DEFAULT_METHOD, METHODS, OPTIONS
from shapespace.specs import (DEFAULT_ANIMATION, INTERPOLATIONS, TIMELINES, Limits, MeshSpec, SkeletonSpec, Timing,
                             setting_variable)
from shapespace.warmup import warm_up

PROG = "shapespace"
DEFAULT_FRAMES = 30
DOCUMENTS = tuple(name for name, entry in OUTPUTS.items() if entry.document)
FORMATS = tuple(OUTPUTS)
OUTPUT_SUFFIXES = {suffix: name for name, entry in OUTPUTS.items() for suffix in entry.suffixes}
TRANSPORTS = ("auto", *(name for name, entry in OUTPUTS.items() if not entry.document))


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


def _flag_type(parse: Callable[[str], Any]) -> Callable[[str], Any]:
    """The argparse type of a text parser (`whole_number`, a parameter's `parse`): its ValueError
    is argparse's one-line message (``argument --frame0: -1 is less than 0``)."""
    def flag(text: str) -> Any:
        try:
            return parse(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return flag


def _integer(minimum: int, maximum: int | None = None) -> Callable[[str], int]:
    """argparse type: an integer >= `minimum` (and <= `maximum` when given)."""
    return _flag_type(whole_number(minimum, maximum))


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


def _fps(text: str) -> float:
    """argparse type: a playback rate in (0, 1000] frames per second."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and 0 < value <= 1000):
        raise argparse.ArgumentTypeError(f"{text} is not in (0, 1000]")
    return value


def _input_flag(group: Any, parameter: Parameter, *, one_pose: bool) -> None:
    """The flag of a file input's parameter (``--frame0``): its help, parser and choices are the
    registry's (`Parameter.flag`, `one_pose`, `parse`, `choices`); `one_pose`: for encode."""
    text = parameter.one_pose if one_pose and parameter.one_pose is not None else parameter.flag
    group.add_argument(f"--{parameter.name.replace('_', '-')}", choices=parameter.choices, help=text,
                       type=None if parameter.parse is None else _flag_type(parameter.parse))


def _add_input_flags(p: argparse.ArgumentParser, *, encode: bool) -> None:
    """The files and the flags of morph and encode: the file inputs' parameters (`parameters`),
    the skeleton inputs' in one group and the mesh inputs' in another, then the spec's own
    (--weld, --align) and the service's."""
    p.add_argument("pose0", metavar="POSE0", help="mesh file (pose 0), or one .bvh / .glb / .gltf file")
    p.add_argument("pose1", metavar="POSE1", nargs="?",
                   help="the same mesh in pose 1 (omit for a .bvh, a skinned glTF or a glTF with morph targets"
                   + ("; or to encode one pose" if encode else "") + ")")
    skeleton, mesh = parameters("skeleton"), parameters("mesh")
    g = p.add_argument_group("skeleton files")
    for parameter in skeleton.values():
        if parameter.name not in mesh:
            _input_flag(g, parameter, one_pose=encode)
    m = p.add_argument_group("mesh files")
    for parameter in sorted(mesh.values(), key=lambda q: q.name in skeleton):  # both kinds' (file_type) last
        _input_flag(m, parameter, one_pose=encode)
    m.add_argument("--weld", action=argparse.BooleanOptionalAction, default=None,
                   help="merge vertices that coincide in both poses, e.g. UV seams (default: "
                   + ("on" if WELD_DEFAULT else "off") + ", as everywhere)")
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
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}",
                        help="print the version and exit")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    serve = commands.add_parser("serve", help="run the HTTP service (uvicorn, app.main:app)",
                                description="Run the HTTP service with uvicorn. Flags override the SHAPESPACE_HOST, "
                                "SHAPESPACE_PORT, SHAPESPACE_WORKERS and SHAPESPACE_LOG_LEVEL settings.")
    serve.add_argument("--host", help="address to bind (default 127.0.0.1)")
    serve.add_argument("--port", type=_integer(1), help="port (default 8000)")
    serve.add_argument("--workers", type=_integer(1), help="worker processes (default 1)")
    serve.add_argument("--log-level", choices=("critical", "error", "warning", "info", "debug", "trace"))
    serve.set_defaults(run=cmd_serve)

    morph = commands.add_parser(
        "morph", help="morph a mesh or a skeleton between two poses",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Morph between two poses and write the in-betweens.\n\n"
        "Inputs: two mesh files (OBJ, PLY, OFF, STL, GLB, glTF) of one mesh in two poses; or one .bvh\n"
        "with --frame1 (and --frame0); or one skinned .glb/.gltf with --time1 (and --time0, --animation);\n"
        "or one .glb/.gltf with morph targets (--target).\n\n"
        "Outputs (--format, else from -o's suffix; a folder or no suffix: obj):\n"
        + "".join(f"  {o.name:<7} {', '.join(o.suffixes)}: {o.summary}\n" for o in OUTPUTS.values())
        + "Streams go to -o or to stdout (default ndjson); obj with -o a folder writes one OBJ per frame there.\n\n"
        "Runs locally unless --server URL is given; the output is the same either way (over --transport\n"
        "f32, the service's default above 5,000 vertices, positions are float32).",
        epilog="examples:\n"
        "  shapespace morph hand/0.off hand/10.off --frames 60 -o hand.glb\n"
        "  shapespace morph hand/0.off hand/10.off --times 0,0.5,1 --format obj -o frames/\n"
        "  shapespace morph walk.bvh --frame0 0 --frame1 600 --frames 60 > walk.ndjson\n"
        "  shapespace morph Fox.glb --animation Walk --time0 0 --time1 0.5 -o fox.glb --server http://127.0.0.1:8000")
    _add_input_flags(morph, encode=False)
    timing = morph.add_mutually_exclusive_group()
    timing.add_argument("--frames", type=_integer(2),
                        help=f"k frames at t = i / (k - 1) (default {DEFAULT_FRAMES})")
    timing.add_argument("--times", type=_times, help="explicit morph times in [0, 1], comma-separated: 0,0.25,1")
    morph.add_argument("--method", default=DEFAULT_METHOD, choices=tuple(METHODS),
                       help=f"mesh method (default {DEFAULT_METHOD}): " + "; ".join(
                           f"{m.name}: {m.summary}" for m in METHODS.values()))
    options = morph.add_argument_group("mesh method options (default: the method's own)")
    for option in OPTIONS.values():
        users = ", ".join(m.name for m in METHODS.values() if option in m.options)
        options.add_argument(f"--{option.name.replace('_', '-')}", dest=option.name, type=_integer(option.minimum, option.maximum),
                             help=f"{option.help}; {option.minimum}..{option.maximum}, default {option.default} "
                             f"(methods {users})")
    morph.add_argument("--intersections", action="store_true",
                       help="mesh: report every frame's face pairs that pass through each other and those neither "
                       "pose has, and a summary at the end (json, ndjson, sse) or in the animation's extras (glb, "
                       "gltf); a summary line on stderr (default: off)")
    morph.add_argument("--avoid-intersections", action="store_true",
                       help="mesh: blend each frame toward linear interpolation around the faces where it passes "
                       "through itself and linear interpolation does not, by the least amount that clears them "
                       "(default: off)")
    morph.add_argument("--fps", type=_fps, default=30.0, help="glTF playback rate: frame i at i / fps s (default 30)")
    morph.add_argument("--timeline", choices=TIMELINES, default="uniform",
                       help="where frame i sits on the clip: uniform (i / fps, the default) or times "
                       "(times[i] * (k - 1) / fps); the clip lasts k / fps, the last frame held for 1 / fps")
    morph.add_argument("--interpolation", choices=INTERPOLATIONS, default=None,
                       help="between frames of glb/gltf output (default STEP for meshes, LINEAR for skeletons)")
    morph.add_argument("--name", default=DEFAULT_ANIMATION,
                       help=f"the animation's name in glb/gltf output and every header (default {DEFAULT_ANIMATION})")
    morph.add_argument("--format", choices=FORMATS, help="output format (see above)")
    morph.add_argument("-o", "--output", metavar="OUT", help="output file (every format but obj) or folder (obj); "
                       "streams go to stdout without it")
    morph.add_argument("--transport", choices=TRANSPORTS, default="auto",
                       help="--server stream format: auto (f32 above 5,000 vertices, else ndjson), "
                       + ", ".join(TRANSPORTS[1:]))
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

    warm = commands.add_parser(
        "warmup", help="compile the kernels into numba's cache once, so that no later start waits for them",
        description="Compile every numba kernel into numba's cache (NUMBA_CACHE_DIR, else beside the installed "
        "package): about 20 s once after an install; every later serve, morph or encode loads them in under a second.")
    warm.set_defaults(run=cmd_warmup)
    return parser


# -- inputs -------------------------------------------------------------------------------------


FLAGS = {name for kind in ("mesh", "skeleton") for name in parameters(kind)}
"""the file inputs' parameters: each is a flag of its name (``file_type``: ``--file-type``)"""
POSITIONAL = tuple(entry for entry in INPUTS.values() if len(entry.files) <= 2)
"""the inputs whose files POSE0 [POSE1] can be (binary arrays come in three parts: faces and two poses)"""

_ONE_POSE = "one mesh file is one pose; give POSE1 too (or a .glb/.gltf with morph targets)"
_BVH_FRAMES = "--frame0/--frame1 are BVH frames; a skinned glTF takes --time0/--time1 (seconds)"
REFUSED: dict[str, tuple[tuple[frozenset[str], str], ...]] = {
    "bvh": ((frozenset({"time0", "time1", "animation", "target"}),
             "a BVH takes --frame0/--frame1, not --time0/--time1/--animation/--target"),),
    "skin": ((frozenset({"frame0", "frame1"}), _BVH_FRAMES),
             (frozenset({"target"}), "--target (morph targets) and --time0/--time1 (a skin) exclude each other")),
    "morph-targets": ((frozenset({"frame0", "frame1"}), _BVH_FRAMES),),
    "mesh-files": ((frozenset({"frame0", "frame1", "time0", "time1", "animation", "target"}), _ONE_POSE),),
}
"""input -> the flags it refuses when one file is that input, and why, in the order they are
checked (two files take none of them, --file-type aside; --mesh is let through)"""
UNPOSED = {
    "bvh": "give --frame1 (and --frame0, default 0): the BVH frames of the two poses",
    "skin": "give --time1 (and --time0, default 0): the animation times of the two poses",
    "mesh-files": _ONE_POSE,
}
"""input -> what a morph of one file of it lacks when the flags give it one pose only"""


@dataclass
class Inputs:
    """What the positional files and flags describe, for the local run and the client alike.

    ``input`` is the file input of `shapespace.io.inputs` that reads them (`choose_input`'s);
    ``paths`` the files by the input field they go in (``pose0``, ``pose1``, ``model``, ``bvh``);
    ``params`` that input's parameters as the flags give them (None: not given).
    """

    input: Input
    paths: dict[str, Path]
    params: dict[str, Any]

    @property
    def kind(self) -> str:
        """mesh or skeleton."""
        return self.input.kind

    def value(self, name: str) -> Any:
        """The parameter `name` as given, else the input's default for it (None for a required one)."""
        given = self.params[name]
        return next(p.default for p in self.input.parameters if p.name == name) if given is None else given

    def uploads(self) -> dict[str, Upload]:
        """The files by field, read from disk."""
        return {name: Upload(name, path.name, path.read_bytes(), path.resolve().parent)
                for name, path in self.paths.items()}


def _suffix(path: Path, file_type: str | None = None) -> str:
    return (file_type or path.suffix.lower().lstrip(".")).lower()


def _existing(name: str, label: str) -> Path:
    path = Path(name)
    if not path.exists():
        raise CLIError(f"{label} {name}: no such file")
    if not path.is_file():
        raise CLIError(f"{label} {name}: not a file")
    return path


def _own(entry: Input) -> set[str]:
    """The parameters of `entry` but the files' format (``file_type``, which most inputs take)."""
    return {p.name for p in entry.parameters} - {FILE_TYPE.name}


def _readers(count: int, suffix: str) -> list[Input]:
    """The inputs `count` positional files can be, the first with the format `suffix`: for two
    files the input of two; for one, the inputs of one file that take the suffix, else the
    inputs of two that take it (one pose)."""
    if count == 2:
        return [entry for entry in POSITIONAL if len(entry.files) == 2]
    single = [entry for entry in POSITIONAL if len(entry.files) == 1 and suffix in entry.suffixes]
    return single or [entry for entry in POSITIONAL if len(entry.files) == 2 and suffix in entry.suffixes]


def choose(args: argparse.Namespace, *, encode: bool = False) -> Inputs:
    """Which input the files and flags describe (see the module docstring): the files go in the
    fields of the inputs they can be (`_readers`); a file that two kinds read (a glTF) is a
    skeleton when a flag of the skeleton input's own is given, else a mesh; `choose_input` picks
    the input of those fields and kind. CLIError when that is unclear or the flags do not fit it."""
    paths = [_existing(args.pose0, "POSE0"), *([_existing(args.pose1, "POSE1")] if args.pose1 else [])]
    given = {name for name in FLAGS - {FILE_TYPE.name} if getattr(args, name) is not None}
    readers = _readers(len(paths), _suffix(paths[0], args.file_type))
    if not readers:
        raise CLIError(f"{paths[0]}: cannot tell what this is from its name; give a mesh ({', '.join(MESH_FORMATS)}, "
                       "or --file-type), a .bvh, or a .glb/.gltf")
    kinds = {entry.kind: entry for entry in readers}
    kind = readers[0].kind if len(kinds) == 1 else "skeleton" if given & _own(kinds["skeleton"]) else "mesh"
    fields = readers[0].files[:len(paths)]
    chosen = choose_input(kind, fields)
    _check_flags(chosen, paths, given, encode=encode, file_type=args.file_type)
    return Inputs(chosen, dict(zip(fields, paths)), {p.name: getattr(args, p.name) for p in chosen.parameters})


def _check_flags(chosen: Input, paths: list[Path], given: set[str], *, encode: bool, file_type: str | None) -> None:
    """CLIError, in the command line's words, when the flags `given` (the input parameters but
    --file-type) do not fit the input `chosen` for the files, or a morph would have one pose."""
    if len(paths) == 2:
        if given:
            raise CLIError("two files are one mesh in two poses: --frame0/--frame1, --time0/--time1, --animation "
                           "--target and --mesh go with a single file")
        for path in paths:
            if _suffix(path, file_type) not in chosen.suffixes:
                raise CLIError(f"{path}: not a mesh file (give {', '.join(chosen.suffixes)}, or --file-type)")
        return
    for refused, why in REFUSED[chosen.name]:
        if given & refused:
            raise CLIError(f"{paths[0]}: {why}")
    one_pose = len(paths) < len(chosen.files) or any(p.required and p.default is None and p.name not in given
                                                     for p in chosen.parameters)
    if one_pose and not encode:
        raise CLIError(f"{paths[0]}: {UNPOSED[chosen.name]}")


def _options(args: argparse.Namespace) -> dict[str, int]:
    """The mesh method options given as flags (absent: the registry's defaults)."""
    return {name: getattr(args, name) for name in OPTIONS if getattr(args, name, None) is not None}


def read_spec(inputs: Inputs, args: argparse.Namespace, *, encode: bool = False) -> MeshSpec | SkeletonSpec:
    """The spec of the files and flags, read by the same file inputs the service uses."""
    spec = read_with(inputs.input, inputs.uploads(), inputs.params, Limits.local(os.environ), need_pose1=not encode)
    if inputs.kind == "skeleton":
        return replace(spec, align=args.align)
    weld = WELD_DEFAULT if args.weld is None else args.weld
    return replace(spec, method=getattr(args, "method", DEFAULT_METHOD), align=args.align, weld=weld,
                   options=_options(args), intersections=bool(getattr(args, "intersections", False)),
                   avoid_intersections=bool(getattr(args, "avoid_intersections", False)))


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

    @contextlib.contextmanager
    def waiting(self, what: str, tick: float = 0.5) -> Iterator[None]:
        """While the body runs, a line saying `what` is awaited and for how long, redrawn every
        `tick` seconds (a document from the service: its frames cannot be counted here)."""
        if not self.enabled:
            yield
            return
        done = threading.Event()

        def draw() -> None:
            while not done.wait(tick):
                elapsed = time.monotonic() - self.start
                if elapsed >= self.delay:
                    self.stream.write(f"\r\033[K{self.label}: {what} ... {elapsed:.0f} s")
                    self.stream.flush()
                    self._drawn = True

        drawer = threading.Thread(target=draw, name="shapespace-progress", daemon=True)
        drawer.start()
        try:
            yield
        finally:
            done.set()
            drawer.join()
            self.close()


# -- running a morph --------------------------------------------------------------------------


def _client() -> ModuleType:
    """The Python client, `shapespace_client`, which --server runs through; CLIError (exit
    status 2) when it is not installed."""
    try:
        import shapespace_client
    except ImportError:
        raise CLIError("--server needs the Python client: pip install -e clients/python") from None
    return shapespace_client


def _client_call(client: Any, inputs: Inputs, args: argparse.Namespace, transport: str):
    """The client's morph stream for the inputs (the same files, flags and defaults as locally)."""
    timing: dict[str, Any] = {"frames": _frame_count(args)} if args.times is None else {"times": args.times}
    clip = {"timeline": args.timeline, "interpolation": args.interpolation, "name": args.name}
    common = {"align": bool(args.align), "fps": float(args.fps), "format": transport, **timing, **clip}
    if inputs.kind == "mesh":
        weld = WELD_DEFAULT if args.weld is None else args.weld
        mesh = {"method": args.method, "weld": weld, "file_type": inputs.params["file_type"], **_options(args),
                "intersections": bool(args.intersections), "avoid_intersections": bool(args.avoid_intersections),
                **common}
        if "pose1" in inputs.paths:
            return client.morph_mesh_files(inputs.paths["pose0"], inputs.paths["pose1"], **mesh)
        return client.morph_mesh_files(inputs.paths["model"], target=inputs.value("target"),
                                       mesh=inputs.params.get("mesh"), **mesh)
    if "bvh" in inputs.paths:
        return client.morph_skeleton_file(inputs.paths["bvh"], frame0=inputs.value("frame0"),
                                          frame1=inputs.params["frame1"], **common)
    return client.morph_skeleton_file(inputs.paths["model"], time0=inputs.value("time0"), time1=inputs.params["time1"],
                                      animation=inputs.params["animation"], **common)


def _frame_count(args: argparse.Namespace) -> int:
    return args.frames if args.frames is not None else DEFAULT_FRAMES


def _output_format(args: argparse.Namespace) -> str:
    if args.format:
        return args.format
    if args.output is None:
        return "ndjson"
    out = Path(args.output)
    suffix = out.suffix.lower()
    if suffix in OUTPUT_SUFFIXES:
        return OUTPUT_SUFFIXES[suffix]
    if _is_folder(args.output):
        return "obj"
    raise CLIError(f"-o {args.output}: cannot tell the format from the suffix {suffix}; give --format "
                   f"({', '.join(FORMATS)})")


def cmd_morph(args: argparse.Namespace) -> int:
    """``shapespace morph``: see the module docstring."""
    inputs = choose(args)
    fmt = _output_format(args)
    if fmt in DOCUMENTS and not args.output and sys.stdout.isatty():
        raise CLIError(f"{fmt} is a binary/large document: give -o FILE (or redirect stdout)")
    if inputs.kind == "skeleton" and (args.method != DEFAULT_METHOD or _options(args) or args.weld is not None
                                      or args.file_type or args.intersections or args.avoid_intersections):
        raise CLIError("--method, the method options, --weld, --file-type, --intersections and --avoid-intersections "
                       "are mesh options; the input is a skeleton")
    total = _frame_count(args) if args.times is None else len(args.times)
    progress = Progress(total, "morph", enabled=False if args.quiet else None)
    try:
        if args.server:
            _morph_remote(args, inputs, fmt, progress)
        else:
            _morph_local(args, inputs, fmt, progress)
    finally:
        progress.close()
    return 0


def _morph_local(args, inputs: Inputs, fmt: str, progress: Progress) -> None:
    """The morph in this process: the job's document (`MorphJob.render`), or its header and
    batches through the output's encoder; the bar counts the frames the job decodes."""
    spec = read_spec(inputs, args)
    clip = (args.timeline, args.interpolation, args.name)
    timing = Timing(_frame_count(args), None, float(args.fps), *clip) if args.times is None else \
        Timing(None, tuple(args.times), float(args.fps), *clip)
    build = mesh_job if inputs.kind == "mesh" else skeleton_job
    job = build(spec, timing, fmt, Limits.local(os.environ), on_decode=progress.update)
    summary = (lambda: None) if job.contacts is None else job.contacts.summary
    if fmt in DOCUMENTS:
        _write_bytes(args.output, job.render())
    else:
        _write_frames(fmt, args.output, job.header(), job.batches(), summary)
    _say_intersections(summary(), int(job.times.size), progress)


def _morph_remote(args, inputs: Inputs, fmt: str, progress: Progress) -> None:
    """The morph on the service: its document, or its stream's frames through the output's
    encoder, as a local run writes its batches."""
    with _client().Client(args.server, args.api_key, timeout=args.timeout) as client:
        stream = _client_call(client, inputs, args, args.transport)
        if fmt in DOCUMENTS:
            with progress.waiting(f"the service decodes {progress.total} frames into a {fmt} document"):
                data = stream.download(fmt)
            _write_bytes(args.output, data)
            extras = Container(data, f"morph.{fmt}", None).raw["animations"][-1].get("extras") or {}
            _say_intersections(extras.get("shapespace", {}).get("intersections"), _frame_count(args)
                               if args.times is None else len(args.times), progress)
            return
        with stream:
            _write_frames(fmt, args.output, _with_uvs(fmt, inputs, args, stream.header), _received(stream, progress),
                          lambda: stream.intersections)
        _say_intersections(stream.intersections, stream.frames_read, progress)


def _say_intersections(summary: dict[str, Any] | None, frames: int, progress: Progress) -> None:
    """The intersections report's summary as one line on stderr (nothing when none was asked for)."""
    if summary is None:
        return
    progress.close()
    ends = summary["ends"]
    added = (f"{summary['frames_with_new']} of {frames} frames have face pairs through each other that neither pose "
             f"has (most {summary['most_new']}, first at frame {summary['frame_most_new']})"
             if summary["frames_with_new"] else f"no frame of {frames} has face pairs through each other that "
             "neither pose has")
    print(f"{PROG} morph: intersections: {added}; pose0 has {ends[0]}, pose1 {ends[1]}", file=sys.stderr)


def _with_uvs(fmt: str, inputs: Inputs, args, header: dict) -> dict:
    """The server's header with what the output adds for the UVs of the pose0 mesh file (the obj
    output's ``vt``: `Output.header`), read here from the file as a local run reads it."""
    entry = OUTPUTS[fmt]
    if entry.header is None or inputs.kind != "mesh" or set(inputs.paths) - {"pose0", "pose1"}:
        return header
    path = inputs.paths["pose0"]
    try:
        _, _, uvs = read_textured_mesh(path.read_bytes(), filename=path.name, file_type=args.file_type,
                                       base_dir=path.parent)
    except (OSError, ShapeSpaceError, ValueError) as exc:
        raise CLIError(f"{path}: {exc}") from None
    return header if uvs is None else {**header, **entry.header(uvs)}


def _received(frames: Iterator[Any], progress: Progress) -> Iterator[Batch]:
    """The client's frames (`shapespace_client.Frame`) as batches of one, counted on the bar as
    each is written."""
    for f in frames:
        rotations = None if f.orientations is None else f.orientations[None]
        yield Batch(f.index, np.array([f.t]), f.positions[None], rotations, None if f.report is None else (f.report,))
        progress.update()


# -- writers ------------------------------------------------------------------------------------


def _write_bytes(output: str | None, data: bytes) -> None:
    if output is None:
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return
    Path(output).write_bytes(data)


def _is_folder(output: str) -> bool:
    """-o names a folder: an existing one, a name ending in a separator, or a name without a suffix."""
    return Path(output).is_dir() or not Path(output).suffix or output.endswith(("/", os.sep))


def _write_frames(fmt: str, output: str | None, header: dict, batches: Iterator[Batch],
                  summary: Callable[[], dict | None]) -> None:
    """A stream output's records to `output` (None: stdout), or for obj with a folder one file a frame;
    `summary()`, once the batches are drained: the intersections summary of the end record, or None."""
    if fmt == "obj" and output is not None and _is_folder(output):
        _write_obj_folder(Path(output), header, batches)
    else:
        _write_stream(OUTPUTS[fmt].encoder(), output, header, batches, summary)


def _write_stream(encoder: Any, output: str | None, header: dict, batches: Iterator[Batch],
                  summary: Callable[[], dict | None]) -> None:
    """The records of a stream format, as the service sends them: header, each frame
    (`stream_bytes`), end (with `summary()`)."""
    stream = sys.stdout.buffer if output is None else open(output, "wb")
    try:
        stream.write(encoder.header(header))
        count = 0
        for batch in batches:
            stream.write(stream_bytes(encoder, batch))
            count += batch.times.size
        stream.write(encoder.end(count, summary()))
        stream.flush()
    finally:
        if output is not None:
            stream.close()


def _write_obj_folder(folder: Path, header: dict, batches: Iterator[Batch]) -> None:
    """One OBJ per frame, ``frame_0000.obj``...: the OBJ output's object of each frame, alone."""
    if folder.exists() and not folder.is_dir():
        raise CLIError(f"-o {folder}: exists and is not a folder (obj output writes one file per frame)")
    folder.mkdir(parents=True, exist_ok=True)
    width = max(4, len(str(max(int(header.get("frames", 1)) - 1, 0))))
    for batch in batches:
        for i, t in enumerate(batch.times):
            index = batch.start + i
            text = frame_text(index, float(t), batch.positions[i], header)
            (folder / f"frame_{index:0{width}d}.obj").write_text(text)


# -- encode -------------------------------------------------------------------------------------


def cmd_encode(args: argparse.Namespace) -> int:
    """``shapespace encode``: the shape-space point as the service's encode JSON."""
    inputs = choose(args, encode=True)
    spec = read_spec(inputs, args, encode=True)
    model = inputs.uploads().get("model") if inputs.kind == "mesh" and inputs.params.get("target") is None else None
    if model is not None and Container(model.data, model.filename, model.origin).items("skins"):
        print(f"{PROG} encode: note: {model.filename} has a skin; this is the point of its mesh, --time0 S gives its "
              "skeleton's at S seconds", file=sys.stderr)
    if args.server:
        with _client().Client(args.server, args.api_key, timeout=args.timeout) as client:
            if inputs.kind == "mesh":
                result = client.encode_mesh(spec.faces, spec.pose0, spec.pose1, align=spec.align, weld=spec.weld)
            else:
                result = client.encode_skeleton(spec.parents, spec.pose0, spec.pose1, names=spec.names,
                                                align=spec.align)
    else:
        encode = mesh_encoding if inputs.kind == "mesh" else skeleton_encoding
        result = encode(spec, Limits.local(os.environ))
    if args.pretty:
        text = json.dumps(json_ready(result), indent=2).encode() + b"\n"
    else:
        text = orjson.dumps(result, option=orjson.OPT_SERIALIZE_NUMPY) + b"\n"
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


def cmd_warmup(args: argparse.Namespace) -> int:
    """``shapespace warmup``: `shapespace.warmup.warm_up`, which fills numba's cache, timed."""
    print(f"{PROG} warmup: kernels ready in {warm_up():.2f} s", file=sys.stderr)
    return 0


# -- errors and the entry point -------------------------------------------------------------------


def _one_line(text: str) -> str:
    return " ".join(str(text).split()) or "failed"


LIMIT_SLUGS = ("limit-exceeded", "output-too-large", "work-budget-exceeded")
"""The service's problem types of a request over one of its limits."""


def _raise_it(message: str, *, local: bool) -> str:
    """What to change for a run over a limit: the setting the message names, as its variable."""
    setting = re.search(r"\((max_[a-z_]+)\)", message)
    if setting is None:
        return ""
    variable = setting_variable(setting.group(1))
    if local:
        return f"; local runs have no limit but the ones set: raise or unset {variable}"
    return f"; this is the service's limit: raise {variable} where it runs, or run without --server"


def exit_status(exc: BaseException) -> tuple[int, str]:
    """(exit status, one-line message) for an exception: 2 for bad input, 1 otherwise."""
    if isinstance(exc, CLIError):
        return exc.code, str(exc)
    if isinstance(exc, FileNotFoundError):
        return 2, f"{exc.filename}: no such file"
    if isinstance(exc, LimitExceededError):
        return 2, f"{exc}{_raise_it(str(exc), local=True)}"
    if isinstance(exc, ShapeSpaceError):
        return 2, str(exc)
    if isinstance(exc, FileFormatError):
        return 2, f"{exc.field}: {exc}" if exc.field else str(exc)
    client = sys.modules.get("shapespace_client")
    if client is not None and isinstance(exc, client.APIError):
        where = "" if exc.is_client_error else f"the service answered {exc.status} {exc.title}: "
        detail = exc.detail or exc.title
        hint = _raise_it(detail, local=False) if exc.slug in LIMIT_SLUGS else ""
        return (2 if exc.is_client_error else 1), where + detail + hint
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
