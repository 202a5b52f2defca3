"""Shared test fixtures: the real meshes in tests/data (sources and licences in its README) and a furnished room
assembled from them."""
from __future__ import annotations

import os
import select
from pathlib import Path

import pytest
import torch

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = Path(os.environ.get("ROOMPAINTER_FIXTURES", ROOT / "tests" / "data"))
MESH_FIXTURES = ["simple_room.glb", "chair.glb", "kitchen_counter.glb", "fridge_body.glb", "chair_model.obj"]

# Under pytest-xdist (the README's test command runs one worker a core) each worker, and every command a test
# starts, takes one torch thread: workers with a thread a core each would oversubscribe the cores.
if os.environ.get("PYTEST_XDIST_WORKER"):
    os.environ["OMP_NUM_THREADS"] = "1"
    torch.set_num_threads(1)
else:
    torch.set_num_threads(min(2, os.cpu_count() or 1))


def fixture(name: str) -> Path:
    p = FIXTURES / name
    # The meshes are part of the repository: a missing one is a broken checkout, not a reason to skip.
    assert p.exists(), f"test mesh {p} is missing (tests/data/README.md lists them)"
    return p


@pytest.fixture(autouse=True)
def _atlas_cache(tmp_path_factory, monkeypatch):
    # One atlas cache per test session, never the user's.
    monkeypatch.setenv("ROOMPAINTER_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def furnished_fixture_room():
    """simple_room.glb with the chair, the kitchen counter and the fridge standing on its floor."""
    from roompainter.scene.compose import fixture_room

    fixture("simple_room.glb")
    return fixture_room(FIXTURES)


@pytest.fixture(scope="session")
def sample_unwrapped(tmp_path_factory):
    from roompainter.atlas import unwrap_scene
    from roompainter.config import AtlasConfig
    from roompainter.scene import sample_room

    return unwrap_scene(sample_room(), AtlasConfig(cache_dir=str(tmp_path_factory.mktemp("atlas")), max_size=512))


@pytest.fixture(scope="session")
def sample_gl(sample_unwrapped):
    """(scene, GL rasterizer, texel maps, texture sizes) of the unwrapped sample room."""
    from roompainter.render import make_rasterizer

    scene = sample_unwrapped
    rast = make_rasterizer(scene, "gl", "cpu")
    return scene, rast, rast.texel_maps(), [int(i.texture_size or 0) for i in scene.instances]


def pytest_sessionfinish(session, exitstatus):
    """With ROOMPAINTER_FAIL_ON_SKIP=1 (CI sets it), a skipped test fails the run: CI installs every system
    program the suite needs, so a skip there means a test silently stopped checking anything."""
    if not os.environ.get("ROOMPAINTER_FAIL_ON_SKIP") or exitstatus != 0:
        return
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter else []
    if skipped:
        reporter.write_line(f"ROOMPAINTER_FAIL_ON_SKIP: {len(skipped)} tests skipped; failing the run", red=True)
        session.exitstatus = 1


@pytest.fixture(scope="module")
def browser():
    """A headless Chromium (Debian's, driven by Playwright; nothing downloaded), one per test module."""
    from playwright.sync_api import sync_playwright

    from test_serve import CHROMIUM, CHROMIUM_ARGS

    assert CHROMIUM, "Debian's chromium is not installed (apt-get install chromium)"
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


def one_line_error(r, *words) -> str:
    """Assert that a finished command (subprocess.run's result) failed with one line on stderr, no traceback, and
    that line holding each of `words`; return the line."""
    lines = [ln for ln in r.stderr.strip().splitlines() if ln.strip()]
    assert r.returncode != 0, r.stderr[-2000:]
    assert "Traceback" not in r.stderr, r.stderr[-3000:]
    assert len(lines) == 1, r.stderr[-2000:]
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


def readline(stream, timeout: float = 120.0) -> str:
    """The next line a child process writes to `stream` (a text pipe), or an assertion error after `timeout`
    seconds: a child that never writes must fail the test, not hang the suite."""
    ready, _, _ = select.select([stream], [], [], timeout)
    assert ready, f"no line from the child process in {timeout:g} s"
    return stream.readline()
