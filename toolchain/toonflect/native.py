"""Client for `toonflect-native` (toolchain/native/): glslang, SPIRV-Tools and naga in-process.

One `toonflect-native serve` process per worker; each reads one JSON request per line and
writes one JSON response per line (docs/native-protocol.md). `NativePool.run` spreads a list
of requests over the workers (one feeding thread per worker, pulling from a shared queue so
slow requests do not hold up the rest) and returns the responses in request order.

Standard library only.
"""
from __future__ import annotations

import base64
import functools
import itertools
import json
import os
import select
import subprocess
import tempfile
import threading
from pathlib import Path

__all__ = ["NativeError", "native_binary", "versions", "NativePool", "encode_spirv", "decode_spirv"]

_ROOT = Path(__file__).resolve().parents[2]
_DEFAULT_BINARY = _ROOT / "toolchain" / "native" / "target" / "release" / "toonflect-native"
# A request that takes longer than this is treated as a hung worker (killed, reported).
DEFAULT_TIMEOUT_S = 300.0


# TOONFLECT_TIMINGS=FILE: every request asks the server for its timings ("timing": true);
# each answer's server times and its send / receive times (time.perf_counter(), the clock
# other processes on this machine share) are recorded, with the marks the build adds
# (`mark`), and written to FILE as JSON when the process exits (bench/bench_build.py's
# phase table). The outputs are the same.
TIMINGS_FILE = os.environ.get("TOONFLECT_TIMINGS") or None
_records: list[dict] = []
_marks: list[tuple[str, float]] = []


def mark(name: str) -> None:
    """Note that the build reached `name` now (only when TOONFLECT_TIMINGS is set)."""
    if TIMINGS_FILE:
        import time
        _marks.append((name, time.perf_counter()))


def _record(worker: int, req: dict, resp: dict, sent: float, received: float, started: float | None) -> None:
    rec = {"worker": worker, "op": req.get("op"), "targets": req.get("targets"), "sent": sent, "received": received,
           "started": started, "time_ms": resp.get("time_ms"), "timings_ms": resp.get("timings_ms")}
    if req.get("op") == "batch":
        rec["inner"] = [{"op": q.get("op"), "source": q.get("source", "")[:20], "time_ms": a.get("time_ms")}
                        for q, a in zip(req.get("requests", []), resp.get("responses", []))]
    _records.append(rec)


def _write_timings() -> None:
    try:
        Path(TIMINGS_FILE).write_text(json.dumps({"records": _records, "marks": _marks}))
    except OSError:
        pass


if TIMINGS_FILE:
    import atexit
    atexit.register(_write_timings)


def _timed(req: dict) -> dict:
    if not TIMINGS_FILE:
        return req
    req = dict(req, timing=True)
    if req.get("op") == "batch":
        req["requests"] = [dict(q, timing=True) for q in req.get("requests", [])]
    return req


def _now() -> float:
    import time
    return time.perf_counter()


class NativeError(Exception):
    """The native binary is missing, crashed, hung, or broke the protocol."""


def native_binary() -> Path:
    """$TOONFLECT_NATIVE, else toolchain/native/target/release/toonflect-native."""
    env = os.environ.get("TOONFLECT_NATIVE")
    return Path(env) if env else _DEFAULT_BINARY


def _checked_binary() -> Path:
    path = native_binary()
    if not path.is_file() or not os.access(path, os.X_OK):
        raise NativeError(
            f"toonflect-native not found at {path}: run `make setup` to build it "
            "(or set $TOONFLECT_NATIVE to a built binary)"
        )
    return path


