import json
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import furnished_fixture_room
from roompainter.atlas import unwrap_scene
from roompainter.cameras import Camera
from roompainter.config import AtlasConfig, Config, TextureConfig
from roompainter.render import TextureSet, make_rasterizer
from roompainter.scene import Instance, Scene, sample_room
from roompainter.texture import (Projector, band_merge, dynamic_merge, merge_exponent, pad_textures, pattern_textures,
                                 push_pull, split_bands, surface_interior)
from roompainter.texture.roundtrip import roundtrip
from roompainter.training.train import RECOMMENDED_CONFIG


@pytest.mark.parametrize("which", ["sample", "fixture room"])
def test_roundtrip_recovers_pattern(which):
    # The tolerance is bilinear resampling, twice (texture -> view, view -> texture). Texels seen only at
    # grazing angles are reported apart (mae_facing excludes them): there one pixel spans many texels. The
    # fixture room is 10 m across and its rig sees much of the floor from 5 m at a few degrees.
    scene = sample_room() if which == "sample" else furnished_fixture_room()
    r = roundtrip(scene, Config(), res=512, texture_size=512)
    assert r["mae_facing"] <= 1 / 255, r
    if which == "sample":
        assert r["mae"] <= 1 / 255, r
    assert r["facing_fraction"] > 0.7
    assert r["hidden_painted"] == 0 and r["hidden"] > 0       # some texels are hidden, and none got paint
    assert 0.1 < r["painted_fraction"] < 1


def test_roundtrip_torch_backend_agrees():
    a = roundtrip(sample_room(), Config(), res=256, texture_size=256, backend="gl")
    b = roundtrip(sample_room(), Config(), res=256, texture_size=256, backend="torch")
    assert abs(a["painted_fraction"] - b["painted_fraction"]) < 0.01 and b["hidden_painted"] == 0


def _floor_scene(tmp_path):
    v = np.array([[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]], np.float32)
    f = np.array([[0, 2, 1], [0, 3, 2]], np.int32)
    s = Scene([Instance("floor", "room", v, f, is_room_frame=True)])
    return unwrap_scene(s, AtlasConfig(cache_dir=str(tmp_path), min_size=64, max_size=64))


def test_exponent_favours_the_view_facing_the_texel(tmp_path):
    s = _floor_scene(tmp_path)
    rast = make_rasterizer(s, "gl")
    above = Camera([0, 3, 0.01], [0, 0, 0], np.radians(60), 96, 96)       # looks straight down
    slant = Camera([0, 1.0, 3.0], [0, 0, 0], np.radians(60), 96, 96)      # grazing
    cams = [above, slant]
    gb = rast.gbuffers(cams)
    proj = Projector(gb, cams, rast.texel_maps(), [64], TextureConfig())
    images = torch.zeros(2, 96, 96, 3)
    images[0, ..., 0] = 1.0                                             # the overhead view says red
    images[1, ..., 2] = 1.0                                             # the grazing view says blue
    both = torch.bincount(proj.texels.texel, minlength=64 * 64) == 2
    assert both.sum() > 100
    red = [proj.merge(images, e)[0].data[both, 0].mean().item() for e in (1.0, 3.0, 6.0)]
    assert 0.5 < red[0] < red[1] < red[2] < 1.0
    # The merge is normalised: views that agree give their colour back at any exponent.
    same = torch.full((2, 96, 96, 3), 0.4)
    for e in (1.0, 6.0):
        tex, painted = proj.merge(same, e)
        assert torch.allclose(tex.data[painted], torch.tensor(0.4), atol=1e-5)


