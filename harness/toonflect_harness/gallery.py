"""The live gallery: every canonical scene rendered in the browser from the shipped pack.

    build(out, scenes=None, pack=TARGETS, log=print) -> Path      (out/index.html)

`toonflect gallery` builds it (into build/gallery/ by default) and serves it on localhost; the
folder is static, so the same files can be hosted anywhere. Layout of `out`:

    index.html, gallery.mjs, gallery.css     the page (harness/gallery/)
    web/                                      the browser FrameScript executors (harness/web/)
    pack/manifest.json, pack/<target>/...     the shipped pack's GLSL ES 3.00 and WGSL files
    gallery.json                              scenes, their controls, reference images
    scenes/<scene>/frame.json, blobs/         the scene's FrameScript (all frames: the camera path)
    scenes/<scene>/alt/<control>/<value>/     the FrameScript with a discrete control moved
    scenes/<scene>/reference/<frame>.png      the reference runtime's golden frames

Every path inside a scene's frame.json (blobs, shader files) is relative to the scene folder.

Controls: the page renders what the frame planner computed, and never computes anything about
the scene itself. So each control is found by planning the scene again with one technique
parameter moved (on every object of that technique that shares the most common value) and
comparing the two FrameScripts:
- same structure (resources, passes, pipelines) and every changed 4-byte word of the uniform
  data is the parameter's new value (float32, uint32 or int32; an rgb's three components):
  a *direct* control. It records the words ({buffer, frame, offset, type, component}); the page
  writes the slider's value there. Checked again with a third value, whose FrameScript must be
  exactly the base one with those words rewritten. A numeric control's range is the interval
  of values around the scene's own for which this holds (e.g. an outline width up to the search
  radius the planner chose: beyond it the plan changes);
- a different structure or other changed data (a ramp, a choice, a bool that changes the
  variant): a *discrete* control for kinds ramp / choice / bool, with one prepared FrameScript
  per value under alt/ (only the blobs that differ are stored there); one discrete control
  at a time is away from its default (moving one resets the others), direct controls apply
  on top of any;
- otherwise (a value the planner turns into something else, e.g. a scroll speed): not offered,
  listed in gallery.json with the reason.
"""
from __future__ import annotations

import dataclasses
import json
import shutil
import struct
from collections import Counter
from pathlib import Path

from . import planner, techniques
from .scene import Scene
from .technique import Param, PlanError

HERE = Path(__file__).resolve().parent
PAGE = HERE.parent / "gallery"           # index.html, gallery.mjs, gallery.css
WEB = HERE.parent / "web"                # the browser executors
PAGE_TARGETS = ("glsl300es", "wgsl")      # what the page's two APIs run
OUTLINE_RADIUS = ("r8", 8)                # the outline search radius the gallery plans with
SAMPLES = 9                              # candidate values per numeric parameter
ENCODINGS = ("f32", "u32", "i32")


# --------------------------------------------------------------------------- structure
def _structure(script: dict) -> str:
    """The FrameScript without its shader file paths: equal for two plans exactly when they
    have the same resources, passes, pipelines and blob names."""
    return json.dumps(script, sort_keys=True)


def _encode(kind: str, v) -> bytes | None:
    try:
        if kind == "f32":
            return struct.pack("<f", float(v))
        if kind == "u32":
            return struct.pack("<I", int(v)) if float(v).is_integer() and v >= 0 else None
        return struct.pack("<i", int(v)) if float(v).is_integer() else None
    except (OverflowError, struct.error, ValueError):
        return None


def _components(kind: str, v) -> list:
    if kind == "rgb":
        return [float(x) for x in v]
    if kind == "bool":
        return [1 if v else 0]
    return [v]


def _blob_owner(script: dict) -> dict[str, tuple[str, int]]:
    """blob path -> (buffer name, frame index or -1 for a buffer's static data)."""
    own = {}
    for fi, fr in enumerate(script["frames"]):
        for name, rel in fr["buffers"].items():
            own[rel] = (name, fi)
    for name, b in script["buffers"].items():
        if b.get("data") and b["data"] not in own:
            own[b["data"]] = (name, -1)
    return own


