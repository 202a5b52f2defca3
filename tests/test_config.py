import json
import re

import pytest

from roompainter.config import Config
from roompainter.errors import ConfigError


def test_defaults_are_the_papers():
    c = Config()
    s = c.sampler
    assert (s.steps, s.train_timesteps) == (50, 1000)
    assert (s.guidance_start, s.guidance_end, s.controlnet_scale) == (10.0, 7.0, 1.0)
    assert (c.texture.exp_start, c.texture.exp_end) == (1.0, 6.0)
    assert (s.mvis.first_end, s.mvis.integrate_end, s.mvis.alternate_end) == (0.9, 0.5, 0.3)
    assert (s.mvrs.first_end, s.mvrs.integrate_end, s.mvrs.alternate_end) == (0.8, 0.5, 0.3)
    assert s.sigma == 0.01
    r = c.rigs
    assert (r.global_.views, r.global_.radius_fraction, r.global_.neighbours) == (6, 0.5, 1)
    assert (r.room.views, r.room.fov_deg) == (12, 80.0)
    assert (r.furniture.views, r.furniture.distance_factor) == (9, 0.95)


def test_save_load_roundtrip(tmp_path):
    c = Config()
    c.override(["rigs.global.views=8", "sampler.steps=20", "texture.background=[0.5,0.5,0.5]",
                "sampler.attention=false", "prompt=A Japanese style bedroom"])
    assert c.rigs.global_.views == 8 and c.sampler.attention is False
    p = tmp_path / "c.json"
    c.save(p)
    d = Config.load(p)
    assert d.to_dict() == c.to_dict()
    assert d.texture.background == (0.5, 0.5, 0.5)


def test_partial_toml(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('seed = 7\n[sampler]\nsteps = 12\n[rigs.furniture]\nviews = 5\n')
    c = Config.load(p)
    assert (c.seed, c.sampler.steps, c.rigs.furniture.views) == (7, 12, 5)
    assert c.sampler.guidance_start == 10.0


@pytest.mark.parametrize("bad", ["sampler.nope=1", "sampler=3", "sampler.steps=many", "steps"])
def test_bad_overrides_are_one_line_errors(bad):
    with pytest.raises(ConfigError) as e:
        Config().override([bad])
    assert "\n" not in str(e.value)


def test_bad_file(tmp_path):
    p = tmp_path / "c.json"
    p.write_text("{nope")
    with pytest.raises(ConfigError):
        Config.load(p)
    p.write_text(json.dumps({"sampler": {"bogus": 1}}))
    with pytest.raises(ConfigError, match="sampler.bogus"):
        Config.load(p)


@pytest.mark.parametrize("bad, says", [("sampler.steps=0", "sampler.steps"), ("render.res=-8", "render.res"),
                                       ("rigs.furniture.fov_deg=180", "rigs.furniture.fov_deg"),
                                       ("sampler.mvrs.first_end=0.4", "phase boundaries"),
                                       ("rigs.far=0.01", "rigs.far"), ("atlas.max_size=64", "atlas.max_size"),
                                       ("render.backend=vulkan", "render.backend"),
                                       ("pbr.consensus=instance", "pbr.consensus")])
def test_validate_names_the_bad_key(bad, says):
    assert Config().validate() is not None            # the paper's defaults are valid
    with pytest.raises(ConfigError, match=re.escape(says)) as e:
        Config().override([bad]).validate()
    assert "\n" not in str(e.value)


def test_a_models_profile_fills_only_what_the_user_left(tmp_path):
    """A model's profile (the demo model's guidance, merge, feather and phases) replaces the paper's defaults
    where nothing was given: the guidance pair and the two-band merge as groups, other keys one by one, never a
    value that a file, an override, a flag or code gave; each key says where its value came from."""
    import copy

    rec = {"sampler.guidance_start": 5.0, "sampler.guidance_end": 3.5, "texture.border_feather_px": 8.0,
           "texture.detail_exponent": 32.0, "texture.detail_sigma_px": 1.5}
    c = Config()
    assert c.apply_profile(rec) == rec
    assert (c.sampler.guidance_start, c.sampler.guidance_end, c.texture.border_feather_px) == (5.0, 3.5, 8.0)
    assert c.source("sampler.guidance_end") == "profile" and not c.given("sampler.guidance_end")
    assert c.apply_profile(rec) == rec                                                   # again
    # An override of either guidance value keeps the config's pair whole (no 5 -> 8 mixture); the other keys apply.
    d = Config().override(["sampler.guidance_end=8"])
    assert d.given("sampler.guidance_end") and not d.given("sampler.guidance_start")
    got = d.apply_profile(rec)
    assert "sampler.guidance_start" not in got and got["texture.border_feather_px"] == 8.0
    assert (d.sampler.guidance_start, d.sampler.guidance_end) == (10.0, 8.0)
    assert d.source("sampler.guidance_end") == "--set"
    assert copy.deepcopy(d).given("sampler.guidance_end")          # a batch copies its base config this way
    # The two-band merge is a group too: a user's sigma keeps the paper's one-band merge.
    g = Config().override(["texture.detail_sigma_px=3"])
    assert "texture.detail_exponent" not in g.apply_profile(rec) and g.texture.detail_exponent == 0.0
    # A file that names the paper's value counts as given; so does a value set in code; a flag says its name.
    p = tmp_path / "c.toml"
    p.write_text("[sampler]\nguidance_start = 10.0\n")
    e = Config.load(p)
    assert e.given("sampler.guidance_start") and "sampler.guidance_start" not in e.apply_profile(rec)
    assert e.source("sampler.guidance_start") == "file"
    f = Config()
    f.sampler.guidance_start = 8.0
    assert "sampler.guidance_end" not in f.apply_profile(rec) and f.sampler.guidance_end == 7.0
    assert Config().override(["sampler.steps=3"], source="--steps").source("sampler.steps") == "--steps"
    # Keys given through a section alias are recorded under their field names.
    assert Config().override(["rigs.global.views=8"]).given("rigs.global_.views")
    with pytest.raises(ConfigError, match="sampler.bogus"):
        Config().apply_profile({"sampler.bogus": 1})
    with pytest.raises(ConfigError, match="guidance_start"):
        Config().apply_profile({"sampler.guidance_start": "high"})


def test_removed_keys_are_named_in_one_line(tmp_path):
    """stage2.context = "scene" and what existed only for it are gone: a config that sets them is told so; a
    run folder's saved config.json from 0.2 still loads."""
    for key in ("stage2.context=scene", "rigs.fill.max_views=2", "rigs.furniture.max_fov_deg=90"):
        with pytest.raises(ConfigError, match="was removed") as e:
            Config().override([key])
        assert key.split("=")[0] in str(e.value) and "\n" not in str(e.value)
    old = {**Config().to_dict(), "stage2": {"context": "instance"}, "edit": {"source": ""}}
    with pytest.raises(ConfigError, match="'stage2' was removed"):
        Config.from_dict(old)
    assert Config.from_dict(old, saved=True).to_dict() == Config().to_dict()
