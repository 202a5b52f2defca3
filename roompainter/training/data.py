"""The demo model's training views, made procedurally: random rooms (rooms.py) painted in texture space with
each style's materials (materials.py), rendered through the project's own rasterizer into the views of both
stages, each with its depth control image and the prompt the pipeline would give it.

    views = room_views(seed=0, res=256)                   # TrainingViews of one random bedroom, uint8 images

Per room and style: the global rig's views of the whole room with the stage-1 view prompts ("A Japanese style
bedroom with double bed and wardrobe."), the room rig's views of the room frame alone ("..., without
furniture.") and each piece alone from its furniture rig ("A Japanese-style wardrobe, front view").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from ..atlas import unwrap_scene
from ..cameras import furniture_rig, global_rig, room_rig
from ..config import AtlasConfig, RigsConfig, SamplerConfig
from ..diffusion.prompts import direction_word, furniture_prompt, room_frame_prompt, view_prompt
from ..render import make_rasterizer
from ..render.buffers import TexelMap
from ..render.texturing import TextureSet, render
from ..sampling.views import depth_control
from ..scene.model import Scene
from ..texture.padding import pad_textures
from .materials import FRAME_CLASSES, STYLES, category_class, frame_class, room_params, shade
from .rooms import random_kitchen, random_room

ROOM_WORDS = ("bedroom", "bedroom", "room", "living room", "study", "kitchen")
# room type -> (the room generator, the words its holistic prompts draw from)
ROOM_TYPES = {"bedroom": (random_room, ROOM_WORDS), "kitchen": (random_kitchen, ("kitchen",))}


@dataclass
class TrainingViews:
    """N training views.

    images: (N, H, W, 3) uint8 sRGB, row 0 at the top; control: (N, H, W) uint8 depth control (one channel of
    the three the ControlNet gets); prompts: N strings; style: (N,) int index into STYLES; room: (N,) int.
    """

    images: np.ndarray
    control: np.ndarray
    prompts: list[str]
    style: np.ndarray
    room: np.ndarray

    def __len__(self) -> int:
        return len(self.prompts)


def paint_instance(scene: Scene, k: int, m: TexelMap, style: str, params: dict) -> torch.Tensor:
    """(T * T, 3) procedural texels of instance k in `style` (invalid texels shaded too; pad them after)."""
    pos = m.position.reshape(-1, 3).float()
    nrm = m.normal.reshape(-1, 3).float()
    inst = scene.instances[k]
    if not inst.is_room_frame:
        return shade(style, category_class(inst.category), pos, nrm, params)
    out = torch.empty_like(pos)
    cls = frame_class(nrm)
    for i, name in enumerate(FRAME_CLASSES):
        sel = cls == i
        if sel.any():
            out[sel] = shade(style, name, pos[sel], nrm[sel], params)
    return out


def paint_scene(scene: Scene, maps: list[TexelMap], sizes: list[int], style: str, params: dict,
                reach: int | None = None) -> TextureSet:
    """Every instance's procedural texture in `style`, seam-padded so bilinear lookups at chart borders stay
    on the material (`reach`: pad_textures')."""
    parts = [paint_instance(scene, k, maps[k], style, params) for k in range(len(scene))]
    tex = TextureSet(sizes, torch.cat(parts))
    valid = torch.cat([m.valid.reshape(-1) for m in maps])
    return pad_textures(tex, valid, valid, radius=0, reach=reach)


def _to_u8(x: torch.Tensor) -> np.ndarray:
    return (x.clamp(0, 1) * 255 + 0.5).to(torch.uint8).cpu().numpy()


def training_rigs(scene: Scene, rigs: RigsConfig, res: int) -> list[tuple[str, object, int | None]]:
    """The rigs a training room is seen from, as (kind, Rig, instance shown alone or None): ("global", stage 1's
    rig, None), ("frame", the room frame's, its index), then ("piece", each furniture piece's, its index)."""
    frame = next(k for k, i in enumerate(scene.instances) if i.is_room_frame)
    return [("global", global_rig(scene, rigs, res), None), ("frame", room_rig(scene, rigs, res), frame)] + [
        ("piece", furniture_rig(scene, inst, rigs, res), k) for k, inst in enumerate(scene.instances)
        if not inst.is_room_frame]


def room_views(seed: int, res: int = 256, styles=STYLES, atlas: AtlasConfig | None = None,
               rigs: RigsConfig | None = None, room_type: str = "bedroom") -> TrainingViews:
    """All training views of random room `seed` of `room_type` (ROOM_TYPES: bedroom or kitchen) in each style."""
    make, words = ROOM_TYPES[room_type]
    rng = np.random.default_rng(10_000 + seed)
    scene = unwrap_scene(make(seed), atlas or AtlasConfig(cache=False))
    rigs = rigs or RigsConfig()
    rast = make_rasterizer(scene, "gl", "cpu")
    try:
        maps = rast.texel_maps()
        sizes = [int(i.texture_size or 0) for i in scene.instances]
        buffers = [(kind, rig, k, rast.gbuffers(rig.cameras, None if k is None else [k]))
                   for kind, rig, k in training_rigs(scene, rigs, res)]
        params = room_params(seed)
        imgs, ctrls, prompts, style_ix = [], [], [], []
        for si, style in enumerate(styles):
            tex = paint_scene(scene, maps, sizes, style, params)
            holistic = f"A {style} style {words[int(rng.integers(len(words)))]}"
            for kind, rig, k, gb in buffers:
                if kind == "global":
                    ps = [view_prompt(holistic, scene, gb.instance[j], rigs_sigma()) for j in range(len(rig))]
                elif kind == "frame":
                    ps = [room_frame_prompt(holistic)] * len(rig)
                else:
                    inst = scene.instances[k]
                    ps = [furniture_prompt(holistic, inst.category, direction_word(c, inst.center, inst.front))
                          for c in rig.cameras]
                imgs.append(_to_u8(render(tex, gb)))
                ctrls.append(_to_u8(depth_control(gb)[:, 0]))
                prompts += ps
                style_ix += [si] * len(rig)
    finally:
        rast.release()
    n = len(prompts)
    return TrainingViews(np.concatenate(imgs), np.concatenate(ctrls), prompts, np.asarray(style_ix),
                         np.full(n, seed))


def rigs_sigma() -> float:
    return SamplerConfig().sigma


def merge(parts: list[TrainingViews]) -> TrainingViews:
    return TrainingViews(np.concatenate([p.images for p in parts]), np.concatenate([p.control for p in parts]),
                         [s for p in parts for s in p.prompts], np.concatenate([p.style for p in parts]),
                         np.concatenate([p.room for p in parts]))


def reference_view(seed: int, style: str, res: int = 256, view: int = 0, room_type: str = "bedroom",
                   rigs: RigsConfig | None = None) -> np.ndarray:
    """(res, res, 3) uint8: global view `view` of random room `seed` (of `room_type`) painted in `style`'s
    procedural materials, as a training view is: the kind of picture the demo image adapter takes as a reference
    (training/adapter.py; benchmarks/reference.py renders held-out ones)."""
    make, _ = ROOM_TYPES[room_type]
    scene = unwrap_scene(make(seed), AtlasConfig(cache=False))
    rast = make_rasterizer(scene, "gl", "cpu")
    try:
        maps = rast.texel_maps()
        sizes = [int(i.texture_size or 0) for i in scene.instances]
        rig = global_rig(scene, rigs or RigsConfig(), res)
        gb = rast.gbuffers(rig.cameras[view:view + 1], None)
        tex = paint_scene(scene, maps, sizes, style, room_params(seed))
        return _to_u8(render(tex, gb))[0]
    finally:
        rast.release()
