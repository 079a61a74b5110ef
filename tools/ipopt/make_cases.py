#!/usr/bin/env python3
"""Write the comparison cases into tools/ipopt/cases/ from examples/*.json (issue 11 item 6).

Glide: examples/glide_qmax400.json with q_max_pa 500/450/400/350/300 and alpha_max_deg 60;
examples/glide_baseline.json with alpha_max_deg 45. Coupled: examples/glide_parachute_baseline.json
(alpha_max_deg 60) as is, with q_max_pa 1000/800/600/400, and with alpha_max_deg 45.
The design guess and everything else is the example's own.
"""
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
ex = os.path.join(here, "..", "..", "examples")
out = os.path.join(here, "cases")
os.makedirs(out, exist_ok=True)


def load(name):
    with open(os.path.join(ex, name + ".json")) as fh:
        return json.load(fh)


def write(name, raw, title):
    raw["name"] = title
    with open(os.path.join(out, name + ".json"), "w") as fh:
        json.dump(raw, fh, indent=2)
        fh.write("\n")


for q in (500, 450, 400, 350, 300):
    raw = load("glide_qmax400")
    raw["constraints"]["q_max_pa"] = q
    raw["constraints"]["alpha_max_deg"] = 60
    write(f"glide_qmax{q}_a60", raw, f"Glide, Qmax {q} Pa, |alpha| <= 60 deg (thesis Table 5-1)")
raw = load("glide_baseline")
raw.setdefault("constraints", {})["alpha_max_deg"] = 45
write("glide_baseline_a45", raw, "Glide baseline, no Q bound, |alpha| <= 45 deg")
raw = load("glide_parachute_baseline")
write("coupled_baseline", raw, raw["name"])
for q in (1000, 800, 600, 400):
    raw = load("glide_parachute_baseline")
    raw["constraints"]["q_max_pa"] = q
    write(f"coupled_qmax{q}", raw, f"Glide + parachute, Qmax {q} Pa, |alpha| <= 60 deg (thesis Table 6-3)")
raw = load("glide_parachute_baseline")
raw["constraints"]["alpha_max_deg"] = 45
write("coupled_baseline_a45", raw, "Glide + parachute baseline, |alpha| <= 45 deg")
