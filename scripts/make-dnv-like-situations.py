#!/usr/bin/env python3
# Writes 55 synthetic traffic situations in DNV's maritime-schema format
# (schemaVersion 0.2.0): every multiset of one to three encounter codes (HO,
# CR-GW, CR-SO, OT-GW, OT-SO) in the numbering of DNV's baseline set, with
# target speeds in the generator's ranges (encounter_settings.json) but with
# this script's own geometry: each target meets the own ship (north at 10 kn
# for 30 min) with CPA 0 at a random time of 700-1100 s. Not DNV's files: a
# stress set for `roadtest run --suite DIR` (docs/scenarios.md). Some
# geometries are classified otherwise at detection than their code says;
# `roadtest scenario check DIR` lists them.
#   scripts/make-dnv-like-situations.py OUT_DIR [SEED]
import json, math, random, itertools, sys
random.seed(int(sys.argv[2]) if len(sys.argv) > 2 else 7)
out = sys.argv[1]
import os
os.makedirs(out, exist_ok=True)
lat0, lon0 = 58.763449, 10.490654
a = 6378137.0; f = 1/298.257223563; e2 = f*(2-f)
M = a*(1-e2)/(1-e2*math.sin(math.radians(lat0))**2)**1.5
N = a/math.sqrt(1-e2*math.sin(math.radians(lat0))**2)
def ll(x, y):
    return {"lon": lon0 + math.degrees(x/(N*math.cos(math.radians(lat0)))), "lat": lat0 + math.degrees(y/M)}
kn = 1852/3600
own_kn = 10.0
def vel(h, v): return (v*math.sin(math.radians(h)), v*math.cos(math.radians(h)))
def target(code):
    T = random.uniform(700, 1100)
    own_v = own_kn*kn
    P = (0.0, own_v*T)
    if code == "HO":
        course = 180 + random.uniform(-4, 4); ratio = random.uniform(0.5, 1.5)
    elif code == "CR-GW":
        course = random.uniform(200, 320); ratio = random.uniform(0.5, 1.5)
    elif code == "CR-SO":
        course = random.uniform(40, 160); ratio = random.uniform(0.5, 1.5)
    elif code == "OT-GW":
        course = random.uniform(-20, 20); ratio = random.uniform(0.25, 0.75)
    else:
        course = random.uniform(-20, 20); ratio = random.uniform(1.5, 2.0)
    course %= 360
    sp = own_kn*ratio
    vx, vy = vel(course, sp*kn)
    sx, sy = P[0]-vx*T, P[1]-vy*T
    L = sp*kn*1800
    ex, ey = sx+vx*1800, sy+vy*1800
    return {"initial": {"heading": round(course, 2), "navStatus": "Under way using engine"},
            "waypoints": [{"position": ll(sx, sy), "leg": {"sog": round(sp, 2)}},
                          {"position": ll(ex, ey), "leg": {"sog": round(sp, 2)}}],
            "static": {"id": 2, "name": "target_ship", "dimensions": {"length": 50.0, "width": 10.0, "height": 8.0, "a": 25.0, "b": 25.0, "c": 5.0, "d": 5.0}, "shipType": "Cargo"}}
codes = ["HO", "CR-GW", "CR-SO", "OT-GW", "OT-SO"]
combos = []
for n in (1, 2, 3):
    combos += list(itertools.combinations_with_replacement(codes, n))
for i, combo in enumerate(combos):
    ts = []
    for k, c in enumerate(combo):
        t = target(c); t["static"]["id"] = k+2; t["static"]["name"] = f"target_ship_{k+1}"; ts.append(t)
    doc = {"trafficgenVersion": "synthetic", "schemaVersion": "0.2.0", "title": ", ".join(combo),
           "description": "synthetic", "ownShip": {"initial": {"heading": 0.0, "navStatus": "Under way using engine"},
           "waypoints": [{"position": ll(0, 0), "leg": {"sog": own_kn}}, {"position": ll(0, own_kn*kn*1800), "leg": {"sog": own_kn}}],
           "static": {"id": 1, "mmsi": 257847600, "name": "BASTO VI", "dimensions": {"length": 122.0, "width": 20.0, "height": 8.0, "a": 61.0, "b": 61.0, "c": 10.0, "d": 10.0}, "shipType": "Passenger"}},
           "targetShips": ts}
    json.dump(doc, open(f"{out}/traffic_situation_{i+1:02d}.json", "w"), indent=1)
print(len(combos))
