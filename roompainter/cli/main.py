"""`roompainter`: paint a room (paint), edit a run (edit), describe a scene (scene-info), evaluate runs (eval),
batch (batch), look at runs in a browser (serve)."""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from ..atlas import uv_choice
from ..blender_addon import write_addon_zip
from ..batch import (BatchOptions, PaintJob, house_jobs, job_plan, read_manifest, run_batch, shorthand_jobs,
                     write_house_glb)
from ..diffusion.samplers import KINDS as SAMPLERS
from ..errors import RoomPainterError
from ..evaluate import evaluate, markdown_table
from ..intrinsics import estimators
from ..paint_options import PAINT_FLAGS, PAINT_SWITCHES
from ..plan import EditOptions, RunOptions, plan
from ..recipes import run
from ..web.server import check_bind, find_runs, serve
from .common import (Parser, add_config_args, add_scene_args, apply_flags, build_config, cli_main, load_scene_from_args,
                     nonnegative_float, nonnegative_int, positive_float, positive_int, setup_logging)


def _scene_info(args: argparse.Namespace) -> int:
    setup_logging()  # warnings go to stderr; --json output on stdout stays one object
    cfg = build_config(args)
    scene = load_scene_from_args(args, cfg)
    insts = []
    for i in scene.instances:
        uvs, size = uv_choice(i, cfg.atlas)
        insts.append({"name": i.name, "category": i.category, "kind": i.kind, "triangles": i.triangles,
                      "bbox": [[round(float(x), 4) for x in row] for row in i.bbox], "texture_size": size,
                      "uvs": uvs})
    bounds = [[round(float(x), 4) for x in row] for row in scene.bounds]
    if args.json:
        print(json.dumps({"instances": insts, "bounds": bounds, "up": scene.up, "source": scene.source,
                          "triangles": scene.triangles}))
        return 0
    print(f"{scene.source}: {len(insts)} instances, {scene.triangles} triangles, source up axis {scene.up}")
    lo, hi = scene.bounds
    print(f"bounds (m, Y up): [{lo[0]:.2f}, {lo[1]:.2f}, {lo[2]:.2f}] .. [{hi[0]:.2f}, {hi[1]:.2f}, {hi[2]:.2f}]"
          f"  size {hi[0]-lo[0]:.2f} x {hi[1]-lo[1]:.2f} x {hi[2]-lo[2]:.2f}")
    w = max(len(i["name"]) for i in insts)
    wc = max(len(i["category"]) for i in insts)
    print(f"{'name':<{w}}  {'category':<{wc}}  {'kind':<10}  {'tris':>7}  {'atlas':>5}  {'size (m)':<18}  UVs")
    for i in insts:
        (a, b) = i["bbox"]
        size = " x ".join(f"{hi - lo:.2f}" for lo, hi in zip(a, b))
        print(f"{i['name']:<{w}}  {i['category']:<{wc}}  {i['kind']:<10}  {i['triangles']:>7}  "
              f"{i['texture_size']:>5}  {size:<18}  {i['uvs']['used']}: {i['uvs']['why']}")
    return 0


def _paint(args: argparse.Namespace) -> int:
    setup_logging(args.quiet or (args.dry_run and args.json))
    cfg = build_config(args)
    apply_flags(cfg, [(key, getattr(args, dest), flag) for dest, key, flag in PAINT_FLAGS]
                + [(key, False, flag) for dest, key, flag in PAINT_SWITCHES if getattr(args, dest)])
    cfg.instance_prompts.update(args.instance_prompt or {})
    cfg.reference.instances.update(args.instance_reference or {})
    if args.room == "all":
        return _paint_house(args, cfg)
    opts = RunOptions(scene=args.scene, room=args.room, future_dir=args.future_dir, out=args.out,
                      stage1_only=args.stage1_only, force=args.force, quiet=args.quiet, device=args.device)
    p = plan(cfg, opts)
    if args.dry_run:
        print(json.dumps(p.to_dict(), indent=2) if args.json else dry_run_text(p))
        return 0
    m = run(p)
    if not args.quiet:
        t = m["time_s"]["total"]
        extra = f", unpainted in novel views {m['novel_view_unpainted']:.4f}" if "novel_view_unpainted" in m else ""
        print(f"painted {opts.out} in {t:.1f} s with {m['model']} on {m['device']}: consistency RMSE "
              f"{m['consistency_rmse']:.4f}, coverage {m['coverage_final']:.3f}{extra}")
    return 0


