# Generator of data/assemblies/friction-tester.grasp.json: a friction-testing rig in the manner of
# the thesis' skin machine (App. B.3), 12 main parts and 24 M6 screws.
# Usage: python3 gen_friction.py OUT.grasp.json [REGEX of parts to drop, for scratch variants]
# (tools/models/regenerate runs it).
import json, sys

def box(x0, x1, y0, y1, z0, z1):
    return {"type": "box", "size": [x1 - x0, y1 - y0, z1 - z0], "translation": [x0, y0, z0]}

def zcyl(r, x, y, z0, z1):
    return {"type": "cylinder", "radius": r, "height": z1 - z0, "translation": [x, y, z0]}

def xcyl(r, y, z, x0, x1):
    # cylinder along +x from x0 to x1
    return {"type": "cylinder", "radius": r, "height": x1 - x0,
            "rotation": {"euler_deg": [0, 90, 0]}, "translation": [x0, y, z]}

def diff(a, *rest):
    return {"type": "difference", "of": [a] + list(rest)}

def union(*xs):
    return {"type": "union", "of": list(xs)}

R = 3.0      # screw shank radius (M6)
RH = 5.0     # head radius
HH = 4.0     # head height
PITCH = 1.0

parts = []
threads = []

def part(name, shape):
    parts.append({"name": name, "shape": shape})

def vscrew(name, x, y, zbot, ztop, zthread):
    """vertical screw, head on top (ztop..ztop+HH), shank zbot..ztop, thread point at zthread"""
    parts.append({"name": name, "pose": {"translation": [x, y, 0]},
                  "shape": union(zcyl(RH, 0, 0, ztop, ztop + HH), zcyl(R, 0, 0, zbot, ztop))})
    threads.append({"point": [x + R, y, zthread], "pitch": PITCH, "hand": "right", "_owner": name})

def xscrew(name, y, z, xhead, xtip, xthread):
    """screw along x; head outside at xhead (face), shank from xhead to xtip"""
    if xtip < xhead:   # head on +x side, shank points -x
        head = xcyl(RH, 0, 0, xhead, xhead + HH)
        shank = xcyl(R, 0, 0, xtip, xhead)
    else:
        head = xcyl(RH, 0, 0, xhead - HH, xhead)
        shank = xcyl(R, 0, 0, xhead, xtip)
    parts.append({"name": name, "pose": {"translation": [0, y, z]}, "shape": union(head, shank)})
    threads.append({"point": [xthread, y, z + R], "pitch": PITCH, "hand": "right", "_owner": name})

RAILS = [("front rail", -60.0), ("rear rail", 60.0)]
import os
RAIL_SCREW_X = [float(v) for v in os.environ.get("RAIL_SCREW_X", "-180,0,90,180").split(",")]
RAIL_END = float(os.environ.get("RAIL_END", "199"))
MOUNT_SCREW_Y = [float(v) for v in os.environ.get("MOUNT_SCREW_Y", "-50,50").split(",")]
BLOCKS = [("bearing block 1", 55.0), ("bearing block 2", 125.0)]
BLOCK_SCREW_Y = [-30.0, 30.0]
END_SCREW_Y = [-85.0, -35.0, 35.0, 85.0]
CLAMP_SCREWS = [(-132.5, -42.5), (-132.5, 42.5), (-47.5, -42.5), (-47.5, 42.5)]
SENSOR_SCREW_Z = [88.0, 112.0]

# ---- base frame plate: 400 x 200 x 20, tapped holes for rails, bearing blocks, end plates
base_holes = []
for _, yr in RAILS:
    for x in RAIL_SCREW_X:
        base_holes.append(zcyl(R, x, yr, 4, 21))          # blind M6, 16 deep
for _, xc in BLOCKS:
    for y in BLOCK_SCREW_Y:
        base_holes.append(zcyl(R, xc, y, 4, 21))
for y in END_SCREW_Y:
    base_holes.append(xcyl(R, y, 10, 170, 201))           # end plate side, 30 deep
for y in MOUNT_SCREW_Y:
    base_holes.append(xcyl(R, y, 10, -201, -170))         # motor mount side
part("base plate", diff(box(-200, 200, -100, 100, 0, 20), *base_holes))

# ---- two linear guide rails of T profile (stem 12 wide, flange 24 wide), counterbored screws
for name, yr in RAILS:
    holes = []
    for x in RAIL_SCREW_X:
        holes.append(zcyl(R, x, yr, 19, 36))
        holes.append(zcyl(RH, x, yr, 35, 41))             # counterbore 5 deep, head sits 1 below top
    part(name, diff(union(box(-RAIL_END, RAIL_END, yr - 6, yr + 6, 20, 32),
                          box(-RAIL_END, RAIL_END, yr - 12, yr + 12, 32, 40)), *holes))

# ---- carriage: T-slots wrap both rails (prismatic along x only), tapped holes for the clamp screws
cut = []
for _, yr in RAILS:
    cut.append(box(-151, -29, yr - 6, yr + 6, 24, 32))
    cut.append(box(-151, -29, yr - 12, yr + 12, 32, 40))
