"""The seam score: near 1 for a texture that is continuous over the surface, far above 1 with seams."""
from __future__ import annotations

import numpy as np
import torch
from scipy import ndimage

from roompainter.cameras import global_rig
from roompainter.metrics import seam_score
from roompainter.render import make_rasterizer
from roompainter.render.texturing import TextureSet, render
from roompainter.texture.padding import pad_textures
from roompainter.texture.projector import valid_texels


def test_seam_score_sees_seams_between_charts(sample_unwrapped):
    scene = sample_unwrapped
    rast = make_rasterizer(scene, "gl", "cpu")
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    smooth = TextureSet.zeros(sizes, 3)
    seams = TextureSet.zeros(sizes, 3)
    rng = np.random.default_rng(0)
    for m in maps:
        # A colour that is a smooth function of world position is continuous across chart borders.
        col = 0.5 + 0.4 * torch.sin(2.0 * m.position)
        smooth.view(m.instance)[:] = col
        labels, n = ndimage.label(m.valid.numpy())
        off = torch.from_numpy(rng.uniform(-0.3, 0.3, (n + 1, 3)).astype(np.float32))[torch.from_numpy(labels).long()]
        seams.view(m.instance)[:] = (col + off).clamp(0, 1)
    # Gutters are seam-padded as in a real run, so bilinear taps at chart edges read surface colours.
    valid = valid_texels(maps, sizes, "cpu")
    smooth, seams = (pad_textures(t, valid, valid, 8) for t in (smooth, seams))
    gb = rast.gbuffers(global_rig(scene, res=256).cameras)
    a = seam_score(render(smooth, gb), gb, sizes)
    b = seam_score(render(seams, gb), gb, sizes)
    assert a["seam_pairs"] > 100
    assert a["seam_score"] < 2.5, a
    assert b["seam_score"] > 5 * a["seam_score"], (a, b)
