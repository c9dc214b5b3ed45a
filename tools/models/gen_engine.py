#!/usr/bin/env python3
"""Generate model-engine-{12,30,42}.grasp.json: a single-cylinder model aircraft engine
after Wilson's thesis App. B.4 (Enya 09-IV).  Axes: crankshaft along y (prop at the front,
-y; backplate at the rear, +y), cylinder axis x = y = 0 pointing up (+z).  Units mm."""
import json, math, sys

def cyl_z(r, z0, z1, x=0.0, y=0.0):
    return {"type": "cylinder", "radius": r, "height": z1 - z0, "translation": [x, y, z0]}

def cyl_y(r, y0, y1, x=0.0, z=0.0):
    # Rx(-90) maps +z to +y
    return {"type": "cylinder", "radius": r, "height": y1 - y0,
            "rotation": {"euler_deg": [-90, 0, 0]}, "translation": [x, y0, z]}

def cyl_x(r, x0, x1, y=0.0, z=0.0):
    return {"type": "cylinder", "radius": r, "height": x1 - x0,
            "rotation": {"euler_deg": [0, 90, 0]}, "translation": [x0, y, z]}

def box(x0, x1, y0, y1, z0, z1):
    return {"type": "box", "size": [x1 - x0, y1 - y0, z1 - z0], "translation": [x0, y0, z0]}

def hex_y(af, y0, y1, x=0.0, z=0.0):
    """hexagonal prism across flats af, axis along y"""
    r = af / math.sqrt(3.0)  # corner radius
    pts = [[round(r * math.cos(math.radians(30 + 60 * k)), 6),
            round(r * math.sin(math.radians(30 + 60 * k)), 6)] for k in range(6)]
    return {"type": "extrusion", "points": pts, "height": y1 - y0,
            "rotation": {"euler_deg": [-90, 0, 0]}, "translation": [x, y0, z]}

def hex_z(af, z0, z1, x=0.0, y=0.0):
    r = af / math.sqrt(3.0)
    pts = [[round(r * math.cos(math.radians(60 * k)), 6),
            round(r * math.sin(math.radians(60 * k)), 6)] for k in range(6)]
    return {"type": "extrusion", "points": pts, "height": z1 - z0, "translation": [x, y, z0]}

def U(*a): return {"type": "union", "of": list(a)}
def D(*a): return {"type": "difference", "of": list(a)}
def I(*a): return {"type": "intersection", "of": list(a)}

# ---------------------------------------------------------------- dimensions
RS, RH, HH = 1.25, 2.25, 2.0       # bolt shank radius, head radius, head height (M2.5)
BP = 9.2                           # backplate bolts at (+-BP, y, +-BP)  (r = 13 on the case)
HB = 9.5                           # head bolts at (+-HB, +-HB, z)
FB = 13.0                          # front housing bolts at (+-FB, y, 0)
CBY = 18.5                         # carburettor bolts at (+-BP, CBY, z)
BOLT_PITCH = 0.5

