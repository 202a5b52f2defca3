import numpy as np
import pytest

import roompainter.atlas as atlas
from roompainter.config import AtlasConfig
from roompainter.scene import sample_room
from conftest import fixture


def test_unwrap_keeps_faces_and_fills_unit_square(tmp_path):
    cfg = AtlasConfig(cache_dir=str(tmp_path), max_size=1024)
    s = sample_room()
    u = atlas.unwrap_scene(s, cfg)
    for a, b in zip(s, u):
        assert b.faces.shape == a.faces.shape
        assert np.allclose(a.vertices[a.faces], b.vertices[b.faces])       # same triangles, same order
        assert b.uv.min() >= 0 and b.uv.max() <= 1
        assert cfg.min_size <= b.texture_size <= cfg.max_size
        t = b.uv[b.faces]
        area = np.abs((t[:, 1, 0] - t[:, 0, 0]) * (t[:, 2, 1] - t[:, 0, 1])
                      - (t[:, 2, 0] - t[:, 0, 0]) * (t[:, 1, 1] - t[:, 0, 1])) / 2
        assert (area > 0).mean() > 0.99


def test_texture_size_follows_density():
    cfg = AtlasConfig(texels_per_metre=100, min_size=64, max_size=4096, size_multiple=64)
    assert atlas.texture_size_for(0.0, cfg) == 64
    small, big = atlas.texture_size_for(1.0, cfg), atlas.texture_size_for(16.0, cfg)
    assert big in (4 * small - 64, 4 * small, 4 * small + 64) and big % 64 == 0
    assert atlas.texture_size_for(1e6, cfg) == 4096


def test_cache_skips_xatlas(tmp_path, monkeypatch):
    cfg = AtlasConfig(cache_dir=str(tmp_path), max_size=512)
    s = sample_room()
    first = atlas.unwrap_scene(s, cfg)
    assert len(list(tmp_path.glob("*.npz"))) == len(s)

    def boom(*a, **k):
        raise AssertionError("xatlas ran on a cached mesh")

    monkeypatch.setattr(atlas, "_xatlas", boom)
    second = atlas.unwrap_scene(s, cfg)
    for a, b in zip(first, second):
        assert np.array_equal(a.uv, b.uv) and np.array_equal(a.faces, b.faces)
    # A different mesh is not served from the cache.
    s.instances[1].vertices = s.instances[1].vertices * 1.01
    with pytest.raises(AssertionError, match="cached"):
        atlas.unwrap_scene(s, cfg)


def test_keep_existing_uvs(tmp_path):
    from roompainter.scene import load_scene
    s = load_scene(fixture("chair.glb"))
    inst = s.instances[0]
    assert inst.uv is not None
    kept = atlas.unwrap(inst, AtlasConfig(cache_dir=str(tmp_path), keep_existing_uvs=True))
    if atlas._valid_uv(inst):
        assert np.array_equal(kept.uv, inst.uv)
    fresh = atlas.unwrap(inst, AtlasConfig(cache_dir=str(tmp_path)))
    assert fresh.uv.min() >= 0 and fresh.uv.max() <= 1
