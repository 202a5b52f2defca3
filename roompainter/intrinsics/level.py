"""The demo estimator's level model: how bright a shaded view's albedo is, learnt from the materials' colours.

    lev = LevelModel(net, sigma=1 / 32)            # net: a fitted LevelNet; sigma: the smoothing, a view width
    lev = LevelModel(net, 1 / 64, spread, tau=0.4)  # with a fitted spread net and its shrinkage (below)
    albedo = lev.correct(albedo, mask)              # (N, H, W, 3) sRGB estimate, (N, H, W) bool -> (N, H, W, 3)

Why: a view alone cannot tell a dark material under bright light from a light one under dim light, and the network
(net.py) settles it by keeping most of the view's own level: scaled by 0.6 to 1.5, a held-out view's estimate moves
by 0.69 of that in log terms (benchmarks/notes/pbr_training.md). Lights are white, so the colour's hue and
saturation survive the shading, and the demo world's materials come from one palette per style. The level model
learns, from the training views, the albedo's log brightness that a pixel's chromaticity stands for, given the mix
of chromaticities in its view (which tells the style: a grey is concrete in one style and a white ceiling in
another). Where the estimate is darker or brighter than that, the difference, smoothed over the view's foreground
(the pattern's own brightness averages out; the lighting's error is smooth), is a gain on the estimate in linear
light. So detail stays the network's; only its level follows the colours.

Some chromaticities say little about the level: a near-white is the paper of a shoji wall in one room and a
lighter ceiling in the next, and what the colours stand for there is a spread of levels, not one. Where the level
model has a `spread` net beside it (fitted to how far the truth falls from its expectation, a Laplace scale b per
pixel), each pixel's residual counts with the weight 1 / b^2 in the smoothing, and the smoothed gain is shrunk
towards none (the network's own level) by tau^2 / (tau^2 + b_eff^2), b_eff^2 the weighted mean of b^2 around the
pixel and tau how far the network's own level is trusted to be off (chosen on views it was not fitted on).
Without a spread net (estimators fitted before it), every pixel counts alike and nothing is shrunk.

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
# Candidate tau (the gain's shrinkage, in log brightness) where a spread net is fitted; None: no shrinkage.
TAUS = (0.2, 0.3, 0.4, 0.5, 0.7, 1.0, None)
SPREAD_PREFIX = "spread."  # the spread net's tensors in the level model's file, beside the LevelNet's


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
    """A fitted LevelNet and its smoothing (`sigma`, a fraction of the view's width); optionally its `spread` net
    (a LevelNet giving log b, the Laplace scale of the truth about the expectation) and the shrinkage `tau`."""

    def __init__(self, net: LevelNet, sigma: float, spread: LevelNet | None = None, tau: float | None = None):
        self.net, self.sigma = net.eval(), float(sigma)
        self.spread, self.tau = (spread.eval() if spread is not None else None), tau

    @torch.no_grad()
    def terms(self, albedo: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        """(N, H, W, 3) sRGB estimate, (N, H, W) bool -> the residual (N, H, W): the expected log brightness less
        the estimate's, per pixel (0 on the background); and each pixel's weight 1 / b^2 (N, H, W; 0 on the
        background), None without a spread net."""
        chroma, hist, logb = features(albedo, mask)
        h = hist[:, None, None, :].to(chroma)
        m = mask.to(chroma)
        res = (self.net(chroma, h) - logb) * m
        if self.spread is None:
            return res, None
        return res, torch.exp(-2 * self.spread(chroma, h)) * m

    def correct(self, albedo: torch.Tensor, mask: torch.Tensor,
                terms: tuple[torch.Tensor, torch.Tensor | None] | None = None) -> torch.Tensor:
        """(N, H, W, 3) sRGB estimate of shaded views, (N, H, W) bool foreground -> (N, H, W, 3) sRGB, its level
        set by the colours (background unchanged): times the gain exp(g), g the residual averaged over the
        foreground around each pixel (a Gaussian of sigma x the view's width; weighted and shrunk where there is
        a spread net, as the module says). `terms`: `terms(albedo, mask)` where the caller has it already."""
        return self.apply(albedo, mask, self.smooth(self.terms(albedo, mask) if terms is None else terms, mask,
                                                    albedo.shape[2]))

    def smooth(self, terms: tuple[torch.Tensor, torch.Tensor | None], mask: torch.Tensor, width: int
               ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """`terms` of (N, H, W) views `width` px wide -> the residual smoothed at sigma (N, H, W; weighted where
        there is a spread net) and b_eff^2 (N, H, W), None without a spread net. Neither depends on tau, so
        `choose` smooths once per sigma and tries every tau on it."""
        res, w = terms
        m = mask.to(res)
        px = self.sigma * width
        if w is None:
            return _blur(res, px) / _blur(m, px).clamp_min(1e-3), None
        bw = _blur(w, px).clamp_min(1e-6)
        return _blur(w * res, px) / bw, _blur(m, px).clamp_min(1e-6) / bw

    def apply(self, albedo: torch.Tensor, mask: torch.Tensor, smoothed: tuple[torch.Tensor, torch.Tensor | None]
              ) -> torch.Tensor:
        """`correct`'s gain from `smooth`'s output, shrunk by this model's tau, applied to the estimate."""
        g, b2 = smoothed
        if b2 is not None and self.tau is not None:
            g = g * self.tau ** 2 / (self.tau ** 2 + b2)
        g = g * mask.to(g)
        out = linear_to_srgb(srgb_to_linear(albedo.float().clamp(0, 1)) * torch.exp(g)[..., None])
        return torch.where(mask[..., None], out, albedo)


def _pixels(estimates: torch.Tensor, masks: torch.Tensor, truths: torch.Tensor):
    """The foreground pixels' chromaticity (P, 2), the views' histograms (N, BINS * BINS), each pixel's view (P,)
    and its true log brightness (P,). A pixel's histogram is looked up per batch: (P, BINS * BINS) would take
    gigabytes for the training views."""
    chroma, hist, _ = features(estimates, masks)
    target = torch.log(srgb_to_linear(truths.float()).mean(-1) + EPS)
    view = torch.arange(len(masks))[:, None, None].expand_as(masks)[masks]
    return chroma[masks], hist, view, target[masks]


def _train(x: torch.Tensor, hist: torch.Tensor, view: torch.Tensor, loss_of, seed: int, steps: int, batch: int,
           hidden: int) -> LevelNet:
    """A LevelNet trained on pixels (x, hist[view], as `_pixels` gives them) to minimise loss_of(output, pixel
    index): Adam at 3e-3, `steps` batches of `batch` pixels drawn with a generator seeded by `seed`."""
    torch.manual_seed(seed)
    net = LevelNet(hidden)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    gen = torch.Generator().manual_seed(seed + 1)
    for _ in range(steps):
        j = torch.randint(len(x), (batch,), generator=gen)
        loss = loss_of(net(x[j], hist[view[j]]), j)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    return net.eval()


def fit(estimates: torch.Tensor, truths: torch.Tensor, masks: torch.Tensor, seed: int, steps: int = 3000,
        batch: int = 8192, hidden: int = HIDDEN) -> LevelNet:
    """A LevelNet fitted by L1 to the true albedo's log brightness at the estimates' foreground pixels.

    estimates, truths: (N, H, W, 3) sRGB in [0, 1] (the network's estimates of shaded views, and their albedo);
    masks: (N, H, W) bool. Adam at 3e-3, `steps` batches of `batch` pixels drawn with a generator seeded by `seed`.
    """
    x, hist, view, t = _pixels(estimates, masks, truths)
    return _train(x, hist, view, lambda out, j: (out - t[j]).abs().mean(), seed, steps, batch, hidden)


def fit_spread(net: LevelNet, estimates: torch.Tensor, truths: torch.Tensor, masks: torch.Tensor, seed: int,
               steps: int = 3000, batch: int = 8192, hidden: int = HIDDEN) -> LevelNet:
    """The spread net of a fitted `net`: log b per pixel, fitted by the Laplace likelihood (|t - mu| / b + log b)
    of the true log brightness t about net's expectation mu, on the same pixels as `fit` (arguments as there)."""
    x, hist, view, t = _pixels(estimates, masks, truths)
    with torch.no_grad():
        dev = torch.cat([(net(x[i:i + 65536], hist[view[i:i + 65536]]) - t[i:i + 65536]).abs()
                         for i in range(0, len(x), 65536)])
    return _train(x, hist, view, lambda out, j: (dev[j] * torch.exp(-out) + out).mean(), seed, steps, batch,
                  hidden)


def choose(net: LevelNet, estimates: torch.Tensor, truths: torch.Tensor, masks: torch.Tensor,
           spread: LevelNet | None = None) -> tuple[float, float | None, dict[str, float]]:
    """The (sigma, tau) of SIGMAS x TAUS (tau None alone without a spread net) with the least albedo error (mean
    absolute, sRGB, over the foreground) on these views (N, H, W, 3 / N, H, W), and each candidate's error, keyed
    "sigma" as text (no spread net) or "sigma/tau"."""
    taus = TAUS if spread is not None else (None,)
    chunks = [slice(i, i + 16) for i in range(0, len(masks), 16)]
    probe = LevelModel(net, SIGMAS[0], spread)
    terms = [probe.terms(estimates[c], masks[c]) for c in chunks]           # the same for every candidate
    errs, best = {}, None
    for s in SIGMAS:
        smoothed = [LevelModel(net, s, spread).smooth(t, masks[c], estimates.shape[2]) for c, t in zip(chunks, terms)]
        for tau in taus:
            lev = LevelModel(net, s, spread, tau)
            out = torch.cat([lev.apply(estimates[c], masks[c], g) for c, g in zip(chunks, smoothed)])
            key = f"{s:.6f}" if spread is None else f"{s:.6f}/{'none' if tau is None else f'{tau:.2f}'}"
            errs[key] = float((out - truths.float()).abs()[masks].mean())
            if best is None or errs[key] < errs[best[2]]:
                best = (s, tau, key)
    return best[0], best[1], errs