def _paint_house(args: argparse.Namespace, cfg) -> int:
    """`paint house.json --room all`: every room of the house as its own run (a batch), then house.glb."""
    if not args.scene or not args.scene.lower().endswith(".json"):
        raise RoomPainterError("--room all paints every room of a 3D-FRONT house: give the house's .json")
    if args.stage1_only:
        raise RoomPainterError("--room all paints whole runs (with their exports); leave out --stage1-only")
    left_out: list[str] = []
    jobs = house_jobs(args.scene, args.future_dir, left_out)
    if args.dry_run or not args.quiet:          # a dry run always says which rooms it leaves out
        for line in left_out:
            print(line, file=sys.stderr)
    out = Path(args.out)
    if args.dry_run:
        # A room that cannot be planned is told and left out; the others are planned (as a paint paints them).
        planned = []
        for j in jobs:
            try:
                planned.append((j, job_plan(cfg, j, out.resolve(), args.device)))
            except RoomPainterError as e:
                print(f"room {j.room}: left out: {e}", file=sys.stderr)
        if not planned:
            raise RoomPainterError(f"{args.scene}: no room of the house can be planned")
        print(json.dumps([{"room": j.room, "folder": j.id, **p.to_dict()} for j, p in planned], indent=2)
              if args.json else "\n\n".join(f"room {j.room} (into {out / j.id}):\n{dry_run_text(p)}"
                                              for j, p in planned))
        return 0
    rows = run_batch(jobs, out, cfg, BatchOptions(use_ray=True, device=args.device, quiet=args.quiet))
    n = write_house_glb(out / "house.glb", out.resolve(), jobs, rows)
    failed = [r for r in rows if r["status"] != "done"]
    if not args.quiet:
        print(f"painted {n} of {len(jobs)} rooms of {args.scene} into {out} (house.glb; each room's run in its "
              f"folder; summary.md)")
    for r in failed:
        print(f"failed: room {r['job']}: {r['error']}", file=sys.stderr)
    return 1 if failed else 0


def dry_run_text(p) -> str:
    """What `paint --dry-run` prints: the model and its profile, what differs from the paper, rigs, NFE and the
    estimates."""
    d = p.to_dict()
    lines = [f"model: {d['model']}" + (f" (as given: {d['model_as_given']})" if d["model_as_given"] != d["model"]
                                      else "") + f" on {d['device']}, views {d['res']} px",
             f"profile: {d['profile']['source'] or 'none (the paper)'}"]
    diff = d["differs_from_paper"]
    lines.append("differs from the paper:" + ("" if diff else " nothing (the documented fixes aside)"))
    w = max([len(k) for k in diff] or [0])
    lines += [f"  {k:<{w}}  {v['value']!r} (paper {v['paper']!r}; from {v['source']})" for k, v in diff.items()]
    lines.append("documented fixes (all models; README 'Where RoomPainter differs from the paper'):")
    lines += [f"  {name}" + (f" [{switch}]" if switch else "") for name, switch in d["fixes"].items()]
    lines.append("views: " + ", ".join(f"{k} {v}" for k, v in d["views"].items()))
    sm = d["config"]["sampler"]
    halves = "no guidance pass" if max(sm["guidance_start"], sm["guidance_end"]) <= 1 else "2 guidance halves"
    lines.append(f"sampler: {sm['kind']}, {sm['steps']} steps, guidance {sm['guidance_start']:g} -> "
                 f"{sm['guidance_end']:g} ({halves}), {sm['noise']} noise"
                 + (f"; every step after the first integrates (at most {sm['few_steps']} steps)"
                    if sm["kind"] != "ddpm" and sm["steps"] <= sm["few_steps"] else ""))
    e = d["estimate"]
    mem = "unknown" if e["peak_memory_gib"] is None else f"about {e['peak_memory_gib']} GiB"
    t = "unknown" if e["time_s"] is None else f"about {e['time_s'] / 60:.1f} min"
    lines.append(f"NFE {d['nfe']}; peak memory {mem} ({e['dtype']}; {e['memory_here_gib']} GiB here); time {t} "
                 f"({e['time_basis']})")
    lines.append(f"PBR maps: {d['pbr']['estimator']}" + (f" ({d['pbr']['why']})" if d["pbr"]["why"] else "")
                 + ("" if d["pbr"]["estimator"] == "none" or d["pbr"]["shaded_input"] else "; the views are unlit"))
    ref = d["reference"]
    if ref is not None:
        n = "unknown" if ref["parameters"] is None else f"{ref['parameters'] / 1e6:.1f} M parameters, " \
            f"about {ref['memory_gib']} GiB"
        own = any(r["instance"] for r in ref["images"])
        lines.append(f"reference images: {len(ref['images'])} at scale {ref['scale']:g}, adapter {ref['adapter']} "
                     f"({n}): " + ", ".join(f"{r['instance'] or 'the room'} <- {Path(r['image']).name}"
                                            for r in ref["images"])
                     + (f"; instances' images in stage 1: {ref['instance_stage1']}" if own else ""))
    lines.append(f"run folder: {d['out']} (nothing written: --dry-run)")
    return "\n".join(lines)


