#!/usr/bin/env python3
"""Writes the mesh-reader test data (tests/io/mesh_reader_test.cpp) into this directory.

Every solid is written counter-clockwise seen from outside; main() checks each one's signed
volume against the value worked out by hand before writing, so a wrong winding cannot slip in.
Run from anywhere: python3 tests/data/mesh/make_data.py
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def box(lo, hi):
    """8 vertices and 6 outward quads of the axis-aligned box [lo, hi]."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    q = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    return v, q


def prism(outer, holes, z0, z1, caps):
    """Extrudes a CCW polygon (and CW holes) from z0 to z1. caps(bottom_ring_lists, top_ring_lists)
    returns the cap polygons as index lists."""
    v, f = [], []
    rings = []
    for ring in [outer] + holes:
        b = len(v)
        v += [(x, y, z0) for x, y in ring]
        t = len(v)
        v += [(x, y, z1) for x, y in ring]
        n = len(ring)
        for i in range(n):
            j = (i + 1) % n
            f.append((b + i, b + j, t + j, t + i))
        rings.append((list(range(b, b + n)), list(range(t, t + n))))
    f += caps(rings)
    return v, f


def signed_volume(v, faces):
    vol = 0.0
    for face in faces:
        for i in range(1, len(face) - 1):
            a, b, c = v[face[0]], v[face[i]], v[face[i + 1]]
            vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                    a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
    return vol


def fmt(x):
    return repr(float(x)).rstrip('0').rstrip('.') if '.' in repr(float(x)) else repr(x)


def obj_object(header, v, faces, base, out):
    """Appends one object to an OBJ text (1-based indices shifted by base)."""
    out.append(header)
    out += ['v %s %s %s' % tuple(fmt(c) for c in p) for p in v]
    out += ['f ' + ' '.join(str(base + i + 1) for i in face) for face in faces]
    return base + len(v)


def write(name, lines):
    with open(os.path.join(HERE, name), 'w') as f:
        f.write('\n'.join(lines) + '\n')


def check(v, faces, expected):
    vol = signed_volume(v, faces)
    assert abs(vol - expected) < 1e-12, (vol, expected)


def triangles(faces):
    return [(f[0], f[i], f[i + 1]) for f in faces for i in range(1, len(f) - 1)]


def stl_ascii(solid, v, faces):
    out = ['solid ' + solid]
    for a, b, c in triangles(faces):
        out += ['  facet normal 0 0 0', '    outer loop']
        out += ['      vertex %s %s %s' % tuple(fmt(x) for x in v[i]) for i in (a, b, c)]
        out += ['    endloop', '  endfacet']
    out.append('endsolid ' + solid)
    return out


def ply_ascii(v, faces):
    out = ['ply', 'format ascii 1.0', 'element vertex %d' % len(v), 'property float x',
           'property float y', 'property float z', 'element face %d' % len(faces),
           'property list uchar int vertex_indices', 'end_header']
    out += ['%s %s %s' % tuple(fmt(x) for x in p) for p in v]
    out += ['%d ' % len(f) + ' '.join(str(i) for i in f) for f in faces]
    return out


def gltf(nodes, scene_nodes, v, faces, mesh_name):
    tris = triangles(faces)
    pos = struct.pack('<%df' % (3 * len(v)), *[c for p in v for c in p])
    idx = struct.pack('<%dH' % (3 * len(tris)), *[i for t in tris for i in t])
    idx += b'\0' * (-len(idx) % 4)
    buf = pos + idx
    doc = {
        'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': scene_nodes}],
        'nodes': nodes,
        'meshes': [{'name': mesh_name, 'primitives': [{'attributes': {'POSITION': 0}, 'indices': 1}]}],
        'buffers': [{'byteLength': len(buf),
                     'uri': 'data:application/octet-stream;base64,' + base64.b64encode(buf).decode()}],
        'bufferViews': [{'buffer': 0, 'byteOffset': 0, 'byteLength': len(pos)},
                        {'buffer': 0, 'byteOffset': len(pos), 'byteLength': 6 * len(tris)}],
        'accessors': [
            {'bufferView': 0, 'componentType': 5126, 'count': len(v), 'type': 'VEC3',
             'min': [min(p[k] for p in v) for k in range(3)],
             'max': [max(p[k] for p in v) for k in range(3)]},
            {'bufferView': 1, 'componentType': 5123, 'count': 3 * len(tris), 'type': 'SCALAR'}]}
    return [json.dumps(doc, indent=1)]


