"""Related-view attention (the paper's Sec. 3.4): each view's self-attention reads its related views' keys and
values too, so views share appearance while they are sampled.

`RelatedViewAttnProcessor` is a diffusers attention processor for the self-attention (attn1) layers of the
denoising UNet, where the paper puts it (and of the ControlNet with `sampler.attention_in_controlnet`); every
other layer keeps the stock processor. One instance serves all layers and
holds the current view layout, set by the denoiser before each forward pass:

- the batch is G groups (classifier-free-guidance halves, or one) of N views each, view-major within a group;
  groups never attend to one another;
- `related[n]` lists the views whose keys/values view n reads (itself included).

When every view is related to every other (the instance rigs), the N views' queries are simply folded
into one sequence per group, so no key or value is copied per view.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F


class RelatedViewAttnProcessor:
    """Self-attention over related views. With layout unset (or one view) it is the stock SDPA processor."""

    def __init__(self):
        self.related: list[list[int]] | None = None
        self.enabled = True
        self._index: torch.Tensor | None = None
        self._mask: torch.Tensor | None = None     # (N, R) valid entries of _index; None when all are
        self._all = False

    def set_layout(self, related: list[list[int]] | None) -> None:
        """related[n]: views that view n attends to (including itself); None = each view on its own."""
        self.related = related
        self._index = None
        if related is not None:
            n = len(related)
            self._all = all(sorted(set(r)) == list(range(n)) for r in related)
            width = max(len(r) for r in related)
            # Lists of different lengths are padded (with the view itself) and the padding masked out.
            self._index = torch.tensor([r + [r[0]] * (width - len(r)) for r in related], dtype=torch.long)
            valid = torch.tensor([[True] * len(r) + [False] * (width - len(r)) for r in related])
            self._mask = None if bool(valid.all()) else valid

    def __call__(self, attn, hidden_states: torch.Tensor, encoder_hidden_states: torch.Tensor | None = None,
                 attention_mask: torch.Tensor | None = None, temb: torch.Tensor | None = None, *args, **kwargs):
        if encoder_hidden_states is not None or attention_mask is not None or attn.spatial_norm is not None \
                or attn.group_norm is not None:
            raise ValueError("RelatedViewAttnProcessor is for plain self-attention (attn1) layers only")
        residual = hidden_states
        input_ndim = hidden_states.ndim
        if input_ndim == 4:
            b, c, h, w = hidden_states.shape
            hidden_states = hidden_states.view(b, c, h * w).transpose(1, 2)
        batch, length, _ = hidden_states.shape
        q = attn.to_q(hidden_states)
        k = attn.to_k(hidden_states)
        v = attn.to_v(hidden_states)
        heads = attn.heads
        d = k.shape[-1] // heads

        def split(x):  # (B, L, H*d) -> (B, H, L, d)
            return x.view(batch, -1, heads, d).transpose(1, 2)

        n = len(self.related) if (self.enabled and self.related is not None) else 1
        if n == 1 or batch % n:
            out = F.scaled_dot_product_attention(split(q), split(k), split(v))
        elif self._all:
            g = batch // n
            # All views related: fold the group's views into one sequence; keys and values are shared.
            qg, kg, vg = (x.view(g, n * length, heads, d).transpose(1, 2) for x in (q, k, v))
            out = F.scaled_dot_product_attention(qg, kg, vg)              # (G, H, N*L, d)
            out = out.transpose(1, 2).reshape(g, n, length, heads, d).reshape(batch, length, heads, d)
            out = out.transpose(1, 2)
        else:
            g = batch // n
            if self._index.device != q.device:     # once per layout: every layer reuses the moved copy
                self._index = self._index.to(q.device)
                self._mask = None if self._mask is None else self._mask.to(q.device)
            idx = self._index
            r = idx.shape[1]
            kv = [x.view(g, n, length, heads, d)[:, idx] for x in (k, v)]     # (G, N, R, L, H, d)
            kr, vr = (x.permute(0, 1, 4, 2, 3, 5).reshape(g * n, heads, r * length, d) for x in kv)
            mask = None
            if self._mask is not None:
                m = self._mask[:, :, None].expand(n, r, length).reshape(n, 1, 1, r * length)
                mask = m.repeat(g, 1, 1, 1)
            out = F.scaled_dot_product_attention(split(q), kr, vr, attn_mask=mask)
        out = out.transpose(1, 2).reshape(batch, -1, heads * d).to(q.dtype)
        out = attn.to_out[0](out)
        out = attn.to_out[1](out)
        if input_ndim == 4:
            out = out.transpose(-1, -2).reshape(b, c, h, w)
        if attn.residual_connection:
            out = out + residual
        return out / attn.rescale_output_factor


def install(model, processor: RelatedViewAttnProcessor | None) -> int:
    """Give every attn1 layer of a UNet/ControlNet `processor` (None: the stock processor), and every other layer
    the stock processor, so a model shared between denoisers never keeps an old one; an IP-Adapter processor
    (diffusion/adapters.py: attached for a reference image) keeps its attn2 layer. Returns how many layers got
    `processor`."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers.models.attention_processor import AttnProcessor2_0

    procs = {}
    count = 0
    current = model.attn_processors
    for name in current:
        if processor is not None and name.endswith("attn1.processor"):
            procs[name] = processor
            count += 1
        elif hasattr(current[name], "to_k_ip"):
            procs[name] = current[name]
        else:
            procs[name] = AttnProcessor2_0()
    model.set_attn_processor(procs)
    return count
