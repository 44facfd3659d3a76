"""The content-addressed compile cache (build/cache, or $TOONFLECT_CACHE_DIR).

Contract
- A key is the SHA-256 of everything that decides an output: the flattened source (its
  include closure and defines are in the text), the stage, the operation and its options, and
  the versions of every tool involved. Same key, same bytes.
- An entry is one JSON file `<key[:2]>/<key>.json` holding its payload and the payload's own
  SHA-256. Writes go to a temporary file in the same folder and are renamed into place, so a
  killed build leaves either no entry or a whole one, and two builds sharing a cache at once
  at worst both compute the same entry and one rename wins.
- An entry that does not parse or whose checksum does not match is counted as corrupt,
  deleted, and recomputed: the cache never returns bad data.
"""
from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path


def key_of(material: dict) -> str:
    return hashlib.sha256(json.dumps(material, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _digest(payload) -> str:
    return hashlib.sha256(json.dumps(payload, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


class Cache:
    def __init__(self, root: Path):
        self.root = Path(root)
        self.hits = 0
        self.misses = 0
        self.corrupt = 0

    def _path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str):
        path = self._path(key)
        try:
            raw = path.read_bytes()
        except FileNotFoundError:
            self.misses += 1
            return None
        try:
            entry = json.loads(raw)
            if entry.get("key") != key or entry.get("sha256") != _digest(entry["payload"]):
                raise ValueError("checksum mismatch")
        except (ValueError, KeyError, TypeError, AttributeError):
            self.corrupt += 1
            self.misses += 1
            try:
                path.unlink()
            except FileNotFoundError:
                pass
            return None
        self.hits += 1
        return entry["payload"]

    def put(self, key: str, payload) -> None:
        path = self._path(key)
        path.parent.mkdir(parents=True, exist_ok=True)
        # key order is kept as given: a payload read back equals the one written, field order too
        data = json.dumps({"key": key, "sha256": _digest(payload), "payload": payload},
                          separators=(",", ":")).encode()
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".json")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        except BaseException:
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass
            raise


def write_atomic(path: Path, data: bytes) -> bool:
    """Write `data` to `path` through a temporary file and a rename; returns False (and
    writes nothing) when the file already holds exactly these bytes."""
    path = Path(path)
    try:
        if path.read_bytes() == data:
            return False
    except FileNotFoundError:
        pass
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return True
