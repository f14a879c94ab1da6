"""The command line's input flags and its choice of input, in process (no morph is run).

The flags of ``shapespace morph`` and ``encode`` are the file inputs' parameters
(`shapespace.io.registry.parameters`): their help, parsers and choices are the registry's.
Which input the files are is `shapespace.io.inputs.choose_input`'s; the expected choices and
messages below are the ones the module docstring and the README describe.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

import pytest

from shapespace import cli
from shapespace.io.registry import INPUTS, parameters
from tests.shapes import DATA

ROOT = Path(__file__).resolve().parents[1]
HAND0, HAND10 = DATA / "meshes" / "hand" / "0.off", DATA / "meshes" / "hand" / "10.off"
CACTUS = DATA / "meshes" / "cactus" / "cactus0.ply"
BVH = DATA / "bvh" / "01_01.bvh"
CESIUM = DATA / "gltf" / "CesiumMan.glb"


def subcommand(name: str) -> argparse.ArgumentParser:
    return cli.build_parser()._subparsers._group_actions[0].choices[name]


def args(command: str, *words: object) -> argparse.Namespace:
    return cli.build_parser().parse_args([command, *map(str, words)])


def chosen(command: str, *words: object) -> tuple[str, dict[str, Path], dict]:
    inputs = cli.choose(args(command, *words), encode=command == "encode")
    return inputs.input.name, inputs.paths, inputs.params


def refused(command: str, *words: object) -> str:
    with pytest.raises(cli.CLIError) as caught:
        cli.choose(args(command, *words), encode=command == "encode")
    assert caught.value.code == 2
    return str(caught.value)


@pytest.mark.parametrize("command", ["morph", "encode"])
def test_every_input_parameter_is_a_flag_with_the_registry_help(command):
    actions = {a.dest: a for a in subcommand(command)._actions}
    for kind in ("mesh", "skeleton"):
        for name, parameter in parameters(kind).items():
            action = actions[name]
            assert action.option_strings == [f"--{name.replace('_', '-')}"]
            one_pose = command == "encode" and parameter.one_pose is not None
            assert action.help == (parameter.one_pose if one_pose else parameter.flag)
            assert action.choices == parameter.choices
            assert action.default is None  # absent: the reader's default, as for an upload


def test_the_flags_name_their_defaults_and_the_groups_their_files():
    actions = {a.dest: a for a in subcommand("morph")._actions}
    assert "(default 0)" in actions["frame0"].help and "(required)" in actions["frame1"].help
    assert "(default 0)" in actions["time0"].help and "(default 0)" in actions["animation"].help
    assert "default 0)" in actions["target"].help and "(default auto)" in actions["mesh"].help
    encode = {a.dest: a for a in subcommand("encode")._actions}
    assert encode["frame1"].help.endswith("(omit to encode one pose)")
    assert "default" not in encode["target"].help
    groups = {g.title: [a.dest for a in g._group_actions] for g in subcommand("morph")._action_groups}
    assert groups["skeleton files"] == ["frame0", "frame1", "time0", "time1", "animation"]
    assert groups["mesh files"] == ["target", "mesh", "file_type", "weld"]


@pytest.mark.parametrize("flag, text, message", [
    ("--frame0", "-1", "argument --frame0: -1 is less than 0"),
    ("--frame1", "x", "argument --frame1: 'x' is not an integer"),
    ("--time1", "-1", "argument --time1: -1 is not a time >= 0"),
    ("--time0", "abc", "argument --time0: 'abc' is not a number of seconds"),
    ("--file-type", "xyz", "argument --file-type: invalid choice: 'xyz'"),
])
def test_flag_values_are_parsed_by_the_registry_parsers(capsys, flag, text, message):
    with pytest.raises(SystemExit) as caught:
        args("morph", BVH, flag, text)
    assert caught.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith(f"shapespace morph: error: {message}") and err.count("\n") == 1


def test_flags_parse_to_the_parameter_types():
    parsed = args("morph", CESIUM, "--time0", "0.25", "--time1", "1", "--animation", "2")
    assert (parsed.time0, parsed.time1, parsed.animation) == (0.25, 1.0, "2")
    parsed = args("morph", BVH, "--frame0", "3", "--frame1", "12")
    assert (parsed.frame0, parsed.frame1) == (3, 12)


def test_the_files_and_flags_choose_the_input():
    assert chosen("morph", HAND0, HAND10) == ("mesh-files", {"pose0": HAND0, "pose1": HAND10}, {"file_type": None})
    assert chosen("morph", BVH, "--frame1", 60) == ("bvh", {"bvh": BVH}, {"frame0": None, "frame1": 60})
    assert chosen("morph", CESIUM, "--time1", 1)[:2] == ("skin", {"model": CESIUM})
    assert chosen("morph", CESIUM, "--target", 1)[0] == "morph-targets"
    assert chosen("morph", CESIUM)[0] == "morph-targets"  # a glTF without skin flags: its morph targets
    assert chosen("encode", CESIUM, "--animation", 0)[0] == "skin"  # one pose: no --time1 needed
    assert chosen("encode", HAND0) == ("mesh-files", {"pose0": HAND0}, {"file_type": None})
    assert chosen("encode", BVH, "--frame0", 10)[2] == {"frame0": 10, "frame1": None}
    name, paths, params = chosen("morph", CESIUM, "--time1", 0.5, "--file-type", "glb")
    assert params == {"time0": None, "time1": 0.5, "animation": None, "file_type": "glb"}


def test_every_input_the_files_can_be_has_its_messages():
    for entry in cli.POSITIONAL:
        assert entry.name in cli.REFUSED
        flags = {name for refused, _ in cli.REFUSED[entry.name] for name in refused}
        assert flags <= cli.FLAGS and not flags & {p.name for p in entry.parameters}
        if len(entry.files) == 2 or any(p.required and p.default is None for p in entry.parameters):
            assert entry.name in cli.UNPOSED
    assert {i.name for i in cli.POSITIONAL} == {i.name for i in INPUTS.values() if len(i.files) <= 2}


def test_flags_that_do_not_fit_the_files_are_refused_in_one_line():
    assert refused("morph", HAND0, HAND10, "--frame1", 3) == (
        "two files are one mesh in two poses: --frame0/--frame1, --time0/--time1, --animation --target and --mesh "
        "go with a single file")
    assert refused("morph", HAND0, HAND10, "--mesh", 0).startswith("two files are one mesh")
    assert refused("morph", HAND0, BVH) == (
        f"{BVH}: not a mesh file (give obj, ply, off, stl, glb, gltf, or --file-type)")
    assert refused("morph", BVH, "--time1", 1) == (
        f"{BVH}: a BVH takes --frame0/--frame1, not --time0/--time1/--animation/--target")
    assert refused("morph", BVH) == f"{BVH}: give --frame1 (and --frame0, default 0): the BVH frames of the two poses"
    assert refused("morph", CESIUM, "--frame1", 3, "--time1", 1) == (
        f"{CESIUM}: --frame0/--frame1 are BVH frames; a skinned glTF takes --time0/--time1 (seconds)")
    assert refused("morph", CESIUM, "--frame0", 0) == refused("morph", CESIUM, "--frame0", 0, "--time0", 0)
    assert refused("morph", CESIUM, "--target", 0, "--time1", 1) == (
        f"{CESIUM}: --target (morph targets) and --time0/--time1 (a skin) exclude each other")
    assert refused("morph", CESIUM, "--time0", 0) == (
        f"{CESIUM}: give --time1 (and --time0, default 0): the animation times of the two poses")
    one_pose = f"{HAND0}: one mesh file is one pose; give POSE1 too (or a .glb/.gltf with morph targets)"
    assert refused("morph", HAND0) == one_pose == refused("encode", HAND0, "--frame0", 1)
    assert refused("morph", ROOT / "README.md").startswith(f"{ROOT / 'README.md'}: cannot tell what this is")
    assert refused("morph", ROOT / "nope.off", HAND10) == f"POSE0 {ROOT / 'nope.off'}: no such file"
    assert refused("morph", HAND0, ROOT / "docs") == f"POSE1 {ROOT / 'docs'}: not a file"


def test_mesh_is_let_through_where_it_does_not_apply():
    assert chosen("morph", BVH, "--frame1", 5, "--mesh", 0)[0] == "bvh"
    assert chosen("morph", CESIUM, "--time1", 1, "--mesh", 0)[0] == "skin"
    assert chosen("encode", HAND0, "--mesh", 0)[0] == "mesh-files"


def test_the_client_is_an_installed_package(monkeypatch):
    monkeypatch.setitem(sys.modules, "shapespace_client", None)  # not installed
    with pytest.raises(cli.CLIError) as caught:
        cli._client()
    assert caught.value.code == 2 and "pip install -e clients/python" in str(caught.value)
    tree = ast.parse((ROOT / "shapespace" / "cli.py").read_text())
    assert not [node for node in ast.walk(tree) if isinstance(node, ast.Attribute) and node.attr == "path"
                and isinstance(node.value, ast.Name) and node.value.id == "sys"]


def test_the_command_without_the_client_exits_2(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "shapespace_client", None)
    assert cli.main(["encode", str(HAND0), "--server", "http://127.0.0.1:9"]) == 2
    assert capsys.readouterr().err == ("shapespace encode: error: --server needs the Python client: "
                                       "pip install -e clients/python\n")
