#!/usr/bin/env python3
"""IPOPT's limit of one case parameter (e.g. the tail-wind scale), by bisection.

    tools/ipopt/.venv/bin/python tools/ipopt/threshold.py STUDY_OR_CASE.json \
        [--path wind.scale] [--lo 0] [--hi 1] [--resolution 0.0025]

The independent counterpart of an edlopt threshold study (docs/studies.md):
each value is one fresh `edl_nlp.py` solve from its own start, no
continuation, success = IPOPT's `Solve_Succeeded` or
`Solved_To_Acceptable_Level`. The bisection assumes success below the limit
and failure above it; every value tried is printed, so a non-monotone
answer shows. A study file's `base_case` is used as the case.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SUCCESS = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def set_path(case: dict, path: str, value: float) -> None:
    node = case
    keys = path.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    node[keys[-1]] = value


def solve(case: dict, path: str, value: float) -> tuple[bool, str, float | None]:
    raw = json.loads(json.dumps(case))
    set_path(raw, path, value)
    with tempfile.TemporaryDirectory() as d:
        cp, out = os.path.join(d, "case.json"), os.path.join(d, "r.json")
        with open(cp, "w") as f:
            json.dump(raw, f)
        p = subprocess.run([sys.executable, os.path.join(HERE, "edl_nlp.py"), cp, "--out", out],
                           capture_output=True, text=True)
        if p.returncode != 0 or not os.path.exists(out):
            return False, (p.stderr.strip().splitlines() or ["error"])[-1], None
        with open(out) as f:
            r = json.load(f)
    status = r.get("status", "?")
    return bool(r.get("success", status in SUCCESS)), status, r.get("mass_kg")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case")
    p.add_argument("--path", default="wind.scale")
    p.add_argument("--lo", type=float, default=0.0)
    p.add_argument("--hi", type=float, default=1.0)
    p.add_argument("--resolution", type=float, default=0.0025)
    args = p.parse_args()
    with open(args.case) as f:
        case = json.load(f)
    case = case.get("base_case", case)

    def attempt(v: float) -> bool:
        ok, status, mass = solve(case, args.path, v)
        m = f", {mass:.3f} kg" if isinstance(mass, (int, float)) else ""
        print(f"{args.path} = {v:.5f}: {status}{m}", flush=True)
        return ok

    lo, hi = args.lo, args.hi
    if not attempt(lo):
        print(f"limit: none (fails at {lo})")
        return 0
    if attempt(hi):
        print(f"limit: >= {hi}")
        return 0
    while hi - lo > args.resolution:
        mid = 0.5 * (lo + hi)
        if attempt(mid):
            lo = mid
        else:
            hi = mid
    print(f"limit: {lo:.5f} (first failure found at {hi:.5f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
