"""The built-in sample room: a procedurally built bedroom, deterministic, a few thousand triangles.

Layout (metres, Y up): x in [-2, 2], z in [-2.25, 2.25], y in [0, 2.8]. The door opening is in the wall at
z = +2.25, the window opening in the wall at x = +2. The bed's headboard stands against the wall at
z = -2.25; furniture faces are outward, room-frame faces look into the room.
"""
from __future__ import annotations

import numpy as np
import trimesh

from .model import Instance, Scene

W, D, H = 4.0, 4.5, 2.8          # room width (x), depth (z), height (y)
CELL = 0.25                      # room-frame grid cell along the floor, metres
WALL_ROWS = 14                   # wall cells up the height (0.2 m): openings sit on cell boundaries
FURNITURE_EDGE = 0.12            # furniture boxes are subdivided to edges at most this long
WALL_T = 0.15                    # wall thickness shown in the door and window reveals
DOOR = (0.5, 1.5, 0.0, 2.0)      # along-wall x0, x1, height y0, y1 (wall z = +D/2), on the cell grid
WINDOW = (-1.5, 0.5, 1.0, 2.0)   # along-wall z0, z1, height y0, y1 (wall x = +W/2), on the cell grid


def _grid_quad(origin, u, v, nu: int, nv: int, skip=None) -> tuple[np.ndarray, np.ndarray]:
    """A quad origin + s*u + t*v, s, t in [0, 1], split into nu x nv cells (2 triangles each).

    Faces wind counter-clockwise seen from the side u x v points to. `skip(s, t)` drops the cell whose centre
    is (s, t).
    """
    origin, u, v = (np.asarray(a, dtype=np.float64) for a in (origin, u, v))
    s = np.linspace(0, 1, nu + 1)
    t = np.linspace(0, 1, nv + 1)
    S, T = np.meshgrid(s, t, indexing="ij")
    verts = origin + S[..., None] * u + T[..., None] * v
    verts = verts.reshape(-1, 3)
    faces = []
    for i in range(nu):
        for j in range(nv):
            if skip is not None and skip((s[i] + s[i + 1]) / 2, (t[j] + t[j + 1]) / 2):
                continue
            a, b = i * (nv + 1) + j, (i + 1) * (nv + 1) + j
            faces += [(a, b, b + 1), (a, b + 1, a + 1)]
    return verts, np.asarray(faces, dtype=np.int64).reshape(-1, 3)


def _cells(length: float, cell: float = CELL) -> int:
    return max(1, int(round(length / cell)))


def _concat(parts):
    vs, fs, off = [], [], 0
    for v, f in parts:
        vs.append(v)
        fs.append(f + off)
        off += len(v)
    return np.concatenate(vs), np.concatenate(fs)


