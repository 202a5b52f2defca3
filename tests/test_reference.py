"""Reference images (issue #54): reading them, the IP-Adapter beside related-view attention, masked instance
references, the run folder's records, edits, batch rows and the viewer. The tiny model with its random adapter
(a tiny CLIP image tower), at small sizes; the SDXL layout on the meta device."""
import json
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest
import torch
from PIL import Image

from conftest import one_line_error
from roompainter.errors import InputError
from roompainter.imaging import read_image

RIGS = ["--model", "tiny", "--res", "64", "--steps", "3", "--quiet", "--pbr", "none",
        "--set", "rigs.global_.views=2", "--set", "rigs.room.views=2", "--set", "rigs.furniture.views=2",
        "--set", "rigs.furniture.top_views=0", "--set", "atlas.max_size=256", "--set", "atlas.texels_per_metre=64",
        "--set", "render.preview_res=64", "--set", "render.previews=2"]


def cli(*args, timeout=900):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                          timeout=timeout)


def solid(path: Path, rgb, size=(48, 40)) -> Path:
    Image.fromarray(np.full((size[1], size[0], 3), rgb, np.uint8)).save(path)
    return path


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png16_rgb(path: Path, value: int, w: int = 4, h: int = 3) -> Path:
    """A 16-bit-per-channel RGB PNG, every pixel (value, value / 2, 0), written by hand."""
    row = b"\x00" + b"".join(struct.pack(">HHH", value, value // 2, 0) for _ in range(w))
    ihdr = struct.pack(">IIBBBBB", w, h, 16, 2, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", zlib.compress(row * h))
                     + png_chunk(b"IEND", b""))
    return path


# -- reading images -------------------------------------------------------------------------------------------
def test_bad_images_get_one_line(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        read_image(tmp_path / "missing.png")
    (tmp_path / "notes.png").write_text("not a picture")
    with pytest.raises(InputError, match="not an image"):
        read_image(tmp_path / "notes.png")
    # 20000 x 20000: only the header is read, so the refusal costs nothing
    huge = tmp_path / "huge.png"
    huge.write_bytes(b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 20000, 20000, 8, 2, 0, 0, 0))
                     + png_chunk(b"IEND", b""))
    with pytest.raises(InputError, match="400.0 megapixels is more than a reference image needs"):
        read_image(huge)
    big = tmp_path / "big.png"       # past our limit, within Pillow's
    big.write_bytes(b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 9000, 9000, 8, 2, 0, 0, 0))
                    + png_chunk(b"IEND", b""))
    with pytest.raises(InputError, match="9000 x 9000 pixels is more"):
        read_image(big)
    with pytest.raises(InputError, match="not a file"):
        read_image(tmp_path)


