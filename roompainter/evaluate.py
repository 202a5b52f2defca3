"""`roompainter eval`: metrics recomputed from saved run folders, and the comparison table.

Model-free metrics come from the run's files alone (runs.load_run: its textures, stage 1, instances, config):
coverage, unpainted share of the novel views, stage-1 consistency RMSE and the seam score. The CLIP score
(open_clip ViT-B-32 `laion2b_s34b_b79k`, as SceneTex uses, over the 10 novel views with the holistic prompt)
and the LAION aesthetic score (its linear head on CLIP ViT-L/14) are computed only when their weights are on
this machine; otherwise the table says they are unavailable and why. They are never approximated.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import torch
from PIL import Image

from .cameras import global_rig
from .export import render_previews
from .files import read_png
from .metrics import coverage, seam_score
from .render import make_rasterizer
from .render.texturing import render
from .runs import STAGE1_VIEWS, Run, load_run
from .sampling.mvis import consistency_rmse

CLIP_MODEL, CLIP_PRETRAINED = "ViT-B-32", "laion2b_s34b_b79k"
AESTHETIC_CLIP = ("ViT-L-14", "openai")
AESTHETIC_FILE = "sa_0_4_vit_l_14_linear.pth"     # LAION-AI/aesthetic-predictor, linear head on ViT-L/14


def model_free_metrics(run: Run, rast=None) -> tuple[dict, torch.Tensor]:
    """The recomputed metrics and the (10, H, W, 3) novel-view renders they were measured on."""
    scene, cfg = run.scene, run.cfg
    dev = run.painted.device
    rast = rast or make_rasterizer(scene, cfg.render.backend, dev)
    maps = rast.texel_maps()
    sizes = run.textures.sizes
    out = {"coverage_stage1": coverage(scene, maps, run.painted1),
           "coverage_final": coverage(scene, maps, run.painted)}

    gb, img, out["novel_view_unpainted"] = render_previews(scene, run.textures, run.painted, cfg, rast)
    out.update(seam_score(img, gb, sizes))

    # Stage 1: each view's final image (stage1/views) against the stage-1 texture rendered into it.
    views = sorted((run.root / STAGE1_VIEWS).glob("view*.png"))
    if views:
        imgs = torch.from_numpy(np.stack([read_png(v).astype(np.float32) / 255 for v in views]))
        res = imgs.shape[1]
        g1 = rast.gbuffers(global_rig(scene, cfg.rigs, res).cameras)
        r1 = render(run.textures1, g1, background=cfg.texture.background)
        out["consistency_rmse"] = consistency_rmse(imgs.to(dev), r1, g1.mask.to(dev))
    return out, img


# -- CLIP and aesthetic scores (only with local weights) ---------------------------------------------------
def _offline_clip(name: str, pretrained: str, device):
    """open_clip model + preprocess from local files only; (None, reason) when that is impossible."""
    try:
        # optional (the eval extra): only where its weights are local
        import open_clip
    except ImportError:
        return None, "open_clip is not installed (pip install open_clip_torch)"
    old = {k: os.environ.get(k) for k in ("HF_HUB_OFFLINE", "TRANSFORMERS_OFFLINE")}
    os.environ.update(HF_HUB_OFFLINE="1", TRANSFORMERS_OFFLINE="1")
    try:
        model, _, pre = open_clip.create_model_and_transforms(name, pretrained=pretrained, device=device)
    except Exception as e:  # noqa: BLE001 - any failure means "not available here"
        return None, f"open_clip {name} '{pretrained}' weights are not available locally ({type(e).__name__})"
    finally:
        for k, v in old.items():
            os.environ.pop(k, None) if v is None else os.environ.__setitem__(k, v)
    model.eval()
    return (model, pre, open_clip.get_tokenizer(name)), ""


def _aesthetic_head_path() -> Path | None:
    cands = [os.environ.get("ROOMPAINTER_AESTHETIC_WEIGHTS"),
             Path(os.environ.get("ROOMPAINTER_CACHE", Path.home() / ".cache" / "roompainter")) / AESTHETIC_FILE]
    return next((Path(c) for c in cands if c and Path(c).is_file()), None)


class LearnedScores:
    """CLIP score and aesthetic score, loaded once for all runs; `.clip_reason` / `.aesthetic_reason` say why
    one is unavailable."""

    def __init__(self, device="cpu"):
        self.device = device
        self.clip, self.clip_reason = _offline_clip(CLIP_MODEL, CLIP_PRETRAINED, device)
        head = _aesthetic_head_path()
        self.aesthetic = None
        if head is None:
            self.aesthetic_reason = (f"LAION aesthetic predictor weights ({AESTHETIC_FILE}) not found: set "
                                     f"ROOMPAINTER_AESTHETIC_WEIGHTS")
        else:
            big, self.aesthetic_reason = _offline_clip(*AESTHETIC_CLIP, device)
            if big is not None:
                lin = torch.nn.Linear(768, 1)
                lin.load_state_dict(torch.load(head, map_location="cpu", weights_only=True))
                self.aesthetic = (big, lin.to(device).eval())

    @staticmethod
    def _embed(bundle, images: np.ndarray, device) -> torch.Tensor:
        model, pre, _ = bundle
        x = torch.stack([pre(Image.fromarray((np.clip(i, 0, 1) * 255).astype(np.uint8))) for i in images]).to(device)
        e = model.encode_image(x).float()
        return e / e.norm(dim=-1, keepdim=True)

    @torch.no_grad()
    def score(self, images: np.ndarray, prompt: str) -> dict:
        """images: (N, H, W, 3) in [0, 1]. CLIP score = 100 x mean cosine(image, prompt), floored at 0."""
        out = {}
        if self.clip is not None:
            model, _, tok = self.clip
            e = self._embed(self.clip, images, self.device)
            t = model.encode_text(tok([prompt]).to(self.device)).float()
            t = t / t.norm(dim=-1, keepdim=True)
            out["clip_score"] = float((100 * (e @ t.T).clamp_min(0)).mean())
        if self.aesthetic is not None:
            big, lin = self.aesthetic
            out["aesthetic_score"] = float(lin(self._embed(big, images, self.device)).mean())
        return out


# -- the table ----------------------------------------------------------------------------------------------
COLUMNS = [("run", "run"), ("model", "model"), ("real_weights", "real weights"),
           ("coverage_final", "coverage"), ("novel_view_unpainted", "unpainted"),
           ("consistency_rmse", "consistency RMSE"), ("seam_score", "seam"),
           ("clip_score", "CLIP"), ("aesthetic_score", "AS"), ("time_min", "time (min)"), ("nfe", "NFE"),
           ("pbr", "PBR"), ("roughness", "roughness"), ("metallic", "metallic"), ("edited", "edited")]


def evaluate(roots: list[str | Path], device: str = "cpu", learned: LearnedScores | None = None) -> dict:
    """{"runs": [one dict per run], "unavailable": {metric: reason}}."""
    learned = learned or LearnedScores(device)
    rows = []
    for root in roots:
        run = load_run(root, device)
        m, imgs = model_free_metrics(run)
        m.update(learned.score(imgs.cpu().numpy(), run.cfg.prompt))
        saved = run.metrics
        t = saved.get("time_s", {}).get("total")
        rows.append({**_materials(saved), "run": str(root), "prompt": run.cfg.prompt, "model": saved.get("model"),
                     "real_weights": saved.get("real_weights"), "time_min": t / 60 if t is not None else None,
                     "nfe": saved.get("nfe"), **m, "edited": ", ".join(saved.get("edited", [])),
                     "edit_source": saved.get("edit_source"),
                     "saved": {k: saved.get(k) for k in ("coverage_final", "novel_view_unpainted",
                                                         "consistency_rmse")}})
    unavailable = {}
    if learned.clip is None:
        unavailable["clip_score"] = learned.clip_reason
    if learned.aesthetic is None:
        unavailable["aesthetic_score"] = learned.aesthetic_reason
    return {"runs": rows, "unavailable": unavailable}


def _materials(saved: dict) -> dict:
    """The run's PBR figures from its saved metrics: the estimator, each instance's mean roughness and metallic
    ("materials") and their means over the instances; {} for a run without PBR maps."""
    pbr = saved.get("pbr") if isinstance(saved.get("pbr"), dict) else None
    per = pbr.get("instances") if pbr and isinstance(pbr.get("instances"), dict) else {}
    if not per:
        return {}
    rows = {n: v for n, v in per.items() if isinstance(v, dict)}
    mean = {k: sum(float(v.get(k, 0.0)) for v in rows.values()) / max(len(rows), 1) for k in ("roughness", "metallic")}
    return {"pbr": str(pbr.get("estimator", "")), **mean, "materials": rows}


def markdown_table(result: dict) -> str:
    def fmt(k, v):
        if v is None:
            return "n/a" if k in result["unavailable"] else ""
        if isinstance(v, bool):
            return "yes" if v else "no"
        if isinstance(v, float):
            return f"{v:.2f}" if k in ("clip_score", "aesthetic_score", "time_min") else f"{v:.4f}"
        return str(v)

    lines = ["| " + " | ".join(h for _, h in COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in result["runs"]:
        lines.append("| " + " | ".join(fmt(k, r.get(k)) for k, _ in COLUMNS) + " |")
    for r in result["runs"]:
        if r.get("materials"):
            lines += [f"\n{r['run']}: mean roughness and metallic per instance ({r['pbr']} estimator)\n",
                      "| instance | roughness | metallic |", "|---|---|---|"]
            lines += [f"| {n} | {v.get('roughness', 0.0):.3f} | {v.get('metallic', 0.0):.3f} |"
                      for n, v in r["materials"].items()]
    for k, why in result["unavailable"].items():
        lines.append(f"\n{dict(COLUMNS)[k]}: unavailable here: {why}.")
    lines.append("\nseam: mean colour jump across chart borders / inside charts in the novel views (1 = seamless); "
                 "unpainted: share of novel-view pixels showing unpainted texels.")
    return "\n".join(lines)
