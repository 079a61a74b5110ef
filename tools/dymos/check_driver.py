"""Checks of ipopt_driver.IpoptDriver (a few seconds; exits 1 on a failure).

1. On the Shuttle at Radau 10x3, after 5 IPOPT iterations, the sparse Jacobian and
   the gradient the driver hands IPOPT equal OpenMDAO's uncolored dense total
   derivatives at the same point (both variants).
2. A two-variable problem with a linear and a nonlinear inequality (the linear
   Jacobian path) reaches the known optimum x = 4, y = -5, f = -21.

    tools/dymos/.venv/bin/python tools/dymos/check_driver.py
"""

import os
import shutil
import sys
import tempfile

import numpy as np
import openmdao.api as om

import shuttle
from ipopt_driver import IpoptDriver


def check_shuttle_jacobian(variant):
    p = shuttle.make_problem(variant, 'ipopt', 10, 3,
                             dict(shuttle.IPOPT_SETTINGS, max_iter=5))
    p.run_driver()
    d = p.driver
    x = d._x_last.copy()
    rows, cols = d.jacobianstructure()
    names = [d._obj_name] + d._nl_cons + d._lin_cons
    dense = p.compute_totals(of=names, wrt=d._dv_names, return_format='array',
                             driver_scaling=True, coloring_info=False)
    sparse = np.zeros((dense.shape[0] - 1, dense.shape[1]))
    sparse[rows, cols] = d.jacobian(x)
    scale = np.max(np.abs(dense))
    jac_err = np.max(np.abs(sparse - dense[1:])) / scale
    grad_err = np.max(np.abs(d.gradient(x) - dense[0])) / scale
    ok = jac_err < 1e-12 and grad_err < 1e-12 and d.constraints(x).size == sparse.shape[0]
    print(f"{variant}: Jacobian {sparse.shape}, {rows.size} nonzeros, max error / max entry "
          f"{jac_err:.1e}, gradient {grad_err:.1e}: {'ok' if ok else 'FAIL'}")
    return ok


def check_linear_constraint():
    p = om.Problem(reports=False)
    p.model.add_subsystem('f', om.ExecComp('f = (x-3)**2 + x*y + (y+4)**2 - 3'), promotes=['*'])
    p.model.add_subsystem('c', om.ExecComp('c = x + y'), promotes=['*'])
    p.model.add_subsystem('d', om.ExecComp('d = x*y'), promotes=['*'])
    p.model.add_design_var('x', lower=-50, upper=50)
    p.model.add_design_var('y', lower=-50, upper=50)
    p.model.add_objective('f')
    p.model.add_constraint('c', upper=-1.0, linear=True)
    p.model.add_constraint('d', lower=-20.0)
    p.driver = IpoptDriver()
    p.driver.opt_settings.update(print_level=0, tol=1e-10)
    p.driver.declare_coloring()
    p.setup()
    p.set_val('x', 1.0)
    p.set_val('y', 1.0)
    p.run_driver()
    x, y, f = (float(p.get_val(n)[0]) for n in 'xyf')
    ok = abs(x - 4) < 1e-6 and abs(y + 5) < 1e-6 and abs(f + 21) < 1e-6
    print(f"linear + nonlinear inequality: x {x:.8f}, y {y:.8f}, f {f:.8f}: "
          f"{'ok' if ok else 'FAIL'}")
    return ok


def main():
    work_dir = tempfile.mkdtemp(prefix='dymos-check-')
    os.chdir(work_dir)
    try:
        results = [check_shuttle_jacobian('unconstrained'), check_shuttle_jacobian('heating'),
                   check_linear_constraint()]
    finally:
        os.chdir('/')
        shutil.rmtree(work_dir, ignore_errors=True)
    sys.exit(0 if all(results) else 1)


if __name__ == '__main__':
    main()
