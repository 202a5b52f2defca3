"""Scenes: instances with categories, read from GLB/glTF/OBJ/PLY or 3D-FRONT, or the built-in sample room."""
from .categories import parse_name, style_word
from .load import FORMATS, load_scene
from .model import FURNITURE, ROOM_FRAME, Instance, Scene
from .sample import sample_room

__all__ = ["Instance", "Scene", "load_scene", "sample_room", "parse_name", "style_word", "FORMATS",
           "ROOM_FRAME", "FURNITURE"]
