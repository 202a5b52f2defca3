"""Stage 2 of one instance of a finished run, repainted under other settings: its texture detail, view gradients
and consistency. A diagnostic for one piece (the demo model's industrial bed in RESULTS.md "demo_guidance").

    python benchmarks/stage2_instance.py RUN_DIR STYLE INSTANCE [--set K=V;K=V ...]

Each --set is one variant (';' separates its overrides; '' is the run's own settings). Stage 1 is the run's,
so only the instance's stage-2 rig is sampled again, with the run's seed. Columns: the instance texture's
gradient ratio (style_report: mean gradient over the training texture's), the mean |horizontal pixel step| of
the final views and of the texture rendered back into them inside the instance, and the rig's consistency RMSE.
"""
from __future__ import annotations

import argparse
import copy
import sys
from pathlib import Path
from types import SimpleNamespace

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import describe  # noqa: E402

from roompainter.diffusion.models import load_models  # noqa: E402
from roompainter.evaluate import load_run  # noqa: E402
from roompainter.pipeline import _generator, model_defaults, sampling_context  # noqa: E402
from roompainter.sampling.mvrs import instance_views, mvrs  # noqa: E402
from roompainter.training.style import style_report  # noqa: E402


def pixel_gradient(images: torch.Tensor, mask: torch.Tensor) -> float:
    """Mean |step| between horizontal neighbours that both lie in `mask`; images (N, H, W, C), mask (N, H, W)."""
    step = (images[:, :, 1:] - images[:, :, :-1]).abs().sum(-1)
    both = mask[:, :, 1:] & mask[:, :, :-1]
    return float(step[both].mean())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("style")
    ap.add_argument("instance")
    ap.add_argument("--set", dest="variants", action="append", default=None, metavar="K=V;K=V")
    a = ap.parse_args()
    run = load_run(a.run)
    names = [i.name for i in run.scene.instances]
    if a.instance not in names:
        sys.exit(f"error: {a.instance}: no such instance (instances: {', '.join(names)})")
    k = names.index(a.instance)
    models = load_models(run.cfg.model.name, "cpu")
    print(f"Machine: {describe()}. Run {a.run}, instance {a.instance}, style {a.style}.\n")
    print("| settings | gradient ratio | view gradient | rendered gradient | consistency RMSE |")
    print("|---|---|---|---|---|")
    for variant in a.variants or [""]:
        sets = [s for s in variant.split(";") if s]
        cfg = copy.deepcopy(run.cfg)
        cfg.override(sets)
        model_defaults(cfg, "cpu", models)
        sc = sampling_context(run.scene, cfg, models)
        views = instance_views(run.scene, k, cfg, sc.res, sc.rast, sc.maps, sc.sizes)
        r = mvrs(sc.denoiser, sc.schedule, views, cfg, sc.valid, (run.textures1, run.painted1),
                 _generator(torch.device("cpu"), cfg.seed, 2, k))
        rep = style_report(SimpleNamespace(scene=run.scene, cfg=cfg, textures=r.textures, painted=r.painted),
                           a.style, sc.rast)
        row = next(x for x in rep["instances"] if x["instance"] == a.instance)
        mask = views.gb.mask.bool()
        print(f"| {'; '.join(sets) or 'the run'} | {row['gradient_ratio']:.3f} | {pixel_gradient(r.images, mask):.4f} | "
              f"{pixel_gradient(r.rendered, mask):.4f} | {r.consistency_rmse:.4f} |", flush=True)
        sc.rast.release()


if __name__ == "__main__":
    main()
