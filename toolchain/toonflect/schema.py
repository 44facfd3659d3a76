"""Reading declarative files (TOML recipes, target definitions) against their JSON Schemas.

Every problem becomes one `UsageError` line naming the file and the field, e.g.
`shaders/toon/technique.toml: features.outline.values: [] should be non-empty`; TOML syntax
errors name the line and column that tomllib reports.
"""
from __future__ import annotations

import functools
import json
import tomllib
from pathlib import Path

from .errors import UsageError
from .paths import ROOT, cache_dir, display

SCHEMA_DIR = ROOT / "docs" / "schemas"


@functools.cache
def load_schema(name: str) -> dict:
    return json.loads((SCHEMA_DIR / f"{name}.schema.json").read_text())


@functools.cache
def _validator(schema_name: str):
    import jsonschema
    return jsonschema.Draft202012Validator(load_schema(schema_name))


def field_path(parts) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "(top level)"


def validate(data, schema_name: str, where: str) -> None:
    """Validate `data`; a document already found valid against the same schema text is not
    validated again (the verdict is cached by content), which keeps a no-op build fast."""
    from .cache import Cache, key_of
    cache = Cache(cache_dir())
    key = key_of({"op": "schema-valid", "schema": (SCHEMA_DIR / f"{schema_name}.schema.json").read_text(), "data": data})
    if cache.get(key) is not None:
        return
    import jsonschema
    validator = _validator(schema_name)
    errors = sorted(validator.iter_errors(data), key=lambda e: (list(map(str, e.absolute_path)), e.message))
    if errors:
        e = jsonschema.exceptions.best_match(errors)
        raise UsageError(f"{where}: {field_path(e.absolute_path)}: {e.message}")
    cache.put(key, True)


def load_toml(path: Path, schema_name: str) -> dict:
    where = display(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UsageError(f"{where}: no such file") from None
    except UnicodeDecodeError as e:
        raise UsageError(f"{where}: not UTF-8 text ({e.reason})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise UsageError(f"{where}: TOML syntax error: {e}") from None
    validate(data, schema_name, where)
    return data
