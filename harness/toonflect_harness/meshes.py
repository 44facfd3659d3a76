"""Triangle meshes for scenes: procedural shapes and glTF 2.0 mesh loading.

Every mesh is a ``Mesh``: ``vertices`` (N x 8 float32, interleaved position xyz, normal xyz,
uv; stride 32 bytes, the layout ``VERTEX_LAYOUT`` describes in FrameScript terms), ``indices``
(uint32, a triangle list) and the object-space bounding box. Conventions:

- right-handed, y up; front faces are counter-clockwise seen from outside (``front_face:
  "ccw"``, ``cull: "back"`` draws the outside);
- normals are unit length: smooth on sphere, torus and cylinder sides, flat on box faces,
  planes and cylinder caps;
- uv (0, 0) is the top-left of a texture image (row 0), as in glTF;
- the same parameters give the same bytes (angles come from ``math.cos``/``math.sin``, and the
  seam column repeats the first column exactly).

Shapes (all centred on the origin):
  plane(size=(w, d), subdivisions)  in the XZ plane facing +y; u along +x, v along +z
  box(size=(x, y, z))               24 vertices, 36 indices; each face has uv 0..1
  sphere(radius, segments, rings)   poles on the y axis; u around (from +z towards +x), v from
                                    the top pole (0) to the bottom pole (1)
  torus(radius, tube, segments, sides)  around the y axis; radius to the tube's centre
  cylinder(radius, height, segments, caps)  axis y, from -height/2 to +height/2

``load_gltf(path, mesh, root=None)`` reads one mesh of a .gltf (embedded data-URI or external
buffers) or .glb file: all its primitives (mode TRIANGLES only) merged into one Mesh. Node
transforms, materials, skins and morph targets are ignored: the mesh comes as stored in the
file, which glTF defines as right-handed, y up, counter-clockwise front faces - the
conventions above. Every URI the file names (``buffers[].uri``, ``images[].uri``; images are
not read) is a data: URI or a file that resolves, symlinks followed, inside ``root`` (default:
the file's folder; a scene passes its own folder): nothing outside it is read. The values
read (POSITION, NORMAL, TEXCOORD_0) must be finite, positions within +-``MAX_COORD``.
Errors raise ``MeshError`` with a one-line message that names the file (and the field).
"""
from __future__ import annotations

import base64
import json
import math
import struct
import urllib.parse
from dataclasses import dataclass
from pathlib import Path

import numpy as np

STRIDE = 32
VERTEX_LAYOUT = {"stride": STRIDE, "attributes": [
    {"location": 0, "format": "float32x3", "offset": 0},     # position
    {"location": 1, "format": "float32x3", "offset": 12},    # normal
    {"location": 2, "format": "float32x2", "offset": 24}]}   # uv

KINDS = ("plane", "box", "sphere", "torus", "cylinder", "gltf")
MAX_COORD = 1e6          # largest |position component| a glTF may store (as the scene schema's)
MAX_COUNT = 1 << 24      # most elements one glTF accessor may have


class MeshError(ValueError):
    """A mesh could not be built or loaded; the message is one line naming the file."""


