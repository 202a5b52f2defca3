"""Texture space: back-projection (R^-1), dynamic merge (one- or two-band), seam padding and the round trip."""
from .merge import band_merge, dynamic_merge, merge_exponent, split_bands, surface_interior
from .padding import pad_textures, push_pull
from .pattern import pattern_textures
from .projector import Projector

__all__ = ["Projector", "band_merge", "dynamic_merge", "merge_exponent", "pad_textures", "pattern_textures",
           "push_pull",
           "split_bands", "surface_interior"]
