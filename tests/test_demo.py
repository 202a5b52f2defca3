"""The demo model (issue #14): procedural training data, the training command, the packaged weights and what
they paint. The paint tests use small settings; the full figures are in benchmarks/RESULTS.md."""
import hashlib
import json
import re
import subprocess
import sys

import numpy as np
import pytest
import torch

from roompainter.diffusion.models import DEMO_FOLDER
from roompainter.training.materials import CLASSES, STYLES, category_class
from roompainter.training.style import palettes
from roompainter.training.train import RECOMMENDED_CONFIG


def test_palettes_are_apart_between_styles_and_classes():
    pal = palettes()
    for c in CLASSES:
        cols = [np.array(pal[s][c]) for s in STYLES]
        d = min(np.linalg.norm(a - b) for i, a in enumerate(cols) for b in cols[i + 1:])
        assert d > 0.15, c
    for s in STYLES:
        cols = [np.array(pal[s][c]) for c in CLASSES]
        d = min(np.linalg.norm(a - b) for i, a in enumerate(cols) for b in cols[i + 1:])
        assert d > 0.15, s
    assert category_class("double bed") == "fabric" and category_class("table lamp") == "metal"
    assert category_class("wardrobe") == "wood" and category_class("kitchen counter") == "wood"


def test_training_views_cover_both_stages_with_the_pipelines_prompts():
    from roompainter.training.data import room_views
    from roompainter.training.rooms import random_room

    a, b = random_room(3), random_room(3)
    assert [i.name for i in a.instances] == [i.name for i in b.instances]
    assert all(np.array_equal(x.vertices, y.vertices) for x, y in zip(a.instances, b.instances))
    v = room_views(3, res=64)
    pieces = len(a.instances) - 1
    assert len(v) == len(STYLES) * (6 + 12 + 9 * pieces)
    assert v.images.shape == (len(v), 64, 64, 3) and v.control.shape == (len(v), 64, 64)
    assert any(p.endswith(", without furniture.") for p in v.prompts)
    assert any(" with " in p and p.endswith(".") for p in v.prompts)                     # stage-1 view prompts
    assert any(p.startswith("A Japanese-style ") and p.endswith(" view") for p in v.prompts)
    # Each style paints differently; the control images are the same geometry in every style.
    per = len(v) // len(STYLES)
    assert np.array_equal(v.control[:per], v.control[per:2 * per])
    assert np.abs(v.images[:per].astype(float) - v.images[per:2 * per]).mean() > 20
    # Per style: the 6 stage-1 and 12 room-frame views (training_rigs), then each piece's 9 ("..., front view").
    for k in range(len(STYLES)):
        ps = v.prompts[k * per:(k + 1) * per]
        assert not any(p.endswith(" view") for p in ps[:18]) and all(p.endswith(" view") for p in ps[18:])
    # The kitchen words (training/words.py) are no word of these prompts: a bedroom's results do not change.
    from roompainter.training.words import WORDS

    assert not set(WORDS) & {w for p in v.prompts for w in re.findall(r"[a-z]+", p.lower())}


def test_random_kitchens_name_their_pieces_with_the_words_taught():
    from roompainter.training.data import ROOM_WORDS
    from roompainter.training.rooms import random_kitchen, random_room
    from roompainter.training.words import WORDS

    a, b = random_kitchen(5), random_kitchen(5)
    assert [i.name for i in a.instances] == [i.name for i in b.instances]
    assert all(np.array_equal(x.vertices, y.vertices) for x, y in zip(a.instances, b.instances))
    kitchen = {i.category for s in range(30) for i in random_kitchen(s).instances if not i.is_room_frame}
    assert {"sink", "refrigerator", "lower shelf", "counter", "cube", "chair"} <= kitchen
    assert {w for c in kitchen for w in c.split()} <= set(WORDS) | {"chair"}
    assert {category_class(c) for c in ("sink", "refrigerator", "fridge", "oven")} == {"metal"}
    assert category_class("cube") == "wood" and category_class("lower shelf") == "wood"
    for s in range(30):
        k = random_kitchen(s)
        lo, hi = k.room_frame.bbox
        assert all((i.vertices >= lo - 1e-4).all() and (i.vertices <= hi + 1e-4).all() for i in k.instances), s
    bedroom = {w for s in range(60) for i in random_room(s).instances for w in i.category.split()}
    assert not set(WORDS) & (bedroom | {w for r in ROOM_WORDS for w in r.split()})