def _box(lo, hi, edge: float = FURNITURE_EDGE) -> tuple[np.ndarray, np.ndarray]:
    """An axis-aligned box from corner lo to corner hi with outward faces, each side a fine grid."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    e = hi - lo
    X, Y, Z = np.eye(3)
    sides = [
        (lo, Z * e[2], Y * e[1], 2, 1),                                 # -x
        (lo + X * e[0], Y * e[1], Z * e[2], 1, 2),                      # +x
        (lo, X * e[0], Z * e[2], 0, 2),                                 # -y
        (lo + Y * e[1], Z * e[2], X * e[0], 2, 0),                      # +y
        (lo, Y * e[1], X * e[0], 1, 0),                                 # -z
        (lo + Z * e[2], X * e[0], Y * e[1], 0, 1),                      # +z
    ]
    parts = [_grid_quad(o, u, v, _cells(e[a], edge), _cells(e[b], edge)) for o, u, v, a, b in sides]
    return _concat(parts)


def _cylinder(center, radius, y0, y1, radius_top=None, segments=24) -> tuple[np.ndarray, np.ndarray]:
    """A closed (frustum) cylinder around the vertical axis through `center` (x, z), outward faces."""
    rt = radius if radius_top is None else radius_top
    cx, cz = center
    ang = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    ring0 = np.stack([cx + radius * np.cos(ang), np.full(segments, y0), cz + radius * np.sin(ang)], 1)
    ring1 = np.stack([cx + rt * np.cos(ang), np.full(segments, y1), cz + rt * np.sin(ang)], 1)
    v = np.concatenate([ring0, ring1, [[cx, y0, cz], [cx, y1, cz]]])
    f = []
    for k in range(segments):
        a, b = k, (k + 1) % segments
        f += [(a, segments + b, b), (a, segments + a, segments + b)]          # side, outward
        f += [(2 * segments, a, b), (2 * segments + 1, segments + b, segments + a)]  # bottom, top caps
    return v, np.asarray(f, dtype=np.int64)


def room_frame(w: float = W, d: float = D, h: float = H, door=DOOR, window=WINDOW, rows: int = WALL_ROWS,
               wall_t: float = WALL_T) -> tuple[np.ndarray, np.ndarray]:
    """Floor, ceiling and four walls of a w x d x h room centred on x = z = 0 (metres), with a door in the wall
    at z = +d/2 and a window in the wall at x = +w/2, both with reveals of depth `wall_t`.

    door: (x0, x1, y0, y1) along that wall; window: (z0, z1, y0, y1). Openings should sit on the cell grid
    (CELL along the floor, h / rows up the walls) so that the holes match the reveals.
    """
    W, D, H, WALL_ROWS = w, d, h, rows
    x0, x1, z0, z1 = -W / 2, W / 2, -D / 2, D / 2
    X, Y, Z = np.eye(3)
    dx0, dx1, dy0, dy1 = door
    wz0, wz1, wy0, wy1 = window
    parts = [
        _grid_quad((x0, 0, z0), Z * D, X * W, _cells(D), _cells(W)),              # floor, normal +y
        _grid_quad((x0, H, z0), X * W, Z * D, _cells(W), _cells(D)),              # ceiling, normal -y
        _grid_quad((x0, 0, z0), X * W, Y * H, _cells(W), WALL_ROWS),              # north wall (z0), +z
        _grid_quad((x0, 0, z1), Y * H, X * W, WALL_ROWS, _cells(W),              # south wall (z1), -z
                   skip=lambda s, t: dx0 < x0 + t * W < dx1 and dy0 < s * H < dy1),
        _grid_quad((x0, 0, z0), Y * H, Z * D, WALL_ROWS, _cells(D)),              # west wall (x0), +x
        _grid_quad((x1, 0, z0), Z * D, Y * H, _cells(D), WALL_ROWS,              # east wall (x1), -x
                   skip=lambda s, t: wz0 < z0 + s * D < wz1 and wy0 < t * H < wy1),
    ]
    # Door reveal (jambs and lintel, facing into the opening) and the door leaf, recessed by the wall thickness.
    t = wall_t
    parts += [
        _grid_quad((dx0, dy0, z1), Y * (dy1 - dy0), Z * t, _cells(dy1 - dy0), 1),        # left jamb, +x
        _grid_quad((dx1, dy0, z1), Z * t, Y * (dy1 - dy0), 1, _cells(dy1 - dy0)),        # right jamb, -x
        _grid_quad((dx0, dy1, z1), X * (dx1 - dx0), Z * t, _cells(dx1 - dx0), 1),        # lintel, -y
        _grid_quad((dx0, dy0, z1), Z * t, X * (dx1 - dx0), 1, _cells(dx1 - dx0)),        # threshold, +y
        _grid_quad((dx0, dy0, z1 + t), Y * (dy1 - dy0), X * (dx1 - dx0), _cells(dy1 - dy0),
                   _cells(dx1 - dx0)),                                                    # door leaf, -z
    ]
    # Window reveal and the pane.
    parts += [
        _grid_quad((x1, wy0, wz0), X * t, Y * (wy1 - wy0), 1, _cells(wy1 - wy0)),        # +z jamb
        _grid_quad((x1, wy0, wz1), Y * (wy1 - wy0), X * t, _cells(wy1 - wy0), 1),        # -z jamb
        _grid_quad((x1, wy0, wz0), Z * (wz1 - wz0), X * t, _cells(wz1 - wz0), 1),        # sill, +y
        _grid_quad((x1, wy1, wz0), X * t, Z * (wz1 - wz0), 1, _cells(wz1 - wz0)),        # head, -y
        _grid_quad((x1 + t, wy0, wz0), Z * (wz1 - wz0), Y * (wy1 - wy0), _cells(wz1 - wz0),
                   _cells(wy1 - wy0)),                                                    # pane, -x
    ]
    return _concat(parts)


def _bed():
    x0, x1, z0 = -0.8, 0.8, -D / 2 + 0.06
    parts = [
        _box((x0, 0.0, z0 + 0.04), (x1, 0.35, z0 + 2.1)),                 # base
        _box((x0 + 0.05, 0.35, z0 + 0.08), (x1 - 0.05, 0.6, z0 + 2.05)),  # mattress
        _box((x0 - 0.05, 0.0, z0 - 0.02), (x1 + 0.05, 1.2, z0 + 0.04)),   # headboard
        _box((-0.7, 0.6, z0 + 0.15), (-0.08, 0.75, z0 + 0.55), 0.08),      # pillows
        _box((0.08, 0.6, z0 + 0.15), (0.7, 0.75, z0 + 0.55), 0.08),
    ]
    return _concat(parts)


def _night_table(cx):
    z0 = -D / 2 + 0.05
    return _box((cx - 0.23, 0.0, z0), (cx + 0.23, 0.55, z0 + 0.42), 0.08)


def _wardrobe():
    x0, z0 = -W / 2 + 0.03, 0.6
    body = _box((x0, 0.0, z0), (x0 + 0.6, 2.1, z0 + 1.3))
    # Two door handles on the front (+x side).
    h1 = _box((x0 + 0.6, 0.95, z0 + 0.58), (x0 + 0.63, 1.25, z0 + 0.61), 0.05)
    h2 = _box((x0 + 0.6, 0.95, z0 + 0.69), (x0 + 0.63, 1.25, z0 + 0.72), 0.05)
    return _concat([body, h1, h2])


def _desk():
    x1, z0, z1 = W / 2 - 0.02, -1.2, 0.2
    x0 = x1 - 0.65
    parts = [_box((x0, 0.72, z0), (x1, 0.76, z1), 0.1)]
    for lx in (x0 + 0.03, x1 - 0.07):
        for lz in (z0 + 0.03, z1 - 0.07):
            parts.append(_box((lx, 0.0, lz), (lx + 0.04, 0.72, lz + 0.04), 0.1))
    return _concat(parts)


def _chair():
    cx, cz = W / 2 - 0.95, -0.5
    s = 0.22
    parts = [_box((cx - s, 0.43, cz - s), (cx + s, 0.47, cz + s), 0.08),       # seat
             _box((cx - s - 0.03, 0.47, cz - s), (cx - s, 0.95, cz + s), 0.08)]  # backrest (away from desk)
    for lx in (cx - s, cx + s - 0.04):
        for lz in (cz - s, cz + s - 0.04):
            parts.append(_box((lx, 0.0, lz), (lx + 0.04, 0.43, lz + 0.04), 0.1))
    return _concat(parts)


def _lamp(cx):
    cz = -D / 2 + 0.26
    parts = [_cylinder((cx, cz), 0.08, 0.55, 0.58),
             _cylinder((cx, cz), 0.015, 0.58, 0.85, segments=12),
             _cylinder((cx, cz), 0.16, 0.82, 1.0, radius_top=0.09)]
    return _concat(parts)


def sample_room() -> Scene:
    """The built-in bedroom (see the module docstring). Same output on every call."""
    pieces = [
        ("room_frame", "room", True, room_frame(), None),
        ("double_bed", "double bed", False, _bed(), (0, 0, 1)),
        ("wardrobe", "wardrobe", False, _wardrobe(), (1, 0, 0)),
        ("night_table_left", "night table", False, _night_table(-1.12), (0, 0, 1)),
        ("night_table_right", "night table", False, _night_table(1.12), (0, 0, 1)),
        ("desk", "desk", False, _desk(), (-1, 0, 0)),
        ("chair", "chair", False, _chair(), (1, 0, 0)),
        ("table_lamp", "table lamp", False, _lamp(1.12), (0, 0, 1)),
    ]
    instances = [Instance(name=n, category=c, vertices=v.astype(np.float32), faces=f.astype(np.int32),
                          is_room_frame=rf, front=None if fr is None else np.asarray(fr, np.float32))
                 for n, c, rf, (v, f), fr in pieces]
    return Scene(instances=instances, up="y", source="sample")


def dense_room(max_edge: float = 0.05) -> Scene:
    """The sample room with every triangle subdivided until no edge is longer than `max_edge` metres.

    For benchmarks: 0.05 gives about 250,000 triangles, 0.025 about 1,000,000.
    """
    base = sample_room()
    insts = []
    for inst in base.instances:
        v, f = trimesh.remesh.subdivide_to_size(inst.vertices.astype(np.float64), inst.faces, max_edge=max_edge,
                                                max_iter=20)
        insts.append(Instance(name=inst.name, category=inst.category, vertices=v.astype(np.float32),
                              faces=f.astype(np.int32), is_room_frame=inst.is_room_frame, front=inst.front))
    return Scene(instances=insts, up="y", source=f"sample (dense, max edge {max_edge} m)")


# Builders for other rooms made of the same parts (the demo model's procedural training rooms).
box, cylinder, concat = _box, _cylinder, _concat
