"""Cameras and the paper's camera rigs (supplement A.5).

A `Camera` is a pinhole with look-at extrinsics and a vertical field of view. World space is Y up, metres.
Camera space is OpenGL's: the camera looks down -Z, +X is right, +Y is up. Images have row 0 at the top and
pixel (row i, column j) has its centre at ((j + 0.5) / W, (i + 0.5) / H) in normalised image coordinates.

A `Rig` is a list of cameras with, for each view, the views related to it (the keys/values that its
attention sees; the view itself comes first).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .config import CircleRigConfig, FurnitureRigConfig, RigsConfig
from .scene.model import Instance, Scene


@dataclass
class Camera:
    """A pinhole camera.

    Attributes:
        eye: (3,) position, metres.
        target: (3,) point looked at, metres.
        fov_y: vertical field of view, radians.
        width, height: image size, pixels.
        up: (3,) world up hint.
        near, far: clip distances, metres.
    """

    eye: np.ndarray
    target: np.ndarray
    fov_y: float
    width: int = 512
    height: int = 512
    up: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))
    near: float = 0.02
    far: float = 100.0

    def __post_init__(self):
        self.eye = np.asarray(self.eye, dtype=np.float64)
        self.target = np.asarray(self.target, dtype=np.float64)
        self.up = np.asarray(self.up, dtype=np.float64)

    @property
    def forward(self) -> np.ndarray:
        d = self.target - self.eye
        return d / np.linalg.norm(d)

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(right, up, forward): the camera's unit axes in world space (forward looks at the target)."""
        f = self.forward
        up = self.up
        if abs(float(np.dot(f, up))) > 0.999:  # looking straight along up: pick another hint
            up = np.array([0.0, 0.0, -1.0]) if abs(f[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        r = np.cross(f, up)
        r /= np.linalg.norm(r)
        u = np.cross(r, f)
        return r, u, f

    def view_matrix(self) -> np.ndarray:
        """(4, 4) world -> camera (OpenGL: camera looks down -Z)."""
        r, u, f = self.basis()
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = r, u, -f
        m[:3, 3] = -m[:3, :3] @ self.eye
        return m

    def projection_matrix(self) -> np.ndarray:
        """(4, 4) camera -> clip, OpenGL convention (NDC z in [-1, 1], y up)."""
        t = 1.0 / np.tan(self.fov_y / 2)
        a = self.width / self.height
        n, fa = self.near, self.far
        p = np.zeros((4, 4))
        p[0, 0] = t / a
        p[1, 1] = t
        p[2, 2] = -(fa + n) / (fa - n)
        p[2, 3] = -2 * fa * n / (fa - n)
        p[3, 2] = -1.0
        return p

    def mvp(self) -> np.ndarray:
        """(4, 4) world -> clip."""
        return self.projection_matrix() @ self.view_matrix()

    def azimuth_elevation(self, center: np.ndarray, front: np.ndarray | None = None) -> tuple[float, float]:
        """Azimuth (radians, 0 = in front of `front`, positive counter-clockwise seen from above) and
        elevation (radians above the horizontal) of this camera as seen from `center`."""
        d = self.eye - np.asarray(center, dtype=np.float64)
        elev = float(np.arctan2(d[1], np.hypot(d[0], d[2])))
        fr = np.array([0.0, 0.0, 1.0]) if front is None else np.asarray(front, dtype=np.float64)
        az = float(np.arctan2(d[0], d[2]) - np.arctan2(fr[0], fr[2]))
        return (az + np.pi) % (2 * np.pi) - np.pi, elev


@dataclass
class Rig:
    """Cameras plus, for each view, its related views (itself first)."""

    name: str
    cameras: list[Camera]
    related: list[list[int]]
    instance: str | None = None   # the instance a stage-2 rig repaints

    def __len__(self) -> int:
        return len(self.cameras)

    @property
    def all_related(self) -> bool:
        n = len(self.cameras)
        return all(sorted(r) == list(range(n)) for r in self.related)


def _ring_related(n: int, k: int) -> list[list[int]]:
    out = []
    for i in range(n):
        rel = [i]
        for d in range(1, k + 1):
            for j in ((i - d) % n, (i + d) % n):
                if j not in rel:
                    rel.append(j)
        out.append(rel)
    return out


def _all_related(n: int) -> list[list[int]]:
    return [[i] + [j for j in range(n) if j != i] for i in range(n)]


def ray_hit_distance(origin: np.ndarray, d: np.ndarray, tris: np.ndarray) -> float:
    """Distance along unit `d` from `origin` to the first of `tris` (F, 3, 3) it hits (both sides), else inf.

    Moller-Trumbore, vectorised over triangles.
    """
    e1 = tris[:, 1] - tris[:, 0]
    e2 = tris[:, 2] - tris[:, 0]
    p = np.cross(d[None], e2)
    det = (e1 * p).sum(1)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin[None] - tris[:, 0]
    u = (s * p).sum(1) * inv
    q = np.cross(s, e1)
    v = (q * d[None]).sum(1) * inv
    t = (q * e2).sum(1) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-6)
    return float(t[hit].min()) if hit.any() else float("inf")


class _Occluder:
    """Keeps cameras inside the room and out of furniture.

    Walls are found by casting against the room frame (rooms need not be boxes); furniture by its
    bounding boxes: a camera that would stand inside one is moved back along its line of sight to just in
    front of that box.
    """

    def __init__(self, scene: Scene, furniture: bool = True):
        rf = scene.room_frame
        self.tris = None if rf is None else rf.vertices[rf.faces].astype(np.float64)
        # furniture=False: walls only (the room frame's decoupled rig, where no furniture is drawn).
        self.boxes = [i.bbox.astype(np.float64) for i in scene.furniture] if furniture else []

    def free_distance(self, origin: np.ndarray, d: np.ndarray, dist: float, margin: float) -> float:
        """How far (<= dist) a camera may stand from `origin` along unit `d`."""
        origin = np.asarray(origin, np.float64)
        d = np.asarray(d, np.float64)
        t = dist
        if self.tris is not None:
            hit = ray_hit_distance(origin, d, self.tris)
            if np.isfinite(hit):
                t = min(t, max(hit - margin, 0.5 * hit))
        for _ in range(len(self.boxes)):
            eye = origin + t * d
            inside = [b for b in self.boxes if ((eye > b[0] - margin) & (eye < b[1] + margin)).all()]
            if not inside:
                break
            b = inside[0]
            with np.errstate(divide="ignore", invalid="ignore"):
                t0 = np.where(np.abs(d) > 1e-12, (b[0] - margin - origin) / d, -np.inf)
                t1 = np.where(np.abs(d) > 1e-12, (b[1] + margin - origin) / d, np.inf)
            enter = float(np.max(np.minimum(t0, t1)))
            if enter <= 0.05 * dist:      # the line of sight starts inside the box: nothing better to do
                break
            t = enter
        return float(t)


def _inside_distance(origin: np.ndarray, d: np.ndarray, dist: float, bounds: np.ndarray, margin: float) -> float:
    """How far (<= dist) one can go from `origin` along unit `d` and stay `margin` inside `bounds`."""
    lo, hi = bounds[0] + margin, bounds[1] - margin
    t = dist
    for ax in range(3):
        if d[ax] > 1e-9:
            t = min(t, (hi[ax] - origin[ax]) / d[ax])
        elif d[ax] < -1e-9:
            t = min(t, (lo[ax] - origin[ax]) / d[ax])
    # A piece poking out of the room (origin outside the bounds) still gets a camera just off its centre.
    return float(max(t, 0.05 * dist, 1e-3))


def _circle_rig(scene: Scene, views: int, radius_fraction: float, fov_deg: float, height_fraction: float,
                cfg: RigsConfig, res: int, furniture: bool = True) -> list[Camera]:
    """Cameras on a circle around the room centre at the given height, looking at the centre; each stays
    inside the room (and, with `furniture`, out of the furniture's boxes)."""
    b = scene.room_bounds
    center = (b[0] + b[1]) / 2
    ext = b[1] - b[0]
    radius = radius_fraction * min(ext[0], ext[2])
    height = b[0, 1] + height_fraction * ext[1]
    if scene.room_frame is None:
        # No room to stand in: look at the pieces from outside, as the furniture rig does.
        radius = cfg.furniture.distance_factor * float(np.linalg.norm(ext))
        height = center[1] + radius * np.tan(np.radians(cfg.furniture.ring_elevation_deg))
        b = np.stack([center - 10 * radius, center + 10 * radius])
    occ = _Occluder(scene, furniture=furniture) if scene.room_frame is not None else None
    origin = np.array([center[0], height, center[2]])
    look_at = origin if scene.room_frame is not None else center
    cams = []
    for k in range(views):
        a = 2 * np.pi * k / views
        d = np.array([np.sin(a), 0.0, np.cos(a)])
        r = _inside_distance(origin, d, radius, b, cfg.wall_margin)
        if occ is not None:
            r = occ.free_distance(origin, d, r, cfg.wall_margin)
        cams.append(Camera(origin + r * d, look_at, np.radians(fov_deg), res, res, near=cfg.near, far=cfg.far))
    return cams


def global_rig(scene: Scene, cfg: RigsConfig | None = None, res: int = 512) -> Rig:
    """Stage 1: N = 6 cameras on a circle (radius half the shortest horizontal axis) looking at the centre.

    Views go round counter-clockwise seen from above; related views are each view's neighbours.
    """
    cfg = cfg or RigsConfig()
    g: CircleRigConfig = cfg.global_
    cams = _circle_rig(scene, g.views, g.radius_fraction, g.fov_deg, g.height_fraction, cfg, res)
    return Rig("global", cams, _ring_related(g.views, g.neighbours))


def room_rig(scene: Scene, cfg: RigsConfig | None = None, res: int = 512) -> Rig:
    """Stage 2 for the room frame: the global placement with N = 12 and FOV 80 degrees; all views related.

    The room frame is rendered alone (the paper's decoupled stage 2), so the cameras keep out of the walls
    only, not out of the furniture's boxes as stage 1's do.
    """
    cfg = cfg or RigsConfig()
    r: CircleRigConfig = cfg.room
    cams = _circle_rig(scene, r.views, r.radius_fraction, r.fov_deg, r.height_fraction, cfg, res, furniture=False)
    rf = scene.room_frame
    return Rig("room", cams, _all_related(r.views), instance=rf.name if rf is not None else None)


def piece_front(scene: Scene, inst: Instance) -> np.ndarray:
    """The unit horizontal direction (3,) a furniture piece faces: its `front` (3D-FRONT pieces carry one),
    else towards the room centre (a wardrobe or a desk stands with its back to a wall). The furniture rig's
    first camera stands on this side, and the stage-2 prompts' view words are measured from it."""
    if inst.front is not None:
        return inst.front
    to_room = (scene.room_bounds.mean(0) - inst.center) * np.array([1.0, 0.0, 1.0])
    n = np.linalg.norm(to_room)
    return to_room / n if n > 1e-6 else np.array([0.0, 0.0, 1.0])


def underside_share(inst: Instance, floor_y: float, clearance_m: float) -> float:
    """The share of a piece's surface area (by its faces' winding) that faces down (normal Y below -0.5) and
    lies more than `clearance_m` metres above `floor_y`: an underside a camera in the room can see."""
    area = inst.face_areas
    total = float(area.sum())
    if total <= 0:
        return 0.0
    down = inst.face_normals[:, 1] < -0.5
    above = inst.vertices[inst.faces][:, :, 1].mean(1) > floor_y + clearance_m
    return float(area[down & above].sum()) / total


def furniture_rig(scene: Scene, inst: Instance, cfg: RigsConfig | None = None, res: int = 512) -> Rig:
    """Stage 2 for one furniture piece: N = 9 cameras around it at 0.95 x its bounding-box diagonal.

    The ring views sit at `ring_elevation_deg` starting in front of the piece (`piece_front`); the last
    `top_views` look down on it. The piece is rendered alone (the paper's decoupled stage 2), so every camera
    stands at exactly that distance from the piece's centre, looking at it with `fov_deg`; nothing can block it.
    With `underside_views` (beyond the paper; 0 by default), a piece with an exposed underside (`underside_share`)
    gets that many more views from below, at `underside_elevation_deg`, after the others.
    """
    cfg = cfg or RigsConfig()
    fc: FurnitureRigConfig = cfg.furniture
    center = inst.center
    dist = max(fc.distance_factor * inst.diagonal, 1e-3)
    front = piece_front(scene, inst)
    base_az = np.arctan2(front[0], front[2])
    n_top = min(fc.top_views, fc.views)
    n_ring = fc.views - n_top
    dirs = []
    for k in range(n_ring):
        a = base_az + 2 * np.pi * k / max(n_ring, 1)
        e = np.radians(fc.ring_elevation_deg)
        dirs.append((a, e))
    for k in range(n_top):
        a = base_az + 2 * np.pi * k / max(n_top, 1)
        dirs.append((a, np.radians(fc.top_elevation_deg)))
    n_under = fc.underside_views if fc.underside_views and underside_share(
        inst, float(scene.room_bounds[0][1]), fc.underside_clearance_m) >= fc.underside_min_share else 0
    for k in range(n_under):
        a = base_az + 2 * np.pi * k / n_under
        dirs.append((a, np.radians(fc.underside_elevation_deg)))

    def unit(a, e):
        return np.array([np.cos(e) * np.sin(a), np.sin(e), np.cos(e) * np.cos(a)])

    cams = [Camera(center + dist * unit(a, e), center.astype(np.float64), float(np.radians(fc.fov_deg)), res,
                   res, near=cfg.near, far=cfg.far) for a, e in dirs]
    return Rig("furniture", cams, _all_related(len(cams)), instance=inst.name)
