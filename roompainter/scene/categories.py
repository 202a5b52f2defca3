"""Node name -> (category, is-room-frame) rules.

Three kinds of names turn up in practice:
- 3D-FRONT exports: ``bed/king-size bed_76820ac7-...`` (super-category / category _ uuid) for furniture, and
  ``WallInner_327301593508739754/0``, ``Floor_.../0``, ``Ceiling_.../0`` ... for the architecture;
- hand-made scenes: ``wall_north``, ``floor``, ``Bed``, ``night_table.001``;
- asset-library names: ``Cube.003``, ``frl_apartment_chair_05``.
"""
from __future__ import annotations

import re

# 3D-FRONT architecture types (mesh[].type) and the plain words people use for the same parts.
FRAME_TYPES = (
    "WallInner", "WallOuter", "WallTop", "WallBottom", "Floor", "Ceiling", "Door", "Window", "Pocket",
    "Baseboard", "Front", "Back", "SlabSide", "SlabTop", "SlabBottom", "CustomizedCeiling", "LightBand",
    "BayWindow", "Hole", "Beam", "Column", "Flue", "CustomizedFixedFurniture", "ExtrusionCustomizedCeilingModel",
    "ExtrusionCustomizedBackgroundWall", "CustomizedBackgroundModel", "CustomizedPlatform", "Cabinet/LightBand",
)
FRAME_WORDS = {"wall", "walls", "floor", "floors", "ceiling", "ceilings", "door", "doors", "window", "windows",
               "pocket", "baseboard", "skirting", "slab", "room", "frame", "beam", "column"}
# Words that make a name furniture even when it starts with a frame word ("floor lamp", "wall shelf").
FURNITURE_WORDS = {"lamp", "light", "mat", "rug", "carpet", "shelf", "cabinet", "clock", "painting", "picture",
                   "mirror", "tv", "speaker", "plant", "vase", "curtain", "table", "chair", "bed", "sofa"}
# Tokens that say nothing about what an object is.
NOISE_WORDS = {"frl", "apartment", "mesh", "geometry", "object", "obj", "node", "model", "part", "group",
               "default", "polysurface", "primitive", "instance", "defaultmaterial", "material"}

_UUID = re.compile(r"[_\-]?[0-9a-fA-F]{8}(-[0-9a-fA-F]{4}){3}-[0-9a-fA-F]{12}.*$")
_FRAME_TYPE = re.compile(r"^(%s)(?=$|[_\-/.\d])" % "|".join(sorted(map(re.escape, FRAME_TYPES), key=len,
                                                                        reverse=True)))


def _words(name: str) -> list[str]:
    """Split snake_case, kebab-case, dotted and CamelCase names into lower-case words."""
    name = re.sub(r"(?<=[a-z])(?=[A-Z])", " ", name)
    return [w for w in re.split(r"[^A-Za-z]+", name.lower()) if w]


def parse_name(name: str, extra_frame_patterns: list[str] | tuple[str, ...] = ()) -> tuple[str, bool]:
    """Return (category, is_room_frame) for a node name.

    >>> parse_name("bed/king-size bed_76820ac7-7003-438b-b449-77dafe208332")
    ('king-size bed', False)
    >>> parse_name("WallInner_327301593508739754/0")
    ('room', True)
    >>> parse_name("Cube.003")
    ('cube', False)
    """
    for pat in extra_frame_patterns:
        if re.search(pat, name, re.IGNORECASE):
            return "room", True
    if _FRAME_TYPE.match(name) and not set(_words(name)) & FURNITURE_WORDS:
        return "room", True
    if "/" in name:
        head, tail = name.split("/", 1)
        if tail and not tail.isdigit():
            # 3D-FRONT furniture: "super/category_uuid"; the category is the part after the slash.
            cat = _UUID.sub("", tail).strip(" _-")
            cat = re.sub(r"\s+", " ", cat.replace("_", " ")).strip()
            if cat:
                return cat.lower(), False
        name = head
    words = _words(_UUID.sub("", name))
    if words and words[0] in FRAME_WORDS and not (set(words) & FURNITURE_WORDS):
        return "room", True
    useful = [w for w in words if w not in NOISE_WORDS and len(w) > 1]
    if not useful:
        return "object", False
    return " ".join(useful), False


def style_word(prompt: str) -> str:
    """The style word of a holistic prompt: "A Chinese style bedroom" -> "Chinese".

    Takes the words before "style" when the prompt has it; otherwise the first adjective-like word after
    the article ("a modern living room" -> "modern").
    """
    words = re.findall(r"[A-Za-z][A-Za-z\-']*", prompt)
    low = [w.lower() for w in words]
    if "style" in low:
        k = low.index("style")
        j = k
        while j > 0 and low[j - 1] not in ("a", "an", "the", "in"):
            j -= 1
        if j < k:
            return " ".join(words[j:k])
    rest = [w for w in words if w.lower() not in ("a", "an", "the")]
    return rest[0] if rest else ""
