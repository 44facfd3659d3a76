"""The declarative scene format (docs/scenes.md): load, validate, and evaluate per frame.

A scene is one TOML file, validated against docs/schemas/scene.schema.json (JSON Schema 2020-12)
and then checked for what a schema cannot say (unique names, files that must exist, key
order, a camera that can look somewhere). Every problem becomes a ``SceneError`` whose
message has one line per problem, each naming the file and the field:

    harness/scenes/x.toml: objects[2].mesh.kind: 'cube' is not one of ['plane', ...]

Numbers: every number in the file (``params`` and texture generator params included) must be
finite (TOML's ``nan`` and ``inf`` are refused by field); coordinates, angles and sizes have
bounds in the schema (+-1e6 and the like) so that every matrix of every frame fits float32;
vectors that are normalised (light directions, camera up) are at least ``MIN_LENGTH`` long;
scale components stay at least ``MIN_SCALE`` away from 0 at every frame (the model matrix and
its inverse stay finite); the horizontal field of view that ``fov_y_deg`` and the image's
aspect ratio give stays below ``MAX_FOV_X_DEG`` (beyond it every object is a fraction of a
pixel wide: a 16384 x 1 image at fov_y_deg = 45 sees 179.98 degrees across).
Files: an image texture, a glTF mesh and the files a glTF names (``buffers[].uri``,
``images[].uri``) must resolve, symlinks followed, inside the scene file's folder (data: URIs
are fine), or the field is refused; nothing outside that folder is read.

    scene = load_scene("harness/scenes/toon-basics.toml")
    for f in range(scene.frames):
        view, proj = scene.view(f), scene.projection()
        for obj in scene.objects:
            model = scene.model(obj, f)
            mesh = scene.mesh(obj)           # meshes.Mesh, built once at load

What this module does not do: it does not check technique names or technique ``params``
(the planner does, against the technique recipes), and it does not generate or read
textures (the planner does; ``Texture.image`` is an existing, absolute path).
"""
from __future__ import annotations

import bisect
import copy
import functools
import json
import math
import os
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import jsonschema
import jsonschema.exceptions
import jsonschema.validators
import numpy as np

from . import meshes, xform

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "docs" / "schemas" / "scene.schema.json"
MIN_LENGTH = 1e-9        # shortest vector that is normalised (light direction, camera up)
MIN_SCALE = 1e-6         # smallest |scale component| (the schema bounds it by 1e6 from above)
MAX_FOV_X_DEG = 179.0    # largest horizontal field of view

Vec3 = tuple[float, float, float]


class SceneError(Exception):
    """A scene file is not valid. ``str(e)`` is one line per problem; ``e.errors`` the lines."""

    def __init__(self, message: str):
        super().__init__(message)
        self.errors = message.splitlines()


# ------------------------------------------------------------------------------- data model

@dataclass(frozen=True, eq=False)
class CameraPose:
    position: np.ndarray      # (3,) world space
    target: np.ndarray
    up: np.ndarray

    def view(self) -> np.ndarray:
        return xform.look_at(self.position, self.target, self.up)

    @property
    def forward(self) -> np.ndarray:
        d = self.target - self.position
        return d / np.linalg.norm(d)


@dataclass(frozen=True)
class CameraKey:
    frame: int
    position: Vec3
    target: Vec3
    up: Vec3


@dataclass(frozen=True)
class Camera:
    fov_y_deg: float
    near: float
    far: float
    keys: tuple[CameraKey, ...]

    def pose(self, frame: float) -> CameraPose:
        """Position, target and up at ``frame``: linear between keys, held outside them."""
        frames = [k.frame for k in self.keys]
        p, t, u = (_sample(frames, [np.array(getattr(k, a)) for k in self.keys], frame)
                   for a in ("position", "target", "up"))
        return CameraPose(p, t, u)

    def projection(self, aspect: float) -> np.ndarray:
        return xform.perspective(self.fov_y_deg, aspect, self.near, self.far)


@dataclass(frozen=True)
class DirectionalLight:
    kind: str                 # "directional"
    direction: Vec3           # as written: the direction the light travels
    color: Vec3

    @property
    def unit_direction(self) -> np.ndarray:
        d = np.array(self.direction)
        return d / np.linalg.norm(d)

    @property
    def to_light(self) -> np.ndarray:
        """Unit vector from a surface towards the light (the L of N . L)."""
        return -self.unit_direction