def _direct_targets(base, moved, kind: str, old, new) -> list[dict] | None:
    """The uniform words that hold the parameter, when every byte that changed from `base` to
    `moved` is explained as the parameter's old value turned into its new one; else None."""
    if _structure(base.script) != _structure(moved.script):
        return None
    owner = _blob_owner(base.script)
    olds, news = _components(kind, old), _components(kind, new)
    targets = []
    for rel, a in base.blobs.items():
        b = moved.blobs.get(rel)
        if b == a:
            continue
        if b is None or len(a) != len(b) or rel not in owner:
            return None
        for off in range(0, len(a), 4):
            wa, wb = a[off:off + 4], b[off:off + 4]
            if wa == wb:
                continue
            hits = {(enc, k) for k in range(len(news)) for enc in ENCODINGS
                    if _encode(enc, olds[k]) == wa and _encode(enc, news[k]) == wb}
            if len({k for _, k in hits}) != 1:        # no component, or more than one: not direct
                return None
            hit = min(hits)
            buf, fi = owner[rel]
            targets.append({"buffer": buf, "frame": fi, "offset": off, "type": hit[0], "component": hit[1]})
    return targets or None


def _apply(emitted, targets: list[dict], kind: str, value) -> dict[str, bytes]:
    """`emitted`'s blobs with `value` written at `targets` (what the page does)."""
    owner = {v: k for k, v in _blob_owner(emitted.script).items()}
    comps = _components(kind, value)
    out = {k: bytearray(v) for k, v in emitted.blobs.items()}
    for t in targets:
        rel = owner[(t["buffer"], t["frame"])]
        word = _encode(t["type"], comps[t["component"]])
        if word is None:
            return {}
        out[rel][t["offset"]:t["offset"] + 4] = word
    return {k: bytes(v) for k, v in out.items()}


# --------------------------------------------------------------------------- planning
class _Planner:
    def __init__(self, scene: Scene, manifest, options: dict):
        self.scene, self.manifest, self.options = scene, manifest, options
        self.params = planner.check_params(scene)

    def emit(self, changes: dict[str, dict], top: dict | None = None):
        """The FrameScript with `changes` (object -> {param: value}) and `top` (scene field ->
        value) applied; a PlanError for a value the planner refuses."""
        objs = tuple(dataclasses.replace(o, params={**o.params, **changes[o.name]}) if o.name in changes else o
                     for o in self.scene.objects)
        sc = dataclasses.replace(self.scene, objects=objs, _meshes=self.scene._meshes, **(top or {}))
        return planner.emit(planner.decide(sc, **self.options), self.manifest)


