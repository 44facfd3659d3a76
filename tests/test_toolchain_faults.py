"""Faults in the toolchain's writes and environment: atomic packs under kills at every step
of the write phase, locks between two writers, and file-system errors (a full disk, a
read-only mount, a folder where a file should be, names the file system refuses) as one
line naming the path, exit 2, with the cache degrading to no cache."""
from __future__ import annotations

import hashlib
import json
import os
import random
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, toonflect

MARKER = ".toonflect-incomplete"
TMP = re.compile(r"^\..+\.[A-Za-z0-9_]{8}\.tmp$")


def _stage_tree(d: Path, n: int) -> Path:
    """`n` fragment stages whose every target output depends on the define K."""
    d.mkdir(parents=True, exist_ok=True)
    for i in range(n):
        (d / f"s{i}.frag").write_text(
            "#version 450\nlayout(location = 0) out vec4 o;\n"
            f"void main() {{ o = vec4(K * {i + 1}.0, 0.5, 0.25, 1.0); }}\n")
    return d


def _files(out: Path) -> dict[str, bytes]:
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


def _entries(doc):
    """Every {path, sha256} output entry of a manifest."""
    if isinstance(doc, dict):
        if isinstance(doc.get("path"), str) and isinstance(doc.get("sha256"), str):
            yield doc["path"], doc["sha256"]
        for v in doc.values():
            yield from _entries(v)
    elif isinstance(doc, list):
        for v in doc:
            yield from _entries(v)


def assert_consistent(out: Path) -> str:
    """The folder is a complete pack (its manifest's hashes match the files, no other file
    under the target folders, no temporary file) or marked incomplete with no manifest or a
    complete one. Returns "complete" or "incomplete"."""
    man = out / "manifest.json"
    if man.exists():
        doc = json.loads(man.read_bytes())
        listed = dict(_entries(doc))
        for rel, sha in listed.items():
            assert hashlib.sha256((out / rel).read_bytes()).hexdigest() == sha, f"{rel}: hash mismatch"
        if not (out / MARKER).exists():
            targets = set(doc["targets"])
            extra = [r for r in _files(out) if r.split("/")[0] in targets and r not in listed
                     and not TMP.match(r.rsplit("/", 1)[-1])]        # a killed run's temporaries
            assert not extra, f"files the manifest does not list: {extra}"
            return "complete"
    assert (out / MARKER).exists(), "no manifest and no incomplete marker"
    return "incomplete"


def _forked_compile(src: Path, out: Path, cache: Path, k: str, env=None):
    """`toonflect compile SRC --out OUT -D K=k` by the CLI's own main() in a forked child (the
    fault hook ends it as a kill would); the parent has imported everything once, so a
    trial costs the compile, not Python's start. Returns (exit status, stderr)."""
    from toonflect import cli
    err = out.parent / "stderr.txt"
    pid = os.fork()
    if pid == 0:                                     # the child: never returns
        code = 70
        try:
            fd = os.open(err, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, 1)
            os.dup2(fd, 2)
            sys.stdout = open(1, "w", closefd=False)
            sys.stderr = open(2, "w", closefd=False)
            os.environ.update({"TOONFLECT_CACHE_DIR": str(cache), **(env or {})})
            cli.main(["compile", str(src), "--out", str(out), "-D", f"K={k}"])
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 1
        finally:
            sys.stderr.flush()
            os._exit(code)
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status), err.read_text()


def _compile(src: Path, out: Path, cache: Path, k: str, *extra, env=None):
    e = {"TOONFLECT_CACHE_DIR": str(cache), **(env or {})}
    return subprocess.run([sys.executable, "-m", "toonflect", "compile", str(src), "--out", str(out),
                           "-D", f"K={k}", *extra], cwd=ROOT, env=dict(os.environ, **e),
                          capture_output=True, text=True, timeout=120)


