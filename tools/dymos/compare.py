#!/usr/bin/env python3
"""Time dymos's Shuttle example (both variants), and `edlopt solve` beside it when given.

For each variant and each of R rounds, as fresh processes, one at a time:
  * `python shuttle.py --variant V --driver D --out R.json`: the whole process's wall
    time (measured here), and from R.json the status, iterations, final time and
    latitude, peak heat rate, `run_driver` and the IPOPT solve alone;
  * with `--edlopt BIN` and `examples/shuttle_max_crossrange*.json` present:
    `BIN solve EXAMPLE` as a whole process, its wall time and its answer.
Rounds alternate which one runs first. Medians over the rounds. Writes a markdown
table (`--md`) and every run (`--json`).

    python compare.py --repeat 3 --md results/shuttle.md --json results/shuttle.json
    python compare.py --edlopt ../../target/debug/edlopt --repeat 1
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
REPO = os.path.dirname(os.path.dirname(HERE))
VARIANTS = ['unconstrained', 'heating']
# The edlopt cases of the same two problems (docs/entry_3dof.md §6).
EDLOPT_CASES = {
    'unconstrained': os.path.join(REPO, 'examples', 'shuttle_max_crossrange.json'),
    'heating': os.path.join(REPO, 'examples', 'shuttle_max_crossrange_heating.json'),
}
W_M2_PER_BTU_FT2_S = 11356.53


def run_dymos(python, variant, driver, segments, order, timeout):
    with tempfile.NamedTemporaryFile(suffix='.json', delete=False) as fh:
        out = fh.name
    cmd = [python, os.path.join(HERE, 'shuttle.py'), '--variant', variant, '--driver', driver,
           '--segments', str(segments), '--order', str(order), '--out', out]
    try:
        t0 = time.perf_counter()
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=HERE)
        except subprocess.TimeoutExpired:
            return {'process_wall_s': time.perf_counter() - t0, 'error': f'timeout {timeout:g} s'}
        wall = time.perf_counter() - t0
        if p.returncode != 0:
            return {'process_wall_s': wall,
                    'error': (p.stderr.strip().splitlines() or [f'exit {p.returncode}'])[-1]}
        with open(out) as fh:
            r = json.load(fh)
    finally:
        if os.path.exists(out):
            os.unlink(out)
    run = r['runs'][0]
    run.update(process_wall_s=wall, versions=r['versions'],
               load_average_start=r['load_average_start'])
    return run


def last(column):
    return column[-1] if isinstance(column, list) and column else None


def edlopt_answer(r):
    """The Shuttle answer from `edlopt solve`'s JSON, read by the result's names (docs/cases.md "3-DOF results"):
    `final_time_s`, the final state's `latitude_deg`, the `heat_rate_w_m2` column."""
    traj = r.get('trajectory') or {}
    final = r.get('final_state') or {}
    t = r.get('final_time_s', last(traj.get('t_s')))
    lat = final.get('latitude_deg', last(traj.get('latitude_deg')))
    heat = traj.get('heat_rate_w_m2')
    q = max(heat) / W_M2_PER_BTU_FT2_S if heat else None
    return {'status': r.get('status'), 'iterations': r.get('iterations'),
            'final_time_s': t, 'final_latitude_deg': lat, 'max_heat_rate_btu_ft2_s': q}


