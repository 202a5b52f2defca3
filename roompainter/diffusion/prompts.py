"""Prompts per view (the paper's supplement A.1 and A.2)."""
from __future__ import annotations

import math
import re

import numpy as np
import torch

from ..cameras import Camera
from ..scene.categories import style_word
from ..scene.model import Scene


def _join(names: list[str]) -> str:
    if len(names) <= 1:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]


def view_prompt(holistic: str, scene: Scene, instance_map: torch.Tensor, sigma: float = 0.01) -> str:
    """Stage 1: the holistic prompt plus the categories of the furniture covering more than `sigma` of the view.

    Args:
        instance_map: (H, W) int instance ids of the view (-1 background).
    Example: "A Chinese style bedroom with single bed, wardrobe and chair."
    """
    counts = torch.bincount(instance_map.reshape(-1).long().clamp_min(-1) + 1, minlength=len(scene) + 1)[1:]
    share = counts.float() / instance_map.numel()
    order = torch.argsort(share, descending=True).tolist()
    names: list[str] = []
    for k in order:
        inst = scene.instances[k]
        if share[k] > sigma and not inst.is_room_frame and inst.category not in names:
            names.append(inst.category)
    base = holistic.strip().rstrip(".")
    return f"{base} with {_join(names)}." if names else f"{base}."


def names_style(text: str) -> bool:
    """Whether a piece's own text says its style ("A Japanese-style wardrobe", "a wardrobe in Shaker style")."""
    return re.search(r"\bstyle\b|-style\b", text, re.IGNORECASE) is not None


def room_frame_prompt(holistic: str, text: str | None = None) -> str:
    """Stage 2, room frame: "A Chinese style bedroom, without furniture."; with the frame's own text
    ("white marble walls"): "A Chinese style bedroom, white marble walls, without furniture." """
    base = holistic.strip().rstrip(".")
    if text:
        base = f"{base}, {text.strip().rstrip('.')}"
    return f"{base}, without furniture."


def direction_word(cam: Camera, center: np.ndarray, front: np.ndarray | None, top_deg: float = 60.0) -> str:
    """front, front side, side, rear or top-down, from the camera's azimuth about the piece's front and its
    elevation."""
    az, el = cam.azimuth_elevation(center, front)
    if math.degrees(el) >= top_deg:
        return "top-down"
    a = abs(math.degrees(az))
    if a <= 22.5:
        return "front"
    if a <= 67.5:
        return "front side"
    if a <= 120.0:
        return "side"
    return "rear"


def furniture_prompt(holistic: str, category: str, direction: str, text: str | None = None) -> str:
    """Stage 2, furniture: "A Chinese-style single bed, front view".

    `text`, the piece's own prompt, takes the category's place ("red leather double bed": "A Chinese-style red
    leather double bed, side view"); a text that names its own style is used as it is, plus the view.
    """
    text = text.strip().rstrip(".") if text else ""
    if text and names_style(text):
        return f"{text}, {direction} view"
    style = style_word(holistic)
    what = text or category
    head = f"A {style}-style {what}" if style else f"A {what}"
    return f"{head}, {direction} view"
