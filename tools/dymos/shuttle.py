"""dymos's own Space Shuttle reentry example (Betts' maximum crossrange), timed.

The ODE is dymos's own, imported from the installed package
(`dymos.examples.shuttle_reentry.shuttle_ode.ShuttleODE`: Betts, Practical
Methods for Optimal Control, 2nd ed., pp. 247-248). The phase, the states'
bounds and scaling, the initial guess and the IPOPT settings are copied from
dymos's test of that example, `dymos/examples/shuttle_reentry/test/test_reentry.py`
(`TestReentry.make_problem`, used by `test_reentry_unconstrained_radau` and
`test_reentry_constrained_radau` at Radau 50 segments x order 3). What differs:
the driver (pyOptSparseDriver is not installable here; `ipopt_driver.IpoptDriver`
hands IPOPT the same problem, or ScipyOptimizeDriver's SLSQP), and `q` is added as
a timeseries output in the unconstrained variant so that its peak can be reported
(an output only: the optimisation is unchanged).

    python shuttle.py --variant unconstrained --driver ipopt --out r.json
"""

import time

PROCESS_START_S = time.perf_counter()

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import pathlib  # noqa: E402
import shutil  # noqa: E402
import statistics  # noqa: E402
import tempfile  # noqa: E402

import numpy as np  # noqa: E402
import openmdao  # noqa: E402
import openmdao.api as om  # noqa: E402
import scipy  # noqa: E402

import dymos as dm  # noqa: E402
from dymos.examples.shuttle_reentry.shuttle_ode import ShuttleODE  # noqa: E402
from ipopt_driver import IpoptDriver  # noqa: E402

# Betts' published optima (the values dymos' test asserts against).
PUBLISHED = {
    'unconstrained': {'final_time_s': 2008.59, 'final_latitude_deg': 34.1412},
    'heating': {'final_time_s': 2198.67, 'final_latitude_deg': 30.6255},
}

HEAT_RATE_MAX_BTU_FT2_S = 70.0

# test_reentry.py's IPOPT settings for pyOptSparseDriver.
IPOPT_SETTINGS = {
    'max_iter': 500,
    'print_level': 0,
    'nlp_scaling_method': 'gradient-based',
    'tol': 1.0e-2,
    'constr_viol_tol': 1.0e-6,
    'mu_strategy': 'monotone',
    'mu_init': 0.01,
    'bound_mult_init_method': 'mu-based',
}


def make_driver(driver, ipopt_settings):
    if driver == 'ipopt':
        d = IpoptDriver()
        d.opt_settings.update(ipopt_settings)
    else:
        d = om.ScipyOptimizeDriver(optimizer='SLSQP')
    d.declare_coloring()
    return d


