"""4 x 4 matrix helpers for scenes: model, view, Vulkan projection, mirror reflection.

Conventions (every function here follows them):
- Matrices are numpy float64 arrays of shape (4, 4) acting on column vectors: p' = M @ p.
  Compose right to left: ``proj @ view @ model``.
- World and view space are right-handed with y up; the camera looks down -z in view space.
- Clip space is Vulkan's: x right, **y down**, depth 0 (near) .. 1 (far). The same matrix is
  used for every target (naga's translations flip y / remap z for WebGPU, D3D and GL ES;
  docs/native-protocol.md and the toolchain notes).
- ``mat4_bytes`` gives the 64 bytes a GLSL ``mat4`` (std140), WGSL ``mat4x4f`` or HLSL
  column-major ``float4x4`` expects: float32, little-endian, column after column.

A reflection matrix has determinant -1: geometry drawn through it has its winding reversed,
so a pass that renders the mirrored world must swap its front face (or its cull mode).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

ArrayLike = Sequence[float] | np.ndarray


def _vec3(v: ArrayLike, what: str = "vector") -> np.ndarray:
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"{what} must have 3 components, got {a.shape[0]}")
    return a


def _cos_sin_deg(deg: float) -> tuple[float, float]:
    """cos and sin of an angle in degrees, exact for multiples of 90 (so 90-degree turns give
    clean 0 / 1 matrices, the same on every machine)."""
    deg = float(deg)
    if deg.is_integer() and int(deg) % 90 == 0:
        return [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][(int(deg) // 90) % 4]
    r = math.radians(deg)
    return math.cos(r), math.sin(r)


def identity() -> np.ndarray:
    return np.eye(4)


def translate(t: ArrayLike) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = _vec3(t, "translate")
    return m


def scale(s: float | ArrayLike) -> np.ndarray:
    """Scale matrix; ``s`` is one number (uniform) or [x, y, z]."""
    if np.ndim(s) == 0:
        s = (float(s),) * 3
    return np.diag([*_vec3(s, "scale"), 1.0])


_translate, _scale = translate, scale


def rotate_x(deg: float) -> np.ndarray:
    c, s = _cos_sin_deg(deg)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], dtype=np.float64)


def rotate_y(deg: float) -> np.ndarray:
    c, s = _cos_sin_deg(deg)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], dtype=np.float64)


def rotate_z(deg: float) -> np.ndarray:
    c, s = _cos_sin_deg(deg)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=np.float64)


def rotate_euler_deg(r: ArrayLike) -> np.ndarray:
    """Rotation by Euler angles [x, y, z] in degrees, right-hand rule about each axis.
    Applied to a point about the world X axis first, then Y, then Z: ``Rz @ Ry @ Rx``."""
    rx, ry, rz = _vec3(r, "rotate_deg")
    return rotate_z(rz) @ rotate_y(ry) @ rotate_x(rx)


def model_matrix(translate: ArrayLike = (0.0, 0.0, 0.0),
                 rotate_deg: ArrayLike = (0.0, 0.0, 0.0),
                 scale: float | ArrayLike = (1.0, 1.0, 1.0)) -> np.ndarray:
    """``T @ Rz @ Ry @ Rx @ S``: scale, then rotate (X, Y, Z), then translate."""
    return _translate(translate) @ rotate_euler_deg(rotate_deg) @ _scale(scale)


def look_at(eye: ArrayLike, target: ArrayLike, up: ArrayLike = (0.0, 1.0, 0.0)) -> np.ndarray:
    """World-to-view matrix of a camera at ``eye`` looking at ``target`` (right-handed:
    the camera looks down -z, x to its right, y up). Raises ValueError when eye == target or
    ``up`` is parallel to the view direction."""
    eye, target, up = _vec3(eye, "eye"), _vec3(target, "target"), _vec3(up, "up")
    f = target - eye
    fl = np.linalg.norm(f)
    if fl < 1e-12:
        raise ValueError("camera position and target are the same point")
    f = f / fl
    ul = np.linalg.norm(up)
    if ul < 1e-12:
        raise ValueError("camera up vector is the zero vector")
    s = np.cross(f, up / ul)
    sl = np.linalg.norm(s)
    if sl < 1e-6:
        raise ValueError("camera up vector is parallel to the view direction")
    s = s / sl
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_y_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """Right-handed perspective projection into Vulkan clip space: view-space y up becomes
    clip y down (row 1 is negated), and depth z = -near maps to 0, z = -far to 1."""
    if not (0.0 < fov_y_deg < 180.0):
        raise ValueError(f"fov_y_deg must be in (0, 180), got {fov_y_deg}")
    if not (0.0 < near < far):
        raise ValueError(f"need 0 < near < far, got near={near}, far={far}")
    if aspect <= 0.0:
        raise ValueError(f"aspect must be positive, got {aspect}")
    f = 1.0 / math.tan(math.radians(fov_y_deg) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = -f
    m[2, 2] = far / (near - far)
    m[2, 3] = near * far / (near - far)
    m[3, 2] = -1.0
    return m


def plane(normal: ArrayLike, point: ArrayLike) -> np.ndarray:
    """Plane as [a, b, c, d] with unit (a, b, c) = normal and a*x + b*y + c*z + d = 0 at point."""
    n = _vec3(normal, "normal")
    nl = np.linalg.norm(n)
    if nl < 1e-12:
        raise ValueError("plane normal must not be the zero vector")
    n = n / nl
    return np.array([*n, -float(n @ _vec3(point, "point"))])


def transform_plane(m: np.ndarray, normal: ArrayLike = (0.0, 1.0, 0.0),
                    point: ArrayLike = (0.0, 0.0, 0.0)) -> np.ndarray:
    """The plane through ``point`` with ``normal`` (in the space m maps from, e.g. a mirror's
    object space; the defaults are the plane mesh's own plane) as [a, b, c, d] in the space
    m maps to, with a unit normal."""
    p = (m @ np.array([*_vec3(point, "point"), 1.0]))[:3]
    n = (normal_matrix(m) @ np.array([*_vec3(normal, "normal"), 0.0]))[:3]
    return plane(n, p)


def reflection(normal_or_plane: ArrayLike, point: ArrayLike | None = None) -> np.ndarray:
    """Mirror matrix about a plane, given as (normal, point) or as one [a, b, c, d] plane.
    ``R = [[I - 2 n n^T, -2 d n], [0, 1]]``; R @ R = I and det R = -1."""
    pl = np.asarray(normal_or_plane, dtype=np.float64).reshape(-1)
    if point is not None:
        pl = plane(pl, point)
    elif pl.shape != (4,):
        raise ValueError("reflection needs (normal, point) or a plane [a, b, c, d]")
    else:
        nl = np.linalg.norm(pl[:3])
        if nl < 1e-12:
            raise ValueError("plane normal must not be the zero vector")
        pl = pl / nl
    n, d = pl[:3], pl[3]
    m = np.eye(4)
    m[:3, :3] -= 2.0 * np.outer(n, n)
    m[:3, 3] = -2.0 * d * n
    return m


def normal_matrix(m: np.ndarray) -> np.ndarray:
    """Inverse transpose of m's upper 3 x 3, in a mat4 (std140 has no clean mat3) with
    zero translation. Transforms normals as ``(N @ [n, 0])[:3]`` (renormalise after)."""
    out = np.eye(4)
    out[:3, :3] = np.linalg.inv(np.asarray(m, dtype=np.float64)[:3, :3]).T
    return out


def transform_points(m: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply m to an (N, 3) array of points, with the perspective divide."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    h = np.concatenate([p, np.ones((p.shape[0], 1))], axis=1) @ np.asarray(m).T
    return h[:, :3] / h[:, 3:4]


def transform_aabb(m: np.ndarray, bmin: ArrayLike, bmax: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned box enclosing the 8 corners of [bmin, bmax] transformed by an affine m."""
    lo, hi = _vec3(bmin, "bmin"), _vec3(bmax, "bmax")
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    w = transform_points(m, corners)
    return w.min(axis=0), w.max(axis=0)


def oblique_near_plane(projection: np.ndarray, clip_plane_view: ArrayLike) -> np.ndarray:
    """Replace the near plane of a Vulkan (depth 0..1) projection by ``clip_plane_view``
    ([a, b, c, d] in view space; kept geometry on its positive side, the camera (origin) on
    its negative side, d < 0), after Lengyel, "Oblique View Frustum Depth Projection and
    Clipping" (2005). Points on the plane get depth 0; the far plane is bent to pass through
    the far frustum corner. Used to cut away what lies behind a mirror in the mirrored pass."""
    p = np.array(projection, dtype=np.float64)
    c = np.asarray(clip_plane_view, dtype=np.float64).reshape(4)
    if c[3] >= 0.0:
        raise ValueError("the camera must lie on the negative side of the clip plane (d < 0)")
    inv = np.linalg.inv(p)
    c_clip = inv.T @ c                                     # the plane in clip space
    q = inv @ np.array([np.sign(c_clip[0]), np.sign(c_clip[1]), 1.0, 1.0])
    p[2] = c * ((p[3] @ q) / (c @ q))
    return p


def mat4_bytes(m: np.ndarray) -> bytes:
    """64 bytes: float32 little-endian, column-major (GLSL mat4 / WGSL mat4x4f layout)."""
    a = np.asarray(m, dtype=np.float64)
    if a.shape != (4, 4):
        raise ValueError(f"expected a 4 x 4 matrix, got shape {a.shape}")
    return a.T.astype("<f4").tobytes()