def test_odd_images_read_correctly(tmp_path):
    # an animated GIF: its first frame
    frames = [Image.new("RGB", (16, 16), c) for c in ((255, 0, 0), (0, 0, 255))]
    frames[0].save(tmp_path / "anim.gif", save_all=True, append_images=frames[1:], duration=100, loop=0)
    a = read_image(tmp_path / "anim.gif")
    assert a.shape == (16, 16, 3) and a.dtype == np.uint8
    assert a[..., 0].mean() > 200 and a[..., 2].mean() < 50
    # 16-bit greyscale: scaled to 8 bits, not clipped to white
    Image.fromarray(np.full((8, 8), 32768, np.uint16)).save(tmp_path / "g16.png")
    g = read_image(tmp_path / "g16.png")
    assert g.shape == (8, 8, 3) and abs(int(g[0, 0, 0]) - 128) <= 1
    # 16-bit RGB
    c = read_image(png16_rgb(tmp_path / "rgb16.png", 40000))
    assert c.shape == (3, 4, 3)
    assert abs(int(c[0, 0, 0]) - 40000 * 255 // 65535) <= 1 and abs(int(c[0, 0, 1]) - 20000 * 255 // 65535) <= 1
    # transparency over white
    Image.new("RGBA", (4, 4), (0, 0, 0, 0)).save(tmp_path / "clear.png")
    assert read_image(tmp_path / "clear.png").min() == 255


# -- the adapter beside related-view attention ------------------------------------------------------------------
def test_adapter_and_related_view_attention_on_the_sdxl_layout():
    """On the meta device: the SDXL UNet with the random IP-Adapter of ip-adapter_sdxl's layout attached and the
    related-view processor installed: every attn1 layer has the related-view processor, every attn2 layer the
    IP-Adapter's, and the image projection reads ViT-bigG's embedding."""
    from diffusers import UNet2DConditionModel
    from diffusers.models.attention_processor import IPAdapterAttnProcessor2_0

    from roompainter.diffusion import adapters, configs
    from roompainter.diffusion.attention import RelatedViewAttnProcessor, install

    with torch.device("meta"):
        unet = UNet2DConditionModel(**configs.SDXL_UNET)
    state = adapters.random_state(unet, adapters.VIT_BIGG["projection_dim"], device="meta")
    ad = adapters.ImageAdapter("random", state, torch.nn.Linear(1, 1), "clip", 224, 4, "random-adapter")
    assert adapters.attach(unet, ad) == 70
    proc = RelatedViewAttnProcessor()
    assert install(unet, proc) == 70
    procs = unet.attn_processors
    attn1 = [p for n, p in procs.items() if n.endswith("attn1.processor")]
    attn2 = [p for n, p in procs.items() if n.endswith("attn2.processor")]
    assert len(attn1) == len(attn2) == 70
    assert all(p is proc for p in attn1)
    assert all(isinstance(p, IPAdapterAttnProcessor2_0) for p in attn2)
    proj = unet.encoder_hid_proj.image_projection_layers[0]
    assert proj.image_embeds.in_features == 1280 and proj.image_embeds.out_features == 4 * 2048
    adapters.detach(unet)
    assert unet.encoder_hid_proj is None and not any(isinstance(p, IPAdapterAttnProcessor2_0)
                                                     for p in unet.attn_processors.values())


@pytest.fixture(scope="module")
def tiny():
    from roompainter.diffusion.models import load_models

    return load_models("tiny", "cpu")


def _eps(dn, image, seed=0):
    g = torch.Generator().manual_seed(seed)
    x = torch.randn(2, 4, 8, 8, generator=g)
    emb = dn.encode_prompts(["A bedroom", "A bedroom"])
    emb.image = image
    ctrl = torch.rand(2, 3, 64, 64, generator=g)
    return dn.eps(x, 500, emb, ctrl, 5.0, [[0, 1], [0, 1]])


def test_reference_changes_the_prediction_and_weight_zero_does_not(tiny):
    from roompainter.diffusion.adapters import random_adapter
    from roompainter.diffusion.denoiser import Denoiser, ImageCondition

    plain = _eps(Denoiser(tiny), None)
    ad = random_adapter(tiny)
    cond, neg = ad.embed([np.full((40, 60, 3), (200, 40, 40), np.uint8)])
    dn = Denoiser(tiny, adapter=ad)
    with_ref = _eps(dn, ImageCondition(cond, neg, None, [1.0]))
    off = _eps(dn, ImageCondition(cond, neg, None, [0.0]))
    assert (with_ref - plain).abs().max() > 1e-3
    assert torch.equal(off, plain)
    # a mask of zeros everywhere reads nothing either
    masked = _eps(dn, ImageCondition(cond, neg, torch.zeros(2, 1, 8, 8), [1.0]))
    assert torch.allclose(masked, plain, atol=1e-6)
    # taking the adapter out (a denoiser without one) gives the model back as it was
    again = _eps(Denoiser(tiny), None)
    assert torch.equal(again, plain)


def test_masks_put_each_image_on_its_instance():
    from roompainter.sampling.reference import ReferenceSet

    room, bed = (torch.ones(1, 8), torch.zeros(1, 8)), (torch.full((1, 8), 2.0), torch.zeros(1, 8))
    ids = torch.full((2, 16, 16), -1)
    ids[0, :8] = 3                       # instance 3 fills the top half of view 0
    c = ReferenceSet(room, {3: bed}, 0.7).stage1(ids)
    assert c.embeds.shape == (2, 8) and c.masks.shape == (2, 2, 2, 2) and c.scales == [0.7, 0.7]
    assert torch.equal(c.masks[0, 1], torch.tensor([[1.0, 1.0], [0.0, 0.0]]))     # the bed's image: its pixels
    assert torch.equal(c.masks[0, 0], 1 - c.masks[0, 1])                           # the room's: the rest
    assert torch.equal(c.masks[1, 0], torch.ones(2, 2))
    assert ReferenceSet(room, {3: bed}).stage2(3).embeds.equal(bed[0])
    assert ReferenceSet(room, {3: bed}).stage2(1).embeds.equal(room[0])
    assert ReferenceSet(None, {3: bed}).stage2(1).scales == [0.0]


# -- runs -----------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def images(tmp_path_factory):
    d = tmp_path_factory.mktemp("refs")
    return {"room": solid(d / "room.png", (30, 90, 200)), "bed": solid(d / "bed.png", (220, 40, 30)),
            "other": solid(d / "other.png", (40, 200, 60))}


@pytest.fixture(scope="module")
def ref_run(tmp_path_factory, images):
    out = tmp_path_factory.mktemp("refrun") / "run"
    r = cli("paint", "--out", str(out), *RIGS, "--reference", str(images["room"]), "--instance-reference",
            f"double_bed={images['bed']}")
    assert r.returncode == 0, r.stderr[-2000:]
    return out


def test_a_run_records_its_references(ref_run, images):
    meta = json.loads((ref_run / "run.json").read_text())
    refs = {r["instance"]: r for r in meta["references"]}
    assert set(refs) == {None, "double_bed"} and all(len(r["sha256"]) == 16 for r in refs.values())
    assert refs["double_bed"]["image"] == str(images["bed"].resolve())
    m = json.loads((ref_run / "metrics.json").read_text())
    rec = m["reference"]
    assert rec["double_bed"]["own"] and rec["double_bed"]["sha256"] == refs["double_bed"]["sha256"]
    assert not rec["wardrobe"]["own"] and rec["wardrobe"]["image"] == str(images["room"].resolve())
    assert all(r["scale"] == 1.0 and r["delta_e"] >= 0 for r in rec.values())
    for r in refs.values():          # each image's copy and its embeddings
        assert (ref_run / "reference" / f"{r['sha256']}.png").is_file()
        assert len(list((ref_run / "reference").glob(f"{r['sha256']}.*.npz"))) == 1
    log = (ref_run / "log.txt").read_text()
    assert log.count("encoded by random") == 2


def test_the_viewer_shows_the_references(ref_run):
    from roompainter.web.server import run_info

    refs = run_info(ref_run)["references"]
    assert [r["instance"] for r in refs] == [None, "double_bed"]
    assert all((ref_run / r["file"]).is_file() for r in refs)


def test_another_image_is_another_run(ref_run, images, tmp_path):
    a = cli("paint", "--out", str(ref_run), *RIGS, "--reference", str(images["room"]), "--instance-reference",
            f"double_bed={images['bed']}", "--dry-run", "--json")
    b = cli("paint", "--out", str(tmp_path / "b"), *RIGS, "--reference", str(images["other"]), "--instance-reference",
            f"double_bed={images['bed']}", "--dry-run", "--json")
    same_bytes = tmp_path / "copy.png"
    same_bytes.write_bytes(images["room"].read_bytes())
    c = cli("paint", "--out", str(tmp_path / "c"), *RIGS, "--reference", str(same_bytes), "--instance-reference",
            f"double_bed={images['bed']}", "--dry-run", "--json")
    none = cli("paint", "--out", str(tmp_path / "n"), *RIGS, "--dry-run", "--json")
    for r in (a, b, c, none):
        assert r.returncode == 0, r.stderr[-2000:]
    fa, fb, fc, fn = (json.loads(r.stdout) for r in (a, b, c, none))
    assert fa["fingerprint"] == json.loads((ref_run / "run.json").read_text())["fingerprint"]
    assert fb["fingerprint"] != fa["fingerprint"] and fn["fingerprint"] != fa["fingerprint"]
    assert fc["fingerprint"] == fa["fingerprint"]          # the same bytes elsewhere: the same run
    assert fa["reference"]["adapter"] == "random" and fa["reference"]["parameters"] > 0
    assert fn["reference"] is None


def test_a_rerun_does_not_encode_again(ref_run, images):
    before = {p.name: p.stat().st_mtime_ns for p in (ref_run / "reference").glob("*.npz")}
    r = cli("paint", "--out", str(ref_run), *RIGS, "--reference", str(images["room"]), "--instance-reference",
            f"double_bed={images['bed']}")
    assert r.returncode == 0, r.stderr[-2000:]
    assert {p.name: p.stat().st_mtime_ns for p in (ref_run / "reference").glob("*.npz")} == before


def test_edit_with_a_reference(ref_run, images, tmp_path):
    out = tmp_path / "edit"
    r = cli("edit", str(ref_run), "--quiet", "--instance", "wardrobe", "--reference", str(images["other"]),
            "--out", str(out))
    assert r.returncode == 0, r.stderr[-2000:]
    m = json.loads((out / "metrics.json").read_text())
    assert m["reference"]["wardrobe"]["image"] == str(images["other"].resolve()) and m["reference"]["wardrobe"]["own"]
    log = (out / "log.txt").read_text()
    assert log.count("encoded by random") == 1        # the new image; the source's come from its folder
    assert (out / "reference" / f"{m['reference']['wardrobe']['sha256']}.png").is_file()


def test_an_instance_image_kept_out_of_stage1_leaves_every_other_instance_as_it_was(tmp_path, images):
    """reference.instance_stage1 = "none": stage 1 paints as without the image (the attached adapter reads a blank
    at weight 0), so every other instance ends bit for bit as in the run without it, and the bed, repainted by its
    rig from its image alone, does not."""
    from roompainter.evaluate import load_run

    plain, own = tmp_path / "plain", tmp_path / "own"
    for out, extra in ((plain, []), (own, ["--instance-reference", f"double_bed={images['bed']}",
                                           "--set", "reference.instance_stage1=none"])):
        r = cli("paint", "--out", str(out), *RIGS, *extra)
        assert r.returncode == 0, r.stderr[-2000:]
    a, b = load_run(plain), load_run(own)
    offs = a.textures.offsets
    for k, inst in enumerate(a.scene.instances):
        sl = slice(offs[k], offs[k + 1])
        same = torch.equal(a.textures.data[sl], b.textures.data[sl]) and torch.equal(a.painted[sl], b.painted[sl])
        assert same == (inst.name != "double_bed"), inst.name
    m = json.loads((own / "metrics.json").read_text())
    assert m["reference"]["double_bed"]["own"] and set(m["reference"]) == {"double_bed"}


def test_bad_reference_inputs_get_one_line(tmp_path, images):
    one_line_error(cli("paint", "--out", str(tmp_path / "a"), *RIGS, "--instance-reference",
                       f"no_such_piece={images['bed']}", "--dry-run"), "no_such_piece", "instances:", "double_bed")
    one_line_error(cli("paint", "--out", str(tmp_path / "b"), *RIGS, "--reference", str(tmp_path / "nope.png"),
                       "--dry-run"), "--reference", "no such file")
    (tmp_path / "x.jpg").write_bytes(b"\x00" * 100)
    one_line_error(cli("paint", "--out", str(tmp_path / "c"), *RIGS, "--reference", str(tmp_path / "x.jpg"),
                       "--dry-run"), "not an image")
    one_line_error(cli("paint", "--out", str(tmp_path / "d"), *RIGS, "--reference", str(images["bed"]),
                       "--reference-adapter", "ip-adapter_sd15", "--dry-run"), "ip-adapter_sd15")


def test_config_file_and_batch_rows_take_the_same_keys(tmp_path, images):
    from roompainter.batch import job_plan, read_manifest
    from roompainter.config import Config

    cfg = tmp_path / "c.toml"
    cfg.write_text(f'[reference]\nimage = "{images["room"]}"\nscale = 0.5\n'
                   f'instances = {{ double_bed = "{images["bed"]}" }}\n')
    r = cli("paint", "--out", str(tmp_path / "run"), *RIGS, "--config", str(cfg), "--dry-run", "--json")
    assert r.returncode == 0, r.stderr[-2000:]
    d = json.loads(r.stdout)["reference"]
    assert d["scale"] == 0.5 and [i["instance"] for i in d["images"]] == [None, "double_bed"]
    man = tmp_path / "rows.jsonl"
    (tmp_path / "imgs").mkdir()
    solid(tmp_path / "imgs" / "r.png", (10, 10, 10))
    man.write_text(json.dumps({"scene": "sample", "reference": "imgs/r.png", "reference_scale": 0.25,
                               "instance_references": "double_bed=imgs/r.png", "model": "tiny"}) + "\n")
    job = read_manifest(str(man))[0]
    p = job_plan(Config(), job, tmp_path / "batch")
    assert p.cfg.reference.scale == 0.25 and p.cfg.reference.image == str((tmp_path / "imgs" / "r.png").resolve())
    assert [r["instance"] for r in p.references] == [None, "double_bed"]


# -- the demo adapter -----------------------------------------------------------------------------------------
def test_the_demo_adapter_ships_small_and_reads_the_style():
    """The packaged demo adapter: at most 5 MB, loads into the demo model and its fast student, and two rooms'
    pictures in two styles give two embeddings and two predictions."""
    from roompainter.diffusion.adapters import DEMO_ADAPTER_FOLDER, load_adapter
    from roompainter.diffusion.denoiser import Denoiser, ImageCondition
    from roompainter.diffusion.models import load_models
    from roompainter.training.data import reference_view

    size = sum(p.stat().st_size for p in DEMO_ADAPTER_FOLDER.iterdir())
    assert size <= 5 * 2**20
    meta = json.loads((DEMO_ADAPTER_FOLDER / "training.json").read_text())
    assert meta["steps_done"] >= 1 and meta["command"].startswith("python -m roompainter.training adapter")
    demo = load_models("demo", "cpu")
    ad = load_adapter("demo", demo)
    japanese, industrial = (reference_view(5, s, res=128) for s in ("Japanese", "industrial"))
    (cj, nj), (ci, _) = ad.embed([japanese]), ad.embed([industrial])
    assert cj.shape == (1, 64) and torch.equal(nj, torch.zeros_like(nj)) and (cj - ci).abs().max() > 1e-3
    for model in (demo, load_models("demo-fast", "cpu")):
        dn = Denoiser(model, adapter=load_adapter("demo", model))
        a = _eps(dn, ImageCondition(cj, nj, None, [1.0]))
        b = _eps(dn, ImageCondition(ci, nj, None, [1.0]))
        assert (a - b).abs().max() > 1e-3


def test_demo_and_demo_fast_paint_from_a_reference(tmp_path, images):
    for model in ("demo", "demo-fast"):
        out = tmp_path / model
        flags = [a if a != "tiny" else model for a in RIGS]
        r = cli("paint", "--out", str(out), *flags, "--reference", str(images["room"]), "--prompt", "")
        assert r.returncode == 0, r.stderr[-2000:]
        m = json.loads((out / "metrics.json").read_text())
        assert m["model"] == model and set(m["reference"]) >= {"double_bed", "room_frame"}
        assert "encoded by demo" in (out / "log.txt").read_text()


def test_the_demo_adapter_profile_applies_where_no_scale_was_given(tmp_path, images):
    base = ["paint", "--out", str(tmp_path / "run"), "--model", "demo", "--reference", str(images["room"]),
            "--dry-run", "--json"]
    d = json.loads(cli(*base).stdout)
    assert d["reference"]["adapter"] == "demo" and d["reference"]["scale"] == 2.0
    assert d["profile"]["applied"]["reference.scale"] == 2.0
    assert d["profile"]["applied"]["reference.instance_stage1"] == d["reference"]["instance_stage1"] == "none"
    d = json.loads(cli(*base, "--reference-scale", "1", "--set", "reference.instance_stage1=masked").stdout)
    assert d["reference"]["scale"] == 1.0 and "reference.scale" not in d["profile"]["applied"]
    assert "reference.instance_stage1" not in d["profile"]["applied"]
    # SDXL's adapter has no profile: the issue's masked stage 1, at diffusers' scale
    d = json.loads(cli("paint", "--out", str(tmp_path / "sx"), "--model", "sdxl-random", "--reference",
                       str(images["room"]), "--dry-run", "--json").stdout)
    assert d["reference"]["scale"] == 1.0 and not any(k.startswith("reference.") for k in d["profile"]["applied"])
    d = json.loads(cli("paint", "--out", str(tmp_path / "run"), "--model", "demo", "--dry-run", "--json").stdout)
    assert d["reference"] is None and "reference.scale" not in d["profile"]["applied"]