@dataclass(frozen=True)
class Ramp:
    name: str
    values: tuple[Vec3, ...]  # texels left to right, linear rgb 0..1 (grey entries expanded)

    @property
    def width(self) -> int:
        return len(self.values)

    def rgba8(self) -> np.ndarray:
        """The ramp as a 1 x N x 4 uint8 image (alpha 255), values rounded to nearest."""
        v = np.floor(np.array(self.values, dtype=np.float64) * 255.0 + 0.5).astype(np.uint8)
        out = np.full((1, len(v), 4), 255, dtype=np.uint8)
        out[0, :, :3] = v
        return out


@dataclass(frozen=True, eq=False)
class Texture:
    name: str
    generate: str | None      # generator name, or None for an image file
    params: dict              # generator parameters ({} for images)
    image: Path | None        # absolute path of an existing file, or None
    where: str = ""           # the scene file, for messages (textures.load)


@dataclass(frozen=True)
class MeshSpec:
    """A mesh table with defaults filled in; hashable, so equal specs can share one mesh."""
    kind: str
    args: tuple[tuple[str, Any], ...]   # sorted (name, value); lists as tuples; gltf path absolute
    root: Path | None = None            # gltf: the folder its buffers must resolve inside

    @property
    def kwargs(self) -> dict:
        return dict(self.args)

    def build(self) -> meshes.Mesh:
        if self.kind == "gltf":
            return meshes.load_gltf(**self.kwargs, root=self.root)
        return meshes.build(self.kind, **self.kwargs)


@dataclass(frozen=True)
class Transform:
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate_deg: Vec3 = (0.0, 0.0, 0.0)
    scale: Vec3 = (1.0, 1.0, 1.0)

    def matrix(self) -> np.ndarray:
        """``T @ Rz @ Ry @ Rx @ S`` (xform.model_matrix)."""
        return xform.model_matrix(self.translate, self.rotate_deg, self.scale)


@dataclass(frozen=True)
class ObjectKey:
    frame: int
    translate: Vec3 | None = None
    rotate_deg: Vec3 | None = None
    scale: Vec3 | None = None


CHANNELS = ("translate", "rotate_deg", "scale")


@dataclass(frozen=True, eq=False)
class SceneObject:
    name: str
    index: int                # position in the scene's objects list
    mesh: MeshSpec
    transform: Transform      # base transform (channels without keys)
    technique: str
    params: dict              # free-form; checked by the planner
    keys: tuple[ObjectKey, ...] = ()

    def transform_at(self, frame: float) -> Transform:
        """Each channel interpolates linearly over the keys that set it (held outside them);
        a channel no key sets keeps ``transform``'s value."""
        vals = {}
        for ch in CHANNELS:
            ks = [k for k in self.keys if getattr(k, ch) is not None]
            if not ks:
                vals[ch] = getattr(self.transform, ch)
            else:
                v = _sample([k.frame for k in ks], [np.array(getattr(k, ch)) for k in ks], frame)
                vals[ch] = tuple(float(x) for x in v)
        return Transform(**vals)

    def model(self, frame: float) -> np.ndarray:
        return self.transform_at(frame).matrix()

    @property
    def animated(self) -> bool:
        return bool(self.keys)


@dataclass(frozen=True)
class ResourceRef:
    object: str               # object name
    param: str                # path inside params, e.g. "ramp" or "layers[1].texture"
    kind: str                 # "ramp" or "texture"
    name: str


