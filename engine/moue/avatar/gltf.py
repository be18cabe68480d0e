"""A small glTF 2.0 binary (GLB) writer: meshes with morph targets (sparse where a target moves few
vertices), node hierarchy, PBR materials. Deterministic: the same input gives the same bytes
(Khronos glTF 2.0 specification, https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html)."""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field

import numpy as np

FLOAT, USHORT, UINT, UBYTE = 5126, 5123, 5125, 5121
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
EPS = 1e-7          # metres: a morph displacement below this is zero (0.1 micrometre)


@dataclass
class Primitive:
    positions: np.ndarray          # (V, 3) metres
    triangles: np.ndarray          # (T, 3)
    material: int
    colours: np.ndarray | None = None     # (V, 3) 0..1
    targets: list = field(default_factory=list)   # per target: (V, 3) displacement (metres) or None


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.doc: dict = {"accessors": [], "bufferViews": [], "meshes": [], "nodes": [], "materials": []}

    def _view(self, data: bytes, target: int | None = None) -> int:
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def _accessor(self, acc: dict) -> int:
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def floats(self, a: np.ndarray, kind: str, minmax: bool = False, target: int | None = ARRAY_BUFFER) -> int:
        a = np.ascontiguousarray(a, dtype="<f4")
        acc = {"bufferView": self._view(a.tobytes(), target), "componentType": FLOAT, "count": len(a), "type": kind}
        if minmax:
            acc["min"] = [float(x) for x in a.min(axis=0)]
            acc["max"] = [float(x) for x in a.max(axis=0)]
        return self._accessor(acc)

    def colours(self, c: np.ndarray) -> int:
        a = np.ascontiguousarray(np.clip(np.rint(c * 255), 0, 255), dtype=np.uint8)
        a = np.concatenate([a, np.full((len(a), 1), 255, np.uint8)], axis=1)       # VEC4: rows of 4 bytes
        return self._accessor({"bufferView": self._view(a.tobytes(), ARRAY_BUFFER), "componentType": UBYTE,
                               "normalized": True, "count": len(a), "type": "VEC4"})

    def indices(self, t: np.ndarray, n_vertices: int) -> int:
        kind, dtype = (USHORT, "<u2") if n_vertices < 65535 else (UINT, "<u4")
        a = np.ascontiguousarray(t.reshape(-1), dtype=dtype)
        return self._accessor({"bufferView": self._view(a.tobytes(), ELEMENT_ARRAY_BUFFER), "componentType": kind,
                               "count": len(a), "type": "SCALAR"})

    def morph(self, d: np.ndarray | None, n: int) -> int:
        """A POSITION displacement accessor: all zeros without a buffer, sparse when it moves few vertices."""
        zero = {"componentType": FLOAT, "count": n, "type": "VEC3", "min": [0.0, 0.0, 0.0], "max": [0.0, 0.0, 0.0]}
        if d is None:
            return self._accessor(zero)
        d = np.asarray(d, dtype="<f4")
        moved = np.flatnonzero(np.abs(d).max(axis=1) > EPS)
        if not len(moved):
            return self._accessor(zero)
        d = np.where(np.abs(d) > EPS, d, 0).astype("<f4")
        acc = {"componentType": FLOAT, "count": n, "type": "VEC3",
               "min": [float(x) for x in d.min(axis=0)], "max": [float(x) for x in d.max(axis=0)]}
        if len(moved) * (12 + 4) < n * 12 * 0.8:
            kind, dtype = (USHORT, "<u2") if n < 65535 else (UINT, "<u4")
            acc["sparse"] = {"count": len(moved),
                             "indices": {"bufferView": self._view(moved.astype(dtype).tobytes()), "componentType": kind},
                             "values": {"bufferView": self._view(np.ascontiguousarray(d[moved]).tobytes())}}
        else:
            acc["bufferView"] = self._view(np.ascontiguousarray(d).tobytes(), ARRAY_BUFFER)
        return self._accessor(acc)

    def material(self, name: str, colour, roughness: float, double: bool = False, metallic: float = 0.0) -> int:
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": [float(c) for c in colour] + [1.0],
                                                     "metallicFactor": metallic, "roughnessFactor": roughness}}
        if double:
            m["doubleSided"] = True
        self.doc["materials"].append(m)
        return len(self.doc["materials"]) - 1

    def mesh(self, name: str, prims: list[Primitive], target_names: list[str]) -> int:
        out = []
        for p in prims:
            n = len(p.positions)
            attrs = {"POSITION": self.floats(p.positions, "VEC3", minmax=True),
                     "NORMAL": self.floats(normals(p.positions, p.triangles), "VEC3")}
            if p.colours is not None:
                attrs["COLOR_0"] = self.colours(p.colours)
            prim = {"attributes": attrs, "indices": self.indices(p.triangles, n), "material": p.material, "mode": 4}
            if target_names:
                ts = p.targets or [None] * len(target_names)
                prim["targets"] = [{"POSITION": self.morph(d, n)} for d in ts]
            out.append(prim)
        mesh = {"name": name, "primitives": out}
        if target_names:
            mesh["weights"] = [0.0] * len(target_names)
            mesh["extras"] = {"targetNames": list(target_names)}
        self.doc["meshes"].append(mesh)
        return len(self.doc["meshes"]) - 1

    def node(self, node: dict) -> int:
        self.doc["nodes"].append(node)
        return len(self.doc["nodes"]) - 1

    def glb(self, asset: dict, roots: list[int]) -> bytes:
        while len(self.bin) % 4:
            self.bin.append(0)
        doc = {"asset": asset, "scene": 0, "scenes": [{"name": "moue head", "nodes": roots}], **self.doc,
               "buffers": [{"byteLength": len(self.bin)}]}
        text = json.dumps(doc, separators=(",", ":"), ensure_ascii=True).encode()
        text += b" " * (-len(text) % 4)
        total = 12 + 8 + len(text) + 8 + len(self.bin)
        return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text
                + struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin))


def normals(pos: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals (unit; +z where a vertex has no triangle)."""
    a, b, c = pos[tris[:, 0]], pos[tris[:, 1]], pos[tris[:, 2]]
    fn = np.cross(b - a, c - a)
    n = np.zeros_like(pos)
    for k in range(3):
        np.add.at(n, tris[:, k], fn)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    out = np.where(length > 0, n / np.where(length > 0, length, 1), [0.0, 0.0, 1.0])
    return out


def read_glb(data: bytes) -> tuple[dict, bytes]:
    """(JSON document, BIN chunk) of a GLB: for tests and `moue avatar --check`."""
    magic, version, total = struct.unpack_from("<III", data, 0)
    if magic != 0x46546C67 or version != 2 or total != len(data):
        raise ValueError("not a glTF 2.0 binary")
    n, kind = struct.unpack_from("<II", data, 12)
    doc = json.loads(data[20:20 + n])
    off = 20 + n
    m, _ = struct.unpack_from("<II", data, off)
    return doc, data[off + 8:off + 8 + m]