def test_projector_merge_keeps_fine_pattern_the_views_draw_out_of_step(tmp_path):
    # Two views of a floor agree on its colour but draw a fine checker on it in opposite phase (locked to the
    # surface through the UV buffer). The paper's merge, weights nearly equal, averages the checker away; the
    # default two-band merge keeps the better-facing view's. The mean colour is the same both ways.
    s = _floor_scene(tmp_path)
    rast = make_rasterizer(s, "gl")
    cams = [Camera([0, 3, 0.01], [0, 0, 0], np.radians(60), 96, 96),
            Camera([0.3, 2.6, 0.8], [0, 0, 0], np.radians(60), 96, 96)]
    gb = rast.gbuffers(cams)
    uv = gb.uv
    checker = ((torch.floor(uv[..., 0] * 16) + torch.floor(uv[..., 1] * 16)) % 2) * 0.3 - 0.15
    images = torch.full((2, 96, 96, 3), 0.5)
    images[0] += checker[0, ..., None]
    images[1] -= checker[1, ..., None]
    maps = rast.texel_maps()
    grads, means = {}, {}
    two_band = RECOMMENDED_CONFIG["texture.detail_exponent"]      # the demo model's profile; the paper's is 0
    for e in (0.0, two_band):
        proj = Projector(gb, cams, maps, [64], TextureConfig(detail_exponent=e))
        tex, painted = proj.merge(images, 6.0)
        both = (torch.bincount(proj.texels.texel, minlength=64 * 64) == 2).view(64, 64)
        t = tex.data.view(64, 64, 3)
        pair = both[:, 1:] & both[:, :-1]
        grads[e] = (t[:, 1:] - t[:, :-1]).abs().sum(-1)[pair].mean().item()
        means[e] = t[both].mean().item()
    assert TextureConfig().detail_exponent == 0.0                 # the default is the paper's one-band merge
    assert grads[two_band] > 1.3 * grads[0.0], grads
    assert abs(means[0.0] - means[two_band]) < 0.02


def test_merge_weights_fall_to_the_view_border_without_losing_paint(tmp_path):
    # Decoded images drift in colour at their borders; the demo profile's weights fade there over
    # border_feather_px, the paper's (border_feather_px=0, the default) do not. Either way the same texels get paint.
    s = _floor_scene(tmp_path)
    rast = make_rasterizer(s, "gl")
    cams = [Camera([0, 1.2, 0.01], [0, 0, 0], np.radians(60), 96, 96)]    # the floor fills the view
    gb = rast.gbuffers(cams)
    maps = rast.texel_maps()
    out = {}
    for f in (0.0, RECOMMENDED_CONFIG["texture.border_feather_px"]):
        proj = Projector(gb, cams, maps, [64], TextureConfig(border_feather_px=f))
        pix = proj.texels.taps[:, 0]
        x, y = pix % 96, pix // 96
        edge = torch.minimum(torch.minimum(x, 95 - x), torch.minimum(y, 95 - y))
        w = proj.texels.weight
        _, painted = proj.merge(torch.full((1, 96, 96, 3), 0.5), 6.0)
        out[f] = (w[edge <= 1].mean().item(), w[edge >= 20].mean().item(), painted)
    assert TextureConfig().border_feather_px == 0.0
    (b0, i0, p0), (b1, i1, p1) = out.values()
    assert b0 > 0.8 * i0 and b1 < 0.3 * i1                # faded at the border only with the feather
    assert abs(i1 - i0) < 1e-6                             # the interior keeps the paper's weights
    assert torch.equal(p0, p1) and p1.sum() > 1000


def test_dynamic_merge_formula():
    vals = torch.tensor([[1.0], [0.0], [0.5]])
    texel = torch.tensor([0, 0, 1])
    w = torch.tensor([0.9, 0.3, 0.0])
    data, painted = dynamic_merge(vals, texel, w, 2.0, 3)
    expect = 0.81 / (0.81 + 0.09)
    assert abs(data[0, 0].item() - expect) < 1e-5
    assert painted.tolist() == [True, False, False]          # zero weight and unseen texels stay unpainted
    assert merge_exponent(0, 50) == 1.0 and merge_exponent(49, 50) == 6.0
    assert abs(merge_exponent(24, 50) - (1 + 5 * 24 / 49)) < 1e-9


def test_split_bands_sums_back_and_keeps_edges_out():
    # Two instances of flat colour side by side and a background strip: a plain blur would put the steps between
    # them into both bands (a halo); here the high band stays empty. A pattern on one of them goes to its high
    # band away from its edges, and stays out of it within 2 sigma of them.
    surface = torch.zeros(1, 32, 32, dtype=torch.int32)
    surface[:, :, 16:] = 1
    surface[:, :2] = -1
    img = torch.where(surface[..., None] == 1, torch.tensor([0.8, 0.2, 0.1]), torch.tensor([0.1, 0.3, 0.6]))
    interior = surface_interior(surface, 1.5)
    low, high = split_bands(img, interior, 1.5).split(3, -1)
    assert torch.allclose(low + high, img, atol=1e-6)
    assert high.abs().max() < 1e-5
    stripes = img.clone()
    stripes[:, :, :16:2] += 0.2
    low, high = split_bands(stripes, interior, 1.5).split(3, -1)
    assert torch.allclose(low + high, stripes, atol=1e-6)
    assert high[:, 6:28, 4:12].abs().mean() > 0.05                      # inside instance 0: its pattern
    assert high[:, :, 13:].abs().max() < 1e-5 and high[:, :5].abs().max() < 1e-5   # near the edges: nothing


