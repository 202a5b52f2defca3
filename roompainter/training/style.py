"""Does a painted room follow the demo model's training materials? Style, material and detail checks.

    report = style_report(run, "Japanese")        # run = roompainter.evaluate.load_run(folder)

Parts: every furniture instance is one part of its category's material class; the room frame splits into its
floor, walls and ceiling by texel normal. For each part, over its painted texels:
  - style: the part's mean colour is nearest (RGB distance) to the palette of the prompt's style, among the
    palettes of that class in every style;
  - material: the mean colour is nearest to its own class's palette, among all classes of the style;
  - detail: the mean gradient magnitude of the painted texture over that of the procedural training texture
    of the same material on the same atlas (so at the same texel density).
Detail is also given per instance texture (`instances`), as the issue's acceptance states it: a piece is one
part, and the room frame's one texture is measured over all its painted texels (floor, walls and ceiling
together), against the training texture of the whole frame. The per-part figure is the stricter one.
A palette is the mean colour of a material as the training textures have it (base colour times pattern),
measured by shading many points, not its nominal base colour.
"""
from __future__ import annotations

from functools import lru_cache

import torch

from ..render import make_rasterizer
from .data import paint_instance
from .materials import CLASSES, FRAME_CLASSES, STYLES, category_class, frame_class, room_params, shade


@lru_cache(maxsize=1)
def palettes(points: int = 40_000, seed: int = 0) -> dict[str, dict[str, tuple[float, float, float]]]:
    """style -> class -> mean sRGB colour of its procedural material (floors/ceilings facing up/down, the
    others on walls facing the four directions), averaged over random points and several rooms' parameters."""
    g = torch.Generator().manual_seed(seed)
    pos = torch.rand(points, 3, generator=g) * torch.tensor([6.0, 3.0, 6.0]) - torch.tensor([3.0, 0.0, 3.0])
    side = torch.randint(4, (points,), generator=g)
    walls = torch.stack([torch.tensor(v, dtype=torch.float32) for v in
                         ((1, 0, 0), (-1, 0, 0), (0, 0, 1), (0, 0, -1))])[side]
    normals = {"floor": torch.tensor([0.0, 1.0, 0.0]).expand(points, 3),
               "ceiling": torch.tensor([0.0, -1.0, 0.0]).expand(points, 3)}
    out: dict[str, dict[str, tuple[float, float, float]]] = {}
    for s in STYLES:
        out[s] = {}
        for c in CLASSES:
            n = normals.get(c, walls)
            cols = torch.stack([shade(s, c, pos, n, room_params(r)).mean(0) for r in range(8)]).mean(0)
            out[s][c] = tuple(float(v) for v in cols)
    return out


def _mean_gradient(tex: torch.Tensor, ok: torch.Tensor, pos: torch.Tensor, texel_m: torch.Tensor) -> float:
    """Mean |colour difference| between neighbouring texels that are both `ok` and lie next to each other on
    the surface (within 2 texel sizes in 3D, so chart borders do not count), per texel step."""
    vals = []
    for dim in (0, 1):
        a = [slice(None)] * 2
        b = [slice(None)] * 2
        a[dim], b[dim] = slice(1, None), slice(None, -1)
        pair = ok[tuple(a)] & ok[tuple(b)]
        near = (pos[tuple(a)] - pos[tuple(b)]).norm(dim=-1) < 2 * texel_m
        pair &= near
        if pair.any():
            vals.append((tex[tuple(a)] - tex[tuple(b)]).abs().sum(-1)[pair])
    if not vals:
        return 0.0
    return float(torch.cat(vals).mean())


def parts(scene, maps) -> list[tuple[int, str, str, torch.Tensor]]:
    """(instance index, label, class, (T, T) bool texel mask) for every part of the room."""
    out = []
    for k, inst in enumerate(scene.instances):
        m = maps[k]
        if inst.is_room_frame:
            cls = frame_class(m.normal)
            for i, c in enumerate(FRAME_CLASSES):
                sel = m.valid & (cls == i)
                if sel.any():
                    out.append((k, f"{inst.name}:{c}", c, sel))
        else:
            out.append((k, inst.name, category_class(inst.category), m.valid.clone()))
    return out


