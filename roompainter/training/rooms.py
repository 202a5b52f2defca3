"""Random rooms for the demo model's training data: bedrooms (the sample room's parts, scene/sample.py, with its
size, openings and furniture layout varied) and kitchens (`random_kitchen`: a counter run of lower shelves with a
sink, a refrigerator, wall shelves, a table of plain boxes and chairs or stools).

Every room is a pure function of its seed. Units are metres, Y up, the room centred on x = z = 0 with its door
in the wall at z = +d/2 and its window in the wall at x = +w/2, as in the sample room.
"""
from __future__ import annotations

import numpy as np

from ..scene.model import Instance, Scene
from ..scene.sample import CELL, box, concat, cylinder, room_frame

ROW = 0.2                         # wall cell height, metres (openings sit on this grid)


def _snap(x: float, step: float = CELL) -> float:
    return round(x / step) * step


def _bed(rng, w: float, d: float, double: bool):
    bw = rng.uniform(1.35, 1.8) if double else rng.uniform(0.9, 1.1)
    bl = rng.uniform(1.9, 2.15)
    cx = rng.uniform(-0.25, 0.25) * (w / 2 - bw / 2 - 0.6)
    z0 = -d / 2 + 0.06
    base_h = rng.uniform(0.25, 0.4)
    top = base_h + rng.uniform(0.18, 0.28)
    head = rng.uniform(0.9, 1.3)
    x0, x1 = cx - bw / 2, cx + bw / 2
    parts = [box((x0, 0.0, z0 + 0.04), (x1, base_h, z0 + bl)),
             box((x0 + 0.05, base_h, z0 + 0.08), (x1 - 0.05, top, z0 + bl - 0.05)),
             box((x0 - 0.05, 0.0, z0 - 0.02), (x1 + 0.05, head, z0 + 0.04))]
    if double:
        parts += [box((x0 + 0.1, top, z0 + 0.15), (cx - 0.08, top + 0.15, z0 + 0.55), 0.08),
                  box((cx + 0.08, top, z0 + 0.15), (x1 - 0.1, top + 0.15, z0 + 0.55), 0.08)]
    else:
        parts += [box((x0 + 0.1, top, z0 + 0.15), (x1 - 0.1, top + 0.15, z0 + 0.55), 0.08)]
    return concat(parts), (x0, x1, z0 + bl)


def _night_table(cx: float, d: float, rng):
    z0 = -d / 2 + 0.05
    s = rng.uniform(0.18, 0.26)
    h = rng.uniform(0.45, 0.6)
    return box((cx - s, 0.0, z0), (cx + s, h, z0 + rng.uniform(0.35, 0.45)), 0.08), h


def _lamp(cx: float, cz: float, y0: float, rng):
    r = rng.uniform(0.12, 0.18)
    return concat([cylinder((cx, cz), 0.08, y0, y0 + 0.03),
                   cylinder((cx, cz), 0.015, y0 + 0.03, y0 + 0.3, segments=12),
                   cylinder((cx, cz), r, y0 + 0.27, y0 + 0.45, radius_top=r * 0.6)])


def _floor_lamp(cx: float, cz: float, rng):
    r = rng.uniform(0.18, 0.25)
    h = rng.uniform(1.4, 1.7)
    return concat([cylinder((cx, cz), 0.14, 0.0, 0.03), cylinder((cx, cz), 0.02, 0.03, h, segments=12),
                   cylinder((cx, cz), r, h - 0.05, h + 0.2, radius_top=r * 0.6)])


def _wardrobe(w: float, z0: float, rng):
    x0 = -w / 2 + 0.03
    dep, length, h = rng.uniform(0.5, 0.65), rng.uniform(0.9, 1.6), rng.uniform(1.8, 2.3)
    body = box((x0, 0.0, z0), (x0 + dep, h, z0 + length))
    mid = z0 + length / 2
    h1 = box((x0 + dep, 0.95, mid - 0.08), (x0 + dep + 0.03, 1.25, mid - 0.05), 0.05)
    h2 = box((x0 + dep, 0.95, mid + 0.05), (x0 + dep + 0.03, 1.25, mid + 0.08), 0.05)
    return concat([body, h1, h2]), z0 + length


