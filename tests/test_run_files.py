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
