"""Teach a trained demo model new words (textual inversion): the kitchen's pieces, on procedural kitchens.

    python -m roompainter.training words --base runs/demo-train/model --out runs/demo-words --seed 0
                                         [--rooms 12] [--steps 800] [--minutes 30]

--base is a model the demo training command made (`python -m roompainter.training`), not one that was taught
the words already (its training.json has a "words" record; the command refuses it): the words start from that
base's rows, so the shipped model is what this command makes from the bedroom-only model.

The demo model learnt bedrooms: its tokenizer has one token per word of DEMO_WORDS, but only the words of its
bedroom prompts were ever trained, so "sink" or "refrigerator" reach its UNet as untrained byte tokens and a
kitchen's pieces come out in whatever class's colours those happen to evoke. This command gives every word of
WORDS one token and trains, for those tokens alone, the input embedding row of both text encoders on views of
random kitchens (rooms.py `random_kitchen`, made and rendered as the bedrooms are: data.py), with the UNet's own
v-prediction loss. Every other weight is the base model's, untouched:
- the new merges are appended after the base tokenizer's, so any text whose words the base tokenized whole
  tokenizes to the same ids (BPE takes the lowest-ranked pair first, and a base merge always ranks first);
- the embedding rows of the base's trained words do not change (their gradients are zero and Adam, with no
  weight decay, leaves them exactly; `export` checks it), and neither does any other network.
A prompt without any of WORDS therefore paints as it did with the base model, bit for bit.

Stages, each resumable from --out: data/room_XXX.npz (the kitchens' views), latents.npz (the base VAE's), the
embedding rows (words_ckpt.pt, loss.csv), then model/: the base folder with the new tokenizers and text encoders
and a "words" record in training.json. Seeded like the other training commands: the same seed, base and step
count give the same rows on the same machine and thread count.
"""
from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from ..diffusion.models import load_models
from ..errors import InputError
from ..files import atomic_write
from .train import (_log, _Nets, build_data, command_parser, cosine_lr, encode_all, fit_steps, noised_batch, record,
                    run_command, say_saved, sdxl_alphas_cumprod, training_folder)

# The words the demo model learns on kitchens: what a kitchen's pieces are called (rooms.py random_kitchen, and
# "cube", the name an unnamed modelled box keeps). None of them is a word of the bedroom training prompts
# (tests/test_demo.py checks), which is what keeps every bedroom prompt's result as it was.
WORDS = ("sink", "refrigerator", "fridge", "oven", "counter", "cabinet", "lower", "upper", "shelf", "stool", "cube")
DEFAULTS = dict(rooms=12, res=256, steps=800, batch=16, lr=2e-3, warmup=50, ckpt_every=100)
FIXED = ("seed", "rooms", "res", "batch", "base", "words")
COUNTS = ("rooms", "steps", "batch", "res", "ckpt_every")     # the settings with flags


# -- the tokenizer -------------------------------------------------------------------------------------------
def extend_tokenizer(src: Path, dst: Path, words) -> tuple[object, list[int]]:
    """The tokenizer of folder `src` with one token for each of `words`, written to `dst` and loaded back;
    returns it and each word's token id.

    A word the base splits into pieces p1 ... pn gets the merges (p1 p2), (p1p2 p3), ... appended after every
    merge the base has, so BPE reaches those pieces first, exactly as the base does, and then joins them.
    Words that were already one token keep it."""
    # optional (the diffusion extra): only to build a tokenizer
    from tokenizers import Tokenizer
    # heavy, optional (the diffusion extra): loaded only with a model
    from transformers import CLIPTokenizer

    spec = json.loads((src / "tokenizer.json").read_text())
    vocab, merges = spec["model"]["vocab"], spec["model"]["merges"]
    for w in dict.fromkeys(x.lower() for x in words):
        bpe = Tokenizer.from_str(json.dumps(spec))
        bpe.no_padding()
        bpe.no_truncation()
        pieces = bpe.encode(w, add_special_tokens=False).tokens
        cur = pieces[0]
        for nxt in pieces[1:]:
            merges.append([cur, nxt])
            cur = cur + nxt
            vocab.setdefault(cur, len(vocab))
    dst.mkdir(parents=True, exist_ok=True)
    Tokenizer.from_str(json.dumps(spec)).save(str(dst / "tokenizer.json"), pretty=True)   # the base's layout
    shutil.copyfile(src / "tokenizer_config.json", dst / "tokenizer_config.json")
    tok = CLIPTokenizer.from_pretrained(str(dst), local_files_only=True)
    ids = []
    for w in words:
        got = tok(w.lower()).input_ids[1:-1]
        if len(got) != 1:
            raise RuntimeError(f"word '{w}' is not one token after extending the tokenizer ({got})")
        ids.append(got[0])
    return tok, ids


