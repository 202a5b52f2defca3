"""The scene model: a `Scene` is a list of `Instance`s, each a triangle mesh in world metres, Y up."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ROOM_FRAME = "room_frame"
FURNITURE = "furniture"


@dataclass
class Instance:
    """One object of the room.

    Attributes:
        name: unique within the scene.
        category: words fit for a prompt ("king-size bed", "night table", "room").
        vertices: (V, 3) float32, world metres, Y up.
        faces: (F, 3) int32 indices into `vertices`, counter-clockwise seen from the front side.
        is_room_frame: walls, floor, ceiling, doors, windows... merged into one instance.
        normals: (V, 3) float32 unit shading normals, or None (face normals are used then).
        uv: (V, 2) float32 in [0, 1], OpenGL convention (v = 0 is the bottom row of the texture), or None
            before unwrapping.
        texture_size: side of the square texture (texels) once an atlas is made, else None.
        front: (3,) unit horizontal vector the piece faces, when the source says so (3D-FRONT), else None.
        uvs: after unwrapping, which UVs the atlas uses and why (atlas.check_uvs): {"used": "kept" |
            "unwrapped", "why": text, and the measured overlap, degenerate share and density}.
        vertex_map: (V,) int64, after xatlas unwrapped it: vertex i was vertex vertex_map[i] before (xatlas
            splits vertices along chart seams); None where the vertices are the loaded ones.
        sources: where its triangles came from in a glTF input (scene.gltf.SourceRef per primitive), so the
            export can write the user's own file back; None for other inputs.
        records: per source part, what a 3D-FRONT house says of it ({"part", "uid", "jid", "pos", "rot",
            "scale", ...}), for the exports' 3D-FRONT record (runs.FRONT3D); None for other inputs.
    """

    name: str
    category: str
    vertices: np.ndarray
    faces: np.ndarray
    is_room_frame: bool = False
    normals: np.ndarray | None = None
    uv: np.ndarray | None = None
    texture_size: int | None = None
    front: np.ndarray | None = None
    uvs: dict | None = None
    vertex_map: np.ndarray | None = None
    sources: list | None = None
    records: list | None = None
    _bbox: tuple | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def kind(self) -> str:
        return ROOM_FRAME if self.is_room_frame else FURNITURE

    @property
    def triangles(self) -> int:
        return int(len(self.faces))

    @property
    def bbox(self) -> np.ndarray:
        """(2, 3) min and max corner, metres (computed once per vertex array: planning asks for it per view)."""
        if self._bbox is None or self._bbox[0] is not self.vertices:
            self._bbox = (self.vertices, np.stack([self.vertices.min(0), self.vertices.max(0)]))
        return self._bbox[1].copy()

    @property
    def center(self) -> np.ndarray:
        return self.bbox.mean(0)

    @property
    def diagonal(self) -> float:
        b = self.bbox
        return float(np.linalg.norm(b[1] - b[0]))

    @property
    def face_normals(self) -> np.ndarray:
        """(F, 3) unit normals from the winding."""
        v = self.vertices[self.faces]
        n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
        return (n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-20)).astype(np.float32)

    @property
    def face_areas(self) -> np.ndarray:
        """(F,) triangle areas, square metres."""
        v = self.vertices[self.faces].astype(np.float64)
        return 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)

    @property
    def area(self) -> float:
        return float(self.face_areas.sum())


@dataclass
class Scene:
    """A room: its instances (id = position in the list) and where it came from.

    Attributes:
        instances: the instances; an instance's id in every buffer is its index here.
        up: the source file's up axis ("y" or "z"); coordinates here are always Y up.
        source: the file it was read from, or "sample".
        scale: the scene.scale the coordinates were multiplied by (an export divides it back out).
        room: the room of a 3D-FRONT house it is (its name: front3d.room_keys), else None.
        room_record: for that room, {"instanceid": its id as the house has it, "index": its place in the
            house's rooms}.
        gltf: for a glTF input, the file as read and checked (scene.gltf.GltfFile), which the export
            writes the user's own file back from; else None.
    """

    instances: list[Instance]
    up: str = "y"
    source: str = ""
    warnings: list[str] = field(default_factory=list)
    scale: float = 1.0
    room: str | None = None
    gltf: object | None = field(default=None, repr=False)
    room_record: dict | None = None
    _bounds: np.ndarray | None = field(default=None, init=False, repr=False, compare=False)

    def __len__(self) -> int:
        return len(self.instances)

    def __iter__(self):
        return iter(self.instances)

    @property
    def names(self) -> list[str]:
        return [i.name for i in self.instances]

    def index(self, name: str) -> int:
        for k, inst in enumerate(self.instances):
            if inst.name == name:
                return k
        raise KeyError(name)

    @property
    def room_frame(self) -> Instance | None:
        return next((i for i in self.instances if i.is_room_frame), None)

    @property
    def furniture(self) -> list[Instance]:
        return [i for i in self.instances if not i.is_room_frame]

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) min and max corner of the whole scene, metres. Computed once: a Scene's instances do not change
        after it is built (a step that changes them makes a new Scene, dataclasses.replace), and every piece's
        camera rig asks for it, so recomputing it made planning quadratic in the pieces."""
        if self._bounds is None:
            boxes = np.stack([i.bbox for i in self.instances])
            self._bounds = np.stack([boxes[:, 0].min(0), boxes[:, 1].max(0)])
        return self._bounds.copy()

    @property
    def room_bounds(self) -> np.ndarray:
        """(2, 3) the room's extent: the room frame's floor plan (the scene's when there is no room frame),
        and the height of the whole scene (a room frame may be a bare floor slab)."""
        rf = self.room_frame
        b = (rf.bbox if rf is not None else self.bounds).copy()
        sb = self.bounds
        b[0, 1], b[1, 1] = min(b[0, 1], sb[0, 1]), max(b[1, 1], sb[1, 1])
        return b

    @property
    def triangles(self) -> int:
        return sum(i.triangles for i in self.instances)

    @property
    def face_offsets(self) -> np.ndarray:
        """(K + 1,) int64: instance k owns global faces face_offsets[k] : face_offsets[k + 1]."""
        return np.concatenate([[0], np.cumsum([i.triangles for i in self.instances])]).astype(np.int64)