def _desk(w: float, z0: float, rng):
    x1 = w / 2 - 0.02
    dep, length, h = rng.uniform(0.55, 0.7), rng.uniform(1.0, 1.5), rng.uniform(0.7, 0.78)
    x0, z1 = x1 - dep, z0 + length
    parts = [box((x0, h - 0.04, z0), (x1, h, z1), 0.1)]
    for lx in (x0 + 0.03, x1 - 0.07):
        for lz in (z0 + 0.03, z1 - 0.07):
            parts.append(box((lx, 0.0, lz), (lx + 0.04, h - 0.04, lz + 0.04), 0.1))
    return concat(parts), (x0, (z0 + z1) / 2)


def _chair(cx: float, cz: float, rng, back_sign: float = -1.0):
    s = rng.uniform(0.2, 0.25)
    seat = rng.uniform(0.42, 0.48)
    back = seat + rng.uniform(0.4, 0.55)
    bx = cx + back_sign * s
    parts = [box((cx - s, seat - 0.04, cz - s), (cx + s, seat, cz + s), 0.08),
             box((min(bx, bx - back_sign * 0.03), seat, cz - s), (max(bx, bx - back_sign * 0.03), back, cz + s),
                 0.08)]
    for lx in (cx - s, cx + s - 0.04):
        for lz in (cz - s, cz + s - 0.04):
            parts.append(box((lx, 0.0, lz), (lx + 0.04, seat - 0.04, lz + 0.04), 0.1))
    return concat(parts)


def _bookshelf(x0: float, x1: float, d: float, rng):
    z1 = d / 2 - 0.03
    dep, h = rng.uniform(0.28, 0.38), rng.uniform(1.2, 2.0)
    parts = [box((x0, 0.0, z1 - dep), (x1, h, z1))]
    return concat(parts)


def _armchair(cx: float, cz: float, rng):
    s = rng.uniform(0.35, 0.45)
    seat = rng.uniform(0.38, 0.45)
    return concat([box((cx - s, 0.0, cz - s), (cx + s, seat, cz + s)),
                   box((cx - s, seat, cz + s - 0.15), (cx + s, seat + 0.45, cz + s)),
                   box((cx - s, seat, cz - s), (cx - s + 0.12, seat + 0.22, cz + s - 0.15)),
                   box((cx + s - 0.12, seat, cz - s), (cx + s, seat + 0.22, cz + s - 0.15))])


def _frame(rng):
    """(w, d, h, door, window, frame mesh) of a random room shell (the bedrooms' draw, in their order)."""
    w = _snap(rng.uniform(3.5, 5.5))
    d = _snap(rng.uniform(3.75, 6.0))
    rows = int(rng.integers(13, 16))
    h = rows * ROW
    door_w = _snap(rng.uniform(0.75, 1.25))
    dx0 = _snap(rng.uniform(-w / 2 + 0.5, w / 2 - 0.5 - door_w))
    door = (dx0, dx0 + door_w, 0.0, 10 * ROW)
    win_l = _snap(rng.uniform(1.0, min(2.5, d - 1.5)))
    wz0 = _snap(rng.uniform(-d / 2 + 0.5, d / 2 - 0.5 - win_l))
    wy0 = ROW * int(rng.integers(4, 6))
    window = (wz0, wz0 + win_l, wy0, wy0 + ROW * int(rng.integers(4, 7)))
    return w, d, h, door, window, room_frame(w, d, h, door, window, rows)


def _scene(pieces, source: str) -> Scene:
    insts = [Instance(name=n, category=c, vertices=v.astype(np.float32), faces=f.astype(np.int32),
                      is_room_frame=rf, front=None if fr is None else np.asarray(fr, np.float32))
             for n, c, rf, (v, f), fr in pieces]
    return Scene(instances=insts, up="y", source=source)