for (x, y) in CLAMP_SCREWS:
    cut.append(zcyl(R, x, y, 45, 61))                     # blind, 15 deep
part("carriage", diff(box(-150, -30, -90, 90, 25, 60), *cut))

# ---- sample plate (skin holder) and clamp plate (window frame)
part("sample plate", diff(box(-140, -40, -50, 50, 60, 66),
                          *[zcyl(R, x, y, 59, 67) for (x, y) in CLAMP_SCREWS]))
part("clamp plate", diff(box(-140, -40, -50, 50, 66, 72),
                         box(-125, -55, -35, 35, 65, 73),
                         *[zcyl(R, x, y, 65, 73) for (x, y) in CLAMP_SCREWS]))

# ---- load arm: rod r 8 along x at z 100 with a flat probe resting on the sample plate
part("load arm", union(xcyl(8, 0, 100, -98, 150), zcyl(5, -90, 0, 66, 100)))

# ---- two pillow bearing blocks carrying the load arm (bore r 8 along x)
for name, xc in BLOCKS:
    part(name, diff(union(box(xc - 15, xc + 15, -40, 40, 20, 35),
                          box(xc - 15, xc + 15, -20, 20, 35, 115)),
                    xcyl(8, 0, 100, xc - 16, xc + 16),
                    *[zcyl(R, xc, y, 19, 36) for y in BLOCK_SCREW_Y]))

# ---- force sensor block, cantilevered from the end plate; the load arm's end bears on it
part("force sensor block", diff(box(150, 200, -20, 20, 80, 120),
                                *[xcyl(R, 0, z, 165, 201) for z in SENSOR_SCREW_Z]))

# ---- end plate (+x) and motor mount plate (-x), screwed to the base's end faces
part("end plate", diff(box(200, 215, -100, 100, 0, 130),
                       *[xcyl(R, y, 10, 199, 216) for y in END_SCREW_Y],
                       *[xcyl(R, 0, z, 199, 216) for z in SENSOR_SCREW_Z]))
part("motor mount plate", diff(box(-215, -200, -100, 100, 0, 100),
                               xcyl(12, 0, 42.5, -216, -199),          # motor spigot bore
                               *[xcyl(R, y, 10, -216, -199) for y in MOUNT_SCREW_Y]))

# ---- the 24 screws
for name, yr in RAILS:
    for i, x in enumerate(RAIL_SCREW_X):
        vscrew(f"{name} screw {i+1}", x, yr, 8, 35, 14)
for name, xc in BLOCKS:
    for i, y in enumerate(BLOCK_SCREW_Y):
        vscrew(f"{name} screw {i+1}", xc, y, 8, 35, 14)
for i, (x, y) in enumerate(CLAMP_SCREWS):
    vscrew(f"clamp screw {i+1}", x, y, 50, 72, 55)
for i, y in enumerate(END_SCREW_Y):
    xscrew(f"end plate screw {i+1}", y, 10, 215, 180, 190)
for i, z in enumerate(SENSOR_SCREW_Z):
    xscrew(f"sensor screw {i+1}", 0, z, 215, 170, 185)
for i, y in enumerate(MOUNT_SCREW_Y):
    xscrew(f"motor mount screw {i+1}", y, 10, -215, -180, -190)

doc = {
    "name": "friction-tester",
    "units": "mm",
    "description": ("A friction-testing rig in the manner of the thesis' skin machine (App. B.3): "
                    "12 main parts held by 24 M6 screws (pitch 1, right-hand): 4 per rail, 2 per bearing block, "
                    "4 through the clamp and sample plates into the carriage, 4 for the end plate, 2 for the force "
                    "sensor block, 2 for the motor mount plate. A carriage with two T-slots rides on two T-profile "
                    "rails (counterbored screws into the base plate; rails end 1 mm short of the end plates), "
                    "prismatic along x only and over-constrained; the skin sample plate and a window clamp plate "
                    "are screwed to the carriage; a load arm slides in two pillow bearing blocks screwed to the "
                    "base, its flat probe resting on the sample through the clamp window and its end bearing on the "
                    "force sensor block screwed to the end plate (+x); the motor mount plate closes the -x end. "
                    "Every screw can come out first, in any order; the carriage leaves only along -x, after the "
                    "motor mount plate and the load arm."),
    "parts": parts,
    "threads": threads,
}
import re
out = sys.argv[1]
if len(sys.argv) > 2:   # scratch variants: drop parts whose name matches the regex
    rx = re.compile(sys.argv[2])
    drop = {p["name"] for p in parts if rx.search(p["name"])}
    doc["parts"] = [p for p in parts if p["name"] not in drop]
    doc["threads"] = [t for t in threads if t["_owner"] not in drop]
    parts, threads = doc["parts"], doc["threads"]
json.dump([t["_owner"] for t in threads], open(out + ".owners", "w"))
for t in threads:
    t.pop("_owner", None)
with open(out, "w") as f:
    json.dump(doc, f, indent=1)
print(len(parts), "parts,", len(threads), "threads")
