import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_shaders_found_from_checkout():
    from roompainter.render.gl import shader_source
    assert "#version 330" in shader_source("gbuffer.frag")


def test_wheel_ships_shaders_and_packages(tmp_path):
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                        str(tmp_path), str(ROOT)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-1000:]
    (whl,) = tmp_path.glob("roompainter-*.whl")
    names = set(zipfile.ZipFile(whl).namelist())
    for s in ["gbuffer.vert", "gbuffer.frag", "background.vert", "background.frag", "uvspace.vert", "uvspace.frag",
              "uvclear.frag"]:
        assert f"roompainter/shaders/{s}" in names
    for mod in ["roompainter/diffusion/models.py", "roompainter/sampling/mvis.py", "roompainter/sampling/mvrs.py",
                "roompainter/cli/main.py", "roompainter/scene/sample.py", "roompainter/web/app.py",
                "roompainter/blender/__init__.py", "roompainter/blender/blender_manifest.toml",
                "roompainter/weights/demo_adapter/ip_adapter.safetensors",
                "roompainter/weights/demo_adapter/image_encoder.safetensors",
                "roompainter/weights/demo_adapter/roompainter.json"]:
        assert mod in names
    entry = next(n for n in names if n.endswith("entry_points.txt"))
    text = zipfile.ZipFile(whl).read(entry).decode()
    assert "roompainter = roompainter.cli.main:main" in text and "roompainter-gl = roompainter.cli.gl:main" in text