def _edit(args: argparse.Namespace) -> int:
    setup_logging(args.quiet)
    opts = EditOptions(source=args.run_dir, instances=args.instance, prompt=args.prompt, seed=args.seed,
                       strength=args.strength, out=args.out, quiet=args.quiet, device=args.device, force=args.force,
                       reference=args.reference)
    p = plan(None, opts)
    m = run(p)
    if not args.quiet:
        print(f"edited {', '.join(m['edited'])} of {args.run_dir} into {p.out} in {m['time_s']['total']:.1f} s "
              f"with {m['model']}: coverage {m['coverage_final']:.3f}, unpainted in novel views "
              f"{m['novel_view_unpainted']:.4f}")
    return 0


def port_number(text: str) -> int:
    """argparse type: a TCP port, 0..65535."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a port number") from None
    if not 0 <= v <= 65535:
        raise argparse.ArgumentTypeError(f"must be in 0..65535 (got {text})")
    return v


def unit_interval(text: str) -> float:
    """argparse type: a number in (0, 1]."""
    v = positive_float(text)
    if v > 1:
        raise argparse.ArgumentTypeError(f"must be in (0, 1] (got {text})")
    return v


def _instance_reference(text: str) -> tuple[str, str]:
    if "=" not in text or not text.split("=", 1)[0].strip() or not text.split("=", 1)[1].strip():
        raise argparse.ArgumentTypeError(f"'{text}' is not NAME=IMAGE (e.g. double_bed=swatch.png)")
    name, value = text.split("=", 1)
    return name.strip(), value.strip()


def _instance_prompt(text: str) -> tuple[str, str]:
    if "=" not in text or not text.split("=", 1)[0].strip() or not text.split("=", 1)[1].strip():
        raise argparse.ArgumentTypeError(f"'{text}' is not NAME=TEXT (e.g. double_bed=red leather double bed)")
    name, value = text.split("=", 1)
    return name.strip(), value.strip()


class _Pairs(argparse.Action):
    """Repeatable NAME=TEXT into one dict (a later NAME wins)."""

    def __call__(self, parser, namespace, values, option_string=None):
        d = dict(getattr(namespace, self.dest) or {})
        d[values[0]] = values[1]
        setattr(namespace, self.dest, d)


def _serve(args: argparse.Namespace) -> int:
    setup_logging(not args.jobs)
    try:
        # optional (the server extra: FastAPI, uvicorn, python-multipart); without it the viewer runs on the
        # standard library
        from ..web import app
        from ..web.jobs import Jobs, JobSettings
    except ImportError:
        if args.jobs or args.token:
            raise RoomPainterError(f"serve {'--jobs' if args.jobs else '--token'} needs the server extra: "
                                   f"pip install 'roompainter[server]'") from None
        app = None
    check_bind(args.host, args.token)
    if not args.jobs:
        if not args.runs:
            raise RoomPainterError("give the run folders to show (RUN_DIR ...), or --jobs to run a job server")
        if app is None:
            serve(args.runs, args.host, args.port)
            return 0
        runs = find_runs_or_fail(args.runs)
        app.serve_app(app.make_app(runs, token=args.token), args.host, args.port,
                      f"{len(runs)} run{'s' if len(runs) != 1 else ''}")
        return 0
    settings = JobSettings(Path(args.workdir), max_upload_mb=args.max_upload_mb,
                           max_unpacked_mb=4 * args.max_upload_mb, max_queue=args.max_queue,
                           address=args.address, device=args.device)
    jobs = Jobs(settings)
    jobs.start()
    runs = find_runs_or_fail(args.runs) if args.runs else []
    app.serve_app(app.make_app(runs, jobs, args.token), args.host, args.port,
                  f"the job server (work folder {settings.workdir})", on_stop=jobs.stop)
    return 0


def find_runs_or_fail(paths: list[str]) -> list[Path]:
    try:
        return find_runs([Path(p) for p in paths])
    except ValueError as e:
        raise RoomPainterError(str(e)) from None


def _blender_addon(args: argparse.Namespace) -> int:
    out = write_addon_zip(Path(args.out))
    print(f"wrote the Blender add-on to {out}: in Blender, Edit > Preferences > Get Extensions > Install from Disk "
          f"(Blender 4.2 or later), then start `roompainter serve --jobs`")
    return 0


def _eval(args: argparse.Namespace) -> int:
    setup_logging(True)
    device = args.device if args.device != "auto" else "cpu"
    result = evaluate(args.runs, device)
    if args.json:
        print(json.dumps(_finite(result), indent=2, allow_nan=False))
    else:
        print(markdown_table(result))
    return 0


def _finite(v):
    """NaN and infinity (a metric of an empty set) as JSON null: `eval --json` prints strict JSON."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    return [_finite(x) for x in v] if isinstance(v, (list, tuple)) else v