def main():
    unit = box((0, 0, 0), (1, 1, 1))
    check(*unit, 1.0)

    # Three named objects; "left post" has a blank in its name (kept verbatim).
    parts = [('base', (0, 0, 0), (6, 2, 1)), ('left post', (0, 0, 1), (1, 2, 4)),
             ('right post', (5, 0, 1), (6, 2, 3))]
    out, base = ['# three boxes: base, left post, right post'], 0
    for name, lo, hi in parts:
        v, q = box(lo, hi)
        check(v, q, (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]))
        base = obj_object('o ' + name, v, q, base, out)
    write('three_parts.obj', out)

    # One object holding two disjoint unit cubes.
    out = ['o pair']
    va, qa = box((0, 0, 0), (1, 1, 1))
    vb, qb = box((3, 0, 0), (4, 1, 1))
    obj_object('# first cube', va, qa, 0, out)
    obj_object('# second cube', vb, qb, 8, out)
    write('two_shells.obj', out)

    # Groups without objects; alpha is re-opened after beta and must stay one closed part.
    va, qa = box((0, 0, 0), (1, 1, 1))
    vb, qb = box((0, 0, 1), (1, 1, 2))
    out = ['v %s %s %s' % tuple(fmt(c) for c in p) for p in va + vb]
    out.append('g alpha')
    out += ['f ' + ' '.join(str(i + 1) for i in f) for f in qa[:3]]
    out.append('g beta')
    out += ['f ' + ' '.join(str(i + 9) for i in f) for f in qb]
    out.append('g alpha')
    out += ['f ' + ' '.join(str(i + 1) for i in f) for f in qa[3:]]
    write('groups.obj', out)

    # One object whose faces use two materials, with texture and normal indices and a negative
    # (relative) index form.
    v, q = unit
    out = ['mtllib crate.mtl', 'o crate']
    out += ['v %s %s %s' % tuple(fmt(c) for c in p) for p in v]
    out += ['vt 0 0', 'vn 0 0 1']
    for k, face in enumerate(q):
        if k == 0:
            out.append('usemtl red')
        if k == 3:
            out.append('usemtl blue')
        if k < 2:
            out.append('f ' + ' '.join('%d/1/1' % (i + 1) for i in face))
        elif k < 4:
            out.append('f ' + ' '.join('%d//1' % (i - 8) for i in face))
        else:
            out.append('f ' + ' '.join('%d/1' % (i + 1) for i in face))
    write('materials.obj', out)

    # Cube of quads (12 triangles), for the derived faces.
    out = []
    obj_object('o cube', *unit, 0, out)
    write('cube.obj', out)

    # Cube with a degenerate (repeated vertex) and a zero-area (collinear) triangle.
    v, q = unit
    out = []
    obj_object('o cube', v + [(0.5, 0, 0)], q + [(0, 1, 1), (0, 8, 1)], 0, out)
    write('degenerate.obj', out)

    # L-shaped prism; caps are concave hexagons written as single faces (ear clipping).
    lshape = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    v, f = prism(lshape, [], 0, 1, lambda r: [tuple(reversed(r[0][0])), tuple(r[0][1])])
    check(v, f, 3.0)
    out = []
    obj_object('o ell', v, f, 0, out)
    write('lprism.obj', out)

    # 3 x 3 x 3 cube with a 1 x 1 square hole along z; caps are four trapezoids each.
    outer = [(0, 0), (3, 0), (3, 3), (0, 3)]
    inner = [(1, 1), (2, 1), (2, 2), (1, 2)]

    def annulus_caps(rings):
        (ob, ot), (ib, it) = rings
        ib, it = list(reversed(ib)), list(reversed(it))  # back to the CCW order of `inner`
        caps = []
        for i in range(4):
            j = (i + 1) % 4
            caps.append((ot[i], ot[j], it[j], it[i]))
            caps.append((ob[i], ib[i], ib[j], ob[j]))
        return caps
    v, f = prism(outer, [list(reversed(inner))], 0, 3, annulus_caps)
    check(v, f, 24.0)
    out = []
    obj_object('o holed', v, f, 0, out)
    write('holed_cube.obj', out)

    # Open cube: the top face is missing.
    v, q = unit
    out = []
    obj_object('o open', v, q[:1] + q[2:], 0, out)
    write('open_cube.obj', out)

    # Bad inputs.
    write('no_faces.obj', ['o nothing', 'v 0 0 0', 'v 1 0 0', 'v 0 1 0'])
    v, q = unit
    out = []
    obj_object('o cube', v, q, 0, out)
    out[1] = 'v nan 0 0'
    write('nan.obj', out)

    # ASCII STL whose solid has another name than the file.
    v, q = box((0, 0, 0), (2, 1, 1))
    write('cube_ascii.stl', stl_ascii('exported_by_some_tool', v, q))

    # PLY cube of quads, moved to x in [10, 11].
    v, q = box((10, 0, 0), (11, 1, 1))
    write('block.ply', ply_ascii(v, q))

    # glTF: node transforms (translation, a parent rotated 90° about z) and an unnamed node
    # named after its mesh. Buffers are embedded data: URIs.
    s = 2 ** -0.5
    nodes = [{'name': 'left', 'mesh': 0, 'translation': [5, 0, 0]},
             {'name': 'frame', 'children': [2], 'translation': [0, 10, 0],
              'rotation': [0, 0, s, s]},
             {'name': 'inner', 'mesh': 0, 'translation': [2, 0, 0]},
             {'mesh': 0, 'translation': [20, 0, 0]}]
    write('nodes.gltf', gltf(nodes, [0, 1, 3], *unit, 'unit cube'))
    nodes = [{'name': 'peg', 'mesh': 0}, {'name': 'peg', 'mesh': 0, 'translation': [3, 0, 0]}]
    write('duplicates.gltf', gltf(nodes, [0, 1], *unit, 'cube'))
    # Two unit cubes stacked along +y, glTF's up: "top" comes off upwards (grasp plan's words).
    nodes = [{'name': 'bottom', 'mesh': 0}, {'name': 'top', 'mesh': 0, 'translation': [0, 1, 0]}]
    write('stacked_y.gltf', gltf(nodes, [0, 1], *unit, 'cube'))

    # Directory of files: alpha.obj (two objects, one part), beta.stl, gamma.ply, and a file
    # that is not a mesh.
    d = os.path.join(HERE, 'dir')
    os.makedirs(d, exist_ok=True)
    va, qa = box((0, 0, 0), (1, 1, 1))
    vb, qb = box((0, 0, 1), (1, 1, 2))
    out = []
    base = obj_object('o lower', va, qa, 0, out)
    obj_object('o upper', vb, qb, base, out)
    write('dir/alpha.obj', out)
    write('dir/beta.stl', stl_ascii('beta', *box((1, 0, 0), (2, 1, 1))))
    write('dir/gamma.ply', ply_ascii(*box((2, 0, 0), (3, 1, 1))))
    write('dir/notes.txt', ['not a mesh'])

    # Directory with two files of the same stem.
    d = os.path.join(HERE, 'dup')
    os.makedirs(d, exist_ok=True)
    out = []
    obj_object('o box', *unit, 0, out)
    write('dup/box.obj', out)
    write('dup/box.stl', stl_ascii('box', *box((1, 0, 0), (2, 1, 1))))


if __name__ == '__main__':
    main()
