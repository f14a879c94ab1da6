"""The glTF JSON decoded into gltflib's model classes, with its types checked first.

gltflib checks very little: a string where an integer belongs would surface later as whatever
its decoder or the reader happened to raise.  So the raw JSON is first checked against the type
hints of gltflib's model fields, and a wrong type is reported with its JSON path (``accessors[3]
.count``) and what arrived.  `is_int` and `is_number` are the JSON value tests every part of the
reader uses (``true`` is not the integer 1 here).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import typing
from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import FileFormatError

ErrorFactory = Callable[..., FileFormatError]
"""``error(problem, where=None)``: the `FileFormatError` naming the file being read."""


def is_int(value: Any) -> bool:
    """Whether a JSON value is an integer (``True``/``False`` are not)."""
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


def is_number(value: Any) -> bool:
    """Whether a JSON value is a number, integer or float (``True``/``False`` are not)."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


def decode_model(raw: dict, error: ErrorFactory) -> Any:
    """gltflib's ``GLTFModel`` of the top-level JSON object ``raw``, once its types are checked.

    Omitted sparse ``byteOffset``s are filled into ``raw`` first (its one change).  gltflib is
    imported here, when a glTF file is first read, so `import shapespace.io` does not load it.
    """
    from gltflib.models import GLTFModel

    _fill_sparse_offsets(raw)
    _check_json_types(error, raw, GLTFModel, "")
    try:
        return GLTFModel.from_dict(raw)
    except Exception as exc:  # noqa: BLE001 - the model decoder raises whatever it hits
        detail = f"{type(exc).__name__}: {str(exc)[:200]}"
        raise error(f"the JSON does not have the glTF structure ({detail})") from exc


@functools.lru_cache(maxsize=None)
def _field_types(cls: type) -> dict[str, tuple[Any, bool]]:
    """Type hint of every field of a gltflib model, and whether glTF requires it (gltflib types
    required properties without ``Optional`` and gives them the default ``None``)."""
    hints = typing.get_type_hints(cls)
    fields = {}
    for f in dataclasses.fields(cls):
        hint = hints[f.name]
        fields[f.name] = (hint, f.default is None and typing.get_origin(hint) is not typing.Union and hint is not Any)
    return fields


def _check_json_types(error: ErrorFactory, value: Any, hint: Any, path: str) -> None:
    """Check the raw JSON against the types of gltflib's model fields, so that a wrong type is
    reported with its JSON path instead of as whatever the model decoder raises."""
    if value is None or hint is Any:
        return
    origin = typing.get_origin(hint)
    if origin is typing.Union:
        options = [h for h in typing.get_args(hint) if h is not type(None)]
        _check_json_types(error, value, options[0], path)
        return
    where = path or "top level"
    if origin is list:
        if not isinstance(value, list):
            raise error(f"expected an array, got {_short(value)}", where)
        (item,) = typing.get_args(hint)
        for i, element in enumerate(value):
            if element is None:
                raise error("null is not allowed in this array", f"{path}[{i}]")
            _check_json_types(error, element, item, f"{path}[{i}]")
    elif dataclasses.is_dataclass(hint):
        if not isinstance(value, dict):
            raise error(f"expected an object, got {_short(value)}", where)
        for name, (field_hint, required) in _field_types(hint).items():
            if value.get(name) is not None:
                _check_json_types(error, value[name], field_hint, f"{path}.{name}" if path else name)
            elif required:
                raise error(f"the required property '{name}' is missing", where)
    elif hint is int:
        if not is_int(value):
            raise error(f"expected an integer, got {_short(value)}", where)
    elif hint is float:
        if not is_number(value):
            raise error(f"expected a number, got {_short(value)}", where)
    elif hint is str:
        if not isinstance(value, str):
            raise error(f"expected a string, got {_short(value)}", where)
    elif hint is bool:
        if not isinstance(value, bool):
            raise error(f"expected true or false, got {_short(value)}", where)


def _fill_sparse_offsets(raw: dict) -> None:
    """gltflib types the optional sparse ``byteOffset`` as required and its decoder warns about
    every file that omits it; fill in the specification's default of 0."""
    for accessor in raw.get("accessors") or []:
        sparse = accessor.get("sparse") if isinstance(accessor, dict) else None
        if isinstance(sparse, dict):
            for part in ("indices", "values"):
                if isinstance(sparse.get(part), dict):
                    sparse[part].setdefault("byteOffset", 0)


def _short(value: Any) -> str:
    text = json.dumps(value) if isinstance(value, (dict, list, str, int, float, bool)) else repr(value)
    return text if len(text) <= 40 else text[:37] + "..."
