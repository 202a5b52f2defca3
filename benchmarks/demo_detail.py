"""How much texture detail can a paint keep at all? The detail ceiling of the pipeline's views and VAE.

    python benchmarks/demo_detail.py [--models demo,DIR...] [--styles Chinese,...] [--res 256] [--set K=V] [--no-write]

For the sample bedroom in each style, the procedural training textures are rendered into exactly the views a
paint uses (stage 1's global rig, then every instance alone from its stage-2 rig) and merged back by the
pipeline's own code (`mvis.merge_views`, stage 2 over stage 1 as `stages.repaint_instances` does), with no
diffusion model:
  - "views": the rendered views as they are, so what is lost is the views' pixel density and the merge;
  - one row per model: the views through that model's VAE (encode, decode), what its latents can carry.
Each row gives `style_report`'s gradient ratio per instance texture and per part (painted texture / training
texture on the same atlas). A paint by a perfect denoiser on that VAE is bounded by its row; RESULTS.md
section "demo_detail".
"""
from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path
from types import SimpleNamespace

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, write_section  # noqa: E402

from roompainter.atlas import unwrap_scene  # noqa: E402
from roompainter.cameras import global_rig  # noqa: E402
from roompainter.config import Config  # noqa: E402
from roompainter.render import make_rasterizer  # noqa: E402
from roompainter.render.texturing import render  # noqa: E402
from roompainter.sampling.mvis import merge_views as finish  # noqa: E402
from roompainter.sampling.mvrs import instance_views  # noqa: E402
from roompainter.sampling.views import prepare  # noqa: E402
from roompainter.scene import load_scene  # noqa: E402
from roompainter.texture.projector import valid_texels  # noqa: E402
from roompainter.training.data import paint_scene  # noqa: E402
from roompainter.training.materials import STYLES, room_params  # noqa: E402
from roompainter.training.style import style_report  # noqa: E402


def ceiling(scene, cfg: Config, rast, maps, sizes, valid, truth, res: int, through=None):
    """(textures, painted) after stage 1 and stage 2 fed with the true views; `through(images) -> images`
    is applied to every view first (a VAE round trip)."""
    through = through or (lambda x: x)
    rig = global_rig(scene, cfg.rigs, res)
    views = prepare(rig, rast, maps, sizes, cfg.texture, prompts=[])
    r1 = finish(views, through(render(truth, views.gb)), valid, cfg)
    final, final_painted = r1.textures.clone(), r1.painted.clone()
    offs = r1.textures.offsets
    for k in range(len(scene)):
        v = instance_views(scene, k, cfg, res, rast, maps, sizes)
        r = finish(v, through(render(truth, v.gb)), valid, cfg, base=(r1.textures, r1.painted), instances={k})
        sl = slice(offs[k], offs[k + 1])
        final.data[sl] = r.textures.data[sl]
        final_painted[sl] = r.painted[sl]
    return final, final_painted


def vae_round_trip(models):
    from roompainter.diffusion.denoiser import Denoiser

    d = Denoiser(models, 1.0, 8, False)
    return lambda images: d.decode(d.encode(images))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default="demo", help="comma-separated model names or folders (VAE rows; '' for none)")
    ap.add_argument("--styles", default=",".join(STYLES))
    ap.add_argument("--res", type=int, default=256)
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--section", default="demo_detail", help="RESULTS.md section to write")
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                    help="config override for every row (e.g. texture.detail_exponent=0 for the paper's merge)")
    a = ap.parse_args()
    from roompainter.diffusion.models import load_models

    cfg = Config()
    cfg.override(a.sets)
    # The merge the demo model paints with: its profile (the two-band, border-feathered merge), where not --set.
    from roompainter.diffusion.models import model_profile
    cfg.apply_profile(model_profile("demo", "cpu").recommends)
    scene = unwrap_scene(load_scene(None, cfg.scene), cfg.atlas)
    rast = make_rasterizer(scene, cfg.render.backend, "cpu")
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    valid = valid_texels(maps, sizes, "cpu")
    rows = [("views", None)] + [(m, vae_round_trip(load_models(m, "cpu"))) for m in a.models.split(",") if m]
    lines = ["| source | style | min ratio, instances | min ratio, parts | mean ratio, parts | parts below 0.5 |",
             "|---|---|---|---|---|---|"]
    for name, through in rows:
        for style in a.styles.split(","):
            truth = paint_scene(scene, maps, sizes, style, room_params(0))
            tex, painted = ceiling(scene, cfg, rast, maps, sizes, valid, truth, a.res, through)
            run = SimpleNamespace(scene=scene, cfg=cfg, textures=tex, painted=painted)
            rep = style_report(run, style, rast)
            ratios = [p["gradient_ratio"] for p in rep["parts"] if p["gradient_ratio"] is not None]
            low = ", ".join(f"{p['part']} {p['gradient_ratio']:.2f}" for p in rep["parts"]
                            if p["gradient_ratio"] is not None and p["gradient_ratio"] < 0.5) or "none"
            line = (f"| {name} | {style} | {rep['min_instance_gradient_ratio']:.2f} | {min(ratios):.2f} | "
                    f"{statistics.mean(ratios):.2f} | {low} |")
            print(line, flush=True)
            lines.append(line)
    rast.release()
    text = ["### The detail ceiling (benchmarks/demo_detail.py)", "",
            f"Machine: {describe()}. Command `python benchmarks/demo_detail.py --models {a.models} --res {a.res}"
            + "".join(f" --set {x}" for x in a.sets) + "`. "
            "The sample bedroom's training textures rendered into a paint's views (stage 1 and stage 2 rigs) "
            "and merged back by the pipeline, raw (views) and through each model's VAE; gradient ratio = "
            "merged texture / training texture per instance texture (the room frame's as a whole) and per "
            "part.", ""] + lines
    if not a.no_write:
        write_section(a.section, "\n".join(text))


if __name__ == "__main__":
    main()
