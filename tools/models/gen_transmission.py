# Generator of data/assemblies/transmission-11.grasp.json and transmission-21.grasp.json: an
# axisymmetric transmission after De Fazio and Whitney's "Assembly from Industry" (thesis App. B.1).
# Usage: python3 gen_transmission.py OUTDIR (tools/models/regenerate runs it).
import json, math, sys

def cyl(r, z0, z1, x=0.0, y=0.0):
    return {"type": "cylinder", "radius": r, "height": round(z1 - z0, 6), "translation": [x, y, z0]}

def ring(ro, ri, z0, z1):
    return {"type": "difference", "of": [cyl(ro, z0, z1), cyl(ri, z0 - 1, z1 + 1)]}

def rnd(v):
    v = round(v, 6)
    return 0.0 if v == 0 else v

# bolt circles
FRONT_R, FRONT_N, FRONT_SHANK = 43.0, 4, 3.0      # M6 front cover bolts
END_R, END_N, END_SHANK = 55.0, 6, 2.5            # M5 end cover bolts
front_pos = [(rnd(FRONT_R*math.cos(math.radians(90*i))), rnd(FRONT_R*math.sin(math.radians(90*i)))) for i in range(FRONT_N)]
end_pos = [(rnd(END_R*math.cos(math.radians(30+60*i))), rnd(END_R*math.sin(math.radians(30+60*i)))) for i in range(END_N)]

def build(with_bolts):
    parts = []
    # housing: body r50 z0..120, flange r60 z105..120; stepped bore
    housing_cuts = [
        cyl(35, -1, 15),      # front bearing seat
        cyl(25, 14, 26),      # web hole
        cyl(28, 25, 70),      # chamber
        cyl(35, 70, 121),     # rear bearing seat / end cover spigot
    ]
    for (x, y) in front_pos:
        housing_cuts.append(cyl(FRONT_SHANK, -1, 20, x, y))    # blind tapped M6, 20 deep (shank reaches 14)
    for (x, y) in end_pos:
        housing_cuts.append(cyl(END_SHANK, 104, 121, x, y))    # tapped through the flange
    parts.append({"name": "housing", "shape": {"type": "difference", "of": [
        {"type": "union", "of": [cyl(50, 0, 120), cyl(60, 105, 120)]}] + housing_cuts}})
    parts.append({"name": "front bearing", "shape": ring(35, 15, 0, 15)})
    parts.append({"name": "input shaft", "shape": {"type": "union", "of": [
        cyl(12, -40, 0), cyl(15, 0, 15), cyl(20, 15, 20), cyl(12, 20, 40)]}})
    fc_cuts = [cyl(12, -11, 1)]
    for (x, y) in front_pos:
        fc_cuts.append(cyl(FRONT_SHANK, -11, 1, x, y))
    parts.append({"name": "front cover", "shape": {"type": "difference", "of": [cyl(50, -10, 0)] + fc_cuts}})
    parts.append({"name": "spline hub", "shape": ring(22, 12, 20, 50)})
    parts.append({"name": "output shaft", "shape": {"type": "union", "of": [
        cyl(12, 40, 50), cyl(26, 50, 55), cyl(15, 55, 170)]}})
    parts.append({"name": "spacer", "shape": ring(24, 15, 55, 70)})
    parts.append({"name": "rear bearing", "shape": ring(35, 15, 70, 85)})
    parts.append({"name": "retaining nut", "shape": ring(25, 15, 85, 95)})
    parts.append({"name": "oil seal", "shape": ring(22, 15, 120, 126)})
    ec_cuts = [cyl(17, 119, 133), cyl(22, 119, 126)]
    for (x, y) in end_pos:
        ec_cuts.append(cyl(END_SHANK, 119, 133, x, y))
    parts.append({"name": "end cover", "shape": {"type": "difference", "of": [
        {"type": "union", "of": [cyl(60, 120, 132), ring(35, 27, 85, 120.5)]}] + ec_cuts}})
    threads = [{"point": [15, 0, 90], "pitch": 1.5, "hand": "right"}]
    if with_bolts:
        for i, (x, y) in enumerate(front_pos):
            parts.append({"name": f"front cover bolt {i+1}", "pose": {"translation": [x, y, 0]},
                          "shape": {"type": "union", "of": [cyl(5.5, -16, -10), cyl(FRONT_SHANK, -10, 14)]}})
            threads.append({"point": [rnd(x + FRONT_SHANK*(x/FRONT_R)), rnd(y + FRONT_SHANK*(y/FRONT_R)), 7], "pitch": 1, "hand": "right"})
        for i, (x, y) in enumerate(end_pos):
            parts.append({"name": f"end cover bolt {i+1}", "pose": {"translation": [x, y, 0]},
                          "shape": {"type": "union", "of": [cyl(4.5, 132, 138), cyl(END_SHANK, 110, 132)]}})
            threads.append({"point": [rnd(x + END_SHANK*(x/END_R)), rnd(y + END_SHANK*(y/END_R)), 115], "pitch": 0.8, "hand": "right"})
    n = len(parts)
    desc = ("An axisymmetric transmission in the manner of De Fazio and Whitney's 'Assembly from Industry' "
            "(Wilson's thesis App. B.1, figs. B.1/B.2), axis z, front (input) side below, end (output) side above: "
            "a flanged housing with a stepped bore and a central web; the input shaft on the front bearing, which the web stops "
            "from above and the front cover from below; a spline hub coupling the input shaft to the output shaft; "
            "the output shaft carrying a spacer, the rear bearing (on a housing shoulder) and a retaining nut (M30x1.5); "
            "the end cover, whose spigot clamps the rear bearing, with an oil seal pressed in from inside")
    if with_bolts:
        desc += "; 4 M6 bolts hold the front cover and 6 M5 bolts the end cover, all threaded into the housing."
    else:
        desc += "; the cover bolts are not modelled (their holes are)."
    return {"name": f"transmission-{n}", "units": "mm", "description": desc, "parts": parts, "threads": threads}

def tidy(o):
    if isinstance(o, float) and o == int(o): return int(o)
    if isinstance(o, list): return [tidy(x) for x in o]
    if isinstance(o, dict): return {k: tidy(v) for k, v in o.items()}
    return o

def dump(obj, path):
    obj = tidy(obj)
    # compact numeric arrays
    s = json.dumps(obj, indent=2)
    import re
    s = re.sub(r"\[\s+([-0-9.,\s]+?)\s+\]", lambda m: "[" + ", ".join(x.strip() for x in m.group(1).split(",")) + "]", s)
    open(path, "w").write(s + "\n")

out = sys.argv[1]
dump(build(False), f"{out}/transmission-11.grasp.json")
dump(build(True), f"{out}/transmission-21.grasp.json")