def build(variant):
    full = variant >= 30
    bolts = variant >= 42
    parts = []
    threads = []
    def part(name, shape):
        parts.append({"name": name, "shape": shape})

    carb_bottom = 16.5 if full else 16.0   # carb sits on its gasket, or straight on the manifold

    # ------------------------------------------------------------ crankcase
    holes = [cyl_y(11, -12, 12),                 # crank chamber, open front and rear
             cyl_z(8, 0, 23)]                    # cylinder bore boss (liner seat)
    for sx in (-1, 1):
        for sy in (-1, 1):
            holes.append(cyl_z(RS, 17.5, 22.5, sx * HB, sy * HB))      # head bolts (threaded)
        for sz in (-1, 1):
            holes.append(cyl_y(RS, 5, 11.5, sx * BP, sz * BP))         # backplate bolts (blind, threaded)
        holes.append(cyl_y(RS, -11.5, -3, sx * FB, 0))                 # front housing bolts (blind, threaded)
        holes.append(cyl_z(RS, 11.5, 16.5, sx * BP, CBY))              # carburettor bolts (clearance)
    part("crankcase", D(
        U(cyl_y(15, -11, 11),                    # crankcase barrel
          cyl_z(10, 0, 22),                      # cylinder boss
          box(-13, 13, -13, 13, 18, 22),         # head flange
          box(-13, 13, 0, 24, 12, 16)),          # intake manifold (carburettor seat), over the backplate
        *holes))

    # ------------------------------------------------------------ front housing
    fh_holes = [cyl_y(6, -30.5, -26), cyl_y(4.5, -26, -9.5), cyl_y(6, -9.5, -5)]
    for sx in (-1, 1):
        fh_holes.append(cyl_y(RS, -14.5, -11, sx * FB, 0))
    part("front housing", D(
        U(cyl_y(8, -30, -14), cyl_y(15, -14, -11.5), cyl_y(11, -11.5, -5.5)),
        *fh_holes))
    if full:
        part("front housing gasket", D(cyl_y(15, -11.5, -11), cyl_y(11, -12, -10.5),
                                       cyl_y(RS, -12, -10.5, FB, 0), cyl_y(RS, -12, -10.5, -FB, 0)))

    # ------------------------------------------------------------ bearings, crankshaft
    part("front ball bearing", D(cyl_y(6, -30, -26), cyl_y(3.5, -31, -25)))
    part("rear ball bearing", D(cyl_y(6, -9.5, -5.5), cyl_y(3.5, -10, -5)))
    if full:
        part("thrust washer", D(cyl_y(5, -5.5, -5), cyl_y(3.5, -6, -4.5)))
    part("crankshaft", U(
        cyl_y(2.5, -42, -36),                    # threaded nose (prop nut)
        cyl_y(3.5, -36, -4),                     # main journal
        cyl_y(9, -5, -2),                        # crank web
        cyl_y(2, -3, 1.5, 0, 6)))                # crankpin, throw 6 (piston at top dead centre)

    # ------------------------------------------------------------ connecting rod, piston
    part("connecting rod", D(
        U(cyl_y(4, -1.5, 1.5, 0, 6), box(-1.5, 1.5, -1.5, 1.5, 6, 16), cyl_y(2.5, -1.5, 1.5, 0, 16)),
        cyl_y(2, -2, 2, 0, 6), cyl_y(1.5, -2, 2, 0, 16)))
    # the small end runs in a slot between the two pin bosses (faces at y = +-1.5)
    part("piston", D(cyl_z(6.5, 13, 23), box(-4, 4, -1.5, 1.5, 12, 20), cyl_y(1.5, -7, 7, 0, 16)))
    part("wrist pin", cyl_y(1.5, -5.5, 5.5, 0, 16))
    if full:
        part("wrist pin pad front", cyl_y(1.5, -6.1, -5.5, 0, 16))
        part("wrist pin pad rear", cyl_y(1.5, 5.5, 6.1, 0, 16))

    # ------------------------------------------------------------ cylinder, head, glow plug
    part("cylinder liner", D(U(cyl_z(8, 12, 22), cyl_z(10, 22, 24)), cyl_z(6.5, 11, 25)))
    if full:
        part("head gasket", D(cyl_z(10, 24, 24.5), cyl_z(6.5, 23.5, 25)))
    head_holes = [cyl_z(10, 21, 24.5), cyl_z(2.5, 24, 31)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            head_holes.append(cyl_z(RS, 21, 31, sx * HB, sy * HB))
    part("cylinder head", D(U(box(-13, 13, -13, 13, 22, 28),
                              cyl_z(11, 28, 29), cyl_z(9, 29, 30)),   # two cooling fins / boss
                            *head_holes))
    if full:
        part("glow plug washer", D(cyl_z(4, 30, 30.5), cyl_z(2.5, 29.5, 31)))
        part("glow plug", U(cyl_z(2.5, 25.5, 30.5), hex_z(7, 30.5, 33.5), cyl_z(1.5, 33.5, 35.5)))
        threads.append({"point": [2.5, 0, 28], "pitch": 0.8, "hand": "right"})

    # ------------------------------------------------------------ backplate
    top = box(-16, 16, 8, 15, -16, 11.5)        # backplate is flattened under the intake manifold
    bp_holes = [cyl_y(RS, 8, 15, sx * BP, sz * BP) for sx in (-1, 1) for sz in (-1, 1)]
    if full:
        part("backplate gasket", D(I(cyl_y(15, 11, 11.5), top), cyl_y(11, 10, 12), *bp_holes))
    part("backplate", D(I(U(cyl_y(15, 11.5, 14), cyl_y(11, 9, 11.5)), top), *bp_holes))

    # ------------------------------------------------------------ carburettor
    CY, CZ = 19.0, 23.0                          # throttle barrel axis: along x through (., CY, CZ)
    cb_holes = [cyl_z(RS, carb_bottom - 0.5, 19, sx * BP, CBY) for sx in (-1, 1)]
    if full:
        part("carburettor gasket", D(box(-12, 12, 15, 23, 16, 16.5),
                                     *[cyl_z(RS, 15.5, 17, sx * BP, CBY) for sx in (-1, 1)]))
    part("carburettor body", D(
        U(box(-12, 12, 15, 23, carb_bottom, 19.5), cyl_x(4.5, -9, 8, CY, CZ)),
        cyl_x(3, -8, 9, CY, CZ),                 # throttle barrel bore (end wall at x = -9..-8)
        cyl_x(RS, -10, -7, CY, CZ),              # spraybar thread in the end wall
        cyl_z(2, 25, 28.5, 0, CY),               # venturi intake
        *cb_holes))
    if full:
        part("throttle barrel", D(U(cyl_x(3, -8, 8, CY, CZ), cyl_x(1.5, 8, 10, CY, CZ)),
                                  cyl_x(RS, -9, 2, CY, CZ)))
        part("throttle arm", D(box(8, 9.5, 17, 21, 20.5, 30), cyl_x(1.5, 7, 11, CY, CZ)))
        part("spraybar", D(U(cyl_x(RS, -14, -11, CY, CZ), cyl_x(2.5, -11, -9, CY, CZ),
                             cyl_x(RS, -9, 1, CY, CZ)),
                           cyl_x(0.75, -15, -10, CY, CZ)))
        threads.append({"point": [-8.5, CY, CZ + RS], "pitch": 0.5, "hand": "right"})
        part("needle spring", D(cyl_x(2, -15, -11, CY, CZ), cyl_x(RS, -16, -10, CY, CZ)))
        part("needle valve", U(cyl_x(2, -19, -15, CY, CZ), cyl_x(0.75, -15, -11, CY, CZ)))
        threads.append({"point": [-12.5, CY, CZ + 0.75], "pitch": 0.5, "hand": "right"})

    # ------------------------------------------------------------ propeller stack
    if full:
        part("prop driver", D(U(cyl_y(7, -32, -30), cyl_y(4.5, -36, -32)), cyl_y(3.5, -37, -29)))
        part("propeller", D(box(-50, 50, -36, -32, -5, 5), cyl_y(4.5, -37, -31)))
        part("prop washer", D(cyl_y(5, -37, -36), cyl_y(2.5, -38, -35)))
        part("prop nut", D(hex_y(8, -41, -37), cyl_y(2.5, -42, -36)))
        threads.append({"point": [0, -39, 2.5], "pitch": 0.8, "hand": "right"})

    # ------------------------------------------------------------ bolts
    def bolt(name, axis, at, head_from, head_dir, length, tpoint):
        """head on the face at coordinate head_from; shank runs opposite head_dir for length"""
        x, y, z = at
        if axis == "z":
            if head_dir > 0:
                shape = U(cyl_z(RH, head_from, head_from + HH, x, y),
                          cyl_z(RS, head_from - length, head_from, x, y))
            else:
                shape = U(cyl_z(RH, head_from - HH, head_from, x, y),
                          cyl_z(RS, head_from, head_from + length, x, y))
        else:  # y
            if head_dir > 0:
                shape = U(cyl_y(RH, head_from, head_from + HH, x, z),
                          cyl_y(RS, head_from - length, head_from, x, z))
            else:
                shape = U(cyl_y(RH, head_from - HH, head_from, x, z),
                          cyl_y(RS, head_from, head_from + length, x, z))
        part(name, shape)
        threads.append({"point": tpoint, "pitch": BOLT_PITCH, "hand": "right"})

    if bolts:
        k = 0
        for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            k += 1
            bolt(f"head bolt {k}", "z", (sx * HB, sy * HB, 0), 28, +1, 9.5,
                 [sx * HB + RS, sy * HB, 20])
        k = 0
        # 1, 2: upper pair (obstructed by the carburettor bolts); 3, 4: lower pair
        for sx, sz in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            k += 1
            bolt(f"backplate bolt {k}", "y", (sx * BP, 0, sz * BP), 14, +1, 8,
                 [sx * BP + RS, 8, sz * BP])
        for k, sx in ((1, 1), (2, -1)):
            bolt(f"carburettor bolt {k}", "z", (sx * BP, CBY, 0), 12, -1, 6.5,
                 [sx * BP + RS, CBY, carb_bottom + 1])
        for k, sx in ((1, 1), (2, -1)):
            bolt(f"front housing bolt {k}", "y", (sx * FB, 0, 0), -14, -1, 10,
                 [sx * FB, -7, RS])

    desc = {
        12: "Single-cylinder glow model aircraft engine after the Enya 09-IV of Wilson's thesis (App. B.4), "
            "12 major parts, no fasteners. Crankshaft along y (propeller at the front, -y), cylinder up (+z), "
            "piston at top dead centre.",
        30: "Single-cylinder glow model aircraft engine after the Enya 09-IV of Wilson's thesis (App. B.4), "
            "all 30 non-bolt parts (prop nut included). Crankshaft along y (propeller at the front, -y), "
            "cylinder up (+z), piston at top dead centre.",
        42: "Single-cylinder glow model aircraft engine after the Enya 09-IV of Wilson's thesis (App. B.4), "
            "42 parts: the 30 of model-engine-30 and 12 bolts (4 head, 4 backplate, 2 carburettor, "
            "2 front housing). The carburettor bolts come up through the intake manifold behind the "
            "backplate; their heads lie in the path of backplate bolts 1 and 2 (App. B.4's obstruction).",
    }[variant]
    doc = {"name": f"model-engine-{variant}", "units": "mm", "description": desc, "parts": parts}
    if threads:
        doc["threads"] = threads
    return doc


def tidy(v):
    if isinstance(v, float):
        v = round(v, 6)
        return int(v) if v == int(v) else v
    if isinstance(v, list): return [tidy(x) for x in v]
    if isinstance(v, dict): return {k: tidy(x) for k, x in v.items()}
    return v

def fmt(v, ind=0, width=130):
    """JSON with nodes that fit in `width` columns on one line, the rest indented by two"""
    one = json.dumps(v, separators=(", ", ": "))
    if len(one) + ind <= width or not isinstance(v, (dict, list)):
        return one
    pad = " " * (ind + 2)
    if isinstance(v, list):
        return "[\n" + ",\n".join(pad + fmt(x, ind + 2, width) for x in v) + "\n" + " " * ind + "]"
    return "{\n" + ",\n".join(pad + json.dumps(k) + ": " + fmt(x, ind + 2, width) for k, x in v.items()) \
        + "\n" + " " * ind + "}"

def dump(doc, path):
    with open(path, "w") as f:
        f.write(fmt(tidy(doc)))
        f.write("\n")

if __name__ == "__main__":
    outdir = sys.argv[1] if len(sys.argv) > 1 else "."
    for v in (12, 30, 42):
        d = build(v)
        assert len(d["parts"]) == v, (v, len(d["parts"]))
        dump(d, f"{outdir}/model-engine-{v}.grasp.json")
        print(v, len(d["parts"]), "parts", len(d.get("threads", [])), "threads")
