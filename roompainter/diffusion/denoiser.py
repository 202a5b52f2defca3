"""The denoiser: prompts -> embeddings, then ControlNet + UNet with classifier-free guidance for N views, with
related-view attention inside; and the VAE's encode/decode between images and latents.

Batching: the two guidance halves and the views go through the networks together in batches of at most
`chunk` views (x 2 halves). With related-view attention on, a batch must hold every view of a half (a view
attends to its related views' keys in the same pass), so the batch is then one half or both; the halves never
attend to each other either way.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch

from ..errors import ModelError
from ..timing import CLOCK
from .adapters import ImageAdapter, attach, detach, set_scale
from .attention import RelatedViewAttnProcessor, install
from .ddpm import alphas_cumprod, eps_from_v
from .models import Models


@dataclass
class ImageCondition:
    """Reference images for N views (an IP-Adapter attached to the UNet reads them).

    embeds, neg: (M, D) or (M, L, D): the M images' conditional and unconditional embeddings
        (adapters.ImageAdapter.embed).
    masks: (N, M, h, w) float in [0, 1]: where in each view each image acts, at the latents' size; None: the one
        image acts everywhere (M = 1).
    scales: M weights of the image attention, one per image.
    """

    embeds: torch.Tensor
    neg: torch.Tensor
    masks: torch.Tensor | None
    scales: list[float]


@dataclass
class PromptEmbeds:
    """Per-view conditional and unconditional embeddings.

    hidden: (N, 77, D); pooled: (N, P) or None (sd15); the same for the negative (unconditional) side; image:
    the views' reference images, or None.
    """

    hidden: torch.Tensor
    pooled: torch.Tensor | None
    neg_hidden: torch.Tensor
    neg_pooled: torch.Tensor | None
    image: ImageCondition | None = None


class Denoiser:
    """Counts its UNet evaluations in `nfe` (one per view and guidance half)."""

    def __init__(self, models: Models, controlnet_scale: float = 1.0, chunk: int = 8, attention: bool = True,
                 attention_in_controlnet: bool = False, alpha_bars: torch.Tensor | None = None,
                 adapter: ImageAdapter | None = None):
        """alpha_bars: (T,) the training schedule's cumulative alphas, needed to turn a v-prediction model's
        output into epsilon (default: Stable Diffusion's schedule). adapter: the IP-Adapter that reads reference
        images (attached to the UNet's attn2 layers; None: any attached before is taken out)."""
        self.m = models
        self.adapter = adapter
        if adapter is not None:
            attach(models.unet, adapter)
        else:
            detach(models.unet)
        self.alpha_bars = alphas_cumprod() if alpha_bars is None else alpha_bars
        self.controlnet_scale = controlnet_scale
        self.chunk = max(1, chunk)
        self.attn = RelatedViewAttnProcessor()
        self.attn.enabled = attention
        install(models.unet, self.attn)
        if models.controlnet is not None:
            install(models.controlnet, self.attn if attention_in_controlnet else None)
        self.nfe = 0
        self._cache: dict[str, tuple] = {}

    @property
    def device(self) -> torch.device:
        return self.m.device

    # -- text -----------------------------------------------------------------------------------------------
    @torch.no_grad()
    def _encode_one(self, text: str) -> tuple[torch.Tensor, torch.Tensor | None]:
        if text in self._cache:
            return self._cache[text]
        with CLOCK.section("text", self.device):
            res = self._encode_text(text)
        self._cache[text] = res
        return res

    def _encode_text(self, text: str) -> tuple[torch.Tensor, torch.Tensor | None]:
        hs, pooled = [], None
        for tok, enc in zip(self.m.tokenizers, self.m.text_encoders):
            ids = tok([text], padding="max_length", max_length=tok.model_max_length, truncation=True,
                      return_tensors="pt").input_ids.to(self.device)
            out = enc(ids, output_hidden_states=True)
            # SDXL: penultimate layer of both encoders, pooled projection of the second; SD 1.5: last layer.
            hs.append(out.hidden_states[-2] if self.m.family == "sdxl" else out.last_hidden_state)
            if self.m.family == "sdxl" and hasattr(out, "text_embeds"):
                pooled = out.text_embeds
        return torch.cat(hs, -1).to(self.m.dtype), None if pooled is None else pooled.to(self.m.dtype)

    def encode_prompts(self, prompts: list[str], negative: str = "") -> PromptEmbeds:
        pos = [self._encode_one(p) for p in prompts]
        hidden = torch.cat([p[0] for p in pos])
        pooled = torch.cat([p[1] for p in pos]) if pos[0][1] is not None else None
        if negative == "" and self.m.family == "sdxl":
            # SDXL is trained with zeroed embeddings for an empty negative prompt.
            nh, npool = torch.zeros_like(hidden), None if pooled is None else torch.zeros_like(pooled)
        else:
            h, pl = self._encode_one(negative)
            nh = h.expand(len(prompts), -1, -1)
            npool = None if pl is None else pl.expand(len(prompts), -1)
        return PromptEmbeds(hidden, pooled, nh, npool)

    # -- the networks ---------------------------------------------------------------------------------------
    @torch.no_grad()
    def eps(self, x_t: torch.Tensor, t: int, emb: PromptEmbeds, control: torch.Tensor | None, guidance: float,
            related: list[list[int]] | None) -> torch.Tensor:
        """Guided noise prediction for N views.

        Args:
            x_t: (N, 4, h, w) latents.
            t: timestep.
            emb: per-view embeddings (N views).
            control: (N, 3, H, W) depth conditioning in [0, 1], or None.
            guidance: classifier-free guidance scale; at most 1 (distilled models: 0) runs the conditional half
                alone, as diffusers' pipelines do (no unconditional pass, half the NFE).
            related: related-view lists for the attention (None: views independent).
        Returns:
            (N, 4, h, w) float32.
        """
        n = x_t.shape[0]
        self.attn.set_layout(related if related is not None and n > 1 else None)
        nfe0 = self.nfe
        halves = (0, 1) if guidance > 1 else (1,)
        while True:
            try:
                out_u, out_c = self._batches(x_t, t, emb, control, related is not None and self.attn.enabled and n > 1,
                                             halves)
                break
            except torch.OutOfMemoryError:
                # The batches are sized to the memory: halve them and redo the step (what was counted is
                # counted again); related views stay one batch, so one guidance half of all of them is the least.
                self.nfe = nfe0
                if self.chunk == 1:
                    raise ModelError(f"out of {self.device.type.upper()} memory with one guidance half of {n} "
                                     f"views at a time; lower --res or the rigs' views") from None
                self.chunk = max(1, self.chunk // 2)
                if self.device.type == "cuda":
                    torch.cuda.empty_cache()
        out = out_u + guidance * (out_c - out_u) if out_u is not None else out_c
        if self.m.prediction_type == "v_prediction":
            out = eps_from_v(out, x_t.float(), float(self.alpha_bars[int(t)]))
        return out

    def _batches(self, x_t, t, emb: PromptEmbeds, control, whole: bool, halves: tuple = (0, 1)
                 ) -> tuple[torch.Tensor | None, torch.Tensor]:
        """(unconditional, conditional) predictions, (N, 4, h, w) float32 each, in batches of `chunk` views;
        `halves` (1,): the conditional alone, and None for the unconditional."""
        n = x_t.shape[0]
        # Batches: both halves of a set of views at once when they fit, else one half at a time.
        if whole:
            groups = [(list(range(n)), halves)] if len(halves) * n <= 2 * self.chunk else \
                [(list(range(n)), (h,)) for h in halves]
        else:
            groups = [(list(range(a, min(a + self.chunk, n))), halves) for a in range(0, n, self.chunk)]
        out_u = torch.empty_like(x_t, dtype=torch.float32) if 0 in halves else None
        out_c = torch.empty_like(x_t, dtype=torch.float32)
        img = emb.image
        for views, halves in groups:
            idx = torch.tensor(views, device=x_t.device)
            xs, hs, ps, cs, ims, ms = [], [], [], [], [], []
            for half in halves:
                xs.append(x_t[idx])
                hs.append((emb.neg_hidden if half == 0 else emb.hidden)[idx])
                if emb.pooled is not None:
                    ps.append((emb.neg_pooled if half == 0 else emb.pooled)[idx])
                if control is not None:
                    cs.append(control[idx])
                if img is not None:
                    e_img = img.neg if half == 0 else img.embeds
                    ims.append(e_img[None].expand(len(views), *e_img.shape))
                    if img.masks is not None:
                        ms.append(img.masks[idx.to(img.masks.device)])
            image = None if img is None else (torch.cat(ims), torch.cat(ms) if ms else None, img.scales)
            e = self._forward(torch.cat(xs), t, torch.cat(hs), torch.cat(ps) if ps else None,
                              torch.cat(cs) if cs else None, image)
            k = len(views)
            for j, half in enumerate(halves):
                (out_u if half == 0 else out_c)[idx] = e[j * k:(j + 1) * k].float()
        return out_u, out_c

    def _forward(self, x, t, hidden, pooled, control, image=None):
        """One batch through ControlNet + UNet. image: (embeds (B, M, ...), masks (B, M, h, w) or None, scales)
        for the UNet's IP-Adapter; the ControlNet reads the text alone (it has no image attention)."""
        m = self.m
        b, _, h, w = x.shape
        x = x.to(m.dtype)
        tt = torch.full((b,), int(t), device=x.device, dtype=torch.long)
        added = None
        if m.family == "sdxl":
            H, W = 8 * h, 8 * w
            time_ids = torch.tensor([[H, W, 0, 0, H, W]], device=x.device, dtype=m.dtype).expand(b, -1)
            added = {"text_embeds": pooled, "time_ids": time_ids}
        down = mid = None
        if m.controlnet is not None and control is not None and self.controlnet_scale != 0:
            with CLOCK.section("controlnet", x.device):
                down, mid = m.controlnet(x, tt, encoder_hidden_states=hidden, controlnet_cond=control.to(m.dtype),
                                         conditioning_scale=self.controlnet_scale, added_cond_kwargs=added,
                                         return_dict=False)
        unet_added, kw = added, {}
        if image is not None:
            embeds, masks, scales = image
            unet_added = {**(added or {}), "image_embeds": [embeds.to(device=x.device, dtype=m.dtype)]}
            if masks is not None:
                kw["cross_attention_kwargs"] = {"ip_adapter_masks": [masks.to(device=x.device, dtype=m.dtype)]}
            # masked images: one weight each; one unmasked image: its weight
            set_scale(m.unet, list(scales) if masks is not None else float(scales[0]))
        elif self.adapter is not None:
            raise ModelError("an IP-Adapter is attached but these views have no reference image")
        with CLOCK.section("unet", x.device):
            out = m.unet(x, tt, encoder_hidden_states=hidden, added_cond_kwargs=unet_added,
                         down_block_additional_residuals=down, mid_block_additional_residual=mid,
                         return_dict=False, **kw)[0]
        self.nfe += b
        return out

    # -- the VAE --------------------------------------------------------------------------------------------
    def _vae_chunks(self, x: torch.Tensor, fn) -> torch.Tensor:
        """fn over `chunk` views at a time (the VAE at full resolution is the memory peak), timed as vae."""
        with torch.no_grad(), CLOCK.section("vae", self.device):
            return torch.cat([fn(x[a:a + self.chunk]) for a in range(0, x.shape[0], self.chunk)])

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """(N, 4, h, w) latents -> (N, 8h, 8w, 3) float32 images in [0, 1]."""
        m = self.m

        def one(zz):
            img = m.vae.decode((zz / m.vae_scale).to(m.vae_dtype), return_dict=False)[0].float()
            return ((img + 1) / 2).clamp(0, 1).permute(0, 2, 3, 1)
        return self._vae_chunks(z, one)

    def encode(self, images: torch.Tensor) -> torch.Tensor:
        """(N, H, W, 3) images in [0, 1] -> (N, 4, H/8, W/8) float32 latents (the posterior mean, no sampling)."""
        m = self.m

        def one(x):
            x = (x.permute(0, 3, 1, 2) * 2 - 1).to(m.vae_dtype)
            return m.vae.encode(x).latent_dist.mean.float() * m.vae_scale
        return self._vae_chunks(images, one)
