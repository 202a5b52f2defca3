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

from .config import FurnitureRigConfig, GlobalRigConfig, RigsConfig, RoomRigConfig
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

    def _basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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
        r, u, f = self._basis()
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

    def with_size(self, width: int, height: int | None = None) -> "Camera":
        """The same camera rendering width x height pixels (height defaults to width)."""
        return Camera(self.eye, self.target, self.fov_y, width, height or width, self.up, self.near, self.far)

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

    def with_views(self, cameras: list["Camera"]) -> "Rig":
        """This rig plus `cameras`, every view related to every other (as in the stage-2 rigs)."""
        cams = list(self.cameras) + list(cameras)
        return Rig(self.name, cams, _all_related(len(cams)), instance=self.instance)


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

    def __init__(self, scene: Scene, exclude: str | None = None, furniture: bool = True):
        rf = scene.room_frame
        self.tris = None if rf is None else rf.vertices[rf.faces].astype(np.float64)
        # furniture=False: walls only (the room frame's decoupled rig, where no furniture is drawn).
        self.boxes = [i.bbox.astype(np.float64) for i in scene.furniture if i.name != exclude] if furniture else []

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
    g: GlobalRigConfig = cfg.global_
    cams = _circle_rig(scene, g.views, g.radius_fraction, g.fov_deg, g.height_fraction, cfg, res)
    return Rig("global", cams, _ring_related(g.views, g.neighbours))


def room_rig(scene: Scene, cfg: RigsConfig | None = None, res: int = 512, decoupled: bool = True) -> Rig:
    """Stage 2 for the room frame: the global placement with N = 12 and FOV 80 degrees; all views related.

    `decoupled` (the paper's stage 2, the room frame rendered alone): cameras keep out of the walls only;
    otherwise (stage2.context = "scene") they keep out of the furniture's boxes too, as stage 1's do.
    """
    cfg = cfg or RigsConfig()
    r: RoomRigConfig = cfg.room
    cams = _circle_rig(scene, r.views, r.radius_fraction, r.fov_deg, r.height_fraction, cfg, res,
                       furniture=not decoupled)
    rf = scene.room_frame
    return Rig("room", cams, _all_related(r.views), instance=rf.name if rf is not None else None)


def furniture_rig(scene: Scene, inst: Instance, cfg: RigsConfig | None = None, res: int = 512,
                  decoupled: bool = True) -> Rig:
    """Stage 2 for one furniture piece: N = 9 cameras around it at 0.95 x its bounding-box diagonal.

    The ring views sit at `ring_elevation_deg` starting in front of the piece (its `front`, else facing the
    room centre); the last `top_views` look down on it.

    `decoupled` (the paper's stage 2: the piece is rendered alone): every camera stands at exactly that
    distance from the piece's centre, looking at it with `fov_deg`; nothing can block it.
    Otherwise (stage2.context = "scene", rendered inside the furnished room) a camera that would leave the
    room (or go below the floor) or stand in another piece is moved back along its line of sight or re-aimed,
    and its field of view widens so that the piece's bounding sphere still fits (up to `max_fov_deg`).
    Nothing is skipped.
    """
    cfg = cfg or RigsConfig()
    fc: FurnitureRigConfig = cfg.furniture
    center = inst.center
    radius_obj = inst.diagonal / 2
    dist = max(fc.distance_factor * inst.diagonal, 1e-3)
    front = inst.front
    if front is None:
        to_room = (scene.room_bounds.mean(0) - center) * np.array([1.0, 0.0, 1.0])
        front = to_room / np.linalg.norm(to_room) if np.linalg.norm(to_room) > 1e-6 else np.array([0, 0, 1.0])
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

    def unit(a, e):
        return np.array([np.cos(e) * np.sin(a), np.sin(e), np.cos(e) * np.cos(a)])

    if decoupled:
        cams = [Camera(center + dist * unit(a, e), center.astype(np.float64), float(np.radians(fc.fov_deg)), res,
                       res, near=cfg.near, far=cfg.far) for a, e in dirs]
        return Rig("furniture", cams, _all_related(fc.views), instance=inst.name)

    bounds = scene.room_bounds if scene.room_frame is not None else None
    occ = _Occluder(scene, exclude=inst.name)
    lo, hi = inst.bbox.astype(np.float64)

    def free(d):
        t = dist if bounds is None else _inside_distance(center, d, dist, bounds, cfg.wall_margin)
        return occ.free_distance(center, d, t, cfg.wall_margin)

    def exit_distance(d):
        """How far along d the camera must be to stand outside the piece itself."""
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(np.abs(d) > 1e-12, np.maximum((lo - center) / d, (hi - center) / d), np.inf)
        return float(np.min(t)) + cfg.wall_margin

    cams = []
    for a, e in dirs:
        # A view whose line of sight is blocked (a wall or another piece close behind) is re-aimed: higher up
        # first, then a little to either side; the clearest candidate wins. Nothing is dropped.
        steps = [(0, 0), (0, 0.35), (-0.35, 0), (0.35, 0), (0, 0.7), (-0.35, 0.35), (0.35, 0.35), (0, 1.0)]
        best = None
        for da, de in steps:
            ca, ce = a + da, min(e + de, np.radians(85))
            d = unit(ca, ce)
            t = free(d)
            ok = t >= max(exit_distance(d), 0.6 * dist)
            score = (ok, t)
            if best is None or score > best[0]:
                best = (score, d, t)
            if ok:
                break
        _, d, t = best
        eye = center + t * d
        actual = float(t)
        fov = np.radians(fc.fov_deg)
        if actual < dist - 1e-6:
            # Closer than planned: widen the view so the bounding sphere stays in frame.
            need = 2 * np.arcsin(min(radius_obj / max(actual, 1e-6), 0.999)) * 1.1
            fov = min(max(fov, need), np.radians(fc.max_fov_deg))
        cams.append(Camera(eye, center.astype(np.float64), float(fov), res, res, near=cfg.near, far=cfg.far))
    return Rig("furniture", cams, _all_related(fc.views), instance=inst.name)