def make_problem(variant, driver, segments, order, ipopt_settings=IPOPT_SETTINGS):
    """test_reentry.py's make_problem, Radau transcription."""
    p = om.Problem(model=om.Group(), reports=False)
    p.driver = make_driver(driver, ipopt_settings)

    traj = p.model.add_subsystem('traj', dm.Trajectory())
    phase0 = traj.add_phase('phase0', dm.Phase(
        ode_class=ShuttleODE, transcription=dm.Radau(num_segments=segments, order=order)))

    phase0.set_time_options(fix_initial=True, units='s', duration_ref=200)
    phase0.add_state('h', fix_initial=True, fix_final=True, units='ft', rate_source='hdot',
                     targets=['h'], lower=0, ref0=75000, ref=300000, defect_ref=1000)
    phase0.add_state('gamma', fix_initial=True, fix_final=True, units='rad',
                     rate_source='gammadot', targets=['gamma'],
                     lower=-89. * np.pi / 180, upper=89. * np.pi / 180)
    phase0.add_state('phi', fix_initial=True, fix_final=False, units='rad',
                     rate_source='phidot', lower=0, upper=89. * np.pi / 180)
    phase0.add_state('psi', fix_initial=True, fix_final=False, units='rad',
                     rate_source='psidot', targets=['psi'], lower=0, upper=90. * np.pi / 180)
    phase0.add_state('theta', fix_initial=True, fix_final=False, units='rad',
                     rate_source='thetadot', targets=['theta'],
                     lower=-89. * np.pi / 180, upper=89. * np.pi / 180)
    phase0.add_state('v', fix_initial=True, fix_final=True, units='ft/s',
                     rate_source='vdot', targets=['v'], lower=500, ref0=2500, ref=25000)
    phase0.add_control('alpha', units='rad', opt=True,
                       lower=-np.pi / 2, upper=np.pi / 2, targets=['alpha'])
    phase0.add_control('beta', units='rad', opt=True,
                       lower=-89 * np.pi / 180, upper=1 * np.pi / 180, targets=['beta'])

    if variant == 'heating':
        phase0.add_path_constraint('q', lower=0, upper=HEAT_RATE_MAX_BTU_FT2_S,
                                   ref=HEAT_RATE_MAX_BTU_FT2_S)
    else:
        phase0.add_timeseries_output('q')

    phase0.add_objective('theta', loc='final', ref=-0.01)

    p.setup(check=True, force_alloc_complex=True)

    phase0.set_time_val(initial=0, duration=2000, units='s')
    phase0.set_state_val('h', [260000, 80000], units='ft')
    phase0.set_state_val('gamma', [-1 * np.pi / 180, -5 * np.pi / 180], units='rad')
    phase0.set_state_val('phi', [0, 75 * np.pi / 180], units='rad')
    phase0.set_state_val('psi', [90 * np.pi / 180, 10 * np.pi / 180], units='rad')
    phase0.set_state_val('theta', [0, 25 * np.pi / 180], units='rad')
    phase0.set_state_val('v', [25600, 2500], units='ft/s')
    phase0.set_control_val('alpha', [17.4 * np.pi / 180, 17.4 * np.pi / 180], units='rad')
    phase0.set_control_val('beta', [-75 * np.pi / 180, 0 * np.pi / 180], units='rad')
    return p


def driver_outcome(p, driver, failed):
    d = p.driver
    if driver == 'ipopt':
        info = d.result_info
        return {'status': info['status_name'], 'status_code': info['status'],
                'message': info['message'],
                'success': not failed, 'iterations': info['iterations'],
                'nlp_solve_s': info['nlp_solve_s'],
                'total_coloring_s': info['total_coloring_s'],
                'model_evaluations': info['model_evaluations'],
                'jacobian_evaluations': info['jacobian_evaluations'],
                'nlp_variables': info['variables'], 'nlp_constraints': info['constraints'],
                'jacobian_nonzeros': info['jacobian_nonzeros']}
    res = d._scipy_optimize_result
    return {'status': 'success' if res.success else 'failure',
            'status_code': int(getattr(res, 'status', -1)), 'message': str(res.message),
            'success': not failed, 'iterations': int(getattr(res, 'nit', -1)),
            'nlp_solve_s': None, 'total_coloring_s': None,
            'model_evaluations': int(getattr(res, 'nfev', -1)),
            'jacobian_evaluations': int(getattr(res, 'njev', -1))}


def solve_once(variant, driver, segments, order, ipopt_settings):
    setup_start = time.perf_counter()
    p = make_problem(variant, driver, segments, order, ipopt_settings)
    p.final_setup()
    setup_s = time.perf_counter() - setup_start

    start = time.perf_counter()
    failed = not p.run_driver().success
    run_driver_s = time.perf_counter() - start

    t = p.get_val('traj.phase0.timeseries.time')[-1, 0]
    lat = p.get_val('traj.phase0.timeseries.theta', units='deg')[-1, 0]
    q = p.get_val('traj.phase0.timeseries.q', units='Btu/ft**2/s')
    pub = PUBLISHED[variant]
    out = {
        'final_time_s': float(t),
        'final_latitude_deg': float(lat),
        'max_heat_rate_btu_ft2_s': float(np.max(q)),
        'final_time_rel_error': float(t / pub['final_time_s'] - 1.0),
        'final_latitude_rel_error': float(lat / pub['final_latitude_deg'] - 1.0),
        'setup_s': setup_s,
        'run_driver_s': run_driver_s,
    }
    out.update(driver_outcome(p, driver, failed))
    return out


