"""Where each reference image acts in a rig's views: the room's everywhere, an instance's on its own pixels.

    refs = ReferenceSet(room=(cond, neg), instances={k: (cond, neg)}, scale=1.0)
    views.reference = refs.stage1(views.gb.instance)     # the global rig: the room's image, masked instances'
    views.reference = refs.stage2(k)                     # instance k's rig: its own image, else the room's

Stage 1 sees the whole room, so an instance's reference acts only inside that instance's pixels of each view
(IP-Adapter's masked image attention) and the room's reference acts on every other pixel: the rest of the room is
not pulled towards the instance's picture, as far as the model keeps pixels apart (reference.instance_stage1 =
"none" keeps the instances' images out of stage 1 altogether). Stage 2 renders each instance alone, so its rig
reads one image everywhere: its own, or else the room's. Views no image concerns read a blank one at weight 0
(the attached adapter then adds nothing: diffusers' processors skip a weight of 0).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import torch
import torch.nn.functional as F

from ..diffusion.denoiser import ImageCondition


@dataclass
class ReferenceSet:
    """A run's reference images as embeddings (adapters.ImageAdapter.embed, one image each).

    room: (cond, neg) of the room's image, or None; instances: instance index -> (cond, neg) of its own; scale:
    the image attention's weight (reference.scale); masked: whether the instances' images act in stage 1, on
    their own pixels (reference.instance_stage1).
    """

    room: tuple[torch.Tensor, torch.Tensor] | None = None
    instances: dict[int, tuple[torch.Tensor, torch.Tensor]] = field(default_factory=dict)
    scale: float = 1.0
    masked: bool = True               # reference.instance_stage1 = "masked": the instances' images act in stage 1

    def __bool__(self) -> bool:
        return self.room is not None or bool(self.instances)

    def _blank(self) -> tuple[torch.Tensor, torch.Tensor]:
        cond = (self.room or next(iter(self.instances.values())))[0]
        return torch.zeros_like(cond), torch.zeros_like(cond)

    def stage1(self, instance: torch.Tensor) -> ImageCondition:
        """The global rig's condition. instance: (N, H, W) int instance ids of the views (-1 background), rows
        from the top; the masks are their share per latent pixel (H/8, W/8)."""
        if not self.instances or not self.masked:
            cond, neg = self.room if self.room is not None else self._blank()
            return ImageCondition(cond, neg, None, [self.scale if self.room is not None else 0.0])
        ks = sorted(self.instances)
        masks = [F.avg_pool2d((instance == k).float()[:, None], 8)[:, 0] for k in ks]
        conds = [self.instances[k][0] for k in ks]
        negs = [self.instances[k][1] for k in ks]
        scales = [self.scale] * len(ks)
        if self.room is not None:
            rest = (1 - torch.stack(masks).sum(0)).clamp(0, 1)
            masks, conds, negs = [rest] + masks, [self.room[0]] + conds, [self.room[1]] + negs
            scales = [self.scale] + scales
        return ImageCondition(torch.cat(conds), torch.cat(negs), torch.stack(masks, 1).to(instance.device), scales)

    def stage2(self, k: int) -> ImageCondition:
        """Instance k's rig (the instance alone): its own image, else the room's, else a blank at weight 0."""
        pair = self.instances.get(k, self.room)
        if pair is None:
            cond, neg = self._blank()
            return ImageCondition(cond, neg, None, [0.0])
        return ImageCondition(pair[0], pair[1], None, [self.scale])
