import numpy as np

from roompainter.cameras import Camera, furniture_rig, global_rig, room_rig
from roompainter.config import RigsConfig
from roompainter.scene import sample_room
from conftest import furnished_fixture_room


def _project(cam, p):
    q = cam.mvp() @ np.append(p, 1.0)
    return q[:3] / q[3]


def test_camera_matrices():
    cam = Camera(eye=[0, 1, 3], target=[0, 1, 0], fov_y=np.radians(60), width=640, height=480)
    assert np.allclose(_project(cam, cam.target)[:2], 0)
    right = _project(cam, np.array([0.5, 1, 0]))
    up = _project(cam, np.array([0, 1.5, 0]))
    assert right[0] > 0 and abs(right[1]) < 1e-9 and up[1] > 0
    # A point at the top edge of the vertical FOV lands on NDC y = 1.
    top = _project(cam, np.array([0, 1 + 3 * np.tan(np.radians(30)), 0]))
    assert np.isclose(top[1], 1.0)
    near = _project(cam, cam.eye + cam.forward * cam.near)
    assert np.isclose(near[2], -1.0)


def test_global_rig_is_the_papers():
    s = sample_room()
    rig = global_rig(s)
    assert len(rig) == 6 and rig.related[0] == [0, 5, 1] and rig.related[3] == [3, 2, 4]
    b = s.room_bounds
    centre = (b[0] + b[1]) / 2
    radius = 0.5 * min(b[1, 0] - b[0, 0], b[1, 2] - b[0, 2])
    for c in rig.cameras:
        assert np.allclose(c.target[[0, 2]], centre[[0, 2]])
        d = np.linalg.norm((c.eye - c.target)[[0, 2]])
        assert d <= radius + 1e-6 and d > 0.3 * radius
        assert (c.eye > b[0]).all() and (c.eye < b[1]).all()


def test_room_rig():
    rig = room_rig(sample_room())
    assert len(rig) == 12 and rig.all_related and rig.instance == "room_frame"
    assert all(np.isclose(c.fov_y, np.radians(80)) for c in rig.cameras)


def test_decoupled_furniture_rig_is_the_papers():
    """Stage 2's default rig: 9 cameras at exactly 0.95 x the diagonal, looking at the centre with the
    configured FOV, also for pieces against a wall (wardrobe, bed headboard, desk) and in the fixture room,
    where a camera kept inside the room would have to come closer."""
    cfg = RigsConfig()
    cfg.furniture.fov_deg = 50.0
    for s in (sample_room(), furnished_fixture_room()):
        lo, hi = s.room_bounds
        outside = 0
        for inst in s.furniture:
            rig = furniture_rig(s, inst, cfg)
            assert len(rig) == 9 and rig.all_related and rig.instance == inst.name
            for c in rig.cameras:
                assert np.isclose(np.linalg.norm(c.eye - inst.center), 0.95 * inst.diagonal)
                assert np.allclose(c.target, inst.center) and np.isclose(c.fov_y, np.radians(50.0))
                outside += int(not ((c.eye > lo) & (c.eye < hi)).all())
            elev = sorted(np.degrees(c.azimuth_elevation(inst.center)[1]) for c in rig.cameras)
            assert np.allclose(elev[:8], cfg.furniture.ring_elevation_deg) and np.isclose(elev[8], 70.0)
        # Nothing pulled them in: some stand outside the room's walls, which stage 2 does not draw.
        assert outside > 0


def test_furniture_rig_in_scene_context_stays_inside_room():
    s = sample_room()
    cfg = RigsConfig()
    for inst in s.furniture:
        rig = furniture_rig(s, inst, cfg, decoupled=False)
        assert len(rig) == 9 and rig.all_related and rig.instance == inst.name
        b = s.room_bounds
        for c in rig.cameras:
            d = np.linalg.norm(c.eye - inst.center)
            assert d <= 0.95 * inst.diagonal + 1e-6
            assert (c.eye >= b[0]).all() and (c.eye <= b[1]).all()
            assert np.allclose(c.target, inst.center)
        elev = [c.azimuth_elevation(inst.center)[1] for c in rig.cameras]
        assert max(elev) > np.radians(60) and min(elev) > 0   # sees the top and the sides


def test_unobstructed_furniture_rig_uses_full_distance():
    s = sample_room()
    bed = s.instances[s.index("double_bed")]
    rig = furniture_rig(s, bed, decoupled=False)
    d = [np.linalg.norm(c.eye - bed.center) for c in rig.cameras]
    assert np.isclose(max(d), 0.95 * bed.diagonal)


def test_rigs_on_fixture_room():
    s = furnished_fixture_room()
    for inst in s.furniture:
        rig = furniture_rig(s, inst, decoupled=False)
        assert len(rig) == 9
        assert all(np.isfinite(c.eye).all() for c in rig.cameras)


def test_fill_views_see_what_the_room_rig_misses(sample_unwrapped):
    """Stage 2's hole-filling views in the "scene" context: inside the room, aimed at room-frame surface that
    no room-rig view sees past the furniture. (Decoupled, the room rig alone sees it: tests/test_stage2.py.)"""
    from roompainter.config import Config
    from roompainter.render import make_rasterizer
    from roompainter.sampling.fill_views import add_fill_views
    from roompainter.sampling.mvrs import instance_rig
    from roompainter.texture import Projector

    scene = sample_unwrapped
    rast = make_rasterizer(scene, "gl", "cpu")
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    cfg = Config()
    cfg.stage2.context = "scene"
    decoupled = False
    k = next(i for i, inst in enumerate(scene.instances) if inst.is_room_frame)
    rig = room_rig(scene, cfg.rigs, 128, decoupled=decoupled)
    filled = add_fill_views(rig, scene, k, rast, maps, sizes, cfg)
    assert len(rig) < len(filled) <= len(rig) + cfg.rigs.fill.max_views
    assert filled.cameras[:len(rig)] == rig.cameras and filled.all_related
    lo, hi = scene.room_bounds
    for c in filled.cameras[len(rig):]:
        assert ((c.eye > lo) & (c.eye < hi)).all()

    def seen(cams):
        p = Projector(rast.gbuffers(cams, [k] if decoupled else None), cams, maps, sizes, cfg.texture, {k})
        return set(p.texels.texel[p.texels.weight > 0].tolist())
    before, after = seen(rig.cameras), seen(filled.cameras)
    assert before < after and len(after - before) > 0.01 * len(before)
    # The pipeline's stage-2 rig is the same, and the paper's rig comes back with max_views = 0.
    assert len(instance_rig(scene, k, cfg, 128, rast, maps, sizes)) == len(filled)
    cfg.rigs.fill.max_views = 0
    assert len(instance_rig(scene, k, cfg, 128, rast, maps, sizes)) == len(rig)
    # Fill views go only to the contexts rigs.fill.contexts names (by default "scene", not the decoupled one).
    cfg.rigs.fill.max_views = 4
    cfg.rigs.fill.contexts = ["instance"]
    assert len(instance_rig(scene, k, cfg, 128, rast, maps, sizes)) == len(rig)
    assert Config().rigs.fill.contexts == ["scene"]