def extend_embeddings(te, n: int, rows: list[int], trained: list[int]) -> torch.nn.Embedding:
    """Grow text encoder `te`'s input embedding to `n` rows: the base's rows as they are, and each row of `rows`
    that is new set to the mean of the base's `trained` rows (a neutral start for every word). Returns it."""
    old = te.get_input_embeddings()
    emb = torch.nn.Embedding(n, old.weight.shape[1])
    with torch.no_grad():
        emb.weight.zero_()
        emb.weight[:old.num_embeddings] = old.weight
        mean = old.weight[trained].mean(0)
        for r in rows:
            if r >= old.num_embeddings:
                emb.weight[r] = mean
    te.set_input_embeddings(emb)
    te.config.vocab_size = n
    return emb


# -- training ------------------------------------------------------------------------------------------------
def train_words(out: Path, models, data: dict, latents: np.ndarray, rows: list[int], seed: int, p: dict,
                deadline: float) -> tuple[int, bool]:
    """Train embedding rows `rows` of both text encoders (models.text_encoders, already extended) on the
    kitchens' views with the UNet's loss; every other weight frozen. Returns (steps done, stopped by time)."""
    te1, te2 = models.text_encoders
    nets = _Nets(models.unet, models.controlnet, te1, te2).requires_grad_(False)
    embs = [te1.get_input_embeddings(), te2.get_input_embeddings()]
    for e in embs:
        e.weight.requires_grad_(True)
    mask = torch.zeros(embs[0].num_embeddings, 1)
    mask[rows] = 1.0
    # Adam without weight decay: a row whose gradient is always zero keeps zero moments and never moves.
    opt = torch.optim.Adam([e.weight for e in embs], lr=p["lr"])
    gen = torch.Generator().manual_seed(seed + 11)
    abar = sdxl_alphas_cumprod()
    tok = models.tokenizers[0]
    ids_all = tok(data["prompts"], padding="max_length", max_length=77, truncation=True,
                  return_tensors="pt").input_ids
    # Only the views whose prompt holds a trained word teach the rows anything.
    useful = torch.nonzero(torch.isin(ids_all, torch.tensor(rows)).any(1))[:, 0]
    lat = torch.from_numpy(latents)
    ctrl = data["control"]
    res = int(ctrl.shape[-1])
    v_pred = models.prediction_type == "v_prediction"
    no_drop = torch.zeros(p["batch"], dtype=torch.bool)

    def one(step):
        idx = useful[torch.randint(len(useful), (p["batch"],), generator=gen)]
        xt, t, c, target = noised_batch(idx, lat, ctrl, abar, gen, v_pred)
        loss = F.mse_loss(nets(xt, t, ids_all[idx], no_drop, c, res), target)
        lr = cosine_lr(p, step)
        for g in opt.param_groups:
            g["lr"] = lr
        opt.zero_grad(set_to_none=True)
        loss.backward()
        for e in embs:
            e.weight.grad.mul_(mask)
        opt.step()
        return loss.item(), lr

    return fit_steps("words", out / "words_ckpt.pt", out / "loss.csv", p["steps"],
                     {"emb1": embs[0], "emb2": embs[1], "opt": opt}, gen, one, p["ckpt_every"], deadline)


