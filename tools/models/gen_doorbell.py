# Generator of data/assemblies/doorbell.grasp.json (22 parts) and doorbell-17.grasp.json (17 parts).
import json, sys
def cyl(r, z0, z1, x=0, y=0):
    return {"type": "cylinder", "radius": r, "height": z1 - z0, "translation": [x, y, z0]}
def box(x0, x1, y0, y1, z0, z1):
    return {"type": "box", "size": [x1 - x0, y1 - y0, z1 - z0], "translation": [x0, y0, z0]}
def U(*a): return {"type": "union", "of": list(a)}
def D(*a): return {"type": "difference", "of": list(a)}
def screw(rh, zh0, zh1, rs, zs0, zs1, x, y):
    return U(cyl(rh, zh0, zh1, x, y), cyl(rs, zs0, zs1, x, y))

simplified = len(sys.argv) > 1 and sys.argv[1] == "17"
C1, C2 = (0, 0), (30, 0)          # coil axes
P = (-102, 30)                    # gong post pillar axis
G = (-62, 30)                     # gong axis (on the end of the post's arm)
HM = (-40, 0)                     # hammer axis
SS = (65, 0)                      # spring (armature) screw
BS = (82, 0)                      # bracket screw
CS = (10, 38)                     # battery case screw
T1, T2 = (85, -35), (85, 35)      # terminals
top = 51                          # bracket column top

parts, threads = [], []
def part(name, shape): parts.append({"name": name, "shape": shape})
def thread(axis, r, z, pitch):
    threads.append({"point": [axis[0] + r, axis[1], z], "pitch": pitch, "hand": "right"})

base_holes = [cyl(4, -9, 0, *C1), cyl(4, -9, 0, *C2), cyl(4, -9, 0, *P),
              cyl(2.5, -9, 0, *T1), cyl(2.5, -9, 0, *T2),
              box(-30, 50, 20, 56, -2, 1),                          # pocket locating the battery case
              box(60, 70 if simplified else 90, -10, 10, -2, 1)]   # pocket locating the bracket
if not simplified:
    base_holes += [cyl(2.5, -9, -1, *BS), cyl(2, -9, -1, *CS)]
part("base plate", D(box(-115, 100, -60, 60, -10, 0), *base_holes))
part("yoke", D(box(-15, 45, -10, 10, 0, 6), cyl(4, -1, 7, *C1), cyl(4, -1, 7, *C2)))
for i, c in enumerate((C1, C2), 1):
    part(f"bobbin {i}", D(U(cyl(10, 6, 46, *c), cyl(13, 6, 9, *c), cyl(13, 43, 46, *c)),
                          cyl(4, 5, 47, *c)))
for i, c in enumerate((C1, C2), 1):
    part(f"core {i}", screw(8, 46, 50, 4, -7, 46, *c))
    thread(c, 4, -4, 1.0)
if simplified:
    part("armature bracket", D(box(60, 70, -10, 10, -2, top), cyl(2, top - 12, top + 1, *SS)))
else:
    col = U(box(60, 70, -10, 10, -2, top), box(70, 90, -10, 10, -2, 6))
    part("armature bracket", D(col, box(59, 71, -6, 6, top - 1, top + 1),   # slot for the spring
                               cyl(2, top - 12, top + 1, *SS), cyl(2.5, -3, 7, *BS)))
    part("bracket screw", screw(5, 6, 10, 2.5, -7, 6, *BS))
    thread(BS, 2.5, -5, 0.8)
    part("armature spring", D(box(45, 70, -6, 6, top - 1, top), cyl(2, top - 2, top + 1, *SS)))
part("armature", D(box(-41, 70, -5, 5, top, top + 3), cyl(2, top - 1, top + 4, *SS),
                   cyl(2.5, top - 1, top + 4, *HM)))
part("armature screw" if simplified else "spring screw", screw(5, top + 3, top + 6, 2, 40, top + 3, *SS))
thread(SS, 2, 44, 0.8)
part("hammer", U(cyl(2.5, top, top + 13, *HM), cyl(6, top + 3, top + 13, *HM)))
thread(HM, 2.5, top + 1.5, 0.8)
part("gong post", U(cyl(4, -7, 0, *P), cyl(6, 0, 48, *P), box(P[0], G[0], G[1] - 5, G[1] + 5, 42, 48),
                    cyl(5, 42, 48, *G), cyl(5, 48, 72, *G), cyl(3, 72, 80, *G)))
thread(P, 4, -4, 1.25)
part("gong", D(cyl(30, 50, 75, *G), cyl(27, 49, 72, *G), cyl(3, 71, 76, *G)))
part("gong nut", D(cyl(6, 75, 80, *G), cyl(3, 74, 81, *G)))
thread(G, 3, 77.5, 0.5)
case = D(box(-30, 50, 20, 56, -2, 40), box(-27, 47, 23, 53, 3, 41))
if simplified:
    part("battery case", case)
else:
    part("battery case", D(case, cyl(5, 0, 4, *CS), cyl(2, -3, 1, *CS)))   # counterbored screw hole
    part("case screw", screw(5, 0, 3, 2, -7, 0, *CS))
    thread(CS, 2, -5, 0.7)
part("battery", box(-27, 47, 23, 53, 3, 35))
for i, t in enumerate((T1, T2), 1):
    part(f"terminal {i}", U(cyl(5, 0, 6, *t), cyl(2.5, -7, 16, *t)))
    thread(t, 2.5, -4, 0.8)
    if not simplified:
        part(f"terminal nut {i}", D(cyl(5, 8, 13, *t), cyl(2.5, 7, 14, *t)))
        thread(t, 2.5, 10.5, 0.8)

name = "doorbell-17" if simplified else "doorbell"
desc = ("An electric bell in the manner of the kit of Wilson's thesis (App. B.2, fig. B.3): two coils "
        "(bobbins on iron cores screwed through the yoke into the base plate), an armature strip on a "
        "flat spring clamped by a screw in a slot on top of a bracket (the bracket located in a pocket "
        "of the base and screwed down), a hammer screwed into the armature's end beside a cup-shaped "
        "gong, the gong held by a nut on the stud at the end of the arm of a gong post screwed into the "
        "base, a battery filling an open-topped case (located in a pocket, screwed down through its "
        "floor under the battery), two binding-post terminals with nuts. Wires are not modelled.")
if simplified:
    desc = desc.replace("an armature strip on a flat spring clamped by a screw in a slot on top of a bracket (the bracket located in a pocket of the base and screwed down)",
                        "an armature strip screwed onto a bracket (located in a pocket of the base)")
    desc = desc.replace(" (located in a pocket, screwed down through its floor under the battery)", " (located in a pocket)")
    desc = desc.replace("terminals with nuts", "terminals")
    desc += " Simplified 17-part version of doorbell.grasp.json: no spring, no bracket or case screw, no terminal nuts."
print(json.dumps({"name": name, "units": "mm", "description": desc, "parts": parts, "threads": threads}, indent=1))