def test_kill_at_every_write_step_leaves_old_pack_or_incomplete_and_a_rerun_heals(tmp_path):
    """66 kills (os._exit at step N of the write: every N from 0 to 59 and 6 drawn at random,
    of a write that replaces 25 or 30 files and removes 5), three in a row over what the last
    left, then a rerun:
    after each kill the folder is a complete pack or marked incomplete, and the rerun gives
    exactly the clean pack."""
    cache = tmp_path / "cache"
    a, b = _stage_tree(tmp_path / "a", 6), _stage_tree(tmp_path / "b", 5)
    want = {}
    for name, src, k in (("A", a, "1.0"), ("B", b, "2.0")):
        ref = tmp_path / f"ref{name}"
        assert _compile(src, ref, cache, k).returncode == 0
        want[name] = _files(ref)
    out = tmp_path / "out"
    assert _compile(a, out, cache, "1.0").returncode == 0
    steps = 1 + 31 + 1 + 1 + 30 + 1 + 1        # marker temp, temporaries, marker, unlink, renames, manifest, marker
    trials = list(range(steps - 6)) + random.Random(10).sample(range(steps), 6)
    seen = {"complete": 0, "incomplete": 0}
    for n, step in enumerate(trials):
        src, k, name = (b, "2.0", "B") if n % 2 == 0 else (a, "1.0", "A")
        rc, err = _forked_compile(src, out, cache, k, env={"TOONFLECT_FAULT_WRITE_STEP": str(step)})
        assert rc in (0, 86), err
        seen[assert_consistent(out)] += 1
        if n % 3 == 2:
            rc, err = _forked_compile(src, out, cache, k)
            assert rc == 0 and "Traceback" not in err, err
            assert not (out / MARKER).exists(), "marker left after a successful rerun"
            assert _files(out) == want[name], f"step {step}: the rerun did not heal the folder"
    assert len(trials) >= 50
    assert seen["incomplete"] >= 20 and seen["complete"] >= 5, seen


def test_interrupted_pack_is_reported_by_check_and_compile_and_stale_temporaries_go(tmp_path):
    cache = tmp_path / "cache"
    src = _stage_tree(tmp_path / "a", 2)
    out = tmp_path / "out"
    assert _compile(src, out, cache, "1.0").returncode == 0
    p = _compile(src, out, cache, "3.0", env={"TOONFLECT_FAULT_WRITE_STEP": "14"})  # 11 temporaries, then phase 2
    assert p.returncode == 86
    assert assert_consistent(out) == "incomplete" and not (out / "manifest.json").exists()
    stale = out / "spirv" / ".s0.frag.spv.abcd1234.tmp"
    stale.write_bytes(b"half")
    (out / ".manifest.json.zz_9yx8w.tmp").write_bytes(b"{")
    healed = _compile(src, out, cache, "3.0")
    assert healed.returncode == 0
    assert "the last write into it was interrupted (incomplete" in healed.stderr
    assert assert_consistent(out) == "complete"
    assert not [p for p in out.rglob(".*") if p.is_file()], "temporary files left"


def test_build_check_reports_an_incomplete_pack(shader_tree, tmp_path):
    out, cache = tmp_path / "pack", tmp_path / "cache"
    env = {"TOONFLECT_CACHE_DIR": str(cache)}
    args = ("--shaders", shader_tree / "shaders", "--include", shader_tree / "include", "--targets", "spirv,wgsl")
    toonflect("build", *args, "--out", out, env=env, check=0)
    toonflect("build", *args, "--out", out, "--check", env=env, check=0)
    inc = shader_tree / "include" / "fullscreen_triangle.glsl"
    inc.write_text(inc.read_text().replace("p * 2.0 - 1.0", "p * 2.0 - 0.999"))
    shutil.copytree(out, tmp_path / "dry")
    dry = json.loads(toonflect("build", *args, "--out", tmp_path / "dry", "--json", env=env, check=0).stdout)
    first_rename = 1 + len(dry["written"]) + 2    # marker temp, temporaries, marker, manifest removal
    p = toonflect("build", *args, "--out", out, env=dict(env, TOONFLECT_FAULT_WRITE_STEP=str(first_rename)))
    assert p.returncode == 86
    assert assert_consistent(out) == "incomplete" and not (out / "manifest.json").exists()
    p = toonflect("build", *args, "--out", out, "--check", env=env, check=1)
    assert "(incomplete: an interrupted build was writing it; rerun `toonflect build`)" in p.stderr
    p = toonflect("build", *args, "--out", out, env=env, check=0)
    assert "interrupted (incomplete" in p.stderr
    toonflect("build", *args, "--out", out, "--check", env=env, check=0)
    assert assert_consistent(out) == "complete"
    assert _files(out) == _files(tmp_path / "dry")


