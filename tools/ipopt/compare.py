#!/usr/bin/env python3
"""Side-by-side timing: `edlopt solve CASE.json` against the IPOPT solve of the same case.

For each case and each of R rounds, alternately (so machine noise hits both alike):
  * `$EDLOPT solve CASE.json` as a whole process: wall time, and the result JSON
    (status, iterations, mass_kg.total, max_q_pa, design);
  * `python edl_nlp.py CASE.json --out R.json` as a fresh process: its wall time
    (Python start-up, CasADi import, NLP build, solve, JSON out) and the `nlpsol`
    call alone (what the solver reports).
Medians over the R rounds. Then one Rust re-flight (`edlopt simulate`) of the IPOPT
answer at the Rust default step and half of it. Prints a markdown table; --json FILE
writes every number.

    EDLOPT=/path/to/edlopt python compare.py                 # all cases in cases/
    python compare.py --edlopt BIN --repeat 5 cases/coupled_baseline.json
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CASES = [
    "glide_qmax500_a60", "glide_qmax450_a60", "glide_qmax400_a60", "glide_qmax350_a60", "glide_qmax300_a60",
    "glide_baseline_a45", "coupled_baseline", "coupled_qmax1000", "coupled_qmax800", "coupled_qmax600",
    "coupled_qmax400", "coupled_baseline_a45", "coupled_powered", "coupled_powered_tail_most_50",
]
DEFAULT_STEP = {"glide": 0.1, "glide_parachute": 0.025, "glide_parachute_powered": 0.025}


def run_edlopt(binary: str, case: str, timeout: float) -> dict:
    t0 = time.perf_counter()
    try:
        p = subprocess.run([binary, "solve", case], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"wall_s": time.perf_counter() - t0, "error": f"timeout {timeout:g} s"}
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        return {"wall_s": wall, "error": (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]}
    r = json.loads(p.stdout)
    return {"wall_s": wall, "status": r.get("status"), "stop_reason": r.get("stop_reason"),
            "iterations": r.get("iterations"),
            "presolve_iterations": r.get("presolve_iterations"), "gamma": r.get("gamma"), "mass_kg": r["mass_kg"]["total"], "penalty_kg": r.get("penalty"),
            "max_q_pa": r.get("max_q_pa"), "design": r.get("design"),
            "constraint_violation": r.get("constraint_violation")}


def run_ipopt(python: str, case: str, extra: list[str], timeout: float) -> dict:
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as fh:
        out = fh.name
    try:
        t0 = time.perf_counter()
        try:
            p = subprocess.run([python, os.path.join(HERE, "edl_nlp.py"), case, "--out", out, *extra],
                               capture_output=True, text=True, timeout=timeout, cwd=HERE)
        except subprocess.TimeoutExpired:
            return {"process_wall_s": time.perf_counter() - t0, "error": f"timeout {timeout:g} s"}
        wall = time.perf_counter() - t0
        if p.returncode != 0:
            return {"process_wall_s": wall, "error": (p.stderr.strip().splitlines() or ["?"])[-1]}
        with open(out) as fh:
            r = json.load(fh)
    finally:
        if os.path.exists(out):
            os.unlink(out)
    r["process_wall_s"] = wall
    return r


def reflight(binary: str, answer_case: dict, steps: list[float]) -> list[dict]:
    res = []
    for h in steps:
        raw = json.loads(json.dumps(answer_case))
        raw.setdefault("solver", {})["step_s"] = h
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump(raw, fh)
            path = fh.name
        try:
            p = subprocess.run([binary, "simulate", "--format", "json", path], capture_output=True, text=True)
        finally:
            os.unlink(path)
        if p.returncode != 0:
            res.append({"step_s": h, "error": (p.stderr.strip().splitlines() or ["?"])[0]})
            continue
        r = json.loads(p.stdout)
        v = r["constraint_violation"]
        res.append({"step_s": h, "psi_x_m": v["x_m"], "psi_y_m": v["y_m"], "psi_vx_mps": v["vx_mps"],
                    "mass_kg": r["mass_kg"]["total"], "max_q_pa": r["max_q_pa"]})
    return res


def med(rows, key):
    vals = [r[key] for r in rows if r.get(key) is not None]
    return statistics.median(vals) if vals else None


def fmt(v, spec=".3f", none="—"):
    return none if v is None else format(v, spec)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("cases", nargs="*", help="case JSON files (default: the 14 of DEFAULT_CASES)")
    p.add_argument("--edlopt", default=os.environ.get("EDLOPT", os.path.join(HERE, "..", "..", "target",
                                                                             "debug", "edlopt")))
    p.add_argument("--python", default=sys.executable, help="the Python that runs edl_nlp.py")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--timeout", type=float, default=600.0, help="per process (s)")
    p.add_argument("--ipopt-args", default="", help="extra edl_nlp.py arguments, one string")
    p.add_argument("--no-reflight", action="store_true")
    p.add_argument("--json", metavar="FILE")
    p.add_argument("--table-from", metavar="FILE", help="only print the tables of an earlier --json FILE")
    args = p.parse_args(argv)
    if args.table_from:
        with open(args.table_from) as fh:
            print_table(json.load(fh)["rows"])
        return 0
    cases = args.cases or [os.path.join(HERE, "cases", c + ".json") for c in DEFAULT_CASES]
    cases = [os.path.abspath(c) for c in cases]  # edl_nlp.py runs in HERE
    extra = args.ipopt_args.split()
    if not os.path.exists(args.edlopt):
        raise SystemExit(f"no edlopt binary at {args.edlopt} (set $EDLOPT or --edlopt)")
    started = datetime.datetime.now(datetime.timezone.utc)
    print(f"# {started:%Y-%m-%d %H:%M} UTC; edlopt {os.path.realpath(args.edlopt)}; "
          f"load average {os.getloadavg()}; {os.cpu_count()} cores; repeat {args.repeat}", flush=True)
    rows = []
    for case in cases:
        name = os.path.splitext(os.path.basename(case))[0]
        with open(case) as fh:
            problem = json.load(fh).get("problem", "glide")
        ed, ip, loads = [], [], []
        for i in range(args.repeat):
            loads.append(os.getloadavg()[0])
            first, second = (run_edlopt, run_ipopt) if i % 2 == 0 else (run_ipopt, run_edlopt)
            for f in (first, second):
                if f is run_edlopt:
                    ed.append(run_edlopt(args.edlopt, case, args.timeout))
                else:
                    ip.append(run_ipopt(args.python, case, extra, args.timeout))
            print(f"{name} round {i + 1}: edlopt {ed[-1].get('status', ed[-1].get('error'))} "
                  f"{ed[-1]['wall_s']:.2f} s; IPOPT {ip[-1].get('status', ip[-1].get('error'))} "
                  f"{ip[-1]['process_wall_s']:.2f} s (solve {fmt(ip[-1].get('nlpsol_wall_s'), '.2f')} s)",
                  flush=True)
        e, q = ed[-1], ip[-1]
        row = {"case": name, "problem": problem, "load_1min": loads,
               "edlopt": {**{k: v for k, v in e.items() if k != "wall_s"}, "wall_s": med(ed, "wall_s"),
                          "wall_runs_s": [r["wall_s"] for r in ed]},
               "ipopt": {k: q.get(k) for k in ("status", "success", "iterations", "stages", "mass_kg", "delta_deg",
                                                "D0_m", "switch_time_s", "max_q_pa", "max_q_glide_pa",
                                                "max_q_parachute_pa", "mach_parachute_range",
                                                "max_alpha_rate_deg_s", "regulariser_kg", "flight_time_s",
                                                "N_glide", "N_para", "q_formulation", "start", "error",
                                                "n_variables", "n_constraints", "build_s")},
               }
        row["ipopt"].update(process_wall_s=med(ip, "process_wall_s"), nlpsol_wall_s=med(ip, "nlpsol_wall_s"),
                            process_runs_s=[r["process_wall_s"] for r in ip],
                            nlpsol_runs_s=[r.get("nlpsol_wall_s") for r in ip])
        if not args.no_reflight and "answer_case" in q:
            row["ipopt"]["reflight"] = reflight(args.edlopt, q["answer_case"],
                                                [DEFAULT_STEP[problem], DEFAULT_STEP[problem] / 2])
        rows.append(row)
    print_table(rows)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"started_utc": started.isoformat(), "edlopt": os.path.realpath(args.edlopt),
                       "load_avg_end": os.getloadavg(), "repeat": args.repeat, "rows": rows}, fh, indent=1)
    return 0


def print_table(rows):
    print()
    print("| case | edlopt status | iter | mass (kg) | max Q (Pa) | wall (s) | IPOPT status | iter | mass (kg) "
          "| max Q (Pa) | wall, process (s) | wall, nlpsol (s) | edlopt / IPOPT nlpsol | edlopt / IPOPT process "
          "| edlopt − IPOPT mass (kg) | IPOPT re-flight miss x, y (m), vx (m/s) at h, h/2 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        e, q = r["edlopt"], r["ipopt"]
        ratio = e["wall_s"] / q["process_wall_s"] if q.get("process_wall_s") else None
        solver_ratio = e["wall_s"] / q["nlpsol_wall_s"] if q.get("nlpsol_wall_s") else None
        pre = e.get("presolve_iterations")
        iters = f"{e.get('iterations', '—')}" + (f" (+{pre})" if pre else "")
        dm = e["mass_kg"] - q["mass_kg"] if e.get("mass_kg") is not None and q.get("mass_kg") is not None else None
        miss = []
        for c in q.get("reflight", []):
            miss.append("refused" if "error" in c else f"{c['psi_x_m']:+.2f}, {c['psi_y_m']:+.2f}, {c['psi_vx_mps']:+.4f}")
        ipst = q.get("status") or q.get("error")
        print(f"| {r['case']} | {e.get('status') or e.get('error')} | {iters} | "
              f"{fmt(e.get('mass_kg'))} | {fmt(e.get('max_q_pa'), '.1f')} | {fmt(e['wall_s'], '.2f')} | "
              f"{ipst} | {q.get('iterations', '—')} | {fmt(q.get('mass_kg'))} | {fmt(q.get('max_q_pa'), '.1f')} | "
              f"{fmt(q.get('process_wall_s'), '.2f')} | {fmt(q.get('nlpsol_wall_s'), '.2f')} | {fmt(solver_ratio, '.2f')} | {fmt(ratio, '.2f')} | "
              f"{fmt(dm, '+.3f')} | {' / '.join(miss)} |")
    print()
    print("IPOPT answers (medians of the wall times; re-flight = `edlopt simulate` of the answer, psi at h and h/2):")
    print()
    print("| case | IPOPT status | iter (per solve) | mass (kg) | delta_c (deg) | D0 (m) | t_s1 (s) | max Q glide (Pa) "
          "| max Q parachute (Pa) | parachute Mach | max abs(dalpha/dt) (deg/s) | regulariser (kg) "
          "| wall, process (s) | wall, nlpsol (s) | re-flight x, y (m), vx (m/s) at h | at h/2 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        q = r["ipopt"]
        if q.get("mass_kg") is None:
            print(f"| {r['case']} | {q.get('error')} |" + " |" * 14)
            continue
        st = "+".join(str(v["iterations"]) for v in q.get("stages") or [])
        mach = q.get("mach_parachute_range")
        fl = []
        for c in q.get("reflight", []):
            fl.append("refused: " + c["error"] if "error" in c else
                      f"{c['psi_x_m']:+.2f}, {c['psi_y_m']:+.2f}, {c['psi_vx_mps']:+.4f} (h {c['step_s']:g})")
        fl += ["—"] * (2 - len(fl))
        print(f"| {r['case']} | {q['status']} | {q['iterations']} ({st}) | {q['mass_kg']:.3f} | {q['delta_deg']:.4f} | "
              f"{fmt(q.get('D0_m'), '.4f')} | {fmt(q.get('switch_time_s'), '.3f')} | {q['max_q_glide_pa']:.2f} | "
              f"{fmt(q.get('max_q_parachute_pa'), '.1f')} | "
              f"{'—' if not mach else f'{mach[0]:.3f}–{mach[1]:.3f}'} | {q['max_alpha_rate_deg_s']:.1f} | "
              f"{q['regulariser_kg']:.1e} | {q['process_wall_s']:.2f} | {q['nlpsol_wall_s']:.2f} | {fl[0]} | {fl[1]} |")


if __name__ == "__main__":
    sys.exit(main())