@dataclass(eq=False)
class Scene:
    path: Path                # the scene file (as given)
    name: str
    width: int
    height: int
    frames: int
    background: Vec3
    camera: Camera
    lights: tuple[DirectionalLight, ...]
    ramps: dict[str, Ramp]
    textures: dict[str, Texture]
    objects: tuple[SceneObject, ...]
    outline_color: Vec3 = (0.0, 0.0, 0.0)                   # the colour of every outline
    _meshes: dict = field(default_factory=dict, repr=False)   # MeshSpec -> Mesh

    @property
    def size(self) -> tuple[int, int]:
        return (self.width, self.height)

    @property
    def aspect(self) -> float:
        return self.width / self.height

    # -- per frame
    def camera_pose(self, frame: float) -> CameraPose:
        return self.camera.pose(frame)

    def view(self, frame: float) -> np.ndarray:
        """World-to-view matrix at ``frame``."""
        return self.camera.pose(frame).view()

    def projection(self, frame: float | None = None) -> np.ndarray:
        """Vulkan clip-space projection (xform.perspective). Field of view, near and far are
        not animated, so ``frame`` changes nothing; it is accepted for symmetry."""
        return self.camera.projection(self.aspect)

    def object(self, ref: str | int | SceneObject) -> SceneObject:
        if isinstance(ref, SceneObject):
            return ref
        if isinstance(ref, int):
            return self.objects[ref]
        for o in self.objects:
            if o.name == ref:
                return o
        raise KeyError(f"{self.path}: no object named {ref!r}")

    def model(self, obj: str | int | SceneObject, frame: float) -> np.ndarray:
        return self.object(obj).model(frame)

    def normal_matrix(self, obj: str | int | SceneObject, frame: float) -> np.ndarray:
        return xform.normal_matrix(self.model(obj, frame))

    def mesh(self, obj: str | int | SceneObject) -> meshes.Mesh:
        """The object's mesh (built at load; objects with equal mesh tables share one)."""
        spec = self.object(obj).mesh
        if spec not in self._meshes:
            self._meshes[spec] = spec.build()
        return self._meshes[spec]

    def world_bounds(self, obj: str | int | SceneObject, frame: float) -> tuple[np.ndarray, np.ndarray]:
        """World-space axis-aligned bounding box of the object at ``frame``."""
        m = self.mesh(obj)
        return xform.transform_aabb(self.model(obj, frame), m.bounds_min, m.bounds_max)

    # -- references
    def resource_refs(self, obj: str | int | SceneObject | None = None) -> list[ResourceRef]:
        """Every string in the objects' params (nested tables and arrays included) that names a
        ramp or a texture, in file order. The planner decides which params must be references;
        strings naming neither are not listed."""
        objs = self.objects if obj is None else (self.object(obj),)
        out = []
        for o in objs:
            for path, v in _strings(o.params, ""):
                if v in self.ramps:
                    out.append(ResourceRef(o.name, path, "ramp", v))
                elif v in self.textures:
                    out.append(ResourceRef(o.name, path, "texture", v))
        return out


# ----------------------------------------------------------------------------------- loading