def run_edlopt(binary, case, timeout):
    t0 = time.perf_counter()
    try:
        p = subprocess.run([binary, 'solve', case], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return {'wall_s': time.perf_counter() - t0, 'error': f'timeout {timeout:g} s'}
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        return {'wall_s': wall,
                'error': (p.stderr.strip().splitlines() or [f'exit {p.returncode}'])[-1]}
    try:
        answer = edlopt_answer(json.loads(p.stdout))
    except (ValueError, AttributeError) as e:
        answer = {'error': f'unreadable result: {e}'}
    answer['wall_s'] = wall
    return answer


def edlopt_unavailable_reason(binary):
    if not binary:
        return 'no --edlopt binary given'
    if not os.access(binary, os.X_OK):
        return f'{binary} is not an executable'
    missing = [os.path.relpath(c, REPO) for c in EDLOPT_CASES.values() if not os.path.exists(c)]
    if missing:
        return 'missing ' + ', '.join(missing)
    return None


def med(rows, key):
    vals = [r[key] for r in rows if isinstance(r.get(key), (int, float))]
    return statistics.median(vals) if vals else None


def first(rows, key):
    return next((r[key] for r in rows if r.get(key) is not None), None)


def fmt(v, spec='.3f'):
    return '—' if v is None else format(v, spec)


def summarise(variant, dymos_runs, edlopt_runs):
    row = {'variant': variant,
           'dymos_status': first(dymos_runs, 'status') or first(dymos_runs, 'error'),
           'dymos_iterations': med(dymos_runs, 'iterations'),
           'dymos_final_time_s': med(dymos_runs, 'final_time_s'),
           'dymos_final_latitude_deg': med(dymos_runs, 'final_latitude_deg'),
           'dymos_max_heat_rate_btu_ft2_s': med(dymos_runs, 'max_heat_rate_btu_ft2_s'),
           'dymos_nlp_solve_s': med(dymos_runs, 'nlp_solve_s'),
           'dymos_total_coloring_s': med(dymos_runs, 'total_coloring_s'),
           'dymos_run_driver_s': med(dymos_runs, 'run_driver_s'),
           'dymos_process_wall_s': med(dymos_runs, 'process_wall_s')}
    if edlopt_runs:
        row.update(edlopt_status=first(edlopt_runs, 'status') or first(edlopt_runs, 'error'),
                   edlopt_iterations=med(edlopt_runs, 'iterations'),
                   edlopt_final_time_s=med(edlopt_runs, 'final_time_s'),
                   edlopt_final_latitude_deg=med(edlopt_runs, 'final_latitude_deg'),
                   edlopt_max_heat_rate_btu_ft2_s=med(edlopt_runs, 'max_heat_rate_btu_ft2_s'),
                   edlopt_wall_s=med(edlopt_runs, 'wall_s'))
        e, d = row['edlopt_wall_s'], row['dymos_process_wall_s']
        row['edlopt_over_dymos_process'] = e / d if e is not None and d else None
    return row


def table(rows, driver, edlopt_note):
    published = {'unconstrained': (2008.59, 34.1412), 'heating': (2198.67, 30.6255)}
    head = ['variant', f'dymos {driver} status', 'iter', 'final time (s)', 'published',
            'final lat (deg)', 'published', 'max q (BTU/ft²/s)', 'IPOPT solve (s)',
            'coloring (s)', 'run_driver (s)', 'process (s)']
    with_edlopt = any('edlopt_wall_s' in r for r in rows)
    if with_edlopt:
        head += ['edlopt status', 'iter', 'final time (s)', 'final lat (deg)',
                 'max q (BTU/ft²/s)', 'edlopt (s)',
                 'edlopt / dymos process']
    lines = ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        t_pub, lat_pub = published[r['variant']]
        cells = [r['variant'], str(r['dymos_status']), fmt(r['dymos_iterations'], '.0f'),
                 fmt(r['dymos_final_time_s'], '.2f'), f'{t_pub:.2f}',
                 fmt(r['dymos_final_latitude_deg'], '.4f'), f'{lat_pub:.4f}',
                 fmt(r['dymos_max_heat_rate_btu_ft2_s'], '.2f'), fmt(r['dymos_nlp_solve_s'], '.2f'),
                 fmt(r['dymos_total_coloring_s'], '.2f'), fmt(r['dymos_run_driver_s'], '.2f'),
                 fmt(r['dymos_process_wall_s'], '.2f')]
        if with_edlopt:
            cells += [str(r.get('edlopt_status')), fmt(r.get('edlopt_iterations'), '.0f'),
                      fmt(r.get('edlopt_final_time_s'), '.2f'),
                      fmt(r.get('edlopt_final_latitude_deg'), '.4f'),
                      fmt(r.get('edlopt_max_heat_rate_btu_ft2_s'), '.2f'),
                      fmt(r.get('edlopt_wall_s'), '.2f'),
                      fmt(r.get('edlopt_over_dymos_process'), '.2f')]
        lines.append('| ' + ' | '.join(cells) + ' |')
    if edlopt_note:
        lines.append('')
        lines.append(f'edlopt: not available ({edlopt_note})')
    return '\n'.join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--edlopt', default='', help='the edlopt binary (optional)')
    ap.add_argument('--driver', choices=['ipopt', 'slsqp'], default='ipopt')
    ap.add_argument('--segments', type=int, default=50)
    ap.add_argument('--order', type=int, default=3)
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--timeout', type=float, default=3600.0, help='per process (s)')
    ap.add_argument('--variant', choices=VARIANTS, action='append',
                    help='repeatable; default both')
    ap.add_argument('--md', help='write the table (with a header) here')
    ap.add_argument('--json', help='write every run here')
    args = ap.parse_args(argv)
    variants = args.variant or VARIANTS
    python = sys.executable
    edlopt_note = edlopt_unavailable_reason(args.edlopt)
    started = datetime.datetime.now(datetime.timezone.utc)
    header = (f"# {started:%Y-%m-%d %H:%M} UTC; dymos Shuttle, Radau {args.segments}x{args.order}, "
              f"driver {args.driver}; load average {tuple(round(x, 2) for x in os.getloadavg())}; "
              f"{os.cpu_count()} cores; repeat {args.repeat}")
    print(header, flush=True)

    rows, runs = [], {}
    for variant in variants:
        dymos_runs, edlopt_runs = [], []
        for k in range(args.repeat):
            order = ['dymos', 'edlopt'] if k % 2 == 0 else ['edlopt', 'dymos']
            for who in order:
                if who == 'dymos':
                    r = run_dymos(python, variant, args.driver, args.segments, args.order,
                                  args.timeout)
                    dymos_runs.append(r)
                    print(f"{variant} round {k + 1}: dymos {r.get('status', r.get('error'))} "
                          f"{r.get('iterations', '?')} it, process {r['process_wall_s']:.2f} s "
                          f"(run_driver {fmt(r.get('run_driver_s'), '.2f')} s, "
                          f"IPOPT solve {fmt(r.get('nlp_solve_s'), '.2f')} s)", flush=True)
                elif edlopt_note is None:
                    r = run_edlopt(args.edlopt, EDLOPT_CASES[variant], args.timeout)
                    edlopt_runs.append(r)
                    print(f"{variant} round {k + 1}: edlopt {r.get('status', r.get('error'))} "
                          f"{r['wall_s']:.2f} s", flush=True)
        rows.append(summarise(variant, dymos_runs, edlopt_runs))
        runs[variant] = {'dymos': dymos_runs, 'edlopt': edlopt_runs}

    versions = next((r['versions'] for v in runs.values() for r in v['dymos'] if 'versions' in r),
                    None)
    text = table(rows, args.driver, edlopt_note)
    print()
    print(text)
    load_end = os.getloadavg()
    print(f"\nload average at the end {tuple(round(x, 2) for x in load_end)}; versions {versions}")
    if args.md:
        with open(args.md, 'w') as fh:
            fh.write(f"{header}\n\n{text}\n\nload average at the end "
                     f"{tuple(round(x, 2) for x in load_end)}; versions {versions}\n")
    if args.json:
        with open(args.json, 'w') as fh:
            json.dump({'started_utc': started.isoformat(), 'driver': args.driver,
                       'transcription': f'Radau {args.segments}x{args.order}',
                       'repeat': args.repeat, 'cores': os.cpu_count(),
                       'load_average_end': list(load_end), 'versions': versions,
                       'edlopt_binary': args.edlopt or None, 'edlopt_unavailable': edlopt_note,
                       'rows': rows, 'runs': runs}, fh, indent=1)
            fh.write('\n')


if __name__ == '__main__':
    main()
