#!/usr/bin/env python3
"""Re-fly an edlopt answer at other integration steps (`edlopt simulate`).

    tools/reflight.py CASE.json RESULT.json [--set wind.scale=0.18] [--steps 0.025,0.0125]

CASE is the case the answer solved (a study's base case with `--set` for
the point's swept values), RESULT an `edlopt solve` result or a point of
`edlopt study --results-dir`. The answer's design and its glide-phase
angle-of-attack history (`control.alpha_deg`, interpolated linearly by the
simulator) are flown at each step; the entry-state miss is printed, to
compare with the case's tolerances (docs/cases.md, `solver.tolerance_*`).
Only the standard library; the binary is $EDLOPT, else target/release/edlopt.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def answer_case(case: dict, result: dict, step_s: float) -> dict:
    raw = json.loads(json.dumps(case))
    raw.pop("warm_start", None)
    d = result["design"]
    design = raw.setdefault("design", {})
    design["cone_half_angle_deg"] = d["cone_half_angle_deg"]
    for key in ("parachute_diameter_m", "switch_time_s"):
        if d.get(key) is not None:
            design[key] = d[key]
    tr = result["trajectory"]
    pts = sorted(
        (t, a) for t, a, ph in zip(tr["t_s"], tr["alpha_deg"], tr["phase"]) if ph == "glide"
    )
    raw["control"] = {"alpha_deg": [[t, max(-90.0, min(90.0, a))] for t, a in pts]}
    raw.setdefault("solver", {})["step_s"] = step_s
    return raw


def set_path(case: dict, assignment: str) -> None:
    path, value = assignment.split("=", 1)
    node = case
    keys = path.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    node[keys[-1]] = float(value)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case")
    p.add_argument("result")
    p.add_argument("--set", action="append", default=[], metavar="PATH=VALUE")
    p.add_argument("--steps", default="0.025,0.0125", help="steps (s), comma-separated")
    p.add_argument("--edlopt", default=os.environ.get(
        "EDLOPT", os.path.join(HERE, "..", "target", "release", "edlopt")))
    args = p.parse_args()
    with open(args.case) as f:
        case = json.load(f)
    case = case.get("base_case", case)
    for a in args.set:
        set_path(case, a)
    with open(args.result) as f:
        result = json.load(f)
    print(f"answer: {result['status']}, mass {result['mass_kg']['total']:.3f} kg")
    for h in (float(s) for s in args.steps.split(",")):
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump(answer_case(case, result, h), fh)
            path = fh.name
        try:
            run = subprocess.run([args.edlopt, "simulate", "--format", "json", path],
                                 capture_output=True, text=True)
        finally:
            os.unlink(path)
        if run.returncode != 0:
            print(f"h {h} s: {run.stderr.strip()}")
            continue
        v = json.loads(run.stdout)["constraint_violation"]
        print(f"h {h} s: miss x {v['x_m']:+.2f} m, y {v['y_m']:+.2f} m, vx {v['vx_mps']:+.4f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
