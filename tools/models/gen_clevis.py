# Generator of data/assemblies/clevis.grasp.json: a clevis mount modelled as designers leave it,
# with clearance fits. A frame (base and two lugs) bolted to a mounting plate by four M6 bolts
# through 6.6 mm holes (0.3 mm of play), their heads in counterbores 0.5 mm deeper than the
# heads; a 10 mm pin through 10.4 mm bores in the lugs (0.2 mm of play), held by two collars
# 1 mm outside the lugs; a rod eye between the lugs (touching their inner faces) on the pin with
# the same play. The pin and its collars touch nothing else: only a clearance link joins them to
# the rest.
import json

def box(x0, x1, y0, y1, z0, z1):
    return {"type": "box", "size": [x1 - x0, y1 - y0, z1 - z0], "translation": [x0, y0, z0]}
def zcyl(r, z0, z1, x, y):
    return {"type": "cylinder", "radius": r, "height": z1 - z0, "translation": [x, y, z0]}
def xcyl(r, x0, x1, y, z):
    return {"type": "cylinder", "radius": r, "height": x1 - x0,
            "rotation": {"euler_deg": [0, 90, 0]}, "translation": [x0, y, z]}
def U(*a): return {"type": "union", "of": list(a)}
def D(*a): return {"type": "difference", "of": list(a)}

BOLTS = [(35, 12), (85, 12), (35, 48), (85, 48)]
PIN_Y, PIN_Z = 30, 40
parts, threads = [], []
def part(name, shape): parts.append({"name": name, "shape": shape})

part("plate", D(box(0, 120, 0, 60, -10, 0), *[zcyl(3, -11, 1, x, y) for x, y in BOLTS]))
part("frame", D(U(box(10, 110, 0, 60, 0, 10), box(10, 22, 0, 60, 10, 60), box(98, 110, 0, 60, 10, 60)),
                xcyl(5.2, 9, 111, PIN_Y, PIN_Z),
                *[zcyl(3.3, -1, 11, x, y) for x, y in BOLTS],
                *[zcyl(5.5, 5.5, 11, x, y) for x, y in BOLTS]))
for i, (x, y) in enumerate(BOLTS, 1):
    part(f"bolt {i}", U(zcyl(5, 6, 10, x, y), zcyl(3, -10, 6, x, y)))
    threads.append({"point": [x + 3, y, -5], "pitch": 1.0, "hand": "right"})
part("pin", xcyl(5, 4, 116, PIN_Y, PIN_Z))
part("collar 1", D(xcyl(8, 4, 9, PIN_Y, PIN_Z), xcyl(5, 3, 10, PIN_Y, PIN_Z)))
part("collar 2", D(xcyl(8, 111, 116, PIN_Y, PIN_Z), xcyl(5, 110, 117, PIN_Y, PIN_Z)))
part("eye", D(U(box(22, 98, 20, 40, 30, 50), zcyl(6, 50, 80, 60, PIN_Y)),
              xcyl(5.2, 21, 99, PIN_Y, PIN_Z)))

print(json.dumps({
    "name": "clevis",
    "units": "mm",
    "description": "A clevis mount with clearance fits (tools/models/gen_clevis.py): frame bolted to a "
                   "plate through holes with 0.3 mm of play, bolt heads 0.5 mm above their counterbore "
                   "floors, a pin with 0.2 mm of play in the lugs and in a rod eye, two collars 1 mm "
                   "outside the lugs, a rod eye between the lugs on the pin with the same play.",
    "parts": parts,
    "threads": threads,
}, indent=2))
