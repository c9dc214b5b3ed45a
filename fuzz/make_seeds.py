#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets, one directory per target: the small files of
tests/data and data/assemblies in each format (at most 64 KiB, less for the formats OpenCASCADE
reads, FORMAT_LIMIT; not tests/data/damaged, whose
files are kept crashes), and for the binary formats the test data lacks — binary STL and PLY,
GLB — a unit cube written here. scripts/fuzz runs it; the seeds are not committed twice.

    python3 fuzz/make_seeds.py OUT_DIR        # rewrites OUT_DIR/<target>/
    python3 fuzz/make_seeds.py OUT_DIR --work WORK --findings FINDINGS
        # also makes the (emptied) working corpus and findings directories of every target,
        # as the test suite's short fuzz runs need them
"""
import argparse
import json
import pathlib
import shutil
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORPUS = ROOT / "build-asan" / "seeds"
LIMIT = 64 * 1024
# Smaller caps where one load of a whole product costs a second under the sanitizers (OpenCASCADE
# translating and meshing, the CSG of .grasp.json): the mutations of small files reach the same
# reader code, dozens of times faster.
FORMAT_LIMIT = {"step": 24 * 1024, "iges": 24 * 1024, "brep": 24 * 1024, "grasp_json": 2 * 1024}
FORMATS = {
    "obj": [".obj"], "stl": [".stl"], "ply": [".ply"], "gltf": [".gltf"], "glb": [".glb"],
    "step": [".step", ".stp"], "iges": [".iges", ".igs"], "brep": [".brep"],
    "grasp_json": [".grasp.json"],
}

# A unit cube: 8 corners, 12 outward triangles.
V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
T = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
     (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]


def normal(t):
    a, b, c = (V[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def binary_stl():
    out = bytearray(b"cube".ljust(80, b"\0")) + struct.pack("<I", len(T))
    for t in T:
        out += struct.pack("<3f", *normal(t))
        for i in t:
            out += struct.pack("<3f", *V[i])
        out += b"\0\0"
    return bytes(out)


def binary_ply():
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
            "property float y\nproperty float z\nelement face 12\n"
            "property list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3f", *v) for v in V)
    body += b"".join(struct.pack("<B3i", 3, *t) for t in T)
    return head + body


def glb():
    positions = b"".join(struct.pack("<3f", *v) for v in V)
    indices = b"".join(struct.pack("<3H", *t) for t in T)
    binary = positions + indices
    gltf = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "cube", "mesh": 0}],
        "meshes": [{"name": "cube", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 1]},
            {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}],
    }
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    chunks += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def main():
    global CORPUS
    parser = argparse.ArgumentParser()
    parser.add_argument("out", nargs="?", type=pathlib.Path, default=CORPUS)
    parser.add_argument("--work", type=pathlib.Path)
    parser.add_argument("--findings", type=pathlib.Path)
    args = parser.parse_args()
    CORPUS = args.out
    if CORPUS.exists():
        shutil.rmtree(CORPUS)
    for fmt in FORMATS:
        (CORPUS / fmt).mkdir(parents=True)
    for source in (ROOT / "tests" / "data", ROOT / "data" / "assemblies"):
        for path in sorted(source.rglob("*")):
            if not path.is_file() or path.stat().st_size > LIMIT or "damaged" in path.parts:
                continue
            name = path.name.lower()
            for fmt, suffixes in FORMATS.items():
                if any(name.endswith(s) for s in suffixes):
                    if path.stat().st_size > FORMAT_LIMIT.get(fmt, LIMIT):
                        break
                    target = CORPUS / fmt / (path.relative_to(ROOT).as_posix().replace("/", "_"))
                    shutil.copyfile(path, target)
                    break
    (CORPUS / "stl" / "cube-binary.stl").write_bytes(binary_stl())
    (CORPUS / "ply" / "cube-binary.ply").write_bytes(binary_ply())
    (CORPUS / "glb" / "cube.glb").write_bytes(glb())
    pipeline = CORPUS / "pipeline"
    pipeline.mkdir()
    for path in sorted((CORPUS / "obj").iterdir()):
        if path.stat().st_size <= 16 * 1024:
            shutil.copyfile(path, pipeline / path.name)
    for extra in (args.work, args.findings):
        if extra is None:
            continue
        if extra.exists():
            shutil.rmtree(extra)
        for fmt in list(FORMATS) + ["isolation", "pipeline"]:
            (extra / fmt).mkdir(parents=True)
    # The isolation target: one selector byte, then a PLY, GLB or BREP beginning (modes 1–3);
    # mode 0 damages messages made at start-up, so "0 0" (the crate, intact) seeds it.
    isolation = CORPUS / "isolation"
    isolation.mkdir()
    (isolation / "message").write_bytes(b"\x00\x00")
    (isolation / "message-cut").write_bytes(b"\x00\x01" + struct.pack("<I", 0x80000000 | 200) + b"\x00")
    for mode, fmt in ((1, "ply"), (2, "glb"), (3, "brep")):
        for path in sorted((CORPUS / fmt).iterdir()):
            (isolation / f"{fmt}-{path.name}").write_bytes(bytes([mode]) + path.read_bytes())
    for fmt in list(FORMATS) + ["isolation", "pipeline"]:
        print(f"{fmt}: {len(list((CORPUS / fmt).iterdir()))} seeds")


if __name__ == "__main__":
    main()
