import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image


def _cli(*args, env):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.gl", *args], capture_output=True, text=True,
                          env=env, timeout=300)


def test_view_without_display_says_so():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = _cli("view", env=env)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode != 0 and len(lines) == 1 and "display" in lines[0] and "Traceback" not in r.stderr


def test_view_under_xvfb(tmp_path):
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb)")
    pytest.importorskip("glfw", reason="glfw is not installed (pip install 'roompainter[viewer]')")
    display = f":{100 + os.getpid() % 400}"
    xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(50):
            if os.path.exists(f"/tmp/.X11-unix/X{display[1:]}"):
                break
            time.sleep(0.1)
        env = dict(os.environ, DISPLAY=display)
        shot = tmp_path / "shot.png"
        r = _cli("view", "--frames", "3", "--res", "128", "--screenshot", str(shot), env=env)
        assert r.returncode == 0, r.stderr
        img = np.asarray(Image.open(shot))
        assert img.shape == (128, 128, 3)
        assert img.std() > 10          # a rendered room, not a blank window
    finally:
        xvfb.terminate()
        xvfb.wait(timeout=10)
