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


def _grid_piece(n: int = 20):
    """A bent n x n grid (a chair back, 2 n^2 triangles) whose UVs are a clean atlas of the unit square."""
    from roompainter.scene.model import Instance

    g = np.linspace(0, 1, n + 1)
    u, v = np.meshgrid(g, g)
    uv = np.stack([u.ravel(), v.ravel()], 1).astype(np.float32)
    xyz = np.stack([u.ravel(), v.ravel(), 0.2 * np.sin(3 * u.ravel())], 1).astype(np.float32)
    q = (np.arange(n)[None, :] + (n + 1) * np.arange(n)[:, None]).ravel()
    faces = np.concatenate([np.stack([q, q + 1, q + n + 2], 1), np.stack([q, q + n + 2, q + n + 1], 1)])
    return Instance("chair_back", "chair", xyz, faces.astype(np.int32), uv=uv)


def test_auto_keeps_authored_uvs_with_a_few_zero_area_faces():
    """A 3D-FRONT-style piece: a clean atlas plus 3 faces whose UVs collapse to a point (0.4% of the faces)."""
    from dataclasses import replace
    inst = _grid_piece()
    extra = np.array([[0, 0, 1], [1, 0, 1], [0, 1, 1.2]] * 3, np.float32)   # 3 real triangles in 3D ...
    v = np.concatenate([inst.vertices, extra])
    uv = np.concatenate([inst.uv, np.full((9, 2), 0.5, np.float32)])         # ... with no UV area at all
    f = np.concatenate([inst.faces, len(inst.vertices) + np.arange(9).reshape(3, 3)]).astype(np.int32)
    inst = replace(inst, vertices=v, faces=f, uv=uv)
    cfg = AtlasConfig(cache=False, texels_per_metre=128)
    out = atlas.unwrap(inst, cfg)
    assert out.uvs["used"] == "kept" and "3 faces of zero UV area" in out.uvs["why"], out.uvs
    assert np.array_equal(out.uv, inst.uv) and np.array_equal(out.faces, inst.faces) and out.vertex_map is None
    assert out.uvs["degenerate"] == pytest.approx(3 / len(f), abs=1e-6)
    # Texture size follows the kept UVs' density: 128 texels/m over a unit of UV square per ~1.1 m^2.
    assert out.texture_size == atlas._round_size(np.sqrt(inst.area / 1.0) * 128, cfg)
    # "unwrap" always runs xatlas, and records the map back to the input's vertices.
    fresh = atlas.unwrap(inst, AtlasConfig(cache=False, uvs="unwrap"))
    assert fresh.uvs["used"] == "unwrapped" and len(fresh.vertex_map) == len(fresh.vertices)
    assert np.allclose(fresh.vertices, inst.vertices[fresh.vertex_map])


def test_auto_unwraps_mirrored_and_tiling_uvs():
    from dataclasses import replace
    inst = _grid_piece()
    # Mirrored: the right half's UVs fold onto the left half's charts.
    uv = inst.uv.copy()
    uv[:, 0] = 0.5 - np.abs(uv[:, 0] - 0.5)
    out = atlas.unwrap(replace(inst, uv=uv), AtlasConfig(cache=False))
    assert out.uvs["used"] == "unwrapped" and "overlaps" in out.uvs["why"] and out.uvs["overlap"] > 0.4
    # Tiling: UVs over three unit tiles.
    out = atlas.unwrap(replace(inst, uv=inst.uv * 3), AtlasConfig(cache=False))
    assert out.uvs["used"] == "unwrapped" and "tiles" in out.uvs["why"]
    # Wholly inside one other tile: shifted into [0, 1] and kept.
    out = atlas.unwrap(replace(inst, uv=inst.uv * 0.9 + np.float32(2.0)), AtlasConfig(cache=False))
    assert out.uvs["used"] == "kept" and out.uv.min() >= 0 and out.uv.max() <= 1
    # Density far from the target (a 1 m piece on a 1/100 of the UV square, clamped at max_size).
    out = atlas.unwrap(replace(inst, uv=inst.uv * 0.01), AtlasConfig(cache=False))
    assert out.uvs["used"] == "unwrapped" and "density" in out.uvs["why"]


def test_uv_coverage_counts_shared_edges_once():
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    for size in (7, 64, 128):       # diagonals through texel centres (odd and even sizes)
        c = atlas.uv_coverage(uv, np.array([[0, 1, 2], [0, 2, 3]]), size)
        assert c.min() == 1 and c.max() == 1
        c = atlas.uv_coverage(uv, np.array([[0, 1, 2], [2, 1, 0]]), size)     # the same triangle twice
        assert c.max() == 2


def test_too_large_to_unwrap_is_refused():
    from roompainter.errors import SceneError
    from roompainter.scene.model import Scene
    inst = _grid_piece()
    with pytest.raises(SceneError, match="chair_back.*too many to unwrap.*UVs of its own"):
        atlas.unwrap_scene(Scene([inst], source="big.glb"),
                           AtlasConfig(cache=False, uvs="unwrap", max_unwrap_triangles=100))


def test_keep_uvs_keeps_any_single_tile(tmp_path):
    from roompainter.scene import load_scene
    s = load_scene(fixture("fridge_body.glb"))
    inst = s.instances[0]
    kept = atlas.unwrap(inst, AtlasConfig(cache_dir=str(tmp_path), uvs="keep"))
    assert kept.uvs["used"] == "kept" and np.allclose(kept.uv, inst.uv)
    auto = atlas.unwrap(inst, AtlasConfig(cache_dir=str(tmp_path)))
    assert auto.uvs["used"] == "unwrapped" and auto.uv.min() >= 0 and auto.uv.max() <= 1


def test_process_pool_unwraps_the_same_atlases(tmp_path, monkeypatch):
    """Instances that xatlas must unwrap run in a pool of processes: the same atlases as one by one, cached."""
    s = sample_room()
    one = atlas.unwrap_scene(s, AtlasConfig(cache=False, max_size=256, workers=1))
    monkeypatch.setattr(atlas, "POOL_MIN_TRIANGLES", 0)
    cfg = AtlasConfig(cache_dir=str(tmp_path), max_size=256, workers=2)
    pooled = atlas.unwrap_scene(s, cfg)
    for a, b in zip(one, pooled):
        assert np.array_equal(a.uv, b.uv) and np.array_equal(a.faces, b.faces)
        assert np.array_equal(a.vertex_map, b.vertex_map) and a.uvs == b.uvs
    assert len(list(tmp_path.glob("*.npz"))) == len(s)