# ----------------------------------------------------------------------------- environment
def _mount(*args) -> bool:
    return subprocess.run(["mount", *map(str, args)], capture_output=True).returncode == 0


@pytest.fixture
def mounts():
    """mount(kind, path, ...) for a tmpfs of a size or a read-only bind mount; all unmounted
    at the end. Skips where this process cannot mount (not root, no CAP_SYS_ADMIN)."""
    done = []

    def mount(kind, path: Path, arg=None):
        path.mkdir(parents=True, exist_ok=True)
        ok = (_mount("-t", "tmpfs", "-o", f"size={arg}", "tmpfs", path) if kind == "tmpfs" else
              _mount("--bind", path, path) and (done.append(path) or True)
              and _mount("-o", "remount,ro,bind", path))
        if not ok:
            pytest.skip("cannot mount here (needs root with CAP_SYS_ADMIN)")
        done.append(path)
        return path
    yield mount
    for p in reversed(done):
        subprocess.run(["umount", str(p)], capture_output=True)


def _one_line_error(p, *parts, rc=2):
    assert p.returncode == rc, (p.returncode, p.stdout, p.stderr)
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and "Traceback" not in p.stderr and "internal error" not in p.stderr, p.stderr
    for part in parts:
        assert part in lines[0], (part, lines[0])
    return lines[0]


def test_unusable_out_is_one_line_naming_it_exit_2(tmp_path, mounts):
    src = _stage_tree(tmp_path / "a", 2)
    cache = tmp_path / "cache"
    (tmp_path / "file").write_text("x")
    _one_line_error(_compile(src, tmp_path / "file", cache, "1.0"), "file: exists and is not a folder")
    _one_line_error(_compile(src, tmp_path / "file" / "sub", cache, "1.0"), "file/sub")
    _one_line_error(_compile(src, Path("/proc/toonflect-out"), cache, "1.0"), "/proc/toonflect-out", "cannot make")
    p = toonflect("build", "--out", tmp_path / "file", "--targets", "spirv", env={"TOONFLECT_CACHE_DIR": str(cache)})
    _one_line_error(p, "file: exists and is not a folder")
    ro = tmp_path / "ro"
    ro.mkdir()
    assert _compile(src, ro / "pack", cache, "1.0").returncode == 0
    before = _files(ro / "pack")
    mounts("ro", ro)
    _one_line_error(_compile(src, ro / "pack", cache, "2.0"), "Read-only file system",
                    "nothing in ", "was changed")
    _one_line_error(_compile(src, ro / "new", cache, "2.0"), "ro/new", "Read-only file system")
    assert _files(ro / "pack") == before


def test_full_disk_leaves_the_old_pack_and_no_temporaries(tmp_path, mounts):
    src = _stage_tree(tmp_path / "a", 3)
    cache = tmp_path / "cache"
    disk = mounts("tmpfs", tmp_path / "disk", "256k")
    out = disk / "pack"
    assert _compile(src, out, cache, "1.0").returncode == 0
    before = _files(out)
    fd = os.open(disk / "filler", os.O_WRONLY | os.O_CREAT)    # fill what is left
    try:
        while os.write(fd, b"\0" * 1024):
            pass
    except OSError:
        pass
    finally:
        os.close(fd)
    _one_line_error(_compile(src, out, cache, "2.0"), "No space left on device", "was changed")
    assert _files(out) == before and assert_consistent(out) == "complete"
    (disk / "filler").unlink()
    assert _compile(src, out, cache, "2.0").returncode == 0
    assert assert_consistent(out) == "complete" and _files(out) != before


