"""A constructed (not random) tiny VAE: SDXL's AutoencoderKL architecture at tiny width, with weights set so that
encode averages 8 x 8 pixel blocks into colour latents and decode upsamples them back smoothly.

Why: MVIS and MVRS are round trips through the VAE (decode, merge, render, encode). A VAE with random weights
cannot give an image back, so a tiny model built on one could never show whether the texture integration
works. The UNet, ControlNet and text encoders of `tiny` stay random; only the VAE is this fixed map.

How, with the architecture untouched: every residual branch and the mid-block attention output are zeroed
(the blocks become identities, or channel selections where widths change); downsampling convolutions
average 2 x 2 blocks; upsampling convolutions blur the nearest-neighbour upsampling with a [1 2 1] kernel
(replicate padding, so image borders do not darken). The one GroupNorm left on each main path (before
conv_out) would remove the image's mean colour, so each colour travels as a pair (c, -c) in one norm group
(group mean exactly 0), the norm's eps is made so large that it only scales, and a shift of +SHIFT keeps
the following SiLU in its linear range; conv_out undoes the shift and the pairing.
"""
from __future__ import annotations

import torch

SHIFT = 50.0
EPS = 1e8                   # GroupNorm: sqrt(var + EPS) ~ 1e4, so the norm is a plain scale by GAMMA / 1e4
GAMMA = EPS ** 0.5
LATENT_SCALE = 2.0          # colour latents in [-1, 1] scaled to about unit spread for the UNet
PAIRS = 3                   # r, g, b


def _zero(m):
    for p in m.parameters():
        p.data.zero_()


def _select(conv, n_in: int, n_out: int, sign: float = 1.0):
    """1x1 (or centre-tap k x k) channel selection: output channel i = input channel i, for the first 2 * PAIRS."""
    _zero(conv)
    kh, kw = conv.weight.shape[-2:]
    for i in range(min(2 * PAIRS, n_in, n_out)):
        conv.weight.data[i, i, kh // 2, kw // 2] = sign


def _identity_resnet(block):
    _zero(block.conv2)              # the residual branch adds nothing
    if block.conv_shortcut is not None:
        _select(block.conv_shortcut, block.conv_shortcut.in_channels, block.conv_shortcut.out_channels)


def _identity_attention(attn):
    _zero(attn.to_out[0])


def _make_pairs(conv):
    """Centre-tap conv: channels 0..2 in -> (c, -c) pairs out."""
    _zero(conv)
    for c in range(PAIRS):
        conv.weight.data[2 * c, c, 1, 1] = 1.0
        conv.weight.data[2 * c + 1, c, 1, 1] = -1.0


def _unpair(conv):
    """Centre-tap conv: (c + SHIFT, -c + SHIFT) pairs in -> c out (the shift cancels)."""
    _zero(conv)
    for c in range(PAIRS):
        conv.weight.data[c, 2 * c, 1, 1] = 0.5
        conv.weight.data[c, 2 * c + 1, 1, 1] = -0.5


def _pair_norm(norm):
    norm.eps = EPS
    norm.weight.data.fill_(GAMMA)
    norm.bias.data.fill_(SHIFT)


def _identity_1x1(conv, channels: int) -> None:
    """A 1x1 convolution that passes its first `channels` inputs through."""
    conv.weight.data.zero_()
    conv.bias.data.zero_()
    for i in range(channels):
        conv.weight.data[i, i, 0, 0] = 1.0


def _per_channel(conv, kernel: torch.Tensor) -> None:
    """Each output channel = its own input channel filtered by `kernel` (k x k); no mixing, no bias."""
    _zero(conv)
    for i in range(conv.in_channels):
        conv.weight.data[i, i] = kernel


def _identity_mid(mid_block) -> None:
    for r in mid_block.resnets:
        _identity_resnet(r)
    for a in mid_block.attentions:
        _identity_attention(a)


def build_tiny_vae(config: dict):
    """AutoencoderKL(**config) with the constructed weights (config's norm groups must hold a (c, -c) pair)."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import AutoencoderKL

    vae = AutoencoderKL(**{**config, "scaling_factor": LATENT_SCALE})
    enc, dec = vae.encoder, vae.decoder
    with torch.no_grad():
        # The stride-2 downsamplers (3 x 3 kernels) take the mean of a 2 x 2 block; the upsamplers blur.
        mean2 = torch.zeros(3, 3)
        mean2[:2, :2] = 0.25
        blur = torch.tensor([1.0, 2.0, 1.0])
        blur = torch.outer(blur, blur) / 16
        # Encoder: conv_in makes the pairs (r, -r, g, -g, b, -b).
        _make_pairs(enc.conv_in)
        for blk in enc.down_blocks:
            for r in blk.resnets:
                _identity_resnet(r)
            for d in blk.downsamplers or []:
                _per_channel(d.conv, mean2)
        _identity_mid(enc.mid_block)
        _pair_norm(enc.conv_norm_out)
        _unpair(enc.conv_out)
        lat = vae.config.latent_channels
        enc.conv_out.bias.data[lat:] = -30.0                            # log-variance: a sharp posterior
        _identity_1x1(vae.quant_conv, 2 * lat)
        _identity_1x1(vae.post_quant_conv, lat)
        # Decoder: conv_in makes the pairs from the colour latents.
        _make_pairs(dec.conv_in)
        _identity_mid(dec.mid_block)
        for blk in dec.up_blocks:
            for r in blk.resnets:
                _identity_resnet(r)
            for u in blk.upsamplers or []:
                _per_channel(u.conv, blur)
                u.conv.padding_mode = "replicate"
        _pair_norm(dec.conv_norm_out)
        _unpair(dec.conv_out)
    return vae