def random_room(seed: int) -> Scene:
    """A furnished bedroom of random size, openings and layout (same output for the same seed).

    Always a room frame and a bed; each other piece (night tables, table lamp, wardrobe, desk with chair,
    bookshelf, armchair, floor lamp) with some probability, placed along the walls so that pieces do not meet.
    """
    rng = np.random.default_rng(seed)
    w, d, h, door, window, frame = _frame(rng)
    dx0, door_w = door[0], door[1] - door[0]
    pieces = [("room_frame", "room", True, frame, None)]

    double = bool(rng.random() < 0.7)
    bed, (bx0, bx1, bz1) = _bed(rng, w, d, double)
    pieces.append(("bed", "double bed" if double else "single bed", False, bed, (0, 0, 1)))
    if rng.random() < 0.8:
        for side, cx in (("left", bx0 - 0.3), ("right", bx1 + 0.3)):
            if abs(cx) + 0.3 < w / 2 - 0.7:
                nt, nh = _night_table(cx, d, rng)
                pieces.append((f"night_table_{side}", "night table", False, nt, (0, 0, 1)))
                if side == "right" and rng.random() < 0.7:
                    pieces.append(("table_lamp", "table lamp", False, _lamp(cx, -d / 2 + 0.26, nh, rng),
                                   (0, 0, 1)))
    if rng.random() < 0.8:
        wz0_ = max(bz1 + 0.3, -d / 2 + 0.3) if bx0 < -w / 2 + 0.9 else -d / 2 + rng.uniform(0.3, 1.0)
        if wz0_ < d / 2 - 1.4:
            wr, _ = _wardrobe(w, wz0_, rng)
            pieces.append(("wardrobe", "wardrobe", False, wr, (1, 0, 0)))
    if rng.random() < 0.75:
        dz0 = rng.uniform(-d / 2 + 0.6, 0.0)
        if bx1 + 0.2 < w / 2 - 0.75 or dz0 > bz1 - d / 2 + 0.3:
            dz0 = max(dz0, bz1 + 0.2) if bx1 > w / 2 - 0.9 else dz0
            if dz0 < d / 2 - 1.6:
                desk, (dx, dzc) = _desk(w, dz0, rng)
                pieces.append(("desk", "desk", False, desk, (-1, 0, 0)))
                if rng.random() < 0.85:
                    pieces.append(("chair", "chair", False, _chair(dx - 0.3, dzc, rng, -1.0), (1, 0, 0)))
    if rng.random() < 0.5 and dx0 - (-w / 2) > 1.2:
        pieces.append(("bookshelf", "bookshelf", False, _bookshelf(-w / 2 + 0.6, dx0 - 0.2, d, rng), (0, 0, -1)))
    if rng.random() < 0.4 and w / 2 - (dx0 + door_w) > 1.3:
        pieces.append(("armchair", "armchair", False,
                       _armchair(w / 2 - 0.9, d / 2 - 0.75, rng), (0, 0, -1)))
    elif rng.random() < 0.4:
        pieces.append(("floor_lamp", "floor lamp", False, _floor_lamp(w / 2 - 0.35, d / 2 - 0.35, rng), (0, 0, -1)))
    return _scene(pieces, f"random room {seed}")