def test_unusable_cache_degrades_to_no_cache_with_one_warning(tmp_path, mounts):
    src = _stage_tree(tmp_path / "a", 2)
    assert _compile(src, tmp_path / "ref", tmp_path / "c0", "1.0").returncode == 0
    want = _files(tmp_path / "ref")
    (tmp_path / "cfile").write_text("x")
    ro = tmp_path / "roc"
    ro.mkdir()
    mounts("ro", ro)
    full = mounts("tmpfs", tmp_path / "full", "8k")
    for n, cache in enumerate([tmp_path / "cfile", ro, full / "cache"]):
        p = _compile(src, tmp_path / f"o{n}", cache, "1.0")
        assert p.returncode == 0, p.stderr
        warns = [l for l in p.stderr.splitlines() if l.startswith("toonflect: warning: cache")]
        assert len(warns) == 1 and "building without it" in warns[0], p.stderr
        assert _files(tmp_path / f"o{n}") == want
    cache = tmp_path / "cfile"
    p = toonflect("build", "--targets", "spirv", "--features", "outline=off", "--out", tmp_path / "b",
                  env={"TOONFLECT_CACHE_DIR": str(cache)}, check=0)
    assert "cannot be used" in p.stderr


def test_cache_entries_of_the_wrong_kind_are_removed_and_rebuilt(tmp_path):
    src = _stage_tree(tmp_path / "a", 2)
    cache = tmp_path / "cache"
    assert _compile(src, tmp_path / "ref", cache, "1.0").returncode == 0
    want = _files(tmp_path / "ref")
    entries = sorted(cache.glob("??/*.json"))
    assert len(entries) >= 4
    for e in entries[::2]:                       # a folder where an entry's file should be
        e.unlink()
        (e / "junk").mkdir(parents=True)
    shard = entries[1].parent                    # a file where a shard folder should be
    shutil.rmtree(shard)
    shard.write_text("not a folder")
    p = _compile(src, tmp_path / "o", cache, "1.0", "--json")
    assert p.returncode == 0 and "warning" not in p.stderr, p.stderr
    assert json.loads(p.stdout)["cache_misses"] > 0             # rebuilt, not read
    assert _files(tmp_path / "o") == want
    assert all(e.is_file() for e in entries) and shard.is_dir()
    p = _compile(src, tmp_path / "o2", cache, "1.0", "--json")
    assert json.loads(p.stdout)["cache_misses"] == 0


def test_names_the_file_system_refuses_and_symlink_loops(tmp_path):
    cache = tmp_path / "cache"
    body = "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(1.0); }\n"
    bad = os.fsdecode(bytes(tmp_path) + b"/\xff\xfe.frag")
    Path(bad).write_text(body)
    _one_line_error(_compile(Path(bad), tmp_path / "o", cache, "1"), "\\xff\\xfe.frag", "not valid UTF-8")
    d = tmp_path / "tree"
    d.mkdir()
    Path(os.fsdecode(bytes(d) + b"/ok\xe9.frag")).write_text(body)
    _one_line_error(_compile(d, tmp_path / "o", cache, "1"), "ok\\xe9.frag", "not valid UTF-8")
    _one_line_error(_compile(tmp_path / ("n" * 300 + ".frag"), tmp_path / "o", cache, "1"), "File name too long")
    long = tmp_path / ("m" * 250 + ".frag")         # fits; its output name (.frag.spv) does not
    long.write_text(body)
    _one_line_error(_compile(long, tmp_path / "o", cache, "1"), "File name too long", "was changed")
    (tmp_path / "loop.glsl").symlink_to("loop.glsl")
    (tmp_path / "l.frag").write_text('#version 450\n#include "loop.glsl"\n' + body.split("\n", 1)[1])
    _one_line_error(_compile(tmp_path / "l.frag", tmp_path / "o", cache, "1"),
                    "l.frag:2:11: error: include 'loop.glsl'", "symbolic link loop")
    assert not (tmp_path / "o").exists() or not list((tmp_path / "o").rglob("*.spv"))
    p = _compile(tmp_path / ("n" * 300 + ".frag"), tmp_path / "o", cache, "1", env={"TOONFLECT_DEBUG": "1"})
    assert p.returncode != 0 and "Traceback" in p.stderr and "File name too long" in p.stderr


# ----------------------------------------------------------------------------- bad input
FRAG_BODY = "layout(location = 0) out vec4 o;\nvoid main() { o = vec4(Q); }\n"