def test_the_words_command_teaches_new_tokens_and_keeps_every_other_prompt(tmp_path):
    """The words stage on a base made as the demo model was before it (its word tokenizer, 780 embedding
    rows): each word becomes one token, every other text keeps its ids and its text embedding, every other
    network's files stay byte for byte, and the command is seeded and resumable."""
    import shutil

    import torch
    from transformers import CLIPTextModel, CLIPTextModelWithProjection

    from roompainter.diffusion.configs import DEMO_WORDS
    from roompainter.diffusion.models import load_models, word_tokenizer
    from roompainter.training.words import WORDS

    base = tmp_path / "base"
    shutil.copytree(DEMO_FOLDER, base)
    tok = word_tokenizer(DEMO_WORDS)
    for sub, cls in (("text_encoder", CLIPTextModel), ("text_encoder_2", CLIPTextModelWithProjection)):
        te = cls.from_pretrained(str(DEMO_FOLDER / sub), local_files_only=True)
        te.resize_token_embeddings(len(tok), mean_resizing=False)
        shutil.rmtree(base / sub)
        te.save_pretrained(base / sub)
    for sub in ("tokenizer", "tokenizer_2"):
        shutil.rmtree(base / sub)
        tok.save_pretrained(base / sub)
    record = json.loads((base / "training.json").read_text())
    record.pop("words", None)
    (base / "training.json").write_text(json.dumps(record))
    args = ["--base", str(base), "--rooms", "1", "--res", "64", "--steps", "2", "--batch", "2", "--ckpt-every", "1"]

    def train(out, *more):
        r = subprocess.run([sys.executable, "-m", "roompainter.training", "words", "--out", str(out), *args, *more],
                           capture_output=True, text=True, timeout=900)
        assert r.returncode == 0, r.stderr[-2000:]

    def digest(folder, part):
        return hashlib.sha256(next((folder / part).glob("*.safetensors")).read_bytes()).hexdigest()

    train(tmp_path / "a")
    train(tmp_path / "b")
    a = tmp_path / "a" / "model"
    assert digest(a, "text_encoder") == digest(tmp_path / "b" / "model", "text_encoder")     # seeded
    for part in ("unet", "controlnet", "vae"):
        assert digest(a, part) == digest(base, part)
    train(tmp_path / "a")                                                  # resumes: nothing left to do
    assert len((tmp_path / "a" / "loss.csv").read_text().splitlines()) == 2
    # A model that knows the words already is no base: the words would start from their trained rows.
    r = subprocess.run([sys.executable, "-m", "roompainter.training", "words", "--out", str(tmp_path / "c"),
                        "--base", str(tmp_path / "a" / "model"), "--rooms", "1", "--res", "64"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode != 0 and "taught the words already" in r.stderr and "Traceback" not in r.stderr
    old, new = load_models(str(base), device="cpu"), load_models(str(a), device="cpu")
    rec = json.loads((a / "training.json").read_text())["words"]
    assert rec["words"] == list(WORDS) and rec["steps_done"] == 2
    for w in WORDS:
        assert len(new.tokenizers[0](w).input_ids) == 3, w
    texts = [" ".join(w for w in DEMO_WORDS if w not in WORDS),
             "A Japanese style bedroom with double bed, wardrobe and table lamp.",
             "A Chinese-style night table, front side view", "A Scandinavian style room, without furniture."]
    for text in texts:
        ids_old = old.tokenizers[0](text, return_tensors="pt").input_ids
        assert torch.equal(ids_old, new.tokenizers[1](text, return_tensors="pt").input_ids), text
        for te_old, te_new in zip(old.text_encoders, new.text_encoders):
            with torch.no_grad():
                h_old = te_old(ids_old, output_hidden_states=True).hidden_states[-2]
                h_new = te_new(ids_old, output_hidden_states=True).hidden_states[-2]
            assert torch.equal(h_old, h_new), text
    # The kitchen's words now reach the UNet as their own trained rows.
    sink = new.tokenizers[0]("sink").input_ids[1]
    assert sink >= len(tok) and sink in rec["token_ids"]


def test_word_tokenizer_keeps_prompt_words_whole():
    from roompainter.diffusion.configs import DEMO_WORDS
    from roompainter.diffusion.models import word_tokenizer

    tok = word_tokenizer(DEMO_WORDS)
    for w in DEMO_WORDS:
        assert len(tok(w).input_ids) == 3, w                     # start, the word, end
    ids = tok("A Scandinavian style bedroom with wardrobe").input_ids
    assert len(ids) == 2 + 6


def test_the_training_command_is_seeded_resumable_and_loadable(tmp_path):
    from roompainter.diffusion.models import load_models

    args = ["--rooms", "1", "--res", "64", "--steps", "2", "--batch", "2", "--ckpt-every", "1", "--seed", "4",
            "--decoder-steps", "2"]

    def train(out):
        r = subprocess.run([sys.executable, "-m", "roompainter.training", "--out", str(out), *args],
                           capture_output=True, text=True, timeout=900)
        assert r.returncode == 0, r.stderr[-2000:]
        return r

    train(tmp_path / "a")
    train(tmp_path / "b")
    def digest(d, part="unet"):
        return hashlib.sha256((d / "model" / part / "diffusion_pytorch_model.safetensors").read_bytes()).hexdigest()

    assert digest(tmp_path / "a") == digest(tmp_path / "b")           # same seed, same weights
    rec = json.loads((tmp_path / "a" / "model" / "training.json").read_text())
    assert rec["steps_done"] == 2 and rec["final_loss"] > 0 and rec["seed"] == 4
    assert len((tmp_path / "a" / "loss.csv").read_text().splitlines()) == 2
    assert len((tmp_path / "a" / "decoder_loss.csv").read_text().splitlines()) == 2
    train(tmp_path / "a")                                              # rerun: resumes, nothing left to do
    assert len((tmp_path / "a" / "loss.csv").read_text().splitlines()) == 2
    assert len((tmp_path / "a" / "decoder_loss.csv").read_text().splitlines()) == 2
    assert digest(tmp_path / "a") == digest(tmp_path / "b")
    assert digest(tmp_path / "a", "vae") == digest(tmp_path / "b", "vae")
    m = load_models(str(tmp_path / "a" / "model"), device="cpu")
    assert m.real_weights is False and m.native_res == 64 and m.controlnet is not None
    assert m.prediction_type == "v_prediction" and rec["params"]["prediction"] == "v_prediction"
    assert m.extra["config"] == RECOMMENDED_CONFIG                # the model's profile, written by the command
    # A training folder is never resumed with other fixed settings, nor one made with the removed --room-share
    # or --prediction epsilon.
    r = subprocess.run([sys.executable, "-m", "roompainter.training", "--out", str(tmp_path / "a"), *args,
                        "--steps", "3", "--batch", "3"], capture_output=True, text=True, timeout=900)
    assert r.returncode != 0 and "--batch 2, not 3" in r.stderr and "Traceback" not in r.stderr
    for key, old in (("room_share", 0.5), ("prediction", "epsilon")):
        (tmp_path / key).mkdir()
        (tmp_path / key / "settings.json").write_text(json.dumps({key: old}))
        r = subprocess.run([sys.executable, "-m", "roompainter.training", "--out", str(tmp_path / key), *args],
                           capture_output=True, text=True, timeout=900)
        assert r.returncode != 0 and "Traceback" not in r.stderr, r.stderr[-2000:]
        assert f"--{key.replace('_', '-')} {old}, not " in r.stderr and not (tmp_path / key / "data").exists()


def test_the_trained_decoder_adds_detail_and_keeps_the_block_colour_encoder(tmp_path):
    """train_decoder on striped images (stripes 3 px wide, at every phase against the 8 px latent grid): the
    decoder learns to put the stripes' detail back, which the constructed one blurs away, while the encoder
    stays the exact block mean, and encode(decode(z)) stays near z."""
    import time

    import torch

    from roompainter.diffusion import configs
    from roompainter.diffusion.tiny_vae import build_tiny_vae
    from roompainter.training.train import DEFAULTS, _detail, train_decoder

    g = torch.Generator().manual_seed(0)
    imgs = []
    for _ in range(16):
        base = torch.rand(3, generator=g) * 0.6 + 0.2
        phase = int(torch.randint(6, (1,), generator=g))
        stripe = ((torch.arange(64) + phase) % 6 < 3).float()
        img = base[None, None] * (0.7 + 0.6 * stripe)[None, :, None].expand(64, 64, 1)   # (64, 64, 3)
        imgs.append((img.clamp(0, 1) * 255).round().to(torch.uint8).numpy())
    data = {"images": np.stack(imgs)}
    ref = build_tiny_vae(configs.TINY_VAE).eval()
    p = dict(DEFAULTS, decoder_steps=150, vae_crop=64, warmup=20, ckpt_every=1000)
    vae = train_decoder(tmp_path, build_tiny_vae(configs.TINY_VAE), data, 0, p, time.time() + 600)
    x = torch.from_numpy(data["images"]).permute(0, 3, 1, 2).float() / 127.5 - 1
    with torch.no_grad():
        z, z_ref = vae.encode(x).latent_dist.mean, ref.encode(x).latent_dist.mean
        assert torch.equal(z, z_ref)                                         # the encoder is untouched
        rec, rec_ref = vae.decode(z).sample, ref.decode(z).sample
        detail = float(_detail(rec).mean() / _detail(x).mean())
        detail_ref = float(_detail(rec_ref).mean() / _detail(x).mean())
        assert detail > detail_ref + 0.15, (detail, detail_ref)
        assert float((vae.encode(rec).latent_dist.mean - z).abs().mean()) < 0.05


def test_packaged_demo_weights_load_through_from_pretrained():
    from roompainter.diffusion.models import load_models

    size = sum(p.stat().st_size for p in DEMO_FOLDER.rglob("*") if p.is_file())
    assert size <= 30 * 2 ** 20, size
    m = load_models("demo", device="cpu")
    assert m.name == "demo" and m.real_weights is False and m.native_res == 256
    assert m.unet.config.block_out_channels == (32, 64, 96) or list(m.unet.config.block_out_channels) == [32, 64, 96]
    auto = load_models("auto", device="cpu")            # the fast demo: the demo with its student's UNet
    assert auto.name == "demo-fast" and m.prediction_type == auto.prediction_type == "v_prediction"
    assert all(torch.equal(a, b) for a, b in zip(auto.vae.parameters(), m.vae.parameters()))
    meta = json.loads((DEMO_FOLDER / "training.json").read_text())
    assert meta["steps_done"] >= 1000 and meta["command"].startswith("python -m roompainter.training")
    # The shipped roompainter.json says what the training command's export writes, the profile too.
    assert m.extra["config"] == RECOMMENDED_CONFIG and m.extra["source"] == "demo"


@pytest.fixture(scope="module")
def style_runs(tmp_path_factory):
    """The sample room painted by the demo model in two styles at small settings (128 px, 12 steps)."""
    base = tmp_path_factory.mktemp("demo")
    out = {}
    for style in ("Japanese", "industrial"):
        d = base / style
        r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", "--out", str(d), "--model", "demo",
                            "--prompt", f"A {style} style bedroom", "--res", "128", "--steps", "12", "--quiet",
                            "--set", "atlas.max_size=512", "--set", "render.preview_res=128"],
                           capture_output=True, text=True, timeout=1800)
        assert r.returncode == 0, r.stderr[-2000:]
        assert "demo" in r.stderr and "procedural rooms" in r.stderr         # the banner says what ran
        out[style] = d
    return out


