"""The frame planner: a scene in, a FrameScript (docs/framescript.md) out.

Contract
- `decide(scene, skip)` works out, per frame, the passes the scene needs and the shader
  variant of every draw, from the scene alone. With `skip=True` (the default) it leaves out
  what cannot change the image: the outline G-buffer, dilation and composite passes when no
  drawn object has an outline (and then the `outline=off` variants); the reflection passes of
  a mirror that faces away from the camera or lies outside the view frustum (and the mirror's
  draw, which would produce no fragment); draws of objects wholly outside the frustum; and
  the outline search radius beyond the widest outline. `skip=False` (`--no-skip`) runs every
  pass and every draw with the widest variants. Both give the same image, pixel for pixel
  (tests/test_skip.py).
- `emit(plan, manifest, pack_dir, out_dir)` writes the FrameScript: uniform blocks are packed
  from the manifest's member offsets (so a wrong manifest renders wrong), vertex layouts
  use only the inputs the vertex stage declares, and every shader module points at the pack.
- Techniques and their scene params: `toon` (color, ramp, outline_width) and `mirror`
  (color, reflectivity, highlight, streaks, highlight_color, streak_weight, outline_width).
  Unknown params and wrong types are errors naming the scene file and field.

Frame structure (one frame):
  for each visible mirror m:  reflect.m.shade -> [reflect.m.outline_dilate -> reflect.m.outline_composite]
  shade -> [outline_dilate -> outline_composite]        output: "color"
Mirrors reflect the other (non-mirror) objects once: a mirror is not drawn in a reflection.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import textures, xform
from .scene import Scene, SceneError, SceneObject

OUTLINE_RADII = {"r2": 2, "r4": 4, "r8": 8}
MAX_RADIUS_VARIANT = "r8"
OUTLINE_COLOR = (0.0, 0.0, 0.0, 1.0)

TOON_PARAMS = {"color": "rgb", "ramp": "ramp", "outline_width": "width"}
MIRROR_PARAMS = {"color": "rgb", "reflectivity": "unit", "highlight": "bool", "streaks": "texture",
                 "highlight_color": "rgb", "streak_weight": "float", "outline_width": "width"}
TECHNIQUE_PARAMS = {"toon": TOON_PARAMS, "mirror": MIRROR_PARAMS}


class PlanError(SceneError):
    """A scene that is valid as a file but not renderable (unknown technique, bad params)."""


# --------------------------------------------------------------------------- scene params
def _check_params(scene: Scene) -> dict[str, dict]:
    where = str(scene.path)
    out = {}
    for i, o in enumerate(scene.objects):
        spec = TECHNIQUE_PARAMS.get(o.technique)
        at = f"{where}: objects[{i}]"
        if spec is None:
            raise PlanError(f"{at}.technique: unknown technique '{o.technique}' (the harness draws: {', '.join(TECHNIQUE_PARAMS)})")
        p = {}
        for k, v in o.params.items():
            kind = spec.get(k)
            if kind is None:
                raise PlanError(f"{at}.params.{k}: unknown parameter of technique '{o.technique}' (known: {', '.join(spec)})")
            p[k] = _check_value(v, kind, f"{at}.params.{k}", scene)
        if o.technique == "toon":
            p.setdefault("color", (0.8, 0.8, 0.8))
            p.setdefault("outline_width", 0)
            if "ramp" not in p:
                raise PlanError(f"{at}.params.ramp: required (a name from [ramps])")
        else:
            p.setdefault("color", (0.2, 0.2, 0.25))
            p.setdefault("reflectivity", 1.0)
            p.setdefault("highlight", True)
            p.setdefault("highlight_color", (1.0, 1.0, 1.0))
            p.setdefault("streak_weight", 0.5)
            p.setdefault("outline_width", 0)
            if p["highlight"] and "streaks" not in p:
                raise PlanError(f"{at}.params.streaks: required when highlight = true (a name from [textures])")
            if o.mesh.kind != "plane":
                raise PlanError(f"{at}.mesh.kind: a planar mirror needs a 'plane' mesh, not '{o.mesh.kind}'")
        out[o.name] = p
    return out


def _check_value(v, kind, at, scene):
    if kind == "rgb":
        if not (isinstance(v, list) and len(v) == 3 and all(isinstance(x, (int, float)) and not isinstance(x, bool) and 0 <= x <= 1 for x in v)):
            raise PlanError(f"{at}: expected [r, g, b] with components in 0..1, got {v!r}")
        return tuple(float(x) for x in v)
    if kind in ("unit", "float"):
        if not isinstance(v, (int, float)) or isinstance(v, bool) or (kind == "unit" and not 0 <= v <= 1):
            raise PlanError(f"{at}: expected a number{' in 0..1' if kind == 'unit' else ''}, got {v!r}")
        return float(v)
    if kind == "bool":
        if not isinstance(v, bool):
            raise PlanError(f"{at}: expected true or false, got {v!r}")
        return v
    if kind == "width":
        if not isinstance(v, int) or isinstance(v, bool) or not 0 <= v <= OUTLINE_RADII[MAX_RADIUS_VARIANT]:
            raise PlanError(f"{at}: expected an outline width in pixels, 0..{OUTLINE_RADII[MAX_RADIUS_VARIANT]}, got {v!r}")
        return v
    if kind == "ramp":
        if v not in scene.ramps:
            raise PlanError(f"{at}: no ramp named {v!r} (ramps: {', '.join(scene.ramps) or 'none'})")
        return v
    if kind == "texture":
        if v not in scene.textures:
            raise PlanError(f"{at}: no texture named {v!r} (textures: {', '.join(scene.textures) or 'none'})")
        return v
    raise AssertionError(kind)


# --------------------------------------------------------------------------- decisions
@dataclass
class Draw:
    obj: SceneObject
    variant: str                 # technique variant name
    mirror_texture: str | None = None


@dataclass
class Pass:
    name: str
    kind: str                    # shade | outline_dilate | outline_composite
    camera: str                  # "main" or the mirror's name
    draws: list[Draw] = field(default_factory=list)
    outline: bool = False        # shade pass writes the id target
    color: str = "color"


@dataclass
class FramePlan:
    passes: list[Pass]
    skipped: list[str]           # "what: why"


@dataclass
class Plan:
    scene: Scene
    params: dict[str, dict]
    skip: bool
    frames: list[FramePlan]
    radius_variant: str

    def variants(self) -> dict[str, set[str]]:
        out: dict[str, set[str]] = {}
        for f in self.frames:
            for p in f.passes:
                if p.kind == "shade":
                    for d in p.draws:
                        out.setdefault(d.obj.technique, set()).add(d.variant)
                else:
                    out.setdefault("outline", set()).add(f"radius-{self.radius_variant}")
        return out


def _mirror_plane(scene: Scene, o: SceneObject, frame: int) -> np.ndarray:
    return xform.transform_plane(scene.model(o, frame))


def _outside_frustum(view_proj: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    """Conservative: True only when all 8 corners lie outside one clip plane (Vulkan clip)."""
    c = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    h = c @ view_proj.T
    x, y, z, w = h[:, 0], h[:, 1], h[:, 2], h[:, 3]
    return bool(np.all(x < -w) or np.all(x > w) or np.all(y < -w) or np.all(y > w) or np.all(z < 0) or np.all(z > w))


def view_proj(scene: Scene, frame: int, mirror: SceneObject | None = None):
    """(view_proj, eye, view) of the main camera, or of the camera mirrored in `mirror` with its
    near plane moved onto the mirror (oblique projection), so nothing behind it is reflected."""
    view, proj = scene.view(frame), scene.projection(frame)
    eye = scene.camera_pose(frame).position
    if mirror is None:
        return proj @ view, eye, view
    pl = _mirror_plane(scene, mirror, frame)
    r = xform.reflection(pl)
    mview = view @ r
    plane_view = np.linalg.inv(mview).T @ pl
    if plane_view[3] < 0.0:
        proj = xform.oblique_near_plane(proj, plane_view)
    # else the real eye is behind the mirror: it is invisible and only --no-skip renders its
    # reflection, which no pixel shows; the plain projection serves.
    return proj @ mview, (r @ np.array([*eye, 1.0]))[:3], mview


def decide(scene: Scene, skip: bool = True, radius: str | None = None) -> Plan:
    """`radius` forces an outline radius variant (r2, r4, r8): the run-time-against-error
    benchmark uses it; a radius below the widest outline clamps those outlines."""
    params = _check_params(scene)
    widths = [params[o.name]["outline_width"] for o in scene.objects]
    any_outline = any(w > 0 for w in widths)
    if radius is not None:
        if radius not in OUTLINE_RADII:
            raise PlanError(f"outline radius {radius!r}: not one of {', '.join(OUTLINE_RADII)}")
    elif skip:
        need = max(widths, default=0)
        radius = next((n for n, r in sorted(OUTLINE_RADII.items(), key=lambda kv: kv[1]) if r >= need), MAX_RADIUS_VARIANT)
    else:
        radius = MAX_RADIUS_VARIANT
    use_outline = any_outline or not skip
    frames = []
    for f in range(scene.frames):
        vp_main, eye, _ = view_proj(scene, f)
        skipped: list[str] = []
        passes: list[Pass] = []
        mirrors = [o for o in scene.objects if o.technique == "mirror"]
        others = [o for o in scene.objects if o.technique != "mirror"]
        visible_mirrors = []
        for m in mirrors:
            pl = _mirror_plane(scene, m, f)
            facing = float(pl[:3] @ eye + pl[3]) > 0.0
            inside = not _outside_frustum(vp_main, *scene.world_bounds(m, f))
            if skip and not facing:
                skipped.append(f"reflect.{m.name}: mirror faces away from the camera")
            elif skip and not inside:
                skipped.append(f"reflect.{m.name}: mirror outside the view frustum")
            else:
                visible_mirrors.append(m)
        for m in visible_mirrors:
            vp, _, _ = view_proj(scene, f, m)
            draws = []
            for o in others:
                if skip and _outside_frustum(vp, *scene.world_bounds(o, f)):
                    skipped.append(f"reflect.{m.name}.shade draw {o.name}: outside the mirrored frustum")
                    continue
                draws.append(Draw(o, _variant(o, params, use_outline)))
            passes += _shade_and_outline(f"reflect.{m.name}", m.name, draws, use_outline, skip, params, skipped,
                                         color=f"reflection.{m.name}")
        draws = []
        for o in scene.objects:
            if o.technique == "mirror" and o not in visible_mirrors:
                continue    # its reflection was skipped: it is invisible (reason listed above)
            if skip and _outside_frustum(vp_main, *scene.world_bounds(o, f)):
                skipped.append(f"shade draw {o.name}: outside the view frustum")
                continue
            draws.append(Draw(o, _variant(o, params, use_outline),
                              f"reflection.{o.name}" if o.technique == "mirror" else None))
        passes += _shade_and_outline("", "main", draws, use_outline, skip, params, skipped, color="color")
        frames.append(FramePlan(passes, skipped))
    return Plan(scene, params, skip, frames, radius)


def _variant(o: SceneObject, params: dict, outline: bool) -> str:
    p = params[o.name]
    if o.technique == "toon":
        return f"outline-{'on' if outline else 'off'}"
    return f"highlight-{'on' if p['highlight'] else 'off'}_outline-{'on' if outline else 'off'}"


def _shade_and_outline(prefix, camera, draws, use_outline, skip, params, skipped, color):
    name = (lambda n: f"{prefix}.{n}" if prefix else n)
    drawn_widths = [params[d.obj.name]["outline_width"] for d in draws]
    outline = use_outline and (not skip or any(w > 0 for w in drawn_widths))
    out = [Pass(name("shade"), "shade", camera, draws, outline, color)]
    if outline:
        out.append(Pass(name("outline_dilate"), "outline_dilate", camera, color=color))
        out.append(Pass(name("outline_composite"), "outline_composite", camera, color=color))
    elif use_outline:
        skipped.append(f"{name('outline_dilate')}, {name('outline_composite')}: nothing drawn in {name('shade')} has an outline")
    return out


def variants_for_scenes(specs: list[str]) -> dict[str, set[str]]:
    """Technique -> variant names the given scenes use (for `toonflect build --scene`)."""
    from .scenes import resolve_scene
    out: dict[str, set[str]] = {}
    for s in specs:
        plan = decide(resolve_scene(s))
        for t, vs in plan.variants().items():
            out.setdefault(t, set()).update(vs)
    return out


# --------------------------------------------------------------------------- emission
_FMT = {"vec2<f32>": "float32x2", "vec3<f32>": "float32x3", "vec4<f32>": "float32x4"}
_VERTEX_ATTRS = {0: 0, 1: 12, 2: 24}      # location -> byte offset in the 32-byte vertex


class Manifest:
    def __init__(self, pack_dir: Path):
        self.dir = Path(pack_dir)
        path = self.dir / "manifest.json"
        try:
            self.doc = json.loads(path.read_text())
        except FileNotFoundError:
            raise PlanError(f"{path}: no pack manifest; run `toonflect build`") from None

    def stage(self, tech: str, variant: str, stage: str) -> dict:
        try:
            return self.doc["techniques"][tech]["variants"][variant]["stages"][stage]
        except KeyError:
            raise PlanError(f"{self.dir}/manifest.json: no {tech}/{variant}/{stage} in the pack; "
                            f"run `toonflect build` (a --features or --scene build leaves variants out)") from None

    def program(self, tech: str, program: str) -> dict:
        return self.doc["techniques"][tech]["programs"][program]


def _pack(stage_entry: dict, set_: int, binding: int, values: dict) -> bytes:
    res = next((r for r in stage_entry["resources"] if (r["set"], r["binding"]) == (set_, binding)), None)
    if res is None:
        raise PlanError(f"{stage_entry['source']}: no uniform block at set {set_}, binding {binding}")
    buf = bytearray(res["size"])
    names = {m["name"] for m in res["members"]}
    for k in values:
        if k not in names:
            raise PlanError(f"{stage_entry['source']}: block {res.get('type_name', res['name'])} has no member {k!r}")
    for m in res["members"]:
        if m["name"] not in values:
            continue
        v = values[m["name"]]
        t = m["type"]
        if t == "mat4x4<f32>":
            data = xform.mat4_bytes(v)
        elif t.endswith("<f32>") or t == "f32":
            data = np.asarray(v, dtype="<f4").tobytes()
        elif t.endswith("<u32>") or t == "u32":
            data = np.asarray(v, dtype="<u4").tobytes()
        elif t.endswith("<i32>") or t == "i32":
            data = np.asarray(v, dtype="<i4").tobytes()
        else:
            raise PlanError(f"{stage_entry['source']}: cannot pack member {m['name']} of type {t}")
        if len(data) != m["size"]:
            raise PlanError(f"{stage_entry['source']}: member {m['name']}: {len(data)} bytes for a {m['size']}-byte {t}")
        buf[m["offset"]:m["offset"] + len(data)] = data
    return bytes(buf)


@dataclass
class Emitted:
    script: dict
    blobs: dict[str, bytes]
    summary: dict


def emit(plan: Plan, manifest: Manifest) -> Emitted:
    """The FrameScript for `plan` (shader paths absolute, into the pack)."""
    scene = plan.scene
    w, h = scene.size
    blobs: dict[str, bytes] = {}
    script = {"version": 1, "width": w, "height": h, "textures": {}, "samplers": {}, "buffers": {},
              "shader_modules": {}, "pipelines": {}, "frames": []}
    T, B = script["textures"], script["buffers"]

    def blob(name: str, data: bytes) -> str:
        rel = f"blobs/{name}.bin"
        blobs[rel] = data
        return rel

    def module(tech, variant, stage) -> str:
        key = f"{tech}/{variant}/{stage}"
        if key not in script["shader_modules"]:
            e = manifest.stage(tech, variant, stage)
            mod = {"stage": e["stage"]}
            for t, te in e["targets"].items():
                if te["status"] != "ok":
                    continue
                m = {"path": str((manifest.dir / te["path"]).resolve()), "entry": te["entry_point"]}
                if t.startswith("glsl"):
                    m["uniform_blocks"] = te["uniform_blocks"]
                    m["samplers"] = [{"name": s["name"], "texture": s["texture"], "sampler": s["sampler"]} for s in te["samplers"]]
                mod[t] = m
            script["shader_modules"][key] = mod
        return key

    # samplers and static textures
    script["samplers"] = {"nearest_clamp": {"filter": "nearest", "address": "clamp"},
                          "nearest_repeat": {"filter": "nearest", "address": "repeat"}}
    used_ramps = sorted({p["ramp"] for p in plan.params.values() if "ramp" in p})
    for r in used_ramps:
        img = scene.ramps[r].rgba8()
        T[f"ramp.{r}"] = {"width": img.shape[1], "height": 1, "format": "rgba8unorm",
                          "data": blob(f"ramp.{r}", img.tobytes()), "sampled": True, "render_target": False}
    used_tex = sorted({p["streaks"] for p in plan.params.values() if p.get("highlight") and "streaks" in p})
    for t in used_tex:
        img = textures.load(scene.textures[t])
        T[f"tex.{t}"] = {"width": img.shape[1], "height": img.shape[0], "format": "rgba8unorm",
                         "data": blob(f"tex.{t}", img.tobytes()), "sampled": True, "render_target": False}
    screen = lambda fmt, rt=True: {"width": w, "height": h, "format": fmt, "data": None, "sampled": True, "render_target": rt}
    T["color"] = screen("rgba8unorm")
    T["depth"] = dict(screen("depth32float"), sampled=False)
    any_outline = any(p.outline for f in plan.frames for p in f.passes)
    if any_outline:
        T["ids"] = screen("rg32uint")
        T["mask"] = screen("rgba8unorm")
    for o in scene.objects:
        if o.technique == "mirror" and any(p.color == f"reflection.{o.name}" for f in plan.frames for p in f.passes):
            T[f"reflection.{o.name}"] = screen("rgba8unorm")

    # meshes (shared between objects with equal mesh tables)
    mesh_names: dict[int, str] = {}
    for o in scene.objects:
        mesh = scene.mesh(o)
        if id(mesh) not in mesh_names:
            n = f"mesh{len(mesh_names)}"
            mesh_names[id(mesh)] = n
            B[f"{n}.vertices"] = {"usage": "vertex", "size": len(mesh.vertex_bytes()), "data": blob(f"{n}.vertices", mesh.vertex_bytes())}
            B[f"{n}.indices"] = {"usage": "index", "size": len(mesh.index_bytes()), "data": blob(f"{n}.indices", mesh.index_bytes())}

    light = scene.lights[0] if scene.lights else None
    to_light = light.to_light if light else np.array([0.0, 1.0, 0.0])
    light_color = light.color if light else (1.0, 1.0, 1.0)
    fe = manifest.stage("toon", "outline-off", "toon.vert")     # frame and object blocks: include/*_pars.glsl

    def frame_block(vp, eye, view):
        return _pack(fe, 0, 0, {"view_proj": vp, "view": view, "camera_pos": [*eye, 1.0],
                                "light_dir": [*to_light, 0.0], "light_color": [*light_color, 0.0],
                                "viewport": [w, h, 1.0 / w, 1.0 / h]})

    def ubo(name, size):
        if name not in B:
            B[name] = {"usage": "uniform", "size": size, "data": None}

    def pipeline(tech, variant, program, targets, reflect, blend=None, depth=True):
        prog = manifest.program(tech, program)
        name = f"{tech}.{variant}.{program}{'.mirrored' if reflect else ''}{'.' + '+'.join(t['format'] for t in targets)}"
        if name in script["pipelines"]:
            return name
        vkey = module(tech, variant, prog["vertex"])
        fkey = module(tech, variant, prog["fragment"])
        inputs = manifest.stage(tech, variant, prog["vertex"])["inputs"]
        layout = None
        if inputs:
            layout = {"stride": 32, "attributes": [{"location": i["location"], "format": _FMT[i["type"]],
                                                     "offset": _VERTEX_ATTRS[i["location"]]} for i in inputs]}
        script["pipelines"][name] = {
            "vertex": vkey, "fragment": fkey, "vertex_layout": layout, "topology": "triangle-list",
            "cull": "back" if layout else "none", "front_face": "cw" if reflect else "ccw",
            "depth": {"format": "depth32float", "test": "less", "write": True} if depth else None,
            "color": [dict(t, blend=(blend if i == 0 else None), write_mask="rgba") for i, t in enumerate(targets)],
        }
        return name

    outline_style = None
    if any_outline:
        dil = manifest.stage("outline", f"radius-{plan.radius_variant}", "outline_dilate.frag")
        outline_style = _pack(dil, 0, 0, {"color": OUTLINE_COLOR})
        B["outline.style"] = {"usage": "uniform", "size": len(outline_style), "data": blob("outline.style", outline_style)}

    frames_summary = []
    bg = [*scene.background, 1.0]
    for fi, fp in enumerate(plan.frames):
        frame = {"buffers": {}, "passes": [], "output": "color"}
        cams = {"main": view_proj(scene, fi)}
        for p in fp.passes:
            if p.camera != "main" and p.camera not in cams:
                cams[p.camera] = view_proj(scene, fi, scene.object(p.camera))
        for cam, (vp, eye, view) in cams.items():
            data = frame_block(vp, eye, view)
            ubo(f"frame.{cam}", len(data))
            frame["buffers"][f"frame.{cam}"] = blob(f"f{fi}.frame.{cam}", data)
        for p in fp.passes:
            if p.kind == "shade":
                targets = [{"format": "rgba8unorm"}] + ([{"format": "rg32uint"}] if p.outline else [])
                fpass = {"name": p.name, "color": [{"texture": p.color, "clear": bg}]
                         + ([{"texture": "ids", "clear": [0, 0, 0, 0]}] if p.outline else []),
                         "depth": {"texture": "depth", "clear": 1.0}, "draws": []}
                for d in p.draws:
                    o, prm = d.obj, plan.params[d.obj.name]
                    mesh = mesh_names[id(scene.mesh(o))]
                    model = scene.model(o, fi)
                    if o.technique == "toon":
                        pl = pipeline("toon", d.variant, "shade", targets, p.camera != "main")
                        st = manifest.stage("toon", d.variant, "toon.frag")
                    else:
                        pl = pipeline("mirror", d.variant, "surface", targets, False)
                        st = manifest.stage("mirror", d.variant, "mirror.frag")
                    obj_data = _pack(st, 1, 0, {"model": model, "normal_matrix": xform.normal_matrix(model),
                                                "color": [*prm["color"], 1.0],
                                                "outline": [o.index + 1, prm["outline_width"], 0, 0]})
                    bname = f"object.{o.name}"        # the same block in every pass of the frame
                    ubo(bname, len(obj_data))
                    frame["buffers"][bname] = blob(f"f{fi}.{bname}", obj_data)
                    binds = [{"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": f"frame.{p.camera}"},
                             {"set": 1, "binding": 0, "kind": "uniform_buffer", "resource": bname}]
                    if o.technique == "toon":
                        binds += [{"set": 1, "binding": 1, "kind": "texture", "resource": f"ramp.{prm['ramp']}"},
                                  {"set": 1, "binding": 2, "kind": "sampler", "resource": "nearest_clamp"}]
                    else:
                        mdata = _mirror_block(st, scene, o, fi, prm)
                        ubo(f"mirror.{o.name}", len(mdata))
                        frame["buffers"][f"mirror.{o.name}"] = blob(f"f{fi}.mirror.{o.name}", mdata)
                        binds += [{"set": 1, "binding": 1, "kind": "uniform_buffer", "resource": f"mirror.{o.name}"},
                                  {"set": 1, "binding": 2, "kind": "texture", "resource": d.mirror_texture},
                                  {"set": 1, "binding": 3, "kind": "sampler", "resource": "nearest_clamp"}]
                        if prm["highlight"]:
                            binds += [{"set": 1, "binding": 4, "kind": "texture", "resource": f"tex.{prm['streaks']}"},
                                      {"set": 1, "binding": 5, "kind": "sampler", "resource": "nearest_repeat"}]
                    fpass["draws"].append({"pipeline": pl, "vertex_buffer": f"{mesh}.vertices",
                                           "index_buffer": f"{mesh}.indices", "count": scene.mesh(o).index_count,
                                           "bindings": binds})
            elif p.kind == "outline_dilate":
                pl = pipeline("outline", f"radius-{plan.radius_variant}", "dilate", [{"format": "rgba8unorm"}], False, depth=False)
                fpass = {"name": p.name, "color": [{"texture": "mask", "clear": [0, 0, 0, 0]}], "depth": None,
                         "draws": [{"pipeline": pl, "vertex_buffer": None, "index_buffer": None, "count": 3,
                                    "bindings": [{"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": "outline.style"},
                                                 {"set": 0, "binding": 1, "kind": "texture", "resource": "ids"}]}]}
            else:
                alpha = {"color": {"op": "add", "src": "src-alpha", "dst": "one-minus-src-alpha"},
                         "alpha": {"op": "add", "src": "zero", "dst": "one"}}
                pl = pipeline("outline", f"radius-{plan.radius_variant}", "composite", [{"format": "rgba8unorm"}], False,
                              blend=alpha, depth=False)
                fpass = {"name": p.name, "color": [{"texture": p.color, "clear": None}], "depth": None,
                         "draws": [{"pipeline": pl, "vertex_buffer": None, "index_buffer": None, "count": 3,
                                    "bindings": [{"set": 0, "binding": 2, "kind": "texture", "resource": "mask"}]}]}
            frame["passes"].append(fpass)
        for bname, rel in frame["buffers"].items():
            if B[bname]["data"] is None:       # initial contents: its first frame's
                B[bname]["data"] = rel
        script["frames"].append(frame)
        frames_summary.append({"passes": [p.name for p in fp.passes], "skipped": fp.skipped,
                               "draws": sum(len(p.draws) for p in fp.passes)})
    used = plan.variants()
    in_pack = {t: set(e["variants"]) for t, e in manifest.doc.get("techniques", {}).items()}
    summary = {"scene": scene.name, "skip": plan.skip, "frames": frames_summary,
               "variants": {t: sorted(v) for t, v in sorted(used.items())},
               "variants_skipped": {t: sorted(vs - used.get(t, set())) for t, vs in sorted(in_pack.items())
                                    if vs - used.get(t, set())},
               "pipelines": len(script["pipelines"])}
    return Emitted(script, blobs, summary)


def _mirror_block(stage_entry, scene: Scene, o: SceneObject, frame: int, prm: dict) -> bytes:
    model = scene.model(o, frame)
    mesh = scene.mesh(o)
    ex = mesh.extent
    u = model[:3, :3] @ np.array([1.0, 0.0, 0.0])
    v = model[:3, :3] @ np.array([0.0, 0.0, 1.0])
    width, height = float(np.linalg.norm(u)) * ex[0], float(np.linalg.norm(v)) * ex[2]
    center = (model @ np.array([*mesh.center, 1.0]))[:3]
    return _pack(stage_entry, 1, 1, {
        "center": [*center, 1.0],
        "axis_u": [*(u / np.linalg.norm(u)), width],
        "axis_v": [*(v / np.linalg.norm(v)), height],
        "highlight": [*prm["highlight_color"], prm["streak_weight"]],
        "surface": [prm["reflectivity"], 0.0, 0.0, 0.0],
    })


def write(emitted: Emitted, out_dir: Path) -> Path:
    """Write frame.json and its blobs under out_dir (created); returns out_dir."""
    out_dir = Path(out_dir)
    (out_dir / "blobs").mkdir(parents=True, exist_ok=True)
    for rel, data in emitted.blobs.items():
        (out_dir / rel).write_bytes(data)
    (out_dir / "frame.json").write_text(json.dumps(emitted.script, indent=1) + "\n")
    return out_dir
