"""The documentation's tables of formats, methods, options, inputs and settings, made from the code.

The README and docs/api.md hold each table between ``<!-- registry:NAME -->`` and
``<!-- /registry:NAME -->``. ``python docs/tables.py`` rewrites them from `shapespace.methods`,
`shapespace.io.registry` and `app.settings.Settings` (each field's description); ``python docs/tables.py --check`` exits 1 when one is stale
(tests/test_docs.py runs it), so the docs never list a format or an option the code lacks.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's packages, from anywhere

from shapespace.io.registry import INPUTS, OUTPUTS, PLURAL
from shapespace.methods import DEFAULT_METHOD, METHODS, OPTIONS

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = (ROOT / "README.md", ROOT / "docs" / "api.md")


def formats() -> str:
    rows = ["| format | content type | kind | what |", "|---|---|---|---|"]
    for o in OUTPUTS.values():
        media = f"`{o.media_type}`" + (f" (also {', '.join(f'`{a}`' for a in o.aliases)})" if o.aliases else "")
        rows.append(f"| `{o.name}` | {media} | {'document' if o.document else 'stream'} | {o.summary} |")
    return "\n".join(rows)


def methods() -> str:
    rows = ["| method | what it is | options |", "|---|---|---|"]
    for m in METHODS.values():
        name = f"`{m.name}`" + (" (default)" if m.name == DEFAULT_METHOD else "")
        rows.append(f"| {name} | {m.summary} | {', '.join(f'`{o.name}`' for o in m.options) or 'none'} |")
    return "\n".join(rows)


def options() -> str:
    rows = ["| option | default | range | what | methods |", "|---|---:|---|---|---|"]
    for o in OPTIONS.values():
        users = ", ".join(f"`{m.name}`" for m in METHODS.values() if o in m.options)
        rows.append(f"| `{o.name}` | {o.default:,} | {o.minimum:,} to {o.maximum:,} | {o.help} | {users} |")
    return "\n".join(rows)


def _default(parameter) -> str:
    if parameter.default is not None:
        return f"`{parameter.default}`"
    return "required" if parameter.required else "from the file name"


def inputs() -> str:
    rows = ["| endpoint | file fields | suffixes | what | parameters (default) |", "|---|---|---|---|---|"]
    for i in INPUTS.values():
        params = ", ".join(f"`{p.name}` ({_default(p)})" for p in i.parameters)
        fields = " and ".join(f"`{f}`" for f in i.files)
        rows.append(f"| `/v1/{PLURAL[i.kind]}/morph` | {fields} | {', '.join(i.suffixes)} | {i.summary} | {params} |")
    return "\n".join(rows)


def _setting_default(value) -> str:
    if isinstance(value, bool):
        return f"`{'true' if value else 'false'}`"
    if isinstance(value, list):
        return "none" if not value else f"`{','.join(map(str, value))}`"
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, int) and value >= 1 << 20 and value % (1 << 20) == 0:
        unit, size = ("GiB", value >> 30) if value % (1 << 30) == 0 else ("MiB", value >> 20)
        return f"`{value}` ({size} {unit})"
    return f"`{value}`"


def settings() -> str:
    from app.settings import Settings

    rows = ["| variable | default | meaning |", "|---|---|---|"]
    for name, field in Settings.model_fields.items():
        assert field.description, f"Settings.{name} has no description"
        rows.append(f"| `SHAPESPACE_{name.upper()}` | {_setting_default(field.default)} | {field.description} |")
    return "\n".join(rows)


TABLES = {"formats": formats, "methods": methods, "options": options, "inputs": inputs, "settings": settings}
BLOCK = re.compile(r"(<!-- registry:(\w+) -->\n)(?:.*?\n)?(<!-- /registry:\2 -->)", re.S)


def rewrite(text: str) -> str:
    """`text` with every marked table made anew."""
    return BLOCK.sub(lambda m: m.group(1) + TABLES[m.group(2)]() + "\n" + m.group(3), text)


def main(argv: list[str]) -> int:
    stale = []
    for path in DOCUMENTS:
        text = path.read_text()
        fresh = rewrite(text)
        if fresh != text:
            stale.append(path.relative_to(ROOT))
            if "--check" not in argv:
                path.write_text(fresh)
    if stale and "--check" in argv:
        print(f"stale registry tables in {', '.join(map(str, stale))}: run python docs/tables.py", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
