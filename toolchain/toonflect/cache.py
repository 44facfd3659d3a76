"""The content-addressed compile cache (build/cache, or $TOONFLECT_CACHE_DIR).

Contract
- A key is the SHA-256 of everything that decides an output: the flattened source (its
  include closure and defines are in the text), the stage, the operation and its options, and
  the versions of every tool involved. Same key, same bytes.
- An entry is one JSON file `<key[:2]>/<key>.json` holding its payload and the payload's own
  SHA-256. Writes go to a temporary file in the same folder and are renamed into place, so a
  killed build leaves either no entry or a whole one, and two builds sharing a cache at once
  at worst both compute the same entry and one rename wins.
- An entry that does not parse or whose checksum does not match, or is of the wrong kind (a
  folder where the entry's file should be, a file where its shard folder should be), is
  counted as corrupt, deleted, and recomputed: the cache never returns bad data.
- A cache that cannot be used (its folder is a file, read-only, full, not readable) is not an
  error: the build goes on without it after one `toonflect: warning:` line naming the path
  and the system's reason. Outputs are the same either way.
"""
from __future__ import annotations

import errno
import hashlib
import json
import os
import shutil
import tempfile
import threading
from pathlib import Path

from .errors import warn
from .paths import display


def key_of(material: dict) -> str:
    return hashlib.sha256(json.dumps(material, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _digest(payload) -> str:
    return hashlib.sha256(json.dumps(payload, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


_OFF: dict[str, str] = {}           # cache root -> why it is not used, for this process
_OFF_LOCK = threading.Lock()


class Cache:
    def __init__(self, root: Path):
        self.root = Path(root)
        self.hits = 0
        self.misses = 0
        self.corrupt = 0

    def _path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    @property
    def off(self) -> str | None:
        """Why the cache is not used (None: it is). Once off, off for the whole process."""
        return _OFF.get(str(self.root))

    def _disable(self, e: OSError, path: Path) -> None:
        """Go on without the cache, saying once why."""
        with _OFF_LOCK:
            if str(self.root) in _OFF:
                return
            _OFF[str(self.root)] = why = f"{display(path)}: {e.strerror or e}"
        warn(f"cache {display(self.root)} cannot be used ({why}); building without it")

    def _remove(self, path: Path) -> bool:
        """Delete an entry of the wrong kind or with bad contents; False if that failed."""
        try:
            if path.is_dir() and not path.is_symlink():
                shutil.rmtree(path)
            else:
                path.unlink()
        except FileNotFoundError:
            pass
        except OSError as e:
            self._disable(e, path)
            return False
        return True

    def get(self, key: str):
        path = self._path(key)
        if self.off is not None:
            self.misses += 1
            return None
        try:
            raw = path.read_bytes()
        except FileNotFoundError:
            self.misses += 1
            return None
        except IsADirectoryError:                # an entry of the wrong kind: removed, rebuilt
            self.corrupt += 1
            self.misses += 1
            self._remove(path)
            return None
        except NotADirectoryError:               # the shard folder is a file: put() heals it
            if not self.root.is_dir():
                self._disable(NotADirectoryError(errno.ENOTDIR, "not a folder"), self.root)
            self.misses += 1
            return None
        except OSError as e:
            self._disable(e, path)
            self.misses += 1
            return None
        try:
            entry = json.loads(raw)
            if entry.get("key") != key or entry.get("sha256") != _digest(entry["payload"]):
                raise ValueError("checksum mismatch")
        except (ValueError, KeyError, TypeError, AttributeError):
            self.corrupt += 1
            self.misses += 1
            self._remove(path)
            return None
        self.hits += 1
        return entry["payload"]

    def put(self, key: str, payload) -> None:
        if self.off is not None:
            return
        path = self._path(key)
        # key order is kept as given: a payload read back equals the one written, field order too
        data = json.dumps({"key": key, "sha256": _digest(payload), "payload": payload},
                          separators=(",", ":")).encode()
        for attempt in (0, 1):
            try:
                _put(path, data)
                return
            except (FileExistsError, NotADirectoryError, IsADirectoryError) as e:
                if attempt == 0 and self.root.is_dir():
                    # a file where the shard folder should be, or a folder where the entry should be
                    wrong = path.parent if path.parent.exists() and not path.parent.is_dir() else path
                    if wrong.exists() and self._remove(wrong):
                        self.corrupt += 1
                        continue
                self._disable(e, path)
                return
            except OSError as e:                  # read-only, full, no permission
                self._disable(e, Path(e.filename) if isinstance(e.filename, str) else path)
                return


def _put(path: Path, data: bytes) -> None:
    _replace_via_temp(path, data, ".tmp-", ".json")


def _replace_via_temp(path: Path, data: bytes, prefix: str, suffix: str, mode: int | None = None) -> None:
    """`data` into a temporary file beside `path`, renamed over it (the folder is made)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=prefix, suffix=suffix)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        if mode is not None:
            os.chmod(tmp, mode)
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
    _replace_via_temp(path, data, f".{path.name}.", ".tmp", 0o644)
    return True
