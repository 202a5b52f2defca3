"""Texture space: back-projection (R^-1), dynamic merge, seam padding and the round trip."""
from .merge import dynamic_merge, merge_exponent
from .padding import pad_textures, push_pull
from .pattern import pattern_textures
from .projector import Projector

__all__ = ["Projector", "dynamic_merge", "merge_exponent", "pad_textures", "push_pull", "pattern_textures"]
