"""Views seen in a planar reflection, shared by every reflecting technique.

Contract
- `mirrored_camera(scene, frame, plane, fov_y_deg=None)` gives (view_proj, eye, view) of the
  main camera mirrored in `plane` ([a, b, c, d], unit normal, world space), with the near
  plane moved onto the mirror (oblique projection, Lengyel 2005) so nothing behind it is
  reflected. `fov_y_deg` widens the virtual camera (the curved mirrors of Diepstraten & Ertl,
  type I curved); None keeps the scene camera's. When the real eye lies behind the plane (or
  on it), the mirror is invisible from there and the plain projection serves: every matrix
  stays finite.
- `reflection_view(...)` builds the `technique.View` of such a camera: it draws only the
  objects whose technique is `reflected`, culls those wholly behind the plane, and renders
  into the texture `texture` at `scale` times the frame size.
- `facing(plane, eye)`: the eye is strictly in front of the plane.
- `box_faces`, `facing_face`, `box_side_plane`: the sides of an object's oriented bounding
  box, the one facing the eye, and its plane: where a curved surface is reflected.
"""
from __future__ import annotations

import numpy as np

from . import xform
from .technique import View

MIN_PLANE_DISTANCE = 1e-6


def facing(plane: np.ndarray, eye: np.ndarray) -> bool:
    return float(plane[:3] @ eye + plane[3]) > MIN_PLANE_DISTANCE


def mirrored_camera(scene, frame: int, plane: np.ndarray, fov_y_deg: float | None = None):
    view = scene.view(frame)
    if fov_y_deg is None:
        proj = scene.projection(frame)
    else:
        cam = scene.camera
        proj = xform.perspective(fov_y_deg, scene.aspect, cam.near, cam.far)
    eye = scene.camera_pose(frame).position
    r = xform.reflection(plane)
    mview = view @ r
    plane_view = np.linalg.inv(mview).T @ plane
    if plane_view[3] < -MIN_PLANE_DISTANCE * float(np.linalg.norm(plane_view[:3])):
        proj = xform.oblique_near_plane(proj, plane_view)
    return proj @ mview, (r @ np.array([*eye, 1.0]))[:3], mview


def reflection_view(ctx, *, name: str, camera: str, texture: str, plane: np.ndarray, by: str,
                    clear: list, outlines: bool = True, scale: float = 1.0,
                    fov_y_deg: float | None = None) -> View:
    vp, eye, mview = mirrored_camera(ctx.scene, ctx.frame, plane, fov_y_deg)
    size = ctx.scaled(scale)
    return View(name=name, camera=camera, view_proj=vp, eye=eye, view=mview,
                color=ctx.sized(texture, size), size=size, clear=clear, mirrored=True,
                outlines=outlines, include=lambda o: ctx.technique_of(o).reflected,
                clip_plane=np.asarray(plane, dtype=np.float64), by=by)


def box_faces(scene, obj, frame: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """The six faces of the object's bounding box in world space: (unit outward normal, centre),
    in the order +x, -x, +y, -y, +z, -z of object space."""
    model = scene.model(obj, frame)
    mesh = scene.mesh(obj)
    nm = xform.normal_matrix(model)[:3, :3]
    half = mesh.extent / 2.0
    out = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            e = np.zeros(3)
            e[axis] = sign
            n = nm @ e
            n = n / np.linalg.norm(n)
            c = (model @ np.array([*(mesh.center + e * half), 1.0]))[:3]
            out.append((n, c))
    return out


def facing_face(scene, obj, frame: int, eye: np.ndarray) -> int:
    """Index (into box_faces) of the face most aligned with the direction to the eye. An eye at
    the box centre (no direction) takes the first face."""
    model = scene.model(obj, frame)
    centre = (model @ np.array([*scene.mesh(obj).center, 1.0]))[:3]
    d = np.asarray(eye, dtype=np.float64) - centre
    ln = float(np.linalg.norm(d))
    if not ln > 1e-12:
        return 0
    d = d / ln
    scores = [float(n @ d) for n, _ in box_faces(scene, obj, frame)]
    return int(np.argmax(scores))


def box_side_plane(scene, obj, frame: int, eye) -> np.ndarray:
    """The plane of the bounding-box side facing `eye` (facing_face): the reflection plane of a
    curved surface, the principal-axis choice of shear-warp [LL94]."""
    n, c = box_faces(scene, obj, frame)[facing_face(scene, obj, frame, eye)]
    return xform.plane(n, c)
