"""Thesis Table 6-3 on a live edlopt server: the glide + parachute vehicle's
mass against the glide phase's dynamic-pressure bound, each point chained
from the one before. Writes `table_6_3.png` (mass vs Qmax) in the current
folder and prints the table.

    EDLOPT_URL=http://127.0.0.1:8080 EDLOPT_TOKEN=... python table_6_3.py
    python table_6_3.py --reduced     # 3 points (CI): unbounded, 1000, 600 Pa

Needs the `plot` extra: pip install 'edlopt-client[plot]'.
"""

from __future__ import annotations

import argparse
import copy
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402

from edlopt_client import from_env  # noqa: E402

# The study as the repository ships it (examples/study_table_6_3.json).
STUDY = pathlib.Path(__file__).resolve().parents[3] / "examples" / "study_table_6_3.json"
# The reduced grid keeps the unbounded start and two bounds of the chain.
REDUCED_Q_PA = [100000, 1000, 600]


def study(reduced: bool) -> dict:
    spec = json.loads(STUDY.read_text())
    if reduced:
        spec = copy.deepcopy(spec)
        spec["name"] += " (reduced grid)"
        spec["sweep"]["parameters"][0]["values"] = REDUCED_Q_PA
    return spec


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reduced", action="store_true", help=f"sweep Qmax over {REDUCED_Q_PA} Pa only")
    ap.add_argument("--output", default="table_6_3.png", help="the figure's file")
    args = ap.parse_args()

    ed = from_env()
    spec = study(args.reduced)

    def point(row: dict) -> None:
        q = row["values"].get("constraints.q_max_pa")
        print(f"  point {row['index']}: Qmax {q} Pa -> {row['status']}, {row['mass_kg']} kg", flush=True)

    print(f"study: {spec['name']}", flush=True)
    table = ed.study_and_wait(spec, on_point=point)
    if table["status"] != "finished":
        print(f"the study ended {table['status']}", file=sys.stderr)
        return 1
    rows = sorted(table["points"], key=lambda r: r["index"])
    print(f"{'Qmax (Pa)':>10} {'status':>10} {'mass (kg)':>10} {'max Q (Pa)':>10} {'cone (deg)':>10}")
    for r in rows:
        d = r["design"] or {}
        print(
            f"{r['values']['constraints.q_max_pa']:>10.0f} {r['status']:>10} {r['mass_kg'] or float('nan'):>10.2f}"
            f" {r['max_q_pa'] or float('nan'):>10.1f} {d.get('cone_half_angle_deg') or float('nan'):>10.2f}"
        )
    good = [r for r in rows if r["mass_kg"] is not None]
    if not good:
        print("no point has a mass", file=sys.stderr)
        return 1
    # The unbounded point (a bound far above any flown Q) is drawn at its own max Q.
    q = [min(r["values"]["constraints.q_max_pa"], r["max_q_pa"]) for r in good]
    mass = [r["mass_kg"] for r in good]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(q, mass, "o-")
    for r, x, y in zip(good, q, mass):
        if r["values"]["constraints.q_max_pa"] > r["max_q_pa"]:
            ax.annotate("unbounded", (x, y), textcoords="offset points", xytext=(-30, 8))
    ax.set_xlabel("glide-phase Qmax (Pa)")
    ax.set_ylabel("vehicle mass (kg)")
    ax.set_title("Table 6-3: mass against the dynamic-pressure bound")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