def _candidates(p, scene: Scene, m) -> list:
    """Values to try for parameter `p` whose scene value is `m`, nearest first."""
    if p.kind == "bool":
        return [not m]
    if p.kind == "ramp":
        return [n for n in scene.ramps if n != m]
    if p.kind == "choice":
        return [c for c in p.choices if c != m]
    if p.kind == "rgb":
        # every component moved by a different amount, so that each word names its component
        return [tuple(round((x + d) % 1.0, 4) for x, d in zip(m, ds)) for ds in ((0.2, 0.45, 0.7), (0.6, 0.3, 0.15))]
    if p.kind not in ("float", "int"):
        return []
    span = max(1.0, abs(float(m)))
    lo = p.lo if p.lo is not None else m - 2 * span
    hi = p.hi if p.hi is not None else m + 2 * span
    lo, hi = max(lo, m - 4 * span), min(hi, m + 4 * span)
    if p.kind == "int":
        vals = list(range(int(lo), int(hi) + 1))
        if len(vals) > 2 * SAMPLES:
            step = max(1, len(vals) // (2 * SAMPLES))
            vals = vals[::step]
    else:
        vals = [lo + (hi - lo) * i / (SAMPLES - 1) for i in range(SAMPLES)]
        vals = [round(v, 6) for v in vals]
    vals = [v for v in vals if v != m]
    return sorted(vals, key=lambda v: (abs(v - m), v))


def _label(tech: str, p) -> str:
    return f"{tech}: {p.name.replace('_', ' ')}"


def scene_colours() -> list[tuple[str, str]]:
    """(field, description) of every top-level colour of the scene format (its schema: the
    properties that are a `color`), e.g. background, outline_color."""
    from .scene import schema
    props = schema()["properties"]
    return [(k, v.get("description", "")) for k, v in props.items() if v.get("$ref") == "#/$defs/color"]


def discover(scene: Scene, manifest, options: dict | None = None, log=lambda m: None):
    """(base Emitted, controls, not offered, alternatives {(control id, value): Emitted});
    `options` go to planner.decide (the gallery plans outlines with a search radius of
    OUTLINE_RADIUS where the scene's outlines fit in it, so that the width slider has room:
    the search is exact at any radius, so the default picture does not change)."""
    pl = _Planner(scene, manifest, options or {})
    base = pl.emit({})
    controls, skipped, alts = [], [], {}
    by_tech: dict[str, list] = {}
    for o in scene.objects:
        by_tech.setdefault(o.technique, []).append(o)
    for tech, objs in by_tech.items():
        for p in techniques.REGISTRY[tech].params:
            vals = [pl.params[o.name].get(p.name) for o in objs]
            if any(v is None for v in vals):
                continue
            hashable = [tuple(v) if isinstance(v, (list, tuple)) else v for v in vals]
            m = Counter(hashable).most_common(1)[0][0]
            who = [o.name for o, v in zip(objs, hashable) if v == m]
            cid = f"{tech}.{p.name}"
            entry = {"id": cid, "technique": tech, "param": p.name, "kind": p.kind, "label": _label(tech, p),
                     "doc": p.doc, "objects": who, "default": list(m) if isinstance(m, tuple) else m}
            cands = _candidates(p, scene, m)
            if p.name == "outline_width" and "radius" in pl.options:    # wider would need a wider search
                cands = [v for v in cands if v <= OUTLINE_RADIUS[1]]
            if not cands:
                skipped.append({**entry, "why": f"a {p.kind} parameter: no values to offer"})
                continue
            result = _discover_one(pl, base, p, who, m, cands, cid, alts)
            if isinstance(result, str):
                skipped.append({**entry, "why": result})
            else:
                controls.append({**entry, **result})
                log(f"  {scene.name}: {cid}: {result['mode']}")
    for name, doc in scene_colours():                # scene-wide colours: same discovery
        m = tuple(getattr(scene, name))
        v1, v2 = _candidates(Param(name, "rgb"), scene, m)
        entry = {"id": f"scene.{name}", "technique": "scene", "param": name, "kind": "rgb",
                 "label": f"scene: {name.replace('_', ' ')}", "doc": doc, "objects": [], "default": list(m)}
        e1, e2 = pl.emit({}, {name: v1}), pl.emit({}, {name: v2})
        t = _direct_targets(base, e1, "rgb", m, v1)
        if t and _apply(base, t, "rgb", v2) == e2.blobs and _structure(e2.script) == _structure(base.script):
            controls.append({**entry, "mode": "direct", "targets": t})
        else:
            skipped.append({**entry, "why": "moving it changes more than uniform values (e.g. a clear colour)"})
    return base, controls, skipped, alts


def _discover_one(pl, base, p, who, m, cands, cid, alts):
    def moved(v):
        return pl.emit({n: {p.name: list(v) if isinstance(v, tuple) else v} for n in who})
    if p.kind in ("ramp", "choice", "bool"):
        if p.kind == "bool":
            try:
                e = moved(cands[0])
            except PlanError as err:
                return f"the planner refuses {cands[0]}: {err}"
            t = _direct_targets(base, e, "bool", m, cands[0])
            if t:
                return {"mode": "direct", "targets": t}
        values = []
        for v in cands:
            try:
                alts[(cid, str(v))] = moved(v)
                values.append(v)
            except PlanError:
                continue
        if not values:
            return "the planner refuses every other value"
        return {"mode": "discrete", "values": [m, *values]}
    # numeric / rgb: direct over an interval
    good, targets = [], None
    for v in cands:
        try:
            e = moved(v)
        except PlanError:
            continue
        t = _direct_targets(base, e, p.kind, m, v)
        if t is None:
            continue
        if targets is None:
            targets = t
        if _apply(base, targets, p.kind, v) != e.blobs or _structure(e.script) != _structure(base.script):
            continue
        good.append(v)
    if targets is None or not good:
        return "moving it changes more than its own uniform values (the planner derives other data from it)"
    if p.kind == "rgb":
        return {"mode": "direct", "targets": targets}
    # the contiguous interval around m in which every sampled value is direct
    tried = sorted({*cands, m})
    ok = set(good) | {m}
    i = tried.index(m)
    lo = hi = i
    while lo > 0 and tried[lo - 1] in ok:
        lo -= 1
    while hi < len(tried) - 1 and tried[hi + 1] in ok:
        hi += 1
    if lo == hi:
        return "no nearby value keeps the plan's structure"
    return {"mode": "direct", "targets": targets, "min": tried[lo], "max": tried[hi],
            "step": 1 if p.kind == "int" else round((tried[hi] - tried[lo]) / 100, 6)}


# --------------------------------------------------------------------------- writing
def _rel_script(script: dict, pack: Path, scene_dir_depth: str) -> dict:
    """The script with shader modules reduced to the page's targets, their paths relative to
    the scene folder (`scene_dir_depth` up to the gallery root, then pack/)."""
    s = json.loads(json.dumps(script))
    for key, mod in s["shader_modules"].items():
        out = {"stage": mod["stage"]}
        for t in PAGE_TARGETS:
            if t in mod:
                e = dict(mod[t])
                e["path"] = scene_dir_depth + "pack/" + Path(e["path"]).resolve().relative_to(pack.resolve()).as_posix()
                out[t] = e
        s["shader_modules"][key] = out
    return s


def _write_script(emitted, d: Path, pack: Path, up: str, base=None, base_prefix: str = "") -> None:
    """frame.json + the blobs under `d`; with `base`, blobs equal to the base's are not
    written again but referenced as `base_prefix + rel`."""
    d.mkdir(parents=True, exist_ok=True)
    s = _rel_script(emitted.script, pack, up)
    remap = {}
    for rel, data in emitted.blobs.items():
        if base is not None and base.blobs.get(rel) == data:
            remap[rel] = base_prefix + rel
            continue
        (d / rel).parent.mkdir(parents=True, exist_ok=True)
        (d / rel).write_bytes(data)
    if remap:
        for section in ("textures", "buffers"):
            for res in s[section].values():
                if res.get("data") in remap:
                    res["data"] = remap[res["data"]]
        for fr in s["frames"]:
            fr["buffers"] = {k: remap.get(v, v) for k, v in fr["buffers"].items()}
    (d / "frame.json").write_text(json.dumps(s, indent=1) + "\n")


def _copy_pack(pack: Path, out: Path) -> None:
    dst = out / "pack"
    dst.mkdir(parents=True, exist_ok=True)
    shutil.copy2(pack / "manifest.json", dst / "manifest.json")
    for t in PAGE_TARGETS:
        if (pack / t).is_dir():
            shutil.copytree(pack / t, dst / t, dirs_exist_ok=True)


def build(out: Path, scenes: list[str] | None = None, pack: Path | None = None, golden: Path | None = None,
          log=print) -> Path:
    """Write the gallery into `out` (replaced); returns out/index.html."""
    from toonflect.paths import GOLDEN, TARGETS
    from .runtimes import REFERENCE
    from .scenes import canonical, resolve_scene
    pack = Path(pack or TARGETS)
    golden = Path(golden or GOLDEN)
    out = Path(out)
    tmp = out.with_name(out.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    for f in PAGE.iterdir():
        shutil.copy2(f, tmp / f.name)
    shutil.copytree(WEB, tmp / "web", ignore=shutil.ignore_patterns("node_modules", "*.md"))
    _copy_pack(pack, tmp)
    manifest = planner.Manifest(pack)
    doc = {"version": 1, "reference_runtime": REFERENCE, "scenes": []}
    for spec in scenes or canonical():
        scene = resolve_scene(spec)
        log(f"gallery: {scene.name}")
        widest = max((p.get("outline_width", 0) for p in planner.check_params(scene).values()), default=0)
        options = {"radius": OUTLINE_RADIUS[0]} if widest <= OUTLINE_RADIUS[1] else {}
        base, controls, skipped, alts = discover(scene, manifest, options, log)
        sdir = tmp / "scenes" / scene.name
        _write_script(base, sdir, pack, "../../")
        for (cid, value), em in alts.items():
            _write_script(em, sdir / "alt" / cid / value, pack, "../../../../../", base=base, base_prefix="../../../")
        refs = []
        for i in range(len(base.script["frames"])):
            src = golden / scene.name / REFERENCE / f"{i:03d}.png"
            if src.exists():
                (sdir / "reference").mkdir(exist_ok=True)
                shutil.copy2(src, sdir / "reference" / src.name)
                refs.append(f"reference/{src.name}")
        doc["scenes"].append({"name": scene.name, "size": [scene.width, scene.height],
                              "frames": len(base.script["frames"]), "references": refs,
                              "controls": controls, "not_offered": skipped})
    (tmp / "gallery.json").write_text(json.dumps(doc, indent=1) + "\n")
    shutil.rmtree(out, ignore_errors=True)
    tmp.rename(out)
    return out / "index.html"


def serve(folder: Path, port: int = 8765, log=print, ready=None) -> None:
    """Serve `folder` on http://127.0.0.1:port/ until interrupted (`ready(url)` once listening)."""
    import functools
    import http.server

    class Handler(http.server.SimpleHTTPRequestHandler):
        extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                          ".mjs": "text/javascript", ".js": "text/javascript", ".json": "application/json",
                          ".wgsl": "text/plain", ".glsl": "text/plain", ".bin": "application/octet-stream"}

        def log_message(self, *a):     # quiet: one line per request is noise here
            pass

    try:
        httpd = http.server.ThreadingHTTPServer(("127.0.0.1", port), functools.partial(Handler, directory=str(folder)))
    except OSError as e:
        raise OSError(e.errno, f"cannot listen there: {e.strerror} (choose another --port, or 0 for any free one)",
                      f"127.0.0.1:{port}") from None
    url = f"http://127.0.0.1:{httpd.server_address[1]}/"
    log(f"serving {folder} at {url} (Ctrl-C stops)")
    if ready:
        ready(url)
    try:
        httpd.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        httpd.server_close()
