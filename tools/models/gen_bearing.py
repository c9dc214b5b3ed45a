# Generator of data/assemblies/bearing.grasp.json and bearing-angular.grasp.json: a deep-groove
# ball bearing and its angular-contact variant, modelled with the exact primitives (revolve,
# torus, sphere) so that the balls' contacts are the curved rules'.
#
# Geometry (mm): the balls (radius 3) are centred on the pitch circle of radius 16 in the plane
# z = 0. The inner ring is the profile 10 ≤ r ≤ 14, |z| ≤ 5 revolved about z, minus the groove —
# a torus of centre circle 16 and tube 3, the balls' own radius (a conformal groove) — 1 deep;
# the outer ring is 18 ≤ r ≤ 24, |z| ≤ 5, minus the same torus, also 1 deep. Each ball touches
# each ring along the arc of the tube circle the ring covers and nothing else (the rings are 4
# apart, the balls 2·16·sin(π/n) − 6 apart). In the deep-groove bearing both grooves hold the
# balls from both sides along the axis, so nothing can be taken apart by translations. The
# angular-contact variant removes the outer ring's upper shoulder (its bore is 19.2 above z = 0,
# clear of the balls, whose outermost point is at r = 19): the outer ring comes off downwards,
# then each ball leaves outwards, radially.
#
#   python3 gen_bearing.py [deep|angular] [BALLS] > bearing.grasp.json
import json
import math
import sys

variant = sys.argv[1] if len(sys.argv) > 1 else "deep"
balls = int(sys.argv[2]) if len(sys.argv) > 2 else 8
PITCH, BALL, HALF = 16.0, 3.0, 5.0

def revolve(r0, r1, z0, z1):
    return {"type": "revolve", "points": [[float(r0), z0], [float(r1), z0], [float(r1), z1], [float(r0), z1]]}
groove = {"type": "torus", "major_radius": PITCH, "minor_radius": BALL}
def D(*a): return {"type": "difference", "of": list(a)}

outer = [revolve(18, 24, -HALF, HALF), groove]
if variant == "angular":
    outer.append({"type": "cylinder", "radius": 19.2, "height": HALF + 1, "translation": [0, 0, 0]})
parts = [{"name": "inner ring", "shape": D(revolve(10, 14, -HALF, HALF), groove)},
         {"name": "outer ring", "shape": D(*outer)}]
for k in range(balls):
    a = 2 * math.pi * k / balls
    parts.append({"name": f"ball {k + 1}",
                  "shape": {"type": "sphere", "radius": BALL,
                            "translation": [round(PITCH * math.cos(a), 9),
                                            round(PITCH * math.sin(a), 9), 0]}})
name = "bearing" if variant == "deep" else "bearing-angular"
description = {
    "deep": f"A deep-groove ball bearing: inner and outer rings with conformal toroidal grooves "
            f"and {balls} balls of radius 3 on a pitch circle of radius 16. Both grooves hold the "
            f"balls along the axis: it cannot be taken apart by translations.",
    "angular": f"The bearing with the outer ring's upper shoulder removed (angular-contact style): "
               f"the outer ring comes off downwards, then the {balls} balls leave radially.",
}[variant]
print(json.dumps({"name": name, "units": "mm",
                  "description": description + " (tools/models/gen_bearing.py)", "parts": parts},
                 indent=2))