def load_scene(path: str | Path) -> Scene:
    """Read, validate and build a scene file. Raises SceneError (never anything else for a
    bad file)."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as e:
        raise SceneError(f"{path}: cannot read: {e.strerror or e}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SceneError(f"{path}: not UTF-8 text (byte {e.start})") from None
    return parse_scene(text, p)


def parse_scene(text: str, path: str | Path) -> Scene:
    """Like load_scene for TOML text; ``path`` names the file in messages and is the base of
    relative paths inside it."""
    where = str(path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        m = re.search(r"\s*\(at line (\d+), column (\d+)\)$", msg)
        if m:
            raise SceneError(f"{where}:{m.group(1)}:{m.group(2)}: TOML syntax error: {msg[:m.start()]}") from None
        raise SceneError(f"{where}: TOML syntax error: {msg}") from None
    bad = [(field_path(parts), v) for parts, v in _nonfinite(data, ())]
    errors = [f"{at}: {_toml_repr(v)} is not a finite number (nan and inf are not allowed in a scene)"
              for at, v in bad]
    # the schema would say "inf is greater than the maximum ..." about the same fields
    errors += [e for e in _schema_errors(data) if not any(e.startswith((f"{at}:", f"{at}.", f"{at}["))
                                                          for at, _ in bad)]
    if errors:
        raise SceneError("\n".join(f"{where}: {e}" for e in errors))
    return _build(data, Path(path), where)


def _nonfinite(v, parts: tuple) -> Iterator[tuple[tuple, float]]:
    """(path parts, value) of every NaN or infinite float in nested tables and arrays."""
    if isinstance(v, float) and not math.isfinite(v):
        yield parts, v
    elif isinstance(v, dict):
        for k, x in v.items():
            yield from _nonfinite(x, parts + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from _nonfinite(x, parts + (i,))


@functools.lru_cache(maxsize=1)
def schema() -> dict:
    """The scene JSON Schema (docs/schemas/scene.schema.json)."""
    try:
        return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise SceneError(f"{SCHEMA_PATH}: cannot read the scene schema: {e}") from None


@functools.lru_cache(maxsize=1)
def _validator() -> jsonschema.Draft202012Validator:
    # TOML tells integers from floats: 3.0 is a float, so "integer" must not accept it
    # (JSON Schema's own integer accepts any number with a zero fraction).
    base = jsonschema.Draft202012Validator
    strict = base.TYPE_CHECKER.redefine(
        "integer", lambda _, v: isinstance(v, int) and not isinstance(v, bool))
    return jsonschema.validators.extend(base, type_checker=strict)(schema())


def _defaults(defname: str | None) -> dict:
    """{property: default} of a $defs entry (or of the top level for None)."""
    s = schema() if defname is None else schema()["$defs"][defname]
    return {k: copy.deepcopy(v["default"]) for k, v in s.get("properties", {}).items() if "default" in v}


# -------------------------------------------------------------------------- schema messages

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_-]*$")
_TOML_TYPES = {"object": "table", "array": "array", "string": "string", "integer": "integer",
               "number": "number", "boolean": "boolean", "null": "null"}


def _join(path: str, key: str | int) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    if _IDENT.match(key):
        return f"{path}.{key}" if path else key
    return f"{path}[{json.dumps(key)}]"


def field_path(parts) -> str:
    """objects[2].mesh.kind from ('objects', 2, 'mesh', 'kind')."""
    out = ""
    for p in parts:
        out = _join(out, p)
    return out or "(top level)"


def _toml_type(v) -> str:
    if isinstance(v, bool):
        return "boolean"
    if isinstance(v, int):
        return "integer"
    if isinstance(v, float):
        return "float"
    if isinstance(v, str):
        return "string"
    if isinstance(v, list):
        return "array"
    if isinstance(v, dict):
        return "table"
    return type(v).__name__       # datetime, date, time


def _toml_repr(v) -> str:
    """A value as TOML spells it (true, not True; nan, inf), tables as their keys."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and not math.isfinite(v):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
    if isinstance(v, list):
        return "[" + ", ".join(_toml_repr(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(map(str, v)) + "}"
    return repr(v)


def _short(v) -> str:
    r = _toml_repr(v)
    return r if len(r) <= 60 else r[:57] + "..."


def _schema_errors(data: dict) -> list[str]:
    lines: list[str] = []
    for err in _validator().iter_errors(data):
        for line in _messages(err):
            if line not in lines:
                lines.append(line)
    return lines


def _messages(err: jsonschema.exceptions.ValidationError) -> Iterator[str]:
    v, inst, sch = err.validator, err.instance, err.schema
    path = list(err.absolute_path)
    custom = sch.get("errorMessage", {}).get(v) if isinstance(sch, dict) else None
    here = field_path(path)
    if v == "additionalProperties" and err.validator_value is False:
        allowed = list(sch.get("properties", {}))
        for k in inst:
            if k not in allowed and not any(re.search(p, k) for p in sch.get("patternProperties", {})):
                yield f"{field_path(path + [k])}: unknown key; allowed keys: {', '.join(allowed)}"
    elif v == "required":
        for k in err.validator_value:
            if k not in inst:
                yield f"{field_path(path + [k])}: required key is missing"
    elif v == "type":
        want = err.validator_value if isinstance(err.validator_value, list) else [err.validator_value]
        yield f"{here}: expected {' or '.join(_TOML_TYPES.get(t, t) for t in want)}, got {_toml_type(inst)} {_short(inst)}"
    elif v == "enum":
        yield f"{here}: {_short(inst)} is not one of {err.validator_value!r}"
    elif v in ("minItems", "maxItems") and isinstance(inst, list):
        lo, hi = sch.get("minItems"), sch.get("maxItems")
        n = err.validator_value
        how = "exactly" if lo == hi else ("at least" if v == "minItems" else "at most")
        yield f"{here}: expected {how} {n} item{'s' if n != 1 else ''}, got {len(inst)}"
    elif v == "pattern" and custom:
        yield f"{here}: {_short(inst)} {custom}"
    elif custom:
        yield f"{here}: {custom}"
    elif v in ("oneOf", "anyOf") and err.context:
        best = jsonschema.exceptions.best_match(err.context)
        yield from _messages(best)
    else:
        yield f"{here}: {err.message}"


# ------------------------------------------------------------------------ semantic checks

def _vec(v) -> Vec3:
    return tuple(float(x) for x in v)


def _scale3(v) -> Vec3:
    return (float(v),) * 3 if isinstance(v, (int, float)) else _vec(v)


def _sample(frames: list[int], values: list[np.ndarray], frame: float) -> np.ndarray:
    """Linear interpolation over keys at ``frames`` (increasing), held outside them."""
    if frame <= frames[0]:
        return values[0].astype(np.float64)
    if frame >= frames[-1]:
        return values[-1].astype(np.float64)
    k = bisect.bisect_right(frames, frame) - 1
    t = (frame - frames[k]) / (frames[k + 1] - frames[k])
    return (1.0 - t) * values[k] + t * values[k + 1]


def _strings(v, path: str) -> Iterator[tuple[str, str]]:
    """(path, value) of every string in nested tables and arrays."""
    if isinstance(v, str):
        yield path, v
    elif isinstance(v, dict):
        for k, x in v.items():
            yield from _strings(x, _join(path, k))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from _strings(x, _join(path, i))


def _increasing(keys: list[dict], at: str, errors: list[str]) -> bool:
    ok = True
    for i in range(1, len(keys)):
        if keys[i]["frame"] <= keys[i - 1]["frame"]:
            errors.append(f"{at}[{i}].frame: {keys[i]['frame']} must be greater than the previous key's frame "
                          f"({keys[i - 1]['frame']}); keys go in increasing frame order")
            ok = False
    return ok


def _too_short(v: Vec3, at: str) -> str | None:
    """Why vector ``v`` cannot be normalised, or None."""
    n = math.hypot(*v)
    if n == 0.0:
        return f"{at}: must not be the zero vector"
    if n < MIN_LENGTH:
        return f"{at}: length {n:.3g} is too small to normalise (at least {MIN_LENGTH:g})"
    return None


def _near_zero_scale(s: Vec3) -> str | None:
    if 0.0 in s:
        return "a scale component is 0, which makes the model matrix singular"
    small = min(s, key=abs)
    if abs(small) < MIN_SCALE:
        return (f"a scale component ({small:.3g}) is closer to 0 than {MIN_SCALE:g}, which makes the model "
                "matrix singular in float32")
    return None


def _inside(base: Path, rel: str, at: str, errors: list[str]) -> Path | None:
    """The existing file ``rel`` (relative to the scene's folder ``base``) resolved, symlinks
    followed; None, with an error naming ``at``, when it is missing, cannot be resolved or
    resolves outside ``base``."""
    try:
        if "\0" in rel:
            raise ValueError("the name contains a NUL character")
        root = base.resolve()
        p = (base / rel).resolve()
        inside = p.is_relative_to(root)
        exists = inside and p.is_file()
    except (OSError, RuntimeError, ValueError) as e:       # RuntimeError: a symlink loop
        errors.append(f"{at}: {rel!r} cannot be resolved: {getattr(e, 'strerror', None) or e}")
        return None
    if not inside:
        errors.append(f"{at}: {rel!r} resolves to {p}, outside the scene's folder {root} "
                      "(a scene reads files inside its own folder only)")
        return None
    if not exists:
        errors.append(f"{at}: file {rel!r} not found (looked for {p})")
        return None
    return p


def _build(data: dict, path: Path, where: str) -> Scene:
    errors: list[str] = []
    base = path.parent
    top = {**_defaults(None), **data}

    # camera
    cam_d = {**_defaults("camera"), **data["camera"]}
    if cam_d["far"] <= cam_d["near"]:
        errors.append(f"camera.far: {cam_d['far']} must be greater than camera.near ({cam_d['near']})")
    w, h = data["size"]
    fov_x = 2.0 * math.degrees(math.atan(w / h * math.tan(math.radians(cam_d["fov_y_deg"]) / 2.0)))
    if fov_x >= MAX_FOV_X_DEG:
        most = 2.0 * math.degrees(math.atan(math.tan(math.radians(MAX_FOV_X_DEG) / 2.0) * h / w))
        errors.append(f"camera.fov_y_deg: {cam_d['fov_y_deg']} with a {w} x {h} image gives a horizontal field of "
                      f"view of {fov_x:.2f} degrees, at which objects shrink to slivers; it must be below "
                      f"{MAX_FOV_X_DEG:g} (at this size: fov_y_deg < {most:.3g})")
    key_defaults = _defaults("camera_key")
    ckeys = [{**key_defaults, **k} for k in cam_d["keys"]]
    camera = Camera(float(cam_d["fov_y_deg"]), float(cam_d["near"]), float(cam_d["far"]),
                    tuple(CameraKey(k["frame"], _vec(k["position"]), _vec(k["target"]), _vec(k["up"])) for k in ckeys))
    short_up = [m for i, k in enumerate(camera.keys) if (m := _too_short(k.up, f"camera.keys[{i}].up"))]
    errors += short_up
    if not short_up and _increasing(ckeys, "camera.keys", errors):
        key_frames = [k.frame for k in camera.keys]
        for f in sorted(set(range(top["frames"])) | set(key_frames)):
            try:
                camera.pose(f).view()
            except ValueError as e:
                if f in key_frames:
                    at = f"camera.keys[{key_frames.index(f)}]"
                else:
                    at = f"camera.keys (frame {f}, between two keys)"
                errors.append(f"{at}: {e}")
                break

    # lights
    lights = []
    for i, l in enumerate(top["lights"]):
        l = {**_defaults("light"), **l}
        if why := _too_short(_vec(l["direction"]), f"lights[{i}].direction"):
            errors.append(why)
        lights.append(DirectionalLight(l["kind"], _vec(l["direction"]), _vec(l["color"])))

    # ramps and textures (one namespace, so a string in params names at most one)
    ramps = {n: Ramp(n, tuple(_vec(x) if isinstance(x, list) else (float(x),) * 3 for x in r["values"]))
             for n, r in top["ramps"].items()}
    textures = {}
    for n, t in top["textures"].items():
        if n in ramps:
            errors.append(f"{field_path(['textures', n])}: {n!r} is also the name of a ramp; ramps and textures "
                          "share one namespace")
        image = None
        if "image" in t:
            image = _inside(base, t["image"], field_path(["textures", n, "image"]), errors)
        textures[n] = Texture(n, t.get("generate"), dict(t.get("params", {})), image, where)

    # objects
    objects, seen = [], {}
    for i, o in enumerate(data["objects"]):
        at = f"objects[{i}]"
        o = {**_defaults("object"), **o}
        if o["name"] in seen:
            errors.append(f"{at}.name: {o['name']!r} is already the name of objects[{seen[o['name']]}]")
        seen.setdefault(o["name"], i)
        mesh_d = dict(o["mesh"])
        kind = mesh_d.pop("kind")
        args = {**_defaults(f"mesh_{kind}"), **mesh_d}
        root = None
        if kind == "gltf":
            args["path"] = _inside(base, args["path"], f"{at}.mesh.path", errors) or args["path"]
            root = base.resolve()
        spec = MeshSpec(kind, tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in args.items())), root)
        tr_d = {**_defaults("transform"), **o["transform"]}
        transform = Transform(_vec(tr_d["translate"]), _vec(tr_d["rotate_deg"]), _scale3(tr_d["scale"]))
        keys = tuple(ObjectKey(k["frame"],
                               _vec(k["translate"]) if "translate" in k else None,
                               _vec(k["rotate_deg"]) if "rotate_deg" in k else None,
                               _scale3(k["scale"]) if "scale" in k else None) for k in o["keys"])
        for ch in CHANNELS:
            if ch in o["transform"] and any(getattr(k, ch) is not None for k in keys):
                errors.append(f"{at}.transform.{ch}: is also set by {at}.keys, which replace it; "
                              "give it in the keys only")
        obj = SceneObject(o["name"], i, spec, transform, o["technique"], dict(o["params"]), keys)
        if _increasing(o["keys"], f"{at}.keys", errors):
            if not any(k.scale is not None for k in keys):
                if why := _near_zero_scale(transform.scale):
                    errors.append(f"{at}.transform.scale: {why}")
            else:
                for f in sorted(set(range(top["frames"])) | {k.frame for k in keys}):
                    if why := _near_zero_scale(obj.transform_at(f).scale):
                        errors.append(f"{at}.keys (frame {f}): {why}")
                        break
        objects.append(obj)

    scene = Scene(path=path, name=top.get("name", path.stem), width=data["size"][0], height=data["size"][1],
                  frames=top["frames"], background=_vec(top["background"]), camera=camera,
                  lights=tuple(lights), ramps=ramps, textures=textures, objects=tuple(objects),
                  outline_color=_vec(top["outline_color"]))

    # meshes: built now, so a bad glTF file (or torus) is reported with the scene's errors
    if not errors:
        for obj in objects:
            try:
                scene.mesh(obj)
            except meshes.MeshError as e:
                errors.append(f"objects[{obj.index}].mesh: {e}")
    if errors:
        raise SceneError("\n".join(f"{where}: {e}" for e in errors))
    return scene
