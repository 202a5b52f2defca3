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


def test_rigs_on_fixture_room():
    s = furnished_fixture_room()
    for inst in s.furniture:
        rig = furniture_rig(s, inst)
        assert len(rig) == 9
        assert all(np.isfinite(c.eye).all() for c in rig.cameras)


def test_view_words_come_from_the_front_that_placed_the_cameras(tmp_path):
    """On a GLB scene without fronts (only 3D-FRONT pieces carry one), each piece's first camera faces the side
    turned to the room centre, and its prompt reads "front view"; the words agree with the cameras' azimuths
    about that front all round the rig. (Measured from world +Z, as before, a wardrobe's front camera read
    "rear view".)"""
    import math

    from roompainter.cameras import piece_front
    from roompainter.config import Config
    from roompainter.diffusion.prompts import direction_word
    from roompainter.sampling.mvrs import instance_prompts, instance_rig
    from roompainter.scene import load_scene

    glb = tmp_path / "room.glb"
    _export_glb(sample_room(), glb)
    cfg = Config()
    s = load_scene(str(glb), cfg.scene)
    assert s.furniture and all(i.front is None for i in s.furniture)
    turned = 0
    for inst in s.furniture:
        k = s.index(inst.name)
        rig = instance_rig(s, k, cfg, 64)
        prompts = instance_prompts(s, k, rig, "A Chinese style bedroom")
        assert prompts[0].endswith(", front view"), (inst.name, prompts[0])
        front = piece_front(s, inst)
        for c, text in zip(rig.cameras, prompts):
            az, el = c.azimuth_elevation(inst.center, front)
            assert text.endswith(f", {direction_word(c, inst.center, front)} view")
            if math.degrees(el) < 60:
                want = "front" if abs(math.degrees(az)) <= 22.5 else None
                assert want is None or text.endswith("front view")
        # The old words (from world +Z) differ for pieces that do not face +Z.
        turned += direction_word(rig.cameras[0], inst.center, None) != "front"
    assert turned > 0


def _export_glb(scene, path):
    import trimesh

    ts = trimesh.Scene()
    for inst in scene.instances:
        ts.add_geometry(trimesh.Trimesh(inst.vertices, inst.faces, process=False), node_name=inst.name,
                        geom_name=inst.name)
    ts.export(path)


def test_a_piece_with_an_exposed_underside_gets_a_view_from_below_where_asked():
    """rigs.furniture.underside_views (beyond the paper; 0 by default): the fixture kitchen's table top (Cube.002,
    half its area facing down, a metre above the floor) gets one more camera, below it, which sees its underside;
    the paper's rig shows none of it. A piece standing on the floor (the sample room's wardrobe) gets none."""
    from roompainter.cameras import underside_share
    from roompainter.render import make_rasterizer

    s = furnished_fixture_room()
    floor = float(s.room_bounds[0][1])
    k = next(i for i, inst in enumerate(s.instances) if inst.name == "Cube.002")
    top = s.instances[k]
    assert underside_share(top, floor, 0.1) > 0.4
    cfg = RigsConfig()
    paper = furniture_rig(s, top, cfg, 64)
    cfg.furniture.underside_views = 1
    rig = furniture_rig(s, top, cfg, 64)
    assert len(paper) == 9 and len(rig) == 10 and rig.all_related
    below = rig.cameras[-1]
    assert below.eye[1] < top.center[1]
    assert np.isclose(np.degrees(below.azimuth_elevation(top.center)[1]), cfg.furniture.underside_elevation_deg)
    assert np.isclose(np.linalg.norm(below.eye - top.center), 0.95 * top.diagonal)
    rast = make_rasterizer(s, "torch", "cpu")

    def underside_pixels(r):
        gb = rast.gbuffers(r.cameras, [k])
        return int((gb.mask & (gb.normal[..., 1] < -0.5)).sum())

    assert underside_pixels(paper) == 0 and underside_pixels(rig) > 200
    room = sample_room()
    wardrobe = next(i for i in room.furniture if i.name == "wardrobe")
    assert underside_share(wardrobe, float(room.room_bounds[0][1]), 0.1) < 0.01
    assert len(furniture_rig(room, wardrobe, cfg)) == 9