def test_band_merge_keeps_the_best_views_fine_pattern():
    # Two views agree on a texel's colour but draw a fine pattern out of phase. The paper's merge averages the
    # pattern away (equal-ish weights); the two-band merge takes it from the better-facing view and still
    # blends the low band as the paper does.
    n = 64
    texel = torch.arange(n).repeat(2)
    pattern = 0.1 * torch.tensor([1.0, -1.0]).repeat(n // 2)
    low = torch.full((2 * n, 1), 0.5)
    low[n:] = 0.6                                       # the second view sees it a little lighter
    high = torch.cat([pattern, -pattern])[:, None]
    w = torch.cat([torch.full((n,), 0.9), torch.full((n,), 0.85)])
    one, _ = dynamic_merge(low + high, texel, w, 1.0, n)
    two, painted = band_merge(torch.cat([low, high], 1), texel, w, 1.0, 64.0, n)
    def grad(t):
        return (t[1:] - t[:-1]).abs().mean().item()
    assert grad(one) < 0.02 and grad(two) > 0.15
    assert painted.all()
    assert torch.allclose(two.mean(), one.mean(), atol=0.01)     # the colour is the paper's blend
    # The fused pass is, by definition, the two bands' `dynamic_merge`s summed (random pairs, unseen texels).
    g = torch.Generator().manual_seed(0)
    texel = torch.randint(0, 40, (300,), generator=g)
    w = torch.rand(300, generator=g) * (torch.rand(300, generator=g) > 0.2)
    vals = torch.rand(300, 6, generator=g) * 0.5
    lo, p1 = dynamic_merge(vals[:, :3], texel, w, 2.5, 50)
    hi, _ = dynamic_merge(vals[:, 3:], texel, w, 32.0, 50)
    fused, p2 = band_merge(vals, texel, w, 2.5, 32.0, 50)
    assert torch.equal(p1, p2) and torch.allclose(fused, (lo + hi).clamp(0, 1) * p1[:, None], atol=1e-6)


def test_push_pull_fills_holes_and_keeps_known():
    c = torch.zeros(37, 37, 3)
    a = torch.zeros(37, 37)
    c[5:10, 5:10] = torch.tensor([1.0, 0.5, 0.25])
    a[5:10, 5:10] = 1
    out = push_pull(c, a)
    assert torch.allclose(out[5:10, 5:10], c[5:10, 5:10])
    assert torch.allclose(out[30, 30], torch.tensor([1.0, 0.5, 0.25]), atol=1e-4)   # one colour: fills with it


def test_padding_keeps_black_out_of_zoomed_renders(sample_unwrapped):
    """Sample every atlas at 4x its resolution, at points that really lie on the surface (texel centres of a
    non-conservative 4T x 4T UV raster), as a render zoomed in 4x would: no black near any chart edge."""
    from roompainter.render.texturing import bilinear_taps, gather_bilinear
    from roompainter.render.torch_ref import rasterize

    s = sample_unwrapped
    maps = make_rasterizer(s, "gl").texel_maps()
    sizes = [i.texture_size for i in s]
    tex, valid = pattern_textures(maps, sizes)
    padded = pad_textures(tex, valid, valid, radius=2)
    worst_raw = worst_pad = float('inf')
    checked = 0
    for k, inst in enumerate(s.instances):
        T = sizes[k]
        uv = torch.from_numpy(inst.uv)
        clip = torch.cat([uv * 2 - 1, torch.zeros_like(uv[:, :1]), torch.ones_like(uv[:, :1])], 1)
        fid, _ = rasterize(clip, torch.from_numpy(inst.faces.astype(np.int64)), 4 * T, 4 * T, depth_test=False)
        rows, cols = torch.nonzero(fid >= 0, as_tuple=True)
        pts = torch.stack([(cols + 0.5) / (4 * T), 1 - (rows + 0.5) / (4 * T)], 1)
        # Keep the points within 2 texels of a chart edge (a texel outside every chart).
        outside = (~valid[tex.offsets[k]:tex.offsets[k] + T * T].view(T, T)).float()
        near_edge = torch.nn.functional.max_pool2d(outside[None, None], 5, stride=1, padding=2)[0, 0] > 0
        r, c = (1 - pts[:, 1]) * T, pts[:, 0] * T
        sel = near_edge[r.long().clamp(0, T - 1), c.long().clamp(0, T - 1)]
        pts = pts[sel]
        inst_id = torch.full((len(pts),), k, dtype=torch.int64)
        idx, w = bilinear_taps(pts, inst_id, sizes, tex.offsets)
        # Brightness against the painted texels the sample reads: black pulled in shows as a drop.
        vmask = valid[idx].float()
        ref = (tex.data[idx].sum(-1) * vmask * w).sum(1) / (vmask * w).sum(1).clamp_min(1e-9)

        def ratio(data):
            return gather_bilinear(data, idx, w).sum(1) / ref.clamp_min(1e-9)
        worst_raw = min(worst_raw, float(ratio(tex.data).min()))
        worst_pad = min(worst_pad, float(ratio(padded.data).min()))
        checked += len(pts)
    assert checked > 10000
    assert worst_raw < 0.7              # without padding, chart edges pull in black...
    assert worst_pad > 0.97             # ...with it, nothing near an edge is darker than its own pattern


def test_padding_leaves_far_holes_unpainted():
    tex = TextureSet.zeros([16], 3)
    valid = torch.ones(256, dtype=torch.bool)
    painted = torch.zeros(256, dtype=torch.bool)
    painted[:16] = True                            # top row painted
    tex.data[:16] = 1.0
    out = pad_textures(tex, valid, painted, radius=2).view(0)
    assert (out[1:3] > 0.9).all() and (out[5:] == 0).all()


def test_padding_fills_from_painted_texels_alone_and_treats_channels_apart():
    """What training/pbr.py true_surfaces relies on to pad only the channels not padded already: padding a padded
    texture gives it back bit for bit, and padding channels together equals padding them one set at a time."""
    gen = torch.Generator().manual_seed(0)
    sizes = [64, 0, 32]
    n = sum(s * s for s in sizes)
    valid = torch.rand(n, generator=gen) < 0.6
    a = TextureSet(sizes, torch.rand(n, 3, generator=gen))
    b = TextureSet(sizes, torch.rand(n, 2, generator=gen))
    pa, pb = (pad_textures(t, valid, valid, radius=0) for t in (a, b))
    assert not torch.equal(pa.data, a.data)                        # the padding changed the texels off the charts
    assert torch.equal(pad_textures(pa, valid, valid, radius=0).data, pa.data)
    both = pad_textures(TextureSet(sizes, torch.cat([a.data, b.data], 1)), valid, valid, radius=0)
    assert torch.equal(both.data, torch.cat([pa.data, pb.data], 1))


def test_roundtrip_cli_contract():
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.gl", "roundtrip", "--json", "--res", "128",
                        "--texture-size", "256"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for k in ["mae", "painted_fraction", "hidden_painted", "views", "res", "texture_size"]:
        assert k in d
    assert d["hidden_painted"] == 0 and d["views"] == 6 and d["res"] == 128 and d["texture_size"] == 256


def test_dilation_over_the_rings_alone_is_the_whole_atlas_pooling_bit_for_bit():
    """padding.dilate computes each ring's texels only; the reference pools the whole atlas per ring (its former
    code). Same bits, signed zeros included, on blocky and speckled masks, with negative values (positions)."""
    import torch.nn.functional as F

    from roompainter.texture.padding import dilate

    def pooled(color, alpha, rings):
        c = color.permute(2, 0, 1).unsqueeze(0)
        a = (alpha > 0).to(c.dtype)[None, None]
        for _ in range(rings):
            sa = F.avg_pool2d(a, 3, stride=1, padding=1)
            sc = F.avg_pool2d(c * a, 3, stride=1, padding=1)
            new = (a == 0) & (sa > 0)
            c = torch.where(new, sc / sa.clamp_min(1e-12), c)
            a = torch.where(new, torch.ones_like(a), a)
        return c[0].permute(1, 2, 0), a[0, 0]

    g = torch.Generator().manual_seed(0)
    for t, ch, block in ((96, 3, 8), (61, 6, 1), (64, 2, 32), (33, 5, 64)):
        cells = (torch.rand(1, 1, t // block + 1, t // block + 1, generator=g) > 0.5).float()
        alpha = F.interpolate(cells, size=(t, t), mode="nearest")[0, 0]
        color = torch.randn(t, t, ch, generator=g)
        for rings in (0, 1, 4):
            got, want = dilate(color, alpha, rings), pooled(color, alpha, rings)
            assert torch.equal(got[1], want[1]), (t, block, rings)
            assert torch.equal(got[0].contiguous().view(torch.int32), want[0].contiguous().view(torch.int32))