@pytest.mark.parametrize("spec, why", [
    ("Q=1\nvoid junk(){}", "the value contains a line break"),
    ("Q=1\r", "the value contains a line break"),
    ("Q\n", "is not a valid macro name"),
    ("Q=#line 1", "starts with '#'"),
    ("Q=  #x", "starts with '#'"),
    ("Q=1\\", "ends with a backslash"),
    ("Q=1 /* x", "opens a /* comment"),
    ("1Q=1", "is not a valid macro name"),
])
def test_define_that_would_leave_its_line_is_refused_naming_the_flag(tmp_path, spec, why):
    (tmp_path / "s.frag").write_text("#version 450\n" + FRAG_BODY)
    p = toonflect("compile", tmp_path / "s.frag", "--out", tmp_path / "o", "-D", spec,
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")})
    line = _one_line_error(p, why)
    assert line.startswith("-D '")
    assert not (tmp_path / "o").exists()


def test_define_with_nul_is_refused():
    from toonflect.errors import UsageError
    from toonflect.preprocess import parse_define
    with pytest.raises(UsageError, match=r"-D 'Q=a\\x00b': the value contains a NUL"):
        parse_define("Q=a\0b")
    assert parse_define("Q=1 /* ok */ + 2") == ("Q", "1 /* ok */ + 2")


def test_empty_targets_list_is_a_usage_error(tmp_path):
    (tmp_path / "s.frag").write_text("#version 450\n" + FRAG_BODY)
    for spec in ("", ",", " , "):
        p = toonflect("compile", tmp_path / "s.frag", "--out", tmp_path / "o", "--targets", spec, "-D", "Q=1")
        _one_line_error(p, "--targets: empty list")
    _one_line_error(toonflect("build", "--targets", "", "--out", tmp_path / "b"), "--targets: empty list")
    assert not (tmp_path / "o").exists() and not (tmp_path / "b").exists()


def test_utf8_bom_is_dropped_in_stages_and_includes_with_columns_kept(tmp_path):
    bom = "\ufeff"
    (tmp_path / "inc.glsl").write_text(bom + "float f() { return 0.5; }\n", encoding="utf-8")
    (tmp_path / "s.frag").write_text(bom + '#version 450\n#extension GL_GOOGLE_include_directive : require\n'
                                     '#include "inc.glsl"\n' + FRAG_BODY.replace("Q", "f()"), encoding="utf-8")
    env = {"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}
    toonflect("compile", tmp_path / "s.frag", "--out", tmp_path / "o", check=0, env=env)
    (tmp_path / "plain.frag").write_text((tmp_path / "s.frag").read_text(encoding="utf-8")[1:])
    toonflect("compile", tmp_path / "plain.frag", "--out", tmp_path / "p", check=0, env=env)
    assert (tmp_path / "o/spirv/s.frag.spv").read_bytes() == (tmp_path / "p/spirv/plain.frag.spv").read_bytes()
    (tmp_path / "e.frag").write_text(bom + "#version 450\nvoid main() { zz = 1; }\n", encoding="utf-8")
    p = toonflect("compile", tmp_path / "e.frag", "--out", tmp_path / "q", "--targets", "spirv", env=env, check=1)
    assert "e.frag:2:15: error: undeclared identifier 'zz'" in p.stderr and "#version" not in p.stderr


# ----------------------------------------------------------------------------- concurrency
def _popen(args, cache):
    return subprocess.Popen([sys.executable, "-m", "toonflect", *map(str, args)], cwd=ROOT,
                            env=dict(os.environ, TOONFLECT_CACHE_DIR=str(cache)),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for(proc, text, timeout=60):
    """Read stderr lines until one contains `text`."""
    import select
    import time
    end = time.time() + timeout
    while time.time() < end:
        r, _, _ = select.select([proc.stderr], [], [], 0.5)
        if r:
            line = proc.stderr.readline()
            if text in line:
                return line
            assert line or proc.poll() is None, "ended without saying it waits"
    raise AssertionError(f"no {text!r} within {timeout} s")


def test_two_compiles_into_one_folder_serialise_on_its_lock(tmp_path):
    import fcntl
    cache = tmp_path / "cache"
    a, b = _stage_tree(tmp_path / "a", 4), _stage_tree(tmp_path / "b", 3)
    refs = {}
    for name, src, k in (("A", a, "1.0"), ("B", b, "2.0")):
        assert _compile(src, tmp_path / f"ref{name}", cache, k).returncode == 0
        refs[name] = _files(tmp_path / f"ref{name}")
    out = tmp_path / "out"
    out.mkdir()
    fd = os.open(out, os.O_RDONLY | os.O_DIRECTORY)       # another writer holds the folder
    fcntl.flock(fd, fcntl.LOCK_EX)
    procs = [_popen(["compile", src, "--out", out, "-D", f"K={k}"], cache) for src, k in ((a, "1.0"), (b, "2.0"))]
    for p in procs:
        assert "waiting for another toonflect run that writes into" in _wait_for(p, "waiting")
    assert not (out / "manifest.json").exists()           # nobody wrote while the lock was held
    os.close(fd)
    for p in procs:
        p.communicate(timeout=120)
        assert p.returncode == 0
    assert assert_consistent(out) == "complete"
    assert _files(out) in (refs["A"], refs["B"])
    for _ in range(3):                                      # free races: each ends whole, one wins
        procs = [_popen(["compile", src, "--out", out, "-D", f"K={k}"], cache) for src, k in ((a, "1.0"), (b, "2.0"))]
        for p in procs:
            _, err = p.communicate(timeout=120)
            assert p.returncode == 0, err
        assert assert_consistent(out) == "complete"
        assert _files(out) in (refs["A"], refs["B"])


def test_two_builds_into_one_out_never_mix(shader_tree, tmp_path):
    cache, out = tmp_path / "cache", tmp_path / "out"
    base = ["build", "--shaders", shader_tree / "shaders", "--include", shader_tree / "include",
            "--targets", "spirv,wgsl", "--out", out]
    procs = [_popen(base + ["--features", "outline=on"], cache), _popen(base + ["--features", "outline=off"], cache)]
    for p in procs:
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
    assert assert_consistent(out) == "complete"
    doc = json.loads((out / "manifest.json").read_text())
    feats = {v["features"].get("outline") for t in doc["techniques"].values() for v in t["variants"].values()}
    assert len(feats - {None}) == 1, feats          # one build's pack, whole


# ----------------------------------------------------------------------------- fuzz slice
def _fuzz():
    import importlib
    sys.path.insert(0, str(ROOT / "bench"))
    return importlib.import_module("fuzz_compile")


def test_fuzz_compile_seeded_slice_has_no_internal_error_hang_or_crash():
    """50 mutants of bench/fuzz_compile.py (seed 3) through the real `compile`: every one is
    ok or a located error."""
    res = _fuzz().run(50, seed=3, jobs=1, timeout=60, batch=25)
    c = res["counts"]
    assert sum(c.values()) == 50
    assert not any(c[o] for o in ("unlocated", "internal", "hang", "crash")), res["bad"]
    assert c["error1"] > 0


def test_fuzz_mutants_are_deterministic():
    f = _fuzz()
    assert [f.mutant(5, i) for i in range(20)] == [f.mutant(5, i) for i in range(20)]
    assert len({f.mutant(5, i)[2] for i in range(20)}) > 15


@pytest.mark.parametrize("line", [
    "#if 1 << 99999999999", "#if " + "(" * 3000 + "1" + ")" * 3000, "#if " + " + ".join(["1"] * 5000),
    "#define A A+A+A+A\n#if A", "#if 0x7FFFFFFFFFFFFFFF + 1 > 0", "#if 9999999999999999999999 * 99999999999999999999999",
])
def test_preprocessor_conditions_the_fuzz_found_are_bounded(tmp_path, line):
    """#if expressions the include resolver cannot or need not evaluate in full (huge shifts,
    deep nesting, macros that grow) are decided quickly: glslang gives the verdict."""
    (tmp_path / "s.frag").write_text("#version 450\n" + line + "\n#endif\n" + FRAG_BODY.replace("Q", "1.0"))
    p = toonflect("compile", tmp_path / "s.frag", "--out", tmp_path / "o", "--targets", "spirv",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, timeout=60)
    assert p.returncode in (0, 1) and "internal error" not in p.stderr, p.stderr
    for l in p.stderr.splitlines():
        assert l.startswith(("toonflect: error: 1 stage", str(tmp_path), "s.frag")) or "s.frag" in l.split(":")[0], l
