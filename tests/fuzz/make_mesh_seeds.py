#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_mesh (tests/fuzz/corpus/fuzz_mesh/): a tetrahedron in each
format the importer reads. The first byte of a seed picks the file name (the byte mod 5:
0 .stl, 1 .obj, 2 .gltf, 3 .glb, 4 none) and its high nibble the size; the rest is the file."""
import base64, json, os, struct

V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
T = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]  # outward
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "fuzz_mesh")
os.makedirs(out, exist_ok=True)

def ascii_stl():
    s = "solid t\n"
    for t in T:
        s += "facet normal 0 0 0\nouter loop\n" + "".join("vertex %g %g %g\n" % V[i] for i in t) + "endloop\nendfacet\n"
    return (s + "endsolid t\n").encode()

def binary_stl():
    b = b" " * 80 + struct.pack("<I", len(T))
    for t in T:
        b += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *V[i]) for i in t) + b"\0\0"
    return b

def obj():
    return ("".join("v %g %g %g\n" % v for v in V) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in T)).encode()

def buffer():
    return b"".join(struct.pack("<3f", *v) for v in V) + b"".join(struct.pack("<3H", *t) for t in T)

def gltf(uri):
    return {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
            "nodes": [{"mesh": 0, "translation": [1, 0, 0], "scale": [2, 1, 1]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
            "buffers": [dict({"byteLength": 72}, **({"uri": uri} if uri else {}))],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                          {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]}

def glb():
    j = json.dumps(gltf(None)).encode()
    j += b" " * (-len(j) % 4)
    b = buffer()
    b += b"\0" * (-len(b) % 4)
    body = struct.pack("<I", len(j)) + b"JSON" + j + struct.pack("<I", len(b)) + b"BIN\0" + b
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body

seeds = {
    "ascii_stl": (0x00, ascii_stl()), "binary_stl": (0x14, binary_stl()), "obj": (0x01, obj()),
    "gltf": (0x02, json.dumps(gltf("data:application/octet-stream;base64," + base64.b64encode(buffer()).decode())).encode()),
    "glb": (0x21, glb()), "sniff_obj": (0x04, obj()), "sniff_glb": (0x04, glb()),
}
for name, (first, data) in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(bytes([first]) + data)