def test_demo_paints_follow_the_prompts_style(style_runs):
    """Each part of each run is nearer to its own style's palette than to the other run's style's (for its
    material class) in most cases: a model that ignored the prompt would score about 0.5. The per-style accuracy
    over all four styles at the default settings is measured in benchmarks/RESULTS.md."""
    from roompainter.evaluate import load_run
    from roompainter.training.style import style_report

    pal = palettes()
    reports = {s: style_report(load_run(d), s) for s, d in style_runs.items()}
    hits = []
    for s, other in (("Japanese", "industrial"), ("industrial", "Japanese")):
        m = json.loads((style_runs[s] / "metrics.json").read_text())
        assert m["model"] == "demo" and m["real_weights"] is False
        assert len(reports[s]["parts"]) == 10                      # floor, walls, ceiling and 7 pieces
        for p in reports[s]["parts"]:
            c, rgb = p["class"], np.array(p["mean_rgb"])
            hits.append(np.linalg.norm(rgb - pal[s][c]) < np.linalg.norm(rgb - pal[other][c]))
    assert np.mean(hits) >= 0.65, hits
    # The same part differs between the styles: the floor is tatami-green in one and concrete-grey in the other.
    floor = {s: np.array(next(p["mean_rgb"] for p in rep["parts"] if p["part"].endswith(":floor")))
             for s, rep in reports.items()}
    assert np.linalg.norm(floor["Japanese"] - floor["industrial"]) > 0.1
    # Detail per instance texture: a piece's row is its part's; the room frame's one texture is measured over its
    # floor, walls and ceiling together, so its ratio lies among theirs.
    for rep in reports.values():
        inst = {r["instance"]: r["gradient_ratio"] for r in rep["instances"]}
        part = {r["part"]: r["gradient_ratio"] for r in rep["parts"]}
        assert len(inst) == 8 and rep["min_instance_gradient_ratio"] == min(inst.values())
        assert all(inst[k] == v for k, v in part.items() if ":" not in k)
        frame = [v for k, v in part.items() if k.startswith("room_frame:")]
        assert 0.9 * min(frame) <= inst["room_frame"] <= 1.1 * max(frame)