def _batch(args: argparse.Namespace) -> int:
    setup_logging(args.quiet)
    cfg = build_config(args)
    if args.scenes:
        if args.manifest:
            raise RoomPainterError("give a MANIFEST or --scenes, not both")
        if not args.prompt_template:
            raise RoomPainterError("--scenes needs --prompt-template (e.g. \"a {style} living room\")")
        jobs = shorthand_jobs(args.scenes, args.prompt_template, (args.styles or "").split(","))
    elif args.manifest:
        jobs = read_manifest(args.manifest)
    else:
        raise RoomPainterError("give a MANIFEST (.jsonl or .csv) or --scenes with --prompt-template")
    for j in jobs:
        if args.model and j.model is None and isinstance(j, PaintJob):    # an edit keeps its run's model
            j.model = args.model
    opts = BatchOptions(address=args.address, gpus_per_job=args.gpus_per_job, cpus_per_job=args.cpus_per_job,
                        local_cpus=args.local_cpus, retries=args.retries, retry_failed=args.retry_failed,
                        use_ray=not args.no_ray, device=args.device, quiet=args.quiet,
                        job_timeout=args.job_timeout)
    rows = run_batch(jobs, args.out, cfg, opts)
    failed = [r for r in rows if r["status"] != "done"]
    if not args.quiet:
        print(f"{len(rows) - len(failed)} of {len(rows)} jobs done; summary in {args.out}/summary.md")
        for r in failed:
            print(f"failed: {r['job']}: {r['error']}", file=sys.stderr)
    return 1 if failed else 0


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog="roompainter", description="Paint consistent textures onto an indoor scene.")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("scene-info", help="list the instances, categories, bounds and atlas sizes of a scene")
    add_scene_args(p)
    add_config_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_scene_info)

    p = sub.add_parser("paint", help="paint a room: stage 1 (MVIS) then stage 2 (MVRS per instance), then export")
    add_scene_args(p)
    add_config_args(p)
    p.add_argument("--prompt", default=None, help='holistic prompt (default: "A Chinese style bedroom")')
    p.add_argument("--out", default="runs/paint", help="run folder (default runs/paint); rerunning resumes")
    p.add_argument("--model", default=None,
                   help="auto (default: sdxl on CUDA when its weights load, else demo), demo, demo-fast, tiny, sdxl, "
                        "sdxl-fast, sdxl-small, sd15, sdxl-random, sd15-random, or a local diffusers folder")
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--device", default="auto", help="torch device (default: cuda if available)")
    p.add_argument("--dtype", default=None, help="auto, fp32, bf16 or fp16")
    p.add_argument("--res", type=positive_int, default=None, help="view resolution (default: the model's native size)")
    p.add_argument("--steps", type=positive_int, default=None, help="sampling steps (default 50)")
    p.add_argument("--sampler", choices=list(SAMPLERS), default=None,
                   help="ddpm (default, the paper's), ddim, dpmpp-2m; tcd, lcm, euler-trailing for distilled models")
    p.add_argument("--noise", choices=["view", "texture"], default=None,
                   help="each step's fresh noise: per view (default, the paper's) or one noise texture per instance")
    p.add_argument("--lora", default=None, metavar="NAME_PATH_OR_ID",
                   help="fuse an SDXL LoRA into the UNet: tcd, lightning-4, lightning-8, lcm, a hub id or a local "
                        "file (model.lora_scale sets its weight)")
    p.add_argument("--backend", choices=["gl", "torch"], default=None, help="rasterizer (default gl)")
    p.add_argument("--stage1-only", action="store_true", help="run stage 1 only (no exports)")
    p.add_argument("--pbr", default=None, metavar="ESTIMATOR",
                   help=f"PBR maps after stage 2: {estimators.NAMES} (default auto)")
    p.add_argument("--no-attn", action="store_true", help="ablation: no related-view attention")
    p.add_argument("--no-mvis", action="store_true", help="ablation: sample views independently, merge at the end")
    p.add_argument("--no-mvrs", action="store_true", help="ablation: stage 1 only, exported like a full run")
    p.add_argument("--instance-prompt", type=_instance_prompt, action=_Pairs, default=None, metavar="NAME=TEXT",
                   help="stage-2 text of one instance in place of its category (repeatable), e.g. "
                        "double_bed=\"red leather double bed\"")
    p.add_argument("--reference", default=None, metavar="IMAGE",
                   help="paint like this picture: every view of both stages reads it (IP-Adapter; the prompt "
                        "still applies, --prompt \"\" paints from the image alone)")
    p.add_argument("--reference-scale", type=float, default=None, metavar="S",
                   help="the reference images' weight (default 1)")
    p.add_argument("--instance-reference", type=_instance_reference, action=_Pairs, default=None,
                   metavar="NAME=IMAGE", help="one instance's own reference image (repeatable): its stage-2 rig, "
                                              "and its pixels only in stage 1")
    p.add_argument("--reference-adapter", default=None, metavar="NAME",
                   help="auto (default: the model's), ip-adapter_sdxl, ip-adapter-plus_sdxl_vit-h, "
                        "ip-adapter_sd15, demo, random")
    p.add_argument("--dry-run", action="store_true",
                   help="print the plan (model, profile, what differs from the paper, views, NFE, estimates); "
                        "loads no weights and writes nothing")
    p.add_argument("--json", action="store_true", help="with --dry-run: print the plan as one JSON object")
    p.add_argument("--force", action="store_true", help="discard a run in --out made with other settings")
    p.add_argument("--quiet", action="store_true", help="no progress bars or summary")
    p.set_defaults(func=_paint)

    p = sub.add_parser("edit", help="repaint instances of a finished run (MVRS), keeping the others exactly")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a finished run folder (it is never modified)")
    p.add_argument("--instance", action="append", required=True, metavar="NAME",
                   help="instance to repaint (repeatable; names as in `roompainter scene-info`)")
    p.add_argument("--prompt", default=None,
                   help="the instances' own text in place of their category (the style stays the room's unless "
                        "the text names one)")
    p.add_argument("--seed", type=int, default=None, help="default: the run's seed + 1")
    p.add_argument("--strength", type=unit_interval, default=1.0,
                   help="1 (default): regenerate; S < 1: start from the old texture noised to S x T")
    p.add_argument("--reference", default=None, metavar="IMAGE",
                   help="a reference image for the instances (their rigs read it)")
    p.add_argument("--out", default=None, help="new run folder (default RUN_DIR/edits/<n>/); rerunning resumes")
    p.add_argument("--device", default="auto", help="torch device (default: cuda if available)")
    p.add_argument("--force", action="store_true", help="discard a run in --out made with other settings")
    p.add_argument("--quiet", action="store_true", help="no progress bars or summary")
    p.set_defaults(func=_edit)

    p = sub.add_parser("serve", help="look at runs in a browser (a web page per run, three.js); with --jobs, a job "
                                     "server that paints uploaded scenes (the Blender add-on's)")
    p.add_argument("runs", nargs="*", metavar="RUN_DIR",
                   help="run folders, or a folder of run folders (a batch output): an index page lists them")
    p.add_argument("--jobs", action="store_true",
                   help="also run a job server: POST /api/jobs paints an uploaded scene (README: Paint from Blender)")
    p.add_argument("--token", default=None,
                   help="bearer token every request must carry (needed for any --host but this machine's)")
    p.add_argument("--workdir", default="runs/jobs", help="with --jobs: the jobs' folder (default runs/jobs)")
    p.add_argument("--max-upload-mb", type=positive_float, default=512.0,
                   help="with --jobs: the largest upload, counted as it streams in (default 512)")
    p.add_argument("--max-queue", type=positive_int, default=16,
                   help="with --jobs: the most jobs queued or running at once (default 16)")
    p.add_argument("--address", default=None, help="with --jobs: send each job to this Ray cluster (as batch does)")
    p.add_argument("--device", default="auto", help="with --jobs: torch device of the jobs (default: cuda if "
                                                     "available)")
    p.add_argument("--port", type=port_number, default=8000, help="TCP port (default 8000; 0: any free port)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1: this machine only; use an SSH tunnel)")
    p.set_defaults(func=_serve)

    p = sub.add_parser("blender-addon", help="write the Blender add-on (4.2+ extension zip) that paints through "
                                             "`roompainter serve --jobs`")
    p.add_argument("--out", default="roompainter-blender.zip", help="the zip (default roompainter-blender.zip)")
    p.set_defaults(func=_blender_addon)

    p = sub.add_parser("eval", help="recompute metrics of saved runs and print a comparison table (markdown)")
    p.add_argument("runs", nargs="+", metavar="RUN_DIR", help="run folders written by `roompainter paint`")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    p.add_argument("--device", default="auto", help="torch device for the metrics (default cpu)")
    p.set_defaults(func=_eval)

    p = sub.add_parser("batch", help="paint many rooms (a manifest, or scenes x styles), one Ray task per room")
    p.add_argument("manifest", nargs="?", default=None,
                   help="JSONL or CSV, one job per row: scene, [room], prompt, [seed], [model], [config keys]")
    p.add_argument("--out", required=True, help="batch folder: one run folder per job, summary.csv/.md")
    p.add_argument("--scenes", default=None, help="shorthand: a folder of scenes or a glob (with --prompt-template)")
    p.add_argument("--prompt-template", default=None, help='shorthand: e.g. "a {style} living room"')
    p.add_argument("--styles", default=None, help="shorthand: comma-separated styles, e.g. Chinese,Japanese")
    p.add_argument("--address", default=None, help="join this Ray cluster (e.g. auto); default: a local Ray")
    p.add_argument("--gpus-per-job", type=positive_float, default=1.0, help="GPUs per job where the cluster has GPUs")
    p.add_argument("--cpus-per-job", type=positive_float, default=1.0, help="CPUs per job where it has none")
    p.add_argument("--local-cpus", type=positive_int, default=None, help="CPUs of the local Ray instance (default all)")
    p.add_argument("--retries", type=nonnegative_int, default=2, help="retries of a failed job (default 2)")
    p.add_argument("--retry-failed", action="store_true", help="rerun jobs that failed on unchanged bad input")
    p.add_argument("--job-timeout", type=nonnegative_float, default=None, metavar="SECONDS",
                   help="stop a job after this long and report it timed out (default: 3600 for the tiny model, "
                        "none for others; 0: no limit)")
    p.add_argument("--no-ray", action="store_true", help="run the jobs one after another in this process")
    p.add_argument("--model", default=None, help="model for rows that name none (default: the config's)")
    p.add_argument("--device", default="auto", help="torch device in each worker (default: cuda if available)")
    p.add_argument("--quiet", action="store_true", help="no progress or summary")
    add_config_args(p)
    p.set_defaults(func=_batch)
    return ap


def main(argv: list[str] | None = None) -> int:
    return cli_main(build_parser, argv)


if __name__ == "__main__":
    sys.exit(main())