def random_kitchen(seed: int) -> Scene:
    """A furnished kitchen of random size, openings and layout (same output for the same seed).

    Along the wall at x = -w/2, from the back wall: a refrigerator (or fridge), then a run of lower shelves
    under one counter top, a sink standing in the top over one of them and sometimes an oven in the run;
    wall shelves (upper shelf or cabinet) above the run. In the room: a table built of separate plain boxes
    named "cube" (its top and four legs, as an unnamed modelled table comes out of Blender), with chairs, or
    stools at the counter; sometimes a storage cube in the corner by the window.
    """
    rng = np.random.default_rng(seed)
    w, d, h, door, window, frame = _frame(rng)
    pieces = [("room_frame", "room", True, frame, None)]
    x0 = -w / 2 + 0.03
    z = -d / 2 + 0.05
    fw, fd, fh = rng.uniform(0.6, 0.8), rng.uniform(0.6, 0.72), rng.uniform(1.7, 2.05)
    fridge = concat([box((x0, 0.0, z), (x0 + fd, fh, z + fw)),
                     box((x0 + fd, fh * 0.45, z + fw - 0.1), (x0 + fd + 0.03, fh * 0.8, z + fw - 0.06), 0.05)])
    pieces.append(("refrigerator", "refrigerator" if rng.random() < 0.6 else "fridge", False, fridge, (1, 0, 0)))
    z += fw + 0.05
    run_end = min(d / 2 - 1.0, z + rng.uniform(1.6, 3.2))
    units = max(2, int((run_end - z) / 0.6))
    uw = (run_end - z) / units
    top_h, dep = rng.uniform(0.84, 0.92), rng.uniform(0.56, 0.64)
    sink_at = int(rng.integers(units))
    oven_at = int(rng.integers(units)) if rng.random() < 0.5 and units > 2 else -1
    if oven_at == sink_at:
        oven_at = -1
    for i in range(units):
        a, b = z + i * uw + 0.005, z + (i + 1) * uw - 0.005
        if i == oven_at:
            oven = concat([box((x0, 0.0, a), (x0 + dep, top_h - 0.04, b)),
                           box((x0 + dep, top_h * 0.55, a + 0.08), (x0 + dep + 0.02, top_h * 0.6, b - 0.08), 0.05)])
            pieces.append(("oven", "oven", False, oven, (1, 0, 0)))
        else:
            pieces.append((f"lower_shelf_{i}", "lower shelf", False, box((x0, 0.0, a), (x0 + dep, top_h - 0.04, b)),
                           (1, 0, 0)))
    pieces.append(("counter", "counter", False, box((x0, top_h - 0.04, z), (x0 + dep + 0.03, top_h, run_end), 0.1),
                   (1, 0, 0)))
    sa, sb = z + sink_at * uw + 0.06, z + (sink_at + 1) * uw - 0.06
    sx0, sx1 = x0 + 0.08, x0 + dep - 0.06
    sink = concat([box((sx0, top_h - 0.02, sa), (sx1, top_h + rng.uniform(0.12, 0.25), sb)),
                   cylinder((x0 + 0.05, (sa + sb) / 2), 0.015, top_h, top_h + 0.3, segments=12)])
    pieces.append(("sink", "sink", False, sink, (1, 0, 0)))
    if rng.random() < 0.75:
        y0 = rng.uniform(1.4, 1.6)
        y1 = min(h - 0.1, y0 + rng.uniform(0.55, 0.8))
        cat = "upper shelf" if rng.random() < 0.5 else "cabinet"
        pieces.append(("upper_shelf", cat, False, box((x0, y0, z), (x0 + 0.35, y1, run_end)), (1, 0, 0)))
    # The table: one box per part, each its own instance, the way an unnamed modelled table comes out.
    tw, tl, th = rng.uniform(0.8, 1.4), rng.uniform(0.8, 1.2), rng.uniform(0.72, 0.78)
    cx = rng.uniform(-w / 2 + 1.35 + tw / 2, max(-w / 2 + 1.35 + tw / 2, w / 2 - 1.0 - tw / 2))
    cz = rng.uniform(-d / 2 + 1.1 + tl / 2, max(-d / 2 + 1.1 + tl / 2, d / 2 - 1.3 - tl / 2))
    tx0, tx1, tz0, tz1 = cx - tw / 2, cx + tw / 2, cz - tl / 2, cz + tl / 2
    leg = rng.uniform(0.05, 0.1)
    pieces.append(("Cube", "cube", False, box((tx0, th - 0.04, tz0), (tx1, th, tz1), 0.1), (0, 0, 1)))
    for i, (lx, lz) in enumerate(((tx0 + 0.04, tz0 + 0.04), (tx1 - 0.04 - leg, tz0 + 0.04),
                                  (tx0 + 0.04, tz1 - 0.04 - leg), (tx1 - 0.04 - leg, tz1 - 0.04 - leg))):
        pieces.append((f"Cube.{i + 1:03d}", "cube", False, box((lx, 0.0, lz), (lx + leg, th - 0.04, lz + leg), 0.1),
                       (0, 0, 1)))
    if rng.random() < 0.7:
        for i, (px, sign) in enumerate(((tx0 - 0.35, -1.0), (tx1 + 0.35, 1.0))):
            if rng.random() < 0.8:
                pieces.append((f"chair_{i}", "chair", False, _chair(px, cz, rng, sign), (-sign, 0, 0)))
    else:
        for i in range(int(rng.integers(1, 3))):
            s = rng.uniform(0.16, 0.2)
            px, pz = x0 + dep + 0.45, z + (i + 0.5) * (run_end - z) / 2
            pieces.append((f"stool_{i}", "stool", False, concat([cylinder((px, pz), s, 0.6, 0.65),
                                                               cylinder((px, pz), 0.03, 0.0, 0.6, segments=12)]),
                           (-1, 0, 0)))
    if rng.random() < 0.5:
        s = rng.uniform(0.35, 0.8)
        pieces.append(("Cube.005", "cube", False, box((w / 2 - 0.05 - s, 0.0, -d / 2 + 0.05),
                                                      (w / 2 - 0.05, s, -d / 2 + 0.05 + s)), (-1, 0, 0)))
    return _scene(pieces, f"random kitchen {seed}")
