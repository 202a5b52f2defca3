"""A paint's options as data: the `roompainter paint` flags that set config keys, and the same options as a
JSON object (the job server's `options`, the Blender add-on's settings).

    cfg = options_config({"prompt": "A Japanese style kitchen", "model": "tiny", "steps": 8, "pbr": False})
    argv = options_argv(options)        # the same options as `roompainter paint` flags
    row = options_row(options)          # and as a batch manifest row (for Ray)

One table (PAINT_FLAGS) says which flag sets which config key, so the CLI, the server's checks and the child
process a job runs in read the options the same way, and a bad option gets the same one-line message.
"""
from __future__ import annotations

from .config import Config, override_text
from .errors import ConfigError

# Paint flags that set a config key: (option name, the argparse dest, dotted key, flag); the flag is recorded
# as the key's source. The option name is the flag's dest, which is the JSON object's key.
PAINT_FLAGS = (("prompt", "prompt", "--prompt"), ("seed", "seed", "--seed"), ("model", "model.name", "--model"),
               ("dtype", "model.dtype", "--dtype"), ("res", "render.res", "--res"),
               ("steps", "sampler.steps", "--steps"), ("backend", "render.backend", "--backend"),
               ("pbr", "pbr.estimator", "--pbr"), ("sampler", "sampler.kind", "--sampler"),
               ("noise", "sampler.noise", "--noise"), ("lora", "model.lora", "--lora"),
               ("reference", "reference.image", "--reference"),
               ("reference_scale", "reference.scale", "--reference-scale"),
               ("reference_adapter", "reference.adapter", "--reference-adapter"))
# Switches that turn a config key off: (dest, dotted key, flag).
PAINT_SWITCHES = (("no_attn", "sampler.attention", "--no-attn"), ("no_mvis", "sampler.use_mvis", "--no-mvis"),
                  ("no_mvrs", "sampler.use_mvrs", "--no-mvrs"))
# The JSON options beside the flags: a stage-2 text and a reference image per instance, and config overrides
# (`--set KEY=VALUE`).
OPTION_KEYS = tuple(d for d, _, _ in PAINT_FLAGS) + ("instance_prompts", "instance_references", "set")
_INTS = {"seed": (None, "a whole number"), "steps": (1, "a whole number of at least 1"),
         "res": (1, "a whole number of at least 1")}


def apply_flags(cfg: Config, flags) -> Config:
    """Set config keys from CLI flags, as overrides whose source is the flag: [(dotted key, value or None,
    "--flag")], None leaving the key as it is."""
    for key, value, flag in flags:
        if value is not None:
            cfg.override([f"{key}={override_text(value)}"], source=flag)
    return cfg


def check_options(options) -> dict:
    """`options` with its values checked for type (what argparse checks of the flags); ConfigError naming the
    key otherwise. `pbr` may be true (the default estimator), false (none) or an estimator's name."""
    if not isinstance(options, dict):
        raise ConfigError("options: must be a JSON object")
    out = {}
    for key, v in options.items():
        if key not in OPTION_KEYS:
            raise ConfigError(f"options: unknown key '{key}' (expected {', '.join(OPTION_KEYS)})")
        if v is None:
            continue
        if key in _INTS:
            lo, what = _INTS[key]
            if isinstance(v, bool) or not isinstance(v, int) or (lo is not None and v < lo):
                raise ConfigError(f"options: '{key}' must be {what} (got {v!r})")
        elif key == "pbr":
            if not isinstance(v, (bool, str)):
                raise ConfigError(f"options: 'pbr' must be true, false or an estimator's name (got {v!r})")
            v = "none" if v is False else None if v is True else v
            if v is None:
                continue
        elif key in ("instance_prompts", "instance_references"):
            if not isinstance(v, dict) or not all(isinstance(a, str) and isinstance(b, str) and a.strip()
                                                  for a, b in v.items()):
                raise ConfigError(f"options: '{key}' must map instance names to strings")
        elif key == "reference_scale":
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ConfigError(f"options: 'reference_scale' must be a number (got {v!r})")
        elif key == "set":
            if not isinstance(v, list) or not all(isinstance(x, str) and "=" in x for x in v):
                raise ConfigError("options: 'set' must be a list of \"KEY=VALUE\" strings")
        elif not isinstance(v, str):
            raise ConfigError(f"options: '{key}' must be a string (got {v!r})")
        out[key] = v
    return out


def options_config(options: dict, base: Config | None = None) -> Config:
    """The config of a paint with these options (checked, then validated as the CLI validates its flags)."""
    o = check_options(options)
    cfg = base if base is not None else Config()
    cfg.override(o.get("set", []))
    apply_flags(cfg, [(key, o.get(dest), flag) for dest, key, flag in PAINT_FLAGS])
    cfg.instance_prompts.update(o.get("instance_prompts", {}))
    cfg.reference.instances.update(o.get("instance_references", {}))
    return cfg.validate()


def options_argv(options: dict) -> list[str]:
    """The options as `roompainter paint` flags (after the scene and --out)."""
    o = check_options(options)
    argv: list[str] = []
    for item in o.get("set", []):
        argv += ["--set", item]
    for dest, _, flag in PAINT_FLAGS:
        if dest in o:
            argv += [flag, override_text(o[dest])]
    for name, text in o.get("instance_prompts", {}).items():
        argv += ["--instance-prompt", f"{name}={text}"]
    for name, image in o.get("instance_references", {}).items():
        argv += ["--instance-reference", f"{name}={image}"]
    return argv


def options_row(options: dict) -> dict:
    """The options as a batch manifest row's keys (batch.read_manifest): prompt, seed, model, instance_prompts,
    instance_references, overrides and dotted config keys."""
    o = check_options(options)
    row: dict = {k: o[k] for k in ("prompt", "seed", "model") if k in o}
    row.update({key: o[dest] for dest, key, _ in PAINT_FLAGS if dest in o and dest not in row})
    if o.get("instance_prompts"):
        row["instance_prompts"] = o["instance_prompts"]
    if o.get("instance_references"):
        row["instance_references"] = o["instance_references"]
    if o.get("set"):
        row["overrides"] = o["set"]
    return row
