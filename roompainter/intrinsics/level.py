"""The demo estimator's level model: how bright a shaded view's albedo is, learnt from the materials' colours.

    lev = LevelModel(net, sigma=1 / 32)            # net: a fitted LevelNet; sigma: the smoothing, a view width
    albedo = lev.correct(albedo, mask)              # (N, H, W, 3) sRGB estimate, (N, H, W) bool -> (N, H, W, 3)

Why: a view alone cannot tell a dark material under bright light from a light one under dim light, and the
network (net.py) settles it by keeping most of the view's own level: scaled by 0.6 to 1.5, a held-out view's
estimate moves by 0.69 of that in log terms (RESULTS "pbr_training"). Lights are white, so the colour's hue and
saturation survive the shading, and the demo world's materials come from one palette per style. The level model
learns, from the training views, the albedo's log brightness that a pixel's chromaticity stands for, given the
mix of chromaticities in its view (which tells the style: a grey is concrete in one style and a white ceiling
in another). Where the estimate is darker or brighter than that, the difference, smoothed over the view's
foreground (the pattern's own brightness averages out; the lighting's error is smooth), is a gain on the
estimate in linear light. So detail stays the network's; only its level follows the colours.

Only shaded views are corrected: an unlit view's estimate is its own level already (the demo model paints
albedo, config pbr.shaded_input false), and the level model never sees it.
"""
from __future__ import annotations

import math

import torch
import torch.nn as nn
import torch.nn.functional as F

BINS = 8                  # chromaticity histogram bins per axis (BINS x BINS per view)
RANGE = 1.5               # the histogram's log-chromaticity range, +-RANGE
EPS = 1e-3                # added to linear values before logs: black stays finite
HIDDEN = 64
# Candidate smoothing of the gain field, as fractions of the view's width; training picks one on views it did
# not fit on (training/pbr.py fit_level).
SIGMAS = (1 / 128, 1 / 64, 1 / 32, 1 / 16, 1 / 8)


def srgb_to_linear(x: torch.Tensor) -> torch.Tensor:
    return torch.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055).clamp_min(0) ** 2.4)


def linear_to_srgb(x: torch.Tensor) -> torch.Tensor:
    x = x.clamp(0, 1)
    return torch.where(x <= 0.0031308, x * 12.92, 1.055 * x.clamp_min(1e-9) ** (1 / 2.4) - 0.055)


