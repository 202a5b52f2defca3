"""The pipeline's behaviour pinned: the sample room painted with `tiny` at a fixed seed and small settings, and
one edit of it, give the textures and metrics.json values recorded in tests/data/behaviour.json (timings,
fingerprints, memory and absolute paths aside).

A refactor keeps behaviour, so this test must pass unchanged across one. A change that is meant to change
results (a new default, a fixed bug) regenerates the record, and says why in its commit:

    python tests/test_behaviour.py --write

Every setting that a default change could move (merge, feather, phase boundaries) is pinned for `tiny`, so
that record holds the algorithms, not the defaults. The `demo` paint runs on what the demo model is given by
default (its profile), so it holds that the profile keeps the settings the demo model was measured with.

Bit for bit on a machine like the one that wrote the record. Another CPU (AVX-512 or not, another BLAS kernel)
rounds floats differently: metrics then move in the sixth or seventh digit, and a few texels by one level,
which changes every hash. So where a hash differs, the texture's 8 x 8 block means (also recorded) must agree
within half a level, and metrics agree to a relative 1e-5: a change of behaviour moves both far more. Checking
a refactor still means comparing before and after on one machine (the same run_both, two checkouts).

The commands run with the record's two torch threads (THREADS), whatever the suite's workers take: another
thread count rounds differently too.
"""
import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from test_edit import edit
from test_pipeline import metrics, paint

RECORD = Path(__file__).resolve().parent / "data" / "behaviour.json"
PINNED = ["--seed", "7", "--steps", "6", "--set", "texture.detail_exponent=32", "--set",
          "texture.border_feather_px=8", "--set", "sampler.phase_reference_res=1024",
          "--set", "sampler.mvis.first_end=0.9",
          "--set", "rigs.global_.views=3", "--set", "rigs.room.views=3", "--set", "rigs.furniture.views=3"]
VIEWS = ["--set", "rigs.global_.views=3", "--set", "rigs.room.views=3", "--set", "rigs.furniture.views=3"]
DEMO = ["--model", "demo", "--seed", "7", "--steps", "6", *VIEWS]
EDIT = ["--instance", "double_bed", "--seed", "9", "--strength", "0.6"]
# The torch threads the record was written with (the commands' OMP_NUM_THREADS).
THREADS = "2"
# Values that differ between two identical runs (or two folders), or that name the config's structure.
UNSTABLE = {"fingerprint", "time_s", "peak_mem_bytes", "profile_s", "time_breakdown", "edit_source", "source",
            "stage1_nfe_source"}


def _stable(v):
    if isinstance(v, dict):
        return {k: _stable(x) for k, x in v.items() if k not in UNSTABLE}
    if isinstance(v, list):
        return [_stable(x) for x in v]
    return v


def _blocks(img: np.ndarray, n: int = 8) -> str:
    """(H, W, C) uint8 -> its n x n block means, (n, n, C) in row order, as one line of numbers (levels, two
    decimals): one line of the record per texture."""
    h, w = img.shape[:2]
    x = img[: h - h % n, : w - w % n].astype(np.float64).reshape(n, h // n, n, w // n, -1).mean((1, 3))
    return " ".join(f"{v:.2f}" for v in x.ravel())


def capture(run: Path) -> dict:
    """What a run's behaviour is: each final texture's pixels (sha256, and 8 x 8 block means) and its
    metrics.json values."""
    out = {}
    for key, folder in (("textures", run / "textures"), ("stage1_textures", run / "stage1" / "textures")):
        imgs = {p.name: np.asarray(Image.open(p)) for p in sorted(folder.glob("*.png"))}
        out[key] = {k: hashlib.sha256(v.tobytes()).hexdigest() for k, v in imgs.items()}
        out[key + "_blocks"] = {k: _blocks(v) for k, v in imgs.items()}
    out["metrics"] = _stable(metrics(run))
    return out


def run_both(root: Path) -> dict:
    src = root / "paint"
    paint(src, *PINNED)
    edit(src, *EDIT, "--out", str(root / "edit"))
    paint(root / "demo", *DEMO)
    return {"paint": capture(src), "edit": capture(root / "edit"), "demo": capture(root / "demo")}


def test_paint_and_edit_match_the_recorded_behaviour(tmp_path, monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", THREADS)
    want = json.loads(RECORD.read_text())
    got = run_both(tmp_path)
    for what in ("paint", "edit", "demo"):
        for key in ("textures", "stage1_textures"):
            assert got[what][key].keys() == want[what][key].keys(), (what, key)
            for name, digest in want[what][key].items():
                if got[what][key][name] != digest:           # another CPU's rounding, or a change (docstring)
                    a, b = (np.array(d[what][key + "_blocks"][name].split(), float) for d in (want, got))
                    assert a.shape == b.shape and np.abs(a - b).max() <= 0.5, (what, key, name,
                                                                                float(np.abs(a - b).max()))
        # Only keys the record has (at every depth): new metrics may be added freely, none may change value.
        _holds(want[what]["metrics"], got[what]["metrics"], what)


def _holds(want, got, where):
    if isinstance(want, dict):
        assert isinstance(got, dict), where
        for k, v in want.items():
            assert k in got, f"{where}.{k}"
            _holds(v, got[k], f"{where}.{k}")
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), where
        for i, (a, b) in enumerate(zip(want, got)):
            _holds(a, b, f"{where}[{i}]")
    elif isinstance(want, float) and not isinstance(got, bool) and isinstance(got, (int, float)):
        assert got == pytest.approx(want, rel=1e-5, abs=1e-9), (where, got, want)
    else:
        assert got == want, (where, got, want)


def test_only_the_run_folder_module_spells_its_files():
    """One owner of the run folder's layout: no other module of the package names its bookkeeping files."""
    root = Path(__file__).resolve().parents[1] / "roompainter"
    for p in sorted(root.rglob("*.py")):
        if p.name == "runs.py" and p.parent == root:
            continue
        text = p.read_text()
        for name in ("metrics.json", "run.json", "done.json"):
            assert name not in text, f"{p.relative_to(root)} spells {name}"


if __name__ == "__main__" and "--write" in sys.argv:
    import os
    import tempfile

    os.environ["OMP_NUM_THREADS"] = THREADS
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    with tempfile.TemporaryDirectory() as d:
        RECORD.write_text(json.dumps(run_both(Path(d)), indent=1, sort_keys=True) + "\n")
    print(f"wrote {RECORD}")
