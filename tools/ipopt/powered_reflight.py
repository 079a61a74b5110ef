#!/usr/bin/env python3
"""Re-fly a glide_parachute_powered answer of edl_nlp.py with a Python RK4 (no Rust needed).

`edlopt simulate` does not fly the powered problem yet, so this is the check of such an
answer: the answer's design and control schedules (`answer_case`: `control.throttle`,
`control.thrust_direction_deg`, `control.alpha_deg`, each read piecewise linear in t) flown
backward from touchdown like the NLP and the Rust simulator (s = -t): powered phase
[0, s2], parachute phase [s2, s1] with the whole Viking drag fit (if_else, not the NLP's
sub-phases), glide [s1, S]. It prints the ignition and deployment states against the NLP's
and the miss at the entry state. `--perturb-vy DV` adds DV (m/s) to vy at ignition: the
backward problem's conditioning (README.md).

    python powered_reflight.py RESULT.json [--step 0.025] [--perturb-vy 1e-6]
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casadi as ca  # noqa: E402
import numpy as np  # noqa: E402

import edl_nlp as E  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("result")
    p.add_argument("--step", type=float, default=0.025, help="RK4 step (s)")
    p.add_argument("--perturb-vy", type=float, default=0.0, help="added to vy at ignition (m/s)")
    args = p.parse_args(argv)
    with open(args.result) as fh:
        res = json.load(fh)
    if res.get("problem") != "glide_parachute_powered":
        raise SystemExit("not a glide_parachute_powered result")
    case = E.Case(res["answer_case"], "answer")
    d = res["answer_case"]["design"]
    delta, d0 = math.radians(d["cone_half_angle_deg"]), d["parachute_diameter_m"]
    tmax, prop = d["max_thrust_n"], d["propellant_mass_kg"]
    veh = E.vehicle(case, delta, d0, tmax, prop)
    ctl = res["answer_case"]["control"]
    s = ca.SX.sym("s")

    def schedule(name, key, conv=lambda v: v):
        tab = np.array(ctl[key])  # [[t, value], ...], t increasing (<= 0)
        return ca.interpolant(name, "linear", [-tab[::-1, 0]], conv(tab[::-1, 1]))(s)

    u, phi = schedule("u", "throttle"), schedule("phi", "thrust_direction_deg", np.radians)
    alpha = schedule("alpha", "alpha_deg", np.radians)
    x5, x4 = ca.SX.sym("x", 5), ca.SX.sym("x", 4)
    fw, _ = E.powered_rates(case, x5, u, phi, tmax, veh)
    fp, _, _ = E.parachute_rates(case, x4, veh)
    fg, _ = E.glide_rates(case, x4, alpha, delta, veh)
    Fw, Fp, Fg = (ca.Function(n, [s, x], [-f]) for n, x, f in (("fw", x5, fw), ("fp", x4, fp), ("fg", x4, fg)))

    def rk4(F, x, s0, s1):
        n = max(1, int(math.ceil((s1 - s0) / args.step)))
        h, sv = (s1 - s0) / n, s0
        for _ in range(n):
            k1 = np.array(F(sv, x)).ravel()
            k2 = np.array(F(sv + h / 2, x + h / 2 * k1)).ravel()
            k3 = np.array(F(sv + h / 2, x + h / 2 * k2)).ravel()
            k4 = np.array(F(sv + h, x + h * k3)).ravel()
            x, sv = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), sv + h
        return x

    s2, s1, S = -d["ignition_time_s"], -d["switch_time_s"], res["flight_time_s"]
    m0 = float(veh["m_touchdown"])
    xi = rk4(Fw, np.append(case.landing, m0), 0.0, s2)
    xi_nlp = np.append(np.array(res["powered_x"])[:, -1], res["powered_mass_kg"][-1])
    xi[3] += args.perturb_vy
    xs = rk4(Fp, xi[:4], s2, s1)
    xe = rk4(Fg, xs, s1, S)
    out = {"step_s": args.step, "perturb_vy_mps": args.perturb_vy,
           "ignition_rk4": xi.tolist(), "ignition_nlp": xi_nlp.tolist(),
           "propellant_match_kg": float(xi[4] - m0 - prop),
           "deployment_rk4": xs.tolist(), "deployment_nlp": np.array(res["parachute_x"])[:, -1].tolist(),
           "entry_miss": dict(zip(["x_m", "y_m", "vx_mps", "vy_mps"], (xe - case.entry).tolist()))}
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