def features(albedo: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """albedo: (N, H, W, 3) sRGB in [0, 1]; mask: (N, H, W) bool foreground ->
    chroma (N, H, W, 2): red and blue log-chromaticity (log of each channel over the channels' geometric mean, in
    linear light); hist (N, BINS * BINS): each view's foreground histogram of it, summing to 1 (0 for an empty
    view); logb (N, H, W): the log of the mean linear channel, the brightness the gain acts on."""
    lin = srgb_to_linear(albedo.float().clamp(0, 1)) + EPS
    log = torch.log(lin)
    chroma = (log - log.mean(-1, keepdim=True))[..., [0, 2]]
    cell = ((chroma.clamp(-RANGE, RANGE * (1 - 1e-6)) + RANGE) / (2 * RANGE) * BINS).long()
    idx = cell[..., 0] * BINS + cell[..., 1]
    hist = torch.stack([torch.bincount(idx[i][mask[i]], minlength=BINS * BINS).float() for i in range(len(idx))]) \
        if len(idx) else torch.zeros(0, BINS * BINS)
    hist = hist / hist.sum(1, keepdim=True).clamp_min(1)
    return chroma, hist, torch.log(lin.mean(-1))


class LevelNet(nn.Module):
    """(..., 2) log-chromaticity and (..., BINS * BINS) its view's histogram -> (...) expected log brightness of
    the albedo (log of the mean linear channel)."""

    def __init__(self, hidden: int = HIDDEN):
        super().__init__()
        self.f = nn.Sequential(nn.Linear(2 + BINS * BINS, hidden), nn.SiLU(), nn.Linear(hidden, hidden), nn.SiLU(),
                               nn.Linear(hidden, 1))

    def forward(self, chroma: torch.Tensor, hist: torch.Tensor) -> torch.Tensor:
        return self.f(torch.cat([chroma, hist.expand(*chroma.shape[:-1], hist.shape[-1])], -1))[..., 0]


def _blur(x: torch.Tensor, sigma: float) -> torch.Tensor:
    """(N, H, W) -> the same blurred by a Gaussian of `sigma` px (zero outside the image)."""
    r = max(1, math.ceil(3 * sigma))
    t = torch.arange(-r, r + 1, dtype=x.dtype, device=x.device)
    w = torch.exp(-t * t / (2 * sigma * sigma))
    w = w / w.sum()
    y = F.conv2d(x[:, None], w.view(1, 1, 1, -1), padding=(0, r))
    return F.conv2d(y, w.view(1, 1, -1, 1), padding=(r, 0))[:, 0]


class LevelModel:
    """A fitted LevelNet and its smoothing (`sigma`, a fraction of the view's width)."""

    def __init__(self, net: LevelNet, sigma: float):
        self.net, self.sigma = net.eval(), float(sigma)

    @torch.no_grad()
    def residual(self, albedo: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """(N, H, W, 3) sRGB estimate, (N, H, W) bool -> (N, H, W): the expected log brightness less the
        estimate's, per pixel (0 on the background)."""
        chroma, hist, logb = features(albedo, mask)
        expected = self.net(chroma, hist[:, None, None, :].to(chroma))
        return (expected - logb) * mask.to(chroma)

    def correct(self, albedo: torch.Tensor, mask: torch.Tensor, sigma: float | None = None,
                residual: torch.Tensor | None = None) -> torch.Tensor:
        """(N, H, W, 3) sRGB estimate of shaded views, (N, H, W) bool foreground -> (N, H, W, 3) sRGB, its level
        set by the colours (background unchanged): times the gain exp(g), g the residual averaged over the
        foreground around each pixel (a Gaussian of sigma x the view's width). `residual`: `residual(albedo,
        mask)` where the caller has it already."""
        res = self.residual(albedo, mask) if residual is None else residual
        m = mask.to(res)
        px = (self.sigma if sigma is None else sigma) * albedo.shape[2]
        g = _blur(res, px) / _blur(m, px).clamp_min(1e-3) * m
        out = linear_to_srgb(srgb_to_linear(albedo.float().clamp(0, 1)) * torch.exp(g)[..., None])
        return torch.where(mask[..., None], out, albedo)


def fit(estimates: torch.Tensor, truths: torch.Tensor, masks: torch.Tensor, seed: int, steps: int = 3000,
        batch: int = 8192, hidden: int = HIDDEN) -> LevelNet:
    """A LevelNet fitted by L1 to the true albedo's log brightness at the estimates' foreground pixels.

    estimates, truths: (N, H, W, 3) sRGB in [0, 1] (the network's estimates of shaded views, and their albedo);
    masks: (N, H, W) bool. Adam at 3e-3, `steps` batches of `batch` pixels drawn with a generator seeded by `seed`.
    """
    chroma, hist, _ = features(estimates, masks)
    target = torch.log(srgb_to_linear(truths.float()).mean(-1) + EPS)
    view = torch.arange(len(masks))[:, None, None].expand_as(masks)[masks]
    x, t = chroma[masks], target[masks]
    torch.manual_seed(seed)
    net = LevelNet(hidden)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    gen = torch.Generator().manual_seed(seed + 1)
    for _ in range(steps):
        j = torch.randint(len(x), (batch,), generator=gen)
        loss = (net(x[j], hist[view[j]]) - t[j]).abs().mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    return net.eval()


def choose_sigma(net: LevelNet, estimates: torch.Tensor, truths: torch.Tensor, masks: torch.Tensor
                 ) -> tuple[float, dict[str, float]]:
    """The SIGMAS entry with the least albedo error (mean absolute, sRGB, over the foreground) on these views
    (N, H, W, 3 / N, H, W), and each candidate's error, keyed by its fraction as text."""
    lev, errs = LevelModel(net, SIGMAS[0]), {}
    chunks = [slice(i, i + 16) for i in range(0, len(masks), 16)]
    res = [lev.residual(estimates[c], masks[c]) for c in chunks]          # the same for every sigma
    for s in SIGMAS:
        out = torch.cat([lev.correct(estimates[c], masks[c], s, r) for c, r in zip(chunks, res)])
        errs[f"{s:.6f}"] = float((out - truths.float()).abs()[masks].mean())
    best = min(SIGMAS, key=lambda s: errs[f"{s:.6f}"])
    return best, errs