@dataclass(frozen=True, eq=False)
class Mesh:
    vertices: np.ndarray     # (N, 8) float32: position xyz, normal xyz, uv
    indices: np.ndarray      # (M,) uint32, M a multiple of 3
    bounds_min: np.ndarray   # (3,) float64, object space
    bounds_max: np.ndarray   # (3,) float64

    @property
    def positions(self) -> np.ndarray:
        return self.vertices[:, 0:3]

    @property
    def normals(self) -> np.ndarray:
        return self.vertices[:, 3:6]

    @property
    def uvs(self) -> np.ndarray:
        return self.vertices[:, 6:8]

    @property
    def vertex_count(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def index_count(self) -> int:
        return int(self.indices.shape[0])

    @property
    def center(self) -> np.ndarray:
        return (self.bounds_min + self.bounds_max) / 2.0

    @property
    def extent(self) -> np.ndarray:
        """Size of the bounding box along x, y, z."""
        return self.bounds_max - self.bounds_min

    def vertex_bytes(self) -> bytes:
        """The vertex buffer: N * 32 bytes, little-endian float32."""
        return self.vertices.astype("<f4", copy=False).tobytes()

    def index_bytes(self) -> bytes:
        """The index buffer: M * 4 bytes, little-endian uint32."""
        return self.indices.astype("<u4", copy=False).tobytes()


def _make(positions, normals, uvs, indices) -> Mesh:
    v = np.empty((len(positions), 8), dtype=np.float32)
    v[:, 0:3] = positions
    v[:, 3:6] = normals
    v[:, 6:8] = uvs
    idx = np.ascontiguousarray(indices, dtype=np.uint32).reshape(-1)
    if len(v):
        p = v[:, 0:3].astype(np.float64)
        lo, hi = p.min(axis=0), p.max(axis=0)
    else:
        lo = hi = np.zeros(3)
    return Mesh(np.ascontiguousarray(v), idx, lo, hi)


def _circle(n: int) -> tuple[np.ndarray, np.ndarray]:
    """cos and sin of 2*pi*j/n for j = 0..n, the last entry a copy of the first (seam)."""
    c = [math.cos(2.0 * math.pi * j / n) for j in range(n)]
    s = [math.sin(2.0 * math.pi * j / n) for j in range(n)]
    return np.array(c + c[:1]), np.array(s + s[:1])


def _grid_indices(rows: int, cols: int, skip_first_row_tri: bool = False,
                  skip_last_row_tri: bool = False) -> np.ndarray:
    """Two triangles per cell of a (rows+1) x (cols+1) vertex grid, vertex (i, j) at
    i * (cols + 1) + j, where i runs down the surface and j to the right seen from the front.
    ``skip_*`` drop the triangle that is degenerate at a pole row."""
    tris = []
    w = cols + 1
    for i in range(rows):
        for j in range(cols):
            a, b, c, d = i * w + j, (i + 1) * w + j, (i + 1) * w + j + 1, i * w + j + 1
            if not (skip_last_row_tri and i == rows - 1):
                tris.append((a, b, c))
            if not (skip_first_row_tri and i == 0):
                tris.append((a, c, d))
    return np.array(tris, dtype=np.uint32).reshape(-1)


def _need(cond: bool, msg: str) -> None:
    if not cond:
        raise MeshError(msg)


def _size(v, n: int, what: str) -> tuple[float, ...]:
    t = tuple(float(x) for x in (v if np.ndim(v) else (v,) * n))
    _need(len(t) == n and all(x > 0 for x in t), f"{what}: size must be {n} positive numbers, got {v!r}")
    return t


def plane(size=(1.0, 1.0), subdivisions: int = 1) -> Mesh:
    """Plane in XZ at y = 0 facing +y, ``size`` = (width along x, depth along z), split into
    ``subdivisions`` x ``subdivisions`` cells. u = x / w + 0.5, v = z / d + 0.5 (so, seen from
    above with -z up, the image's top row lies at the far edge)."""
    w, d = _size(size, 2, "plane")
    n = int(subdivisions)
    _need(n >= 1, f"plane: subdivisions must be >= 1, got {subdivisions!r}")
    t = np.arange(n + 1) / n
    zz, xx = np.meshgrid(t, t, indexing="ij")          # row i along z, column j along x
    pos = np.stack([(xx - 0.5) * w, np.zeros_like(xx), (zz - 0.5) * d], axis=-1).reshape(-1, 3)
    uv = np.stack([xx, zz], axis=-1).reshape(-1, 2)
    nrm = np.tile([0.0, 1.0, 0.0], (len(pos), 1))
    # rows run towards +z, i.e. down the screen when seen from above with -z up: the grid order.
    return _make(pos, nrm, uv, _grid_indices(n, n))


# (normal, right, up) of each box face seen from outside: right x up = normal.
_BOX_FACES = (
    ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
)


def box(size=(1.0, 1.0, 1.0)) -> Mesh:
    """Axis-aligned box, flat normals: 6 faces x 4 vertices, 36 indices. Each face's uv runs
    0..1 left to right and top to bottom as seen from outside (faces' "up" is +y, or -z on the
    top face and +z on the bottom face)."""
    half = np.array(_size(size, 3, "box")) / 2.0
    pos, nrm, uv, idx = [], [], [], []
    corners = ((-1, -1, 0, 1), (1, -1, 1, 1), (1, 1, 1, 0), (-1, 1, 0, 0))   # (right, up, u, v)
    for f, (n, r, u) in enumerate(_BOX_FACES):
        n, r, u = np.array(n, float), np.array(r, float), np.array(u, float)
        for a, b, tu, tv in corners:
            pos.append((n + a * r + b * u) * half)
            nrm.append(n)
            uv.append((tu, tv))
        o = 4 * f
        idx += [o, o + 1, o + 2, o, o + 2, o + 3]
    return _make(np.array(pos), np.array(nrm), np.array(uv), idx)


def sphere(radius: float = 1.0, segments: int = 32, rings: int = 16) -> Mesh:
    """UV sphere: (segments + 1) x (rings + 1) vertices (the seam and the poles repeated per
    column so uv stays continuous), smooth normals, no degenerate triangles at the poles."""
    _need(radius > 0, f"sphere: radius must be positive, got {radius!r}")
    _need(int(segments) >= 3 and int(rings) >= 2,
          f"sphere: need segments >= 3 and rings >= 2, got {segments!r}, {rings!r}")
    segments, rings = int(segments), int(rings)
    cphi, sphi = _circle(segments)
    th = [math.pi * i / rings for i in range(rings + 1)]
    ct = np.array([math.cos(t) for t in th])
    st = np.array([math.sin(t) for t in th])
    ct[0], ct[-1], st[0], st[-1] = 1.0, -1.0, 0.0, 0.0     # exact poles
    n = np.stack([st[:, None] * sphi[None, :], np.broadcast_to(ct[:, None], (rings + 1, segments + 1)),
                  st[:, None] * cphi[None, :]], axis=-1).reshape(-1, 3)
    u, v = np.meshgrid(np.arange(segments + 1) / segments, np.arange(rings + 1) / rings)
    uv = np.stack([u, v], axis=-1).reshape(-1, 2)
    return _make(n * radius, n, uv, _grid_indices(rings, segments, True, True))


def torus(radius: float = 1.0, tube: float = 0.25, segments: int = 48, sides: int = 16) -> Mesh:
    """Torus around the y axis: ``radius`` from the centre to the tube's centre line, ``tube``
    the tube's radius; ``segments`` around y, ``sides`` around the tube. u runs around y (from
    +z towards +x), v around the tube starting on the outer equator, going up over the top."""
    _need(radius > 0 and tube > 0, f"torus: radius and tube must be positive, got {radius!r}, {tube!r}")
    _need(tube < radius, f"torus: tube ({tube}) must be smaller than radius ({radius})")
    _need(int(segments) >= 3 and int(sides) >= 3,
          f"torus: need segments >= 3 and sides >= 3, got {segments!r}, {sides!r}")
    segments, sides = int(segments), int(sides)
    cphi, sphi = _circle(segments)
    cth, sth = _circle(sides)
    # vertex (i, j): i around the tube (rows), j around y (columns)
    radial = np.stack([sphi, np.zeros_like(sphi), cphi], axis=-1)              # (segments+1, 3)
    n = cth[:, None, None] * radial[None, :, :]
    n[:, :, 1] = np.broadcast_to(sth[:, None], (sides + 1, segments + 1))
    pos = radius * radial[None, :, :] + tube * n
    u, v = np.meshgrid(np.arange(segments + 1) / segments, np.arange(sides + 1) / sides)
    uv = np.stack([u, v], axis=-1).reshape(-1, 2)
    # rows go up the outside (opposite to _grid_indices' "down"): reverse each triangle.
    idx = _grid_indices(sides, segments).reshape(-1, 3)[:, ::-1].reshape(-1)
    return _make(pos.reshape(-1, 3), n.reshape(-1, 3), uv, idx)


def cylinder(radius: float = 0.5, height: float = 1.0, segments: int = 32, caps: bool = True) -> Mesh:
    """Cylinder along y from -height/2 to +height/2: the side (smooth normals, u around from +z
    towards +x, v from top 0 to bottom 1) and, when ``caps``, two flat discs (normals +-y,
    uv as the plane's: x / (2 radius) + 0.5, and z mirrored on the bottom disc)."""
    _need(radius > 0 and height > 0, f"cylinder: radius and height must be positive, got {radius!r}, {height!r}")
    _need(int(segments) >= 3, f"cylinder: need segments >= 3, got {segments!r}")
    segments = int(segments)
    cphi, sphi = _circle(segments)
    h = height / 2.0
    ring = np.stack([sphi, np.zeros_like(sphi), cphi], axis=-1)
    pos = np.concatenate([ring * radius + [0, h, 0], ring * radius - [0, h, 0]])
    nrm = np.concatenate([ring, ring])
    u = np.arange(segments + 1) / segments
    uv = np.concatenate([np.stack([u, np.zeros_like(u)], -1), np.stack([u, np.ones_like(u)], -1)])
    parts = [(pos, nrm, uv, _grid_indices(1, segments))]
    if caps:
        k = segments
        for y, sign in ((h, 1.0), (-h, -1.0)):
            cp = np.concatenate([[[0.0, y, 0.0]], ring[:k] * radius + [0, y, 0]])
            cn = np.tile([0.0, sign, 0.0], (k + 1, 1))
            cuv = np.stack([cp[:, 0] / (2 * radius) + 0.5, sign * cp[:, 2] / (2 * radius) + 0.5], -1)
            j = np.arange(k)
            a, b = 1 + j, 1 + (j + 1) % k
            tri = np.stack([np.zeros(k, int), a, b] if sign > 0 else [np.zeros(k, int), b, a], -1)
            parts.append((cp, cn, cuv, tri.reshape(-1)))
    return _merge(parts)


def _merge(parts) -> Mesh:
    pos, nrm, uv, idx, base = [], [], [], [], 0
    for p, n, t, i in parts:
        pos.append(np.asarray(p, float))
        nrm.append(np.asarray(n, float))
        uv.append(np.asarray(t, float))
        idx.append(np.asarray(i, np.int64) + base)
        base += len(p)
    return _make(np.concatenate(pos), np.concatenate(nrm), np.concatenate(uv), np.concatenate(idx))


def build(kind: str, **params) -> Mesh:
    """The mesh a scene's ``mesh = {kind = ..., ...}`` table describes (params without kind)."""
    makers = {"plane": plane, "box": box, "sphere": sphere, "torus": torus, "cylinder": cylinder,
              "gltf": load_gltf}
    if kind not in makers:
        raise MeshError(f"unknown mesh kind {kind!r}; expected one of {list(KINDS)}")
    return makers[kind](**params)


# ---------------------------------------------------------------------------------- glTF 2.0

_COMPONENTS = {5120: ("i1", "BYTE"), 5121: ("u1", "UNSIGNED_BYTE"), 5122: ("<i2", "SHORT"),
               5123: ("<u2", "UNSIGNED_SHORT"), 5125: ("<u4", "UNSIGNED_INT"), 5126: ("<f4", "FLOAT")}
_TYPES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
_MODES = {0: "POINTS", 1: "LINES", 2: "LINE_LOOP", 3: "LINE_STRIP", 4: "TRIANGLES",
          5: "TRIANGLE_STRIP", 6: "TRIANGLE_FAN"}
_GLB_MAGIC, _CHUNK_JSON, _CHUNK_BIN = 0x46546C67, 0x4E4F534A, 0x004E4942


class _Gltf:
    """One parsed glTF file: its JSON and buffers, and accessor reading with checks."""

    def __init__(self, path: Path, root: Path | None = None):
        self.path = path
        self.where = str(path)
        self.root = Path(root if root is not None else path.parent).resolve()
        try:
            raw = path.read_bytes()
        except OSError as e:
            self.fail(f"cannot read: {e.strerror or e}")
        glb_bin = None
        if raw[:4] == b"glTF":
            doc_bytes, glb_bin = self._split_glb(raw)
        else:
            doc_bytes = raw
        try:
            self.doc = json.loads(doc_bytes.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            self.fail(f"not a glTF file (neither .glb nor JSON): {e}")
        if not isinstance(self.doc, dict):
            self.fail("not a glTF file: the JSON is not an object")
        version = str(self.doc.get("asset", {}).get("version", ""))
        if not version.startswith("2."):
            self.fail(f"asset.version is {version or 'missing'!r}; only glTF 2.x is supported")
        required = self.doc.get("extensionsRequired") or []
        if required:
            self.fail(f"requires extension(s) {', '.join(map(str, required))}, which this loader does not support")
        self.buffers = [self._buffer(i, b, glb_bin) for i, b in enumerate(self.list("buffers"))]
        for i, im in enumerate(self.list("images")):      # not read, but never pointing outside
            if isinstance(im, dict) and isinstance(im.get("uri"), str) and not im["uri"].startswith("data:"):
                self.local(im["uri"], f"images[{i}].uri")

    def local(self, uri: str, at: str) -> Path:
        """The file a relative URI names, resolved; it must lie inside ``root``."""
        try:
            rel = urllib.parse.unquote(uri, errors="strict")
            if "\0" in rel:
                raise ValueError("the name contains a NUL character")
            p = (self.path.parent / rel).resolve()
        except (OSError, RuntimeError, ValueError) as e:      # RuntimeError: a symlink loop
            self.fail(f"{at}: {uri!r} cannot be resolved: {getattr(e, 'strerror', None) or e}")
        if not p.is_relative_to(self.root):
            self.fail(f"{at}: {uri!r} resolves to {p}, outside the scene's folder {self.root} "
                      "(only files inside it are read)")
        return p

    def fail(self, msg: str):
        raise MeshError(f"{self.where}: {msg}")

    def list(self, key: str) -> list:
        v = self.doc.get(key, [])
        if not isinstance(v, list):
            self.fail(f"'{key}' is not an array")
        return v

    def item(self, key: str, index, ctx: str) -> dict:
        items = self.list(key)
        if not isinstance(index, int) or isinstance(index, bool) or not 0 <= index < len(items):
            self.fail(f"{ctx}: {key} index {index!r} is out of range (the file has {len(items)})")
        return items[index]

    def _split_glb(self, raw: bytes) -> tuple[bytes, bytes | None]:
        if len(raw) < 20:
            self.fail("truncated .glb header")
        magic, version, length = struct.unpack_from("<III", raw, 0)
        if version != 2:
            self.fail(f".glb container version {version}; only version 2 is supported")
        if length > len(raw):
            self.fail(f".glb header says {length} bytes but the file has {len(raw)}")
        json_chunk, bin_chunk, off = None, None, 12
        while off + 8 <= length:
            clen, ctype = struct.unpack_from("<II", raw, off)
            data = raw[off + 8: off + 8 + clen]
            if len(data) != clen:
                self.fail(f".glb chunk at byte {off} is truncated")
            if ctype == _CHUNK_JSON and json_chunk is None:
                json_chunk = data
            elif ctype == _CHUNK_BIN and bin_chunk is None:
                bin_chunk = data
            off += 8 + clen
        if json_chunk is None:
            self.fail(".glb has no JSON chunk")
        return json_chunk, bin_chunk

    def _buffer(self, i: int, b: dict, glb_bin: bytes | None) -> bytes:
        uri = b.get("uri")
        length = b.get("byteLength")
        if uri is not None and not isinstance(uri, str):
            self.fail(f"buffers[{i}].uri: expected a string, got {uri!r}")
        if uri is None:
            if i != 0 or glb_bin is None:
                self.fail(f"buffers[{i}] has no uri (only the first buffer of a .glb may omit it)")
            data = glb_bin
        elif uri.startswith("data:"):
            head, _, payload = uri.partition(",")
            if not head.endswith(";base64"):
                self.fail(f"buffers[{i}]: only base64 data URIs are supported")
            try:
                data = base64.b64decode(payload, validate=True)
            except ValueError as e:
                self.fail(f"buffers[{i}]: bad base64 data URI: {e}")
        else:
            p = self.local(uri, f"buffers[{i}].uri")
            try:
                data = p.read_bytes()
            except OSError as e:
                self.fail(f"buffers[{i}]: cannot read {uri!r} ({p}): {e.strerror or e}")
        if not isinstance(length, int) or length > len(data):
            self.fail(f"buffers[{i}]: byteLength {length!r} but the data has {len(data)} bytes")
        return data[:length]

    def accessor(self, index, ctx: str, types: tuple[str, ...], components: tuple[int, ...]) -> tuple[np.ndarray, dict]:
        """Accessor ``index`` as an (count, ncomp) array of its component type (a copy)."""
        acc = self.item("accessors", index, ctx)
        ctx = f"{ctx} (accessor {index})"
        ctype, atype, count = acc.get("componentType"), acc.get("type"), acc.get("count")
        if atype not in types:
            self.fail(f"{ctx}: type {atype!r}, expected {' or '.join(types)}")
        if ctype not in components:
            names = " or ".join(_COMPONENTS[c][1] for c in components)
            self.fail(f"{ctx}: componentType {ctype!r} ({_COMPONENTS.get(ctype, ('', 'unknown'))[1]}), expected {names}")
        if not isinstance(count, int) or isinstance(count, bool) or count < 0:
            self.fail(f"{ctx}: bad count {count!r}")
        if count > MAX_COUNT:
            self.fail(f"{ctx}: count {count} is more than this loader takes ({MAX_COUNT})")
        dtype, ncomp = np.dtype(_COMPONENTS[ctype][0]), _TYPES[atype]
        if "bufferView" in acc:
            out = self._view(acc["bufferView"], acc.get("byteOffset", 0), count, dtype, ncomp, ctx)
        else:
            out = np.zeros((count, ncomp), dtype=dtype)
        sparse = acc.get("sparse")
        if sparse:
            n = sparse.get("count", 0)
            si, sv = sparse.get("indices", {}), sparse.get("values", {})
            ictype = si.get("componentType")
            if ictype not in (5121, 5123, 5125):
                self.fail(f"{ctx}: sparse indices componentType {ictype!r} is not an unsigned integer type")
            where = self._view(si.get("bufferView"), si.get("byteOffset", 0), n,
                               np.dtype(_COMPONENTS[ictype][0]), 1, ctx + " sparse indices", tight=True)[:, 0]
            vals = self._view(sv.get("bufferView"), sv.get("byteOffset", 0), n, dtype, ncomp,
                              ctx + " sparse values", tight=True)
            if n and int(where.max()) >= count:
                self.fail(f"{ctx}: sparse index {int(where.max())} >= count {count}")
            out[where.astype(np.int64)] = vals
        return out, acc

    def _view(self, view_index, byte_offset, count, dtype, ncomp, ctx, tight=False) -> np.ndarray:
        bv = self.item("bufferViews", view_index, ctx)
        self.item("buffers", bv.get("buffer"), f"{ctx} bufferView {view_index}")
        buf = self.buffers[bv["buffer"]]
        itemsize = dtype.itemsize * ncomp
        stride = itemsize if tight else (bv.get("byteStride") or itemsize)
        if stride < itemsize:
            self.fail(f"{ctx}: bufferView {view_index} byteStride {stride} is smaller than an element ({itemsize} bytes)")
        view_start, view_len = bv.get("byteOffset", 0), bv.get("byteLength", 0)
        if count == 0:
            return np.zeros((0, ncomp), dtype=dtype)
        end = byte_offset + stride * (count - 1) + itemsize
        if end > view_len or view_start + view_len > len(buf):
            self.fail(f"{ctx}: reads past the end of bufferView {view_index} (needs {end} bytes, "
                      f"the view has {view_len} of which the buffer holds {max(0, len(buf) - view_start)})")
        arr = np.ndarray((count, ncomp), dtype=dtype, buffer=buf, offset=view_start + byte_offset,
                         strides=(stride, dtype.itemsize))
        return arr.copy()


def _flat_normals(pos: np.ndarray) -> np.ndarray:
    """Per-vertex normals of an unindexed triangle list: each triangle's face normal;
    (0, 1, 0) for triangles of zero area."""
    tri = pos.reshape(-1, 3, 3)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 0, n / np.where(length > 0, length, 1.0), [0.0, 1.0, 0.0])
    return np.repeat(n, 3, axis=0)


def load_gltf(path: str | Path, mesh: int | str = 0, root: str | Path | None = None) -> Mesh:
    """Mesh ``mesh`` (index, or name) of a .gltf / .glb file, all primitives merged; the files
    it names must lie inside ``root`` (default: its folder)."""
    try:
        return _load_gltf(Path(path), mesh, root)
    except MeshError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError, IndexError, OverflowError) as e:
        # a field of the wrong JSON type somewhere the checks above do not look
        raise MeshError(f"{path}: malformed glTF: {type(e).__name__}: {e}") from None