def parse_option(value):
    """An IPOPT option value as IPOPT types it: integer, number or string."""
    for kind in (int, float):
        try:
            return kind(value)
        except ValueError:
            pass
    return value


def versions():
    v = {'dymos': dm.__version__, 'openmdao': openmdao.__version__,
         'numpy': np.__version__, 'scipy': scipy.__version__}
    try:
        import cyipopt
        v['cyipopt'] = cyipopt.__version__
        v['ipopt'] = '.'.join(str(n) for n in cyipopt.IPOPT_VERSION)
    except (ImportError, AttributeError):
        pass
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--variant', choices=['unconstrained', 'heating'], default='unconstrained')
    ap.add_argument('--driver', choices=['ipopt', 'slsqp'], default='ipopt')
    ap.add_argument('--segments', type=int, default=50)
    ap.add_argument('--order', type=int, default=3)
    ap.add_argument('--repeat', type=int, default=1,
                    help='solves in this process (fresh problem each); medians reported')
    ap.add_argument('--ipopt', nargs='*', default=[], metavar='KEY=VALUE',
                    help="IPOPT options over dymos' test's, e.g. tol=1e-8")
    ap.add_argument('--out', help='write the JSON here')
    args = ap.parse_args()
    ipopt_settings = dict(IPOPT_SETTINGS)
    for kv in args.ipopt:
        key, _, value = kv.partition('=')
        ipopt_settings[key] = parse_option(value)
    out_path = pathlib.Path(args.out).resolve() if args.out else None

    load_start = os.getloadavg()
    # OpenMDAO writes coloring files and an outputs folder into the working directory.
    work_dir = tempfile.mkdtemp(prefix='dymos-shuttle-')
    os.chdir(work_dir)
    try:
        runs = [solve_once(args.variant, args.driver, args.segments, args.order, ipopt_settings)
                for _ in range(args.repeat)]
    finally:
        os.chdir('/')
        shutil.rmtree(work_dir, ignore_errors=True)

    result = {
        'problem': 'shuttle_max_crossrange',
        'variant': args.variant,
        'driver': args.driver,
        'transcription': f'Radau {args.segments}x{args.order}',
        'ipopt_settings': ipopt_settings if args.driver == 'ipopt' else None,
        'published': PUBLISHED[args.variant],
        'runs': runs,
        'median_run_driver_s': statistics.median(r['run_driver_s'] for r in runs),
        'versions': versions(),
        'load_average_start': list(load_start),
        'load_average_end': list(os.getloadavg()),
        'process_wall_s': time.perf_counter() - PROCESS_START_S,
    }
    last = runs[-1]
    print(f"{args.variant} {args.driver} Radau {args.segments}x{args.order}: "
          f"{last['status']} in {last['iterations']} iterations; "
          f"final time {last['final_time_s']:.3f} s ({last['final_time_rel_error']:+.2e}), "
          f"latitude {last['final_latitude_deg']:.5f} deg "
          f"({last['final_latitude_rel_error']:+.2e}), "
          f"max q {last['max_heat_rate_btu_ft2_s']:.3f} BTU/ft^2/s; "
          f"run_driver {result['median_run_driver_s']:.2f} s (median of {len(runs)}), "
          f"process {result['process_wall_s']:.2f} s; load {load_start[0]:.2f}")
    if out_path:
        out_path.write_text(json.dumps(result, indent=2) + '\n')


if __name__ == '__main__':
    main()