@functools.lru_cache(maxsize=None)
def _versions_of(path: str) -> dict:
    try:
        proc = subprocess.run([path, "version"], capture_output=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise NativeError(f"`{path} version` failed: {e}") from None
    if proc.returncode != 0:
        raise NativeError(
            f"`{path} version` exited with {proc.returncode}: {proc.stderr.decode(errors='replace').strip()}"
        )
    try:
        return json.loads(proc.stdout)
    except ValueError:
        raise NativeError(f"`{path} version` printed no JSON: {proc.stdout[:200]!r}") from None


def versions() -> dict:
    """Exact tool versions (glslang, spirv_tools, naga, native, ...), cached per binary."""
    return dict(_identity(str(_checked_binary()))["versions"])


def encode_spirv(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


def decode_spirv(text: str) -> bytes:
    return base64.b64decode(text)


def _describe(req: dict) -> str:
    what = f"id={req.get('id')!r} op={req.get('op')!r}"
    for key in ("name", "stage", "targets", "entry"):
        if key in req:
            what += f" {key}={req[key]!r}"
    return what


class _Worker:
    """One `toonflect-native serve` process, started on first use and after a crash."""

    def __init__(self, index: int, timeout: float | None):
        self.index = index
        self.timeout = timeout
        self.proc: subprocess.Popen | None = None
        self._stderr = None
        self._buf = b""
        self._primed: dict | None = None     # a request sent ahead whose answer is unread
        self._started: float | None = None    # when the process was started (TOONFLECT_TIMINGS)
        self._sent = 0.0
        self._primed_sent = 0.0

    def _start(self) -> None:
        path = _checked_binary()
        self._started = _now() if TIMINGS_FILE else None
        self._stderr = tempfile.TemporaryFile()
        try:
            self.proc = subprocess.Popen(
                [str(path), "serve"],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=self._stderr,
                bufsize=0,
            )
        except OSError as e:
            self.proc = None
            raise NativeError(f"could not start {path}: {e}") from None
        self._buf = b""

    def _stderr_tail(self) -> str:
        if self._stderr is None:
            return ""
        try:
            self._stderr.seek(0)
            data = self._stderr.read()[-2000:]
        except (OSError, ValueError):
            return ""
        return data.decode("utf-8", errors="replace").strip()

    def _died(self, req: dict, why: str) -> NativeError:
        proc, self.proc = self.proc, None
        code = None
        if proc is not None:
            try:
                proc.kill()
            except OSError:
                pass
            try:
                code = proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                pass
            for f in (proc.stdin, proc.stdout):
                try:
                    if f:
                        f.close()
                except OSError:
                    pass
        tail = self._stderr_tail()
        msg = f"toonflect-native worker {self.index} {why} (exit code {code}) on request {_describe(req)}"
        if tail:
            msg += f"; stderr: {tail}"
        return NativeError(msg)

    def _read_line(self, req: dict) -> bytes:
        assert self.proc is not None and self.proc.stdout is not None
        fd = self.proc.stdout.fileno()
        while b"\n" not in self._buf:
            if self.timeout is not None:
                ready, _, _ = select.select([fd], [], [], self.timeout)
                if not ready:
                    raise self._died(req, f"timed out after {self.timeout:g} s")
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                raise self._died(req, "died")
            self._buf += chunk
        line, _, self._buf = self._buf.partition(b"\n")
        return line

    def _send(self, req: dict) -> None:
        if self.proc is None or self.proc.poll() is not None:
            self.proc = None
            self._primed = None
            self._start()
        assert self.proc is not None and self.proc.stdin is not None
        data = (json.dumps(req, separators=(",", ":")) + "\n").encode("utf-8")
        if TIMINGS_FILE:
            self._sent = _now()
        try:
            self.proc.stdin.write(data)
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            raise self._died(req, "died") from None

    def prime(self, req: dict) -> None:
        """Start the process and send `req` without waiting: its answer is read (and
        dropped) before the next call's. Used to warm glslang's built-in tables while the
        caller is still preparing its requests."""
        req = _timed(req)
        self._send(req)
        self._primed = req
        self._primed_sent = self._sent

    def call(self, req: dict) -> dict:
        if self._primed is not None and self.proc is not None:
            primed, self._primed = self._primed, None
            line = self._read_line(primed)
            if TIMINGS_FILE:
                try:
                    _record(self.index, primed, json.loads(line), self._primed_sent, _now(), self._started)
                except ValueError:
                    pass
        asked = req.get("timing") is True
        req = _timed(req)
        self._send(req)
        sent = self._sent
        line = self._read_line(req)
        try:
            resp = json.loads(line)
        except ValueError:
            raise self._died(req, f"broke the protocol (not JSON: {line[:200]!r})") from None
        if not isinstance(resp, dict) or resp.get("id") != req.get("id"):
            raise self._died(req, f"broke the protocol (answered id {resp.get('id') if isinstance(resp, dict) else None!r})")
        if TIMINGS_FILE:
            _record(self.index, req, resp, sent, _now(), self._started)
            if not asked:
                resp.pop("time_ms", None)
                resp.pop("timings_ms", None)
        return resp

    def close(self) -> None:
        proc, self.proc = self.proc, None
        if proc is not None and self._primed is not None:
            # only warmed up, never used: no answer anyone waits for
            self._primed = None
            try:
                proc.kill()
            except OSError:
                pass
        if proc is not None:
            try:
                if proc.stdin:
                    proc.stdin.close()
            except OSError:
                pass
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=5)
            if proc.stdout:
                proc.stdout.close()
        if self._stderr is not None:
            self._stderr.close()
            self._stderr = None


class NativePool:
    """A pool of `toonflect-native serve` processes (started lazily, one per worker).

    `run(requests)` assigns each request a fresh id (the caller's dicts are not modified),
    sends them over the workers and returns the responses in request order. A worker that
    dies is reported as NativeError naming the request it was on, and is restarted for later
    calls. Use as a context manager, or call close().
    """

    def __init__(self, workers: int | None = None, timeout: float | None = DEFAULT_TIMEOUT_S):
        n = workers if workers is not None else (os.cpu_count() or 1)
        if n < 1:
            raise ValueError("workers must be at least 1")
        self._workers = [_Worker(i, timeout) for i in range(n)]
        self._ids = itertools.count(1)
        self._id_lock = threading.Lock()
        self._lock = threading.Lock()      # one run() at a time
        self._closed = False

    @property
    def workers(self) -> int:
        return len(self._workers)

    def __enter__(self) -> "NativePool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def call(self, request: dict) -> dict:
        return self.run([request])[0]

    def call_on(self, worker: int, request: dict) -> dict:
        """Send one request to worker `worker` and wait for its answer. Safe to use from one
        thread per worker at a time (not together with run())."""
        if self._closed:
            raise NativeError("NativePool is closed")
        with self._id_lock:
            rid = next(self._ids)
        resp = self._workers[worker % len(self._workers)].call(dict(request, id=rid))
        del resp["id"]
        return resp

    def warm(self, per_worker: list[list[dict]]) -> None:
        """Start workers now and have worker i run `per_worker[i]` (one `batch` request) in
        the background, so that glslang's one-time built-in symbol tables are built while
        the caller works. Answers are discarded."""
        with self._lock:
            for w, reqs in zip(self._workers, per_worker):
                if reqs and w.proc is None:
                    w.prime({"id": next(self._ids), "op": "batch",
                             "requests": [dict(r, id=next(self._ids)) for r in reqs]})

    def run(self, requests: list[dict]) -> list[dict]:
        """Responses in request order; each request goes to whichever worker is free.
        (`call_on` pins a request to one worker.)"""
        if self._closed:
            raise NativeError("NativePool is closed")
        if not requests:
            return []
        with self._lock:
            reqs = []
            for r in requests:
                if not isinstance(r, dict):
                    raise TypeError("requests must be dicts")
                d = dict(r)
                d["id"] = next(self._ids)
                reqs.append(d)
            results: list[dict | None] = [None] * len(reqs)
            errors: list[tuple[int, BaseException]] = []
            it = iter(range(len(reqs)))
            it_lock = threading.Lock()

            def feed(worker: _Worker) -> None:
                while True:
                    with it_lock:
                        if errors:
                            return
                        i = next(it, None)
                    if i is None:
                        return
                    try:
                        resp = worker.call(reqs[i])
                    except BaseException as e:  # noqa: BLE001 - reported below
                        with it_lock:
                            errors.append((i, e))
                        return
                    del resp["id"]
                    results[i] = resp

            active = self._workers[: min(len(self._workers), len(reqs))]
            if len(active) == 1:
                feed(active[0])
            else:
                threads = [threading.Thread(target=feed, args=(w,), daemon=True) for w in active]
                for t in threads:
                    t.start()
                for t in threads:
                    t.join()
            if errors:
                errors.sort(key=lambda e: e[0])
                err = errors[0][1]
                if isinstance(err, NativeError):
                    raise NativeError(str(err)) from None
                raise err
            return results  # type: ignore[return-value]

    def close(self) -> None:
        self._closed = True
        for w in self._workers:
            w.close()

    def __del__(self):
        try:
            if not self._closed:
                self.close()
        except Exception:
            pass


_PRESTARTED: NativePool | None = None


def prestart(workers: int | None, per_worker: list[list[dict]]) -> None:
    """Start a pool now and warm it (`NativePool.warm`), for `take_prestarted` to hand to
    the build later: glslang's table set-up then overlaps Python's imports."""
    global _PRESTARTED
    if _PRESTARTED is None:
        pool = NativePool(workers)
        pool.warm(per_worker)
        _PRESTARTED = pool


def take_prestarted(workers: int | None) -> NativePool | None:
    """The prestarted pool when it has `workers` workers (default os.cpu_count()), once;
    a pool of another size is closed."""
    global _PRESTARTED
    pool, _PRESTARTED = _PRESTARTED, None
    if pool is not None and pool.workers != (workers if workers is not None else (os.cpu_count() or 1)):
        pool.close()
        pool = None
    return pool


def _identity(path: str) -> dict:
    """{"sha256", "versions"} of the binary at `path`, remembered in a sidecar file next to
    it (`<binary>.identity.json`, keyed by size and mtime) so that neither the hash nor the
    `version` call is paid again while the binary stays the same."""
    import hashlib
    st = os.stat(path)
    side = Path(path + ".identity.json")
    stamp = [st.st_size, st.st_mtime_ns]
    try:
        got = json.loads(side.read_text())
        if got.get("stat") == stamp and "sha256" in got and "versions" in got:
            return got
    except (OSError, ValueError):
        pass
    got = {"stat": stamp, "sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest(),
           "versions": _versions_of(path)}
    try:
        from .cache import write_atomic
        write_atomic(side, json.dumps(got).encode())
    except OSError:
        pass                          # a read-only install: recompute next time
    return got


def build_id() -> str:
    """SHA-256 of the toonflect-native binary: part of every cache key, so that rebuilding
    the native tool (a fixed rewrite, a new naga patch) invalidates what it produced even when
    its version string is unchanged. Not written to manifests (it differs between machines)."""
    return _identity(str(_checked_binary()))["sha256"]