def _finite(g: _Gltf, a: np.ndarray, ctx: str, bound: float | None = None) -> np.ndarray:
    """``a`` when every value is finite (and within +-bound), else a MeshError naming it."""
    bad = ~np.isfinite(a)
    if bad.any():
        i = int(np.argwhere(bad)[0][0])
        g.fail(f"{ctx}: element {i} is {a[i].tolist()!r}; values must be finite")
    if bound is not None and a.size and float(np.abs(a).max()) > bound:
        i = int(np.argwhere(np.abs(a) > bound)[0][0])
        g.fail(f"{ctx}: element {i} is {a[i].tolist()!r}; coordinates must lie within +-{bound:g}")
    return a


def _load_gltf(path: Path, mesh: int | str, root) -> Mesh:
    g = _Gltf(path, root)
    meshes = g.list("meshes")
    if isinstance(mesh, str):
        names = [m.get("name") for m in meshes]
        if mesh not in names:
            g.fail(f"no mesh named {mesh!r} (the file has: {', '.join(repr(n) for n in names) or 'none'})")
        mi = names.index(mesh)
    else:
        mi = mesh
        if not isinstance(mi, int) or not 0 <= mi < len(meshes):
            g.fail(f"mesh {mesh!r} does not exist (the file has {len(meshes)} mesh{'es' if len(meshes) != 1 else ''})")
    prims = meshes[mi].get("primitives") or []
    if not prims:
        g.fail(f"mesh {mi} has no primitives")
    parts = []
    for pi, prim in enumerate(prims):
        ctx = f"mesh {mi} primitive {pi}"
        mode = prim.get("mode", 4)
        if mode != 4:
            g.fail(f"{ctx}: mode {mode} ({_MODES.get(mode, 'unknown')}) is not supported; only TRIANGLES (4)")
        attrs = prim.get("attributes", {})
        if "POSITION" not in attrs:
            g.fail(f"{ctx}: has no POSITION attribute")
        pos, _ = g.accessor(attrs["POSITION"], f"{ctx} POSITION", ("VEC3",), (5126,))
        pos = _finite(g, pos.astype(np.float64), f"{ctx} POSITION", MAX_COORD)
        nv = len(pos)
        if "indices" in prim:
            idx, _ = g.accessor(prim["indices"], f"{ctx} indices", ("SCALAR",), (5121, 5123, 5125))
            idx = idx[:, 0].astype(np.int64)
            if len(idx) and int(idx.max()) >= nv:
                g.fail(f"{ctx}: index {int(idx.max())} is out of range ({nv} vertices)")
        else:
            idx = np.arange(nv, dtype=np.int64)
        if len(idx) % 3:
            g.fail(f"{ctx}: {len(idx)} {'indices' if 'indices' in prim else 'vertices'} is not a multiple of 3")
        if "TEXCOORD_0" in attrs:
            uv, acc = g.accessor(attrs["TEXCOORD_0"], f"{ctx} TEXCOORD_0", ("VEC2",), (5126, 5121, 5123))
            if uv.dtype != np.float32:
                if not acc.get("normalized"):
                    g.fail(f"{ctx} TEXCOORD_0: integer texture coordinates must be normalized")
                uv = uv.astype(np.float64) / float(np.iinfo(uv.dtype).max)
            uv = _finite(g, uv.astype(np.float64), f"{ctx} TEXCOORD_0")
            if len(uv) != nv:
                g.fail(f"{ctx} TEXCOORD_0: {len(uv)} values for {nv} vertices")
        else:
            uv = np.zeros((nv, 2))
        if "NORMAL" in attrs:
            nrm, _ = g.accessor(attrs["NORMAL"], f"{ctx} NORMAL", ("VEC3",), (5126,))
            nrm = _finite(g, nrm.astype(np.float64), f"{ctx} NORMAL")
            if len(nrm) != nv:
                g.fail(f"{ctx} NORMAL: {len(nrm)} values for {nv} vertices")
            length = np.linalg.norm(nrm, axis=1, keepdims=True)
            nrm = np.where(length > 0, nrm / np.where(length > 0, length, 1.0), nrm)
            parts.append((pos, nrm, uv, idx))
        else:                       # flat normals: one vertex per triangle corner
            p = pos[idx]
            parts.append((p, _flat_normals(p), uv[idx], np.arange(len(idx))))
    return _merge(parts)