def _tangents(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors orthogonal to unit n, the first horizontal where n is not vertical."""
    h = np.cross(np.array([0.0, 1.0, 0.0]), n)
    if np.linalg.norm(h) < 1e-3:
        h = np.array([1.0, 0.0, 0.0])
    h /= np.linalg.norm(h)
    v = np.cross(n, h)
    return h, v / np.linalg.norm(v)


def hole_cameras(scene: Scene, inst: Instance, targets: list[tuple[np.ndarray, np.ndarray]], cfg: RigsConfig,
                 fov_y: float, res: int, decoupled: bool = False) -> list[Camera]:
    """Cameras looking at surface points of `inst` (targets: (point (3,), unit normal (3,)), metres): along
    each normal and tilted four ways from it by 40 and 70 degrees (70 sees under and between furniture).

    Each stands up to `cfg.fill.distance_m` from its target, kept inside the room and out of furniture as the
    rigs' cameras are; one that cannot stand `cfg.fill.min_distance_m` away is left out (a candidate only).
    `decoupled` (the instance drawn alone): cameras keep inside the room but not out of the furniture, which
    is not drawn, and stand at least `cfg.fill.min_height_m` above the floor. (Inside the room, because a camera below the floor or behind a wall would paint surface
    that no one in the room can see.)
    """
    fc = cfg.fill
    occ = _Occluder(scene, exclude=None if inst.is_room_frame else inst.name, furniture=not decoupled)
    bounds = scene.room_bounds if scene.room_frame is not None else None
    cams = []
    for c, n in targets:
        h, v = _tangents(n)
        start = c + 0.01 * n   # off the surface, so the casts do not hit the target's own triangle
        dirs = [n] + [n + np.tan(np.radians(a)) * s * t for a in (40.0, 70.0) for t in (h, v) for s in (1, -1)]
        for d in dirs:
            d = d / np.linalg.norm(d)
            t = fc.distance_m
            if bounds is not None:
                t = _inside_distance(start, d, t, bounds, cfg.wall_margin)
            t = occ.free_distance(start, d, t, cfg.wall_margin)
            low = decoupled and bounds is not None and start[1] + t * d[1] < bounds[0, 1] + fc.min_height_m
            if t >= fc.min_distance_m and not low:
                cams.append(Camera(start + t * d, c, fov_y, res, res, near=cfg.near, far=cfg.far))
    return cams
