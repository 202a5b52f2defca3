"""One owner of the run folder's layout (runs.py): no other module of the package spells a run file's name or the
pattern of one (a view's, a preview's, an instance's texture), so that moving a file is a change to runs.py alone.

`config.json` and `contact.png` are left out: diffusers' model folders have a config.json, and
`roompainter-gl render-buffers` writes a contact.png into a folder of its own.
"""
import re
from pathlib import Path

from roompainter import runs

ROOT = Path(__file__).resolve().parents[1] / "roompainter"
NAMES = [runs.RUN, runs.METRICS, runs.PROGRESS, runs.LOG, runs.GLB, runs.OBJ, runs.MTL, runs.FRONT3D,
         runs.VERTEX_MAP, runs.CAMERAS, runs.STAGE1_PAINTED, "done.json", "painted.npz", "cameras.json"]
PATTERNS = [r"view\{[^}]*\}\.png", r"preview\{", r"preview\*", r"textures/\{", r"instances/\{", r"pbr/\{",
            r"reference/\{", r"f\"[^\"]*\{texture_name\("]


def offenders() -> list[str]:
    out = []
    for p in sorted(ROOT.rglob("*.py")):
        if p == ROOT / "runs.py":
            continue
        for i, line in enumerate(p.read_text().splitlines(), 1):
            for name in NAMES:
                if name in line:
                    out.append(f"{p.relative_to(ROOT)}:{i} spells {name}")
            for pat in PATTERNS:
                if re.search(pat, line):
                    out.append(f"{p.relative_to(ROOT)}:{i} spells a run file pattern ({pat}): {line.strip()}")
    return out


def test_only_the_run_folder_module_spells_its_files_and_patterns():
    bad = offenders()
    assert not bad, "\n".join(bad)


def test_the_check_finds_a_pattern(tmp_path, monkeypatch):
    """The check itself: a module that builds a preview's name is found."""
    fake = tmp_path / "roompainter"
    fake.mkdir()
    (fake / "runs.py").write_text("")
    (fake / "other.py").write_text('name = f"preview{i:02d}.png"\nother = "metrics.json"\n')
    monkeypatch.setattr(__import__(__name__), "ROOT", fake)
    bad = offenders()
    assert len(bad) == 3 and "other.py:1" in bad[0] and "metrics.json" in bad[-1]


def test_an_npz_of_the_run_reads_back_bit_for_bit_with_its_floats_stored(tmp_path):
    """files.atomic_npz: what np.load gives back is the arrays as given (floats, bools, ints, text, scalars);
    float arrays are stored (they deflate poorly and slowly), the rest deflated; a damaged one is a one-line
    DamagedFileError."""
    import zipfile

    import numpy as np
    import pytest

    from roompainter.errors import DamagedFileError
    from roompainter.files import atomic_npz, read_npz

    g = np.random.default_rng(0)
    arrays = {"texels": g.random((4096, 3), dtype=np.float32), "painted": g.random(4096) > 0.5,
              "faces": np.arange(4096, dtype=np.int64), "prompts": np.array(["a", "bc"]), "time_s": np.float64(1.5)}
    f = tmp_path / "x.npz"
    atomic_npz(f, **arrays)
    z = read_npz(f, tuple(arrays))
    for k, v in arrays.items():
        assert z[k].dtype == np.asarray(v).dtype and np.array_equal(z[k], v), k
    with zipfile.ZipFile(f) as zf:
        how = {i.filename: i.compress_type for i in zf.infolist()}
    assert how["texels.npy"] == zipfile.ZIP_STORED and how["time_s.npy"] == zipfile.ZIP_STORED
    assert how["painted.npy"] == how["faces.npy"] == how["prompts.npy"] == zipfile.ZIP_DEFLATED
    assert not list(tmp_path.glob(".*"))                  # no temporary file left behind
    f.write_bytes(f.read_bytes()[:1000])
    with pytest.raises(DamagedFileError, match="x.npz"):
        read_npz(f, tuple(arrays))