def style_report(run, style: str, rast=None) -> dict:
    """Per-part rows and the shares over parts: style_accuracy, material_accuracy, and detail (the smallest
    gradient ratio), with per-instance detail rows (`instances`, `min_instance_gradient_ratio`).
    `run`: a roompainter.evaluate.Run (the final textures of a finished run)."""
    scene = run.scene
    rast = rast or make_rasterizer(scene, run.cfg.render.backend, run.painted.device)
    maps = rast.texel_maps()
    pal = palettes()
    offs = run.textures.offsets
    params = room_params(0)
    refs: dict[int, tuple[torch.Tensor, torch.Tensor]] = {}

    def texture_and_reference(k: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Instance k's painted texture, its training texture (T, T, 3) and its texel size (metres)."""
        if k not in refs:
            s, m = run.textures.sizes[k], maps[k]
            texel_m = 1.0 / max(run.cfg.atlas.texels_per_metre, 1e-6)
            # The atlas may be smaller than the density target (size caps): measure the texel size from the map.
            step = (m.position[1:, :] - m.position[:-1, :]).norm(dim=-1)
            okp = m.valid[1:, :] & m.valid[:-1, :]
            if okp.any():
                texel_m = float(step[okp].median())
            refs[k] = (paint_instance(scene, k, m, style, params).view(s, s, 3), torch.tensor(texel_m))
        return (run.textures.view(k).float(), *refs[k])

    def painted_of(k: int) -> torch.Tensor:
        s = run.textures.sizes[k]
        return run.painted[offs[k]:offs[k + 1]].view(s, s) & maps[k].valid

    rows = []
    all_parts = parts(scene, maps)
    for k, label, cls, sel in all_parts:
        painted = painted_of(k) & sel
        if painted.sum() < 16:
            continue
        tex, ref, texel_m = texture_and_reference(k)
        mean = tex[painted].mean(0)
        d_style = {st: float((mean - torch.tensor(pal[st][cls])).norm()) for st in STYLES}
        d_class = {c: float((mean - torch.tensor(pal[style][c])).norm()) for c in CLASSES}
        g_paint = _mean_gradient(tex, painted, maps[k].position, texel_m)
        g_ref = _mean_gradient(ref, painted, maps[k].position, texel_m)
        rows.append({"part": label, "category": scene.instances[k].category, "class": cls,
                     "mean_rgb": [round(float(v), 4) for v in mean], "style": min(d_style, key=d_style.get),
                     "material": min(d_class, key=d_class.get), "gradient": g_paint, "gradient_training": g_ref,
                     "gradient_ratio": g_paint / g_ref if g_ref > 0 else None})
    inst_rows = []
    for k in sorted({k for k, *_ in all_parts}):
        painted = painted_of(k)
        if painted.sum() < 16:
            continue
        tex, ref, texel_m = texture_and_reference(k)
        g_paint = _mean_gradient(tex, painted, maps[k].position, texel_m)
        g_ref = _mean_gradient(ref, painted, maps[k].position, texel_m)
        inst_rows.append({"instance": scene.instances[k].name, "category": scene.instances[k].category,
                          "gradient": g_paint, "gradient_training": g_ref,
                          "gradient_ratio": g_paint / g_ref if g_ref > 0 else None})
    n = max(len(rows), 1)
    ratios = [r["gradient_ratio"] for r in rows if r["gradient_ratio"] is not None]
    inst_ratios = [r["gradient_ratio"] for r in inst_rows if r["gradient_ratio"] is not None]
    return {"style": style, "parts": rows, "instances": inst_rows,
            "style_accuracy": sum(r["style"] == style for r in rows) / n,
            "material_accuracy": sum(r["material"] == r["class"] for r in rows) / n,
            "min_gradient_ratio": min(ratios) if ratios else None,
            "min_instance_gradient_ratio": min(inst_ratios) if inst_ratios else None}