def export(base: Path, folder: Path, models, tok_dir: Path, rows: list[int], record: dict) -> Path:
    """model/: the base folder with the extended tokenizer (`tok_dir`, as `extend_tokenizer` wrote it) for both
    tokenizers, the extended text encoders, and the record in training.json. Checks that every embedding row of
    the base but `rows` came through unchanged."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from transformers import CLIPTextModel

    tmp = folder.with_name(folder.name + ".partial")
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(base, tmp)
    for sub, te in (("text_encoder", models.text_encoders[0]), ("text_encoder_2", models.text_encoders[1])):
        was = CLIPTextModel.from_pretrained(str(base / sub), local_files_only=True).get_input_embeddings().weight
        keep = torch.ones(len(was), dtype=torch.bool)
        keep[[r for r in rows if r < len(was)]] = False
        if not torch.equal(te.get_input_embeddings().weight[:len(was)][keep].detach(), was[keep]):
            raise RuntimeError(f"{sub}: an embedding row of the base's other words changed while training the words")
        shutil.rmtree(tmp / sub)
        te.requires_grad_(False).save_pretrained(tmp / sub)
    for sub in ("tokenizer", "tokenizer_2"):
        shutil.rmtree(tmp / sub)
        shutil.copytree(tok_dir, tmp / sub)
    meta = json.loads((tmp / "training.json").read_text()) if (tmp / "training.json").exists() else {}
    meta["words"] = record
    atomic_write(tmp / "training.json", json.dumps(meta, indent=2))
    shutil.rmtree(folder, ignore_errors=True)
    tmp.replace(folder)
    return folder


def build_parser() -> argparse.ArgumentParser:
    ap = command_parser("words", __doc__, 30.0, "model with the new words", DEFAULTS, COUNTS)
    ap.add_argument("--base", required=True,
                    help="the trained model folder to extend (the demo training command's model/)")
    return ap


def main(argv: list[str] | None = None) -> int:
    return run_command(build_parser(), _train, argv)


def _train(a: argparse.Namespace, argv: list[str] | None) -> int:
    base = Path(a.base).resolve()
    if not (base / "tokenizer" / "tokenizer.json").is_file() or not (base / "text_encoder_2").is_dir():
        raise InputError(f"--base {base}: not a trained demo model folder (no tokenizer/tokenizer.json or "
                         f"text_encoder_2/)")
    try:
        taught = "words" in json.loads((base / "training.json").read_text())
    except (OSError, UnicodeDecodeError, ValueError, TypeError):
        taught = False
    if taught:
        raise InputError(f"--base {base}: was taught the words already (training.json has a 'words' record); give "
                         f"the model the demo training command made")
    if a.res % 8 or a.res < 64:
        raise InputError(f"--res {a.res}: must be a multiple of 8 of at least 64")
    p = dict(DEFAULTS, **{k: getattr(a, k) for k in COUNTS})
    out, t0, deadline = training_folder(a, {"seed": a.seed, "rooms": p["rooms"], "res": p["res"], "batch": p["batch"],
                                            "base": str(base), "words": list(WORDS)}, FIXED, ("data", "words_ckpt.pt"))
    models = load_models(str(base), "cpu", "fp32")
    models.vae.eval()
    data = build_data(out, a.seed, p["rooms"], p["res"], room_type="kitchen")
    _log(f"data: {len(data['prompts'])} views from {p['rooms']} kitchens")
    latents, _scale = encode_all(out, models.vae, data)
    tok, rows = extend_tokenizer(base / "tokenizer", out / "tokenizer", WORDS)
    # The new rows start at the mean of the other words' rows in the kitchens' prompts ("a", "style",
    # "chair", "front", ...: all words the base trained on bedrooms).
    first_word = tok.eos_token_id + 1          # byte symbols and the two special tokens come first
    trained = sorted({i for ids in tok(data["prompts"]).input_ids for i in ids if i >= first_word} - set(rows))
    for te in models.text_encoders:
        extend_embeddings(te, len(tok), rows, trained)
    models.tokenizers = [tok, tok]
    step, stopped = train_words(out, models, data, latents, rows, a.seed, p, deadline)
    rec = record("words", a, argv, out, p, t0, len(data["prompts"]), step, stopped, words=list(WORDS), token_ids=rows)
    folder = export(base, Path(a.model_dir) if a.model_dir else out / "model", models, out / "tokenizer", rows, rec)
    say_saved(folder, rec, a, f"step {p['steps']}")
    return 0
