"""A small OpenMDAO driver that solves the problem with IPOPT through cyipopt.

pyoptsparse (OpenMDAO's usual route to IPOPT) is not on the package index, and
ScipyOptimizeDriver's SLSQP works on dense matrices. This driver hands IPOPT what
pyOptSparseDriver(optimizer='IPOPT') would: the driver-scaled design variables and
their bounds, the objective and its gradient, every constraint (equalities as
cl == cu, one- or two-sided inequalities) and the constraint Jacobian as a sparse
matrix whose pattern is the problem's total-derivative coloring. The Hessian is
IPOPT's limited-memory quasi-Newton approximation (no second derivatives exist in
OpenMDAO), as with pyoptsparse.

Linear constraints (dymos declares some) get their Jacobian once, like
pyOptSparseDriver; the nonlinear ones are recomputed, with the coloring, at every
Jacobian request.
"""

import sys
import time

import cyipopt
import numpy as np
from openmdao.core.driver import Driver, RecordingDebugging

# IPOPT's ApplicationReturnStatus names (IpReturnCodes_inc.h).
IPOPT_STATUS = {
    0: 'Solve_Succeeded', 1: 'Solved_To_Acceptable_Level', 2: 'Infeasible_Problem_Detected',
    3: 'Search_Direction_Becomes_Too_Small', 4: 'Diverging_Iterates',
    5: 'User_Requested_Stop', 6: 'Feasible_Point_Found',
    -1: 'Maximum_Iterations_Exceeded', -2: 'Restoration_Failed',
    -3: 'Error_In_Step_Computation', -4: 'Maximum_CpuTime_Exceeded',
    -10: 'Not_Enough_Degrees_Of_Freedom', -11: 'Invalid_Problem_Definition',
    -12: 'Invalid_Option', -13: 'Invalid_Number_Detected',
    -100: 'Unrecoverable_Exception', -101: 'NonIpopt_Exception_Thrown',
    -102: 'Insufficient_Memory', -199: 'Internal_Error',
}

# IPOPT reads a bound at or beyond +-1e19 as infinite (nlp_upper_bound_inf).
_IPOPT_INF = 1.0e20


class IpoptDriver(Driver):
    """OpenMDAO driver calling IPOPT (cyipopt) with the coloring's sparse Jacobian.

    `opt_settings` holds IPOPT options, passed verbatim to `add_option`. After
    `run`, `result_info` holds status, message, iterations, the solve time and the
    evaluation counts.
    """

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.supports['optimization'] = True
        self.supports['inequality_constraints'] = True
        self.supports['equality_constraints'] = True
        self.supports['two_sided_constraints'] = True
        self.supports['linear_constraints'] = True
        self.supports['gradients'] = True
        self.supports['simultaneous_derivatives'] = True
        self.supports['total_jac_sparsity'] = True
        self.supports['multiple_objectives'] = False
        self.supports['integer_design_vars'] = False
        self.supports['distributed_design_vars'] = False
        self.supports._read_only = True
        self.opt_settings = {}
        self.result_info = {}
        self.fail = False

    def _get_name(self):
        return 'IpoptDriver'

    def run(self):
        self.result.reset()
        problem = self._problem()
        self.iter_count = 0
        self._total_jac = None
        self._total_jac_linear = None
        self._check_for_missing_objective()
        self._check_for_invalid_desvar_values()

        with RecordingDebugging(self._get_name(), self.iter_count, self):
            self._run_solve_nonlinear()
        self.iter_count += 1

        self._dv_names = list(self._designvars)
        self._obj_name = next(iter(self._objs))
        self._nl_cons = [n for n, m in self._cons.items() if not m['linear']]
        self._lin_cons = [n for n, m in self._cons.items() if m['linear']]

        x0 = np.concatenate([np.atleast_1d(v).ravel()
                             for v in self.get_design_var_values().values()])
        lb, ub = self._design_var_bounds(x0.size)
        cl, cu = self._constraint_bounds(self._nl_cons + self._lin_cons)

        # The linear Jacobian must be computed before the nonlinear one: the
        # driver caches one _TotalJacInfo per kind, keyed on the first call.
        self._lin_jac = None
        if self._lin_cons:
            lin = self._compute_totals(of=self._lin_cons, wrt=self._dv_names,
                                       return_format='array')
            self._lin_jac = np.asarray(lin)

        coloring_start = time.perf_counter()
        coloring = problem.get_total_coloring(self._coloring_info, run_model=False)
        coloring_s = time.perf_counter() - coloring_start
        rows, cols = self._jacobian_structure(coloring, x0.size)
        self._jac_rows, self._jac_cols = rows, cols
        self._n_constraints = cl.size

        self._x_last = None
        self._n_model_evals = 0
        self._n_jac_evals = 0
        self._ipopt_iterations = 0
        self._exc_info = None

        nlp = cyipopt.Problem(n=x0.size, m=cl.size, problem_obj=self,
                              lb=lb, ub=ub, cl=cl, cu=cu)
        nlp.add_option('hessian_approximation', 'limited-memory')
        for key, value in self.opt_settings.items():
            nlp.add_option(key, value)

        solve_start = time.perf_counter()
        x, info = nlp.solve(x0)
        solve_s = time.perf_counter() - solve_start
        nlp.close()
        if self._exc_info is not None:
            raise self._exc_info[1].with_traceback(self._exc_info[2])

        self._evaluate(x)
        with RecordingDebugging(self._get_name(), self.iter_count, self):
            pass
        self.iter_count += 1

        status = int(info['status'])
        # 0 solved, 1 solved to an acceptable level (pyOptSparseDriver's reading too).
        self.fail = status not in (0, 1)
        self.result_info = {
            'status': status,
            'status_name': IPOPT_STATUS.get(status, f'status {status}'),
            'message': info['status_msg'].decode() if isinstance(info['status_msg'], bytes)
            else str(info['status_msg']),
            'iterations': self._ipopt_iterations,
            'objective_scaled': float(info['obj_val']),
            'nlp_solve_s': solve_s,
            'total_coloring_s': coloring_s,
            'model_evaluations': self._n_model_evals,
            'jacobian_evaluations': self._n_jac_evals,
            'variables': int(x0.size),
            'constraints': int(cl.size),
            'jacobian_nonzeros': int(rows.size),
        }
        return self.fail

    # --- problem description -------------------------------------------------

    def _design_var_bounds(self, n):
        bounds = self._autoscaler.get_bounds_scaling('design_var')
        lb = np.full(n, -_IPOPT_INF)
        ub = np.full(n, _IPOPT_INF)
        i = 0
        for name in self._dv_names:
            size = self._designvars[name]['size']
            if bounds[name].lower is not None:
                lb[i:i + size] = bounds[name].lower
            if bounds[name].upper is not None:
                ub[i:i + size] = bounds[name].upper
            i += size
        return np.clip(lb, -_IPOPT_INF, _IPOPT_INF), np.clip(ub, -_IPOPT_INF, _IPOPT_INF)

    def _constraint_bounds(self, names):
        bounds = self._autoscaler.get_bounds_scaling('constraint')
        cl, cu = [], []
        for name in names:
            size = self._cons[name]['size']
            b = bounds[name]
            if b.equals is not None:
                eq = np.broadcast_to(b.equals, (size,))
                cl.append(eq)
                cu.append(eq)
                continue
            cl.append(np.full(size, -_IPOPT_INF) if b.lower is None
                      else np.broadcast_to(b.lower, (size,)))
            cu.append(np.full(size, _IPOPT_INF) if b.upper is None
                      else np.broadcast_to(b.upper, (size,)))
        if not cl:
            return np.zeros(0), np.zeros(0)
        cl = np.clip(np.concatenate(cl).astype(float), -_IPOPT_INF, _IPOPT_INF)
        cu = np.clip(np.concatenate(cu).astype(float), -_IPOPT_INF, _IPOPT_INF)
        return cl, cu

    def _jacobian_structure(self, coloring, n):
        """Rows/cols of the constraint Jacobian: the coloring's pattern for the
        nonlinear rows (the coloring's rows are objective then nonlinear
        constraints, its columns the design variables, in the driver's order),
        the constant matrix's nonzeros for the linear rows."""
        n_obj = self._objs[self._obj_name]['size']
        n_nl = sum(self._cons[c]['size'] for c in self._nl_cons)
        if coloring is None:
            raise RuntimeError('IpoptDriver needs a total coloring: call declare_coloring()')
        if list(coloring._row_vars) != [self._objs[self._obj_name]['source']] + \
                [self._cons[c]['source'] for c in self._nl_cons] and \
                list(coloring._row_vars) != [self._obj_name] + self._nl_cons:
            raise RuntimeError('coloring rows are not objective + nonlinear constraints')
        if coloring._shape != (n_obj + n_nl, n):
            raise RuntimeError(f'coloring shape {coloring._shape} != {(n_obj + n_nl, n)}')
        keep = coloring._nzrows >= n_obj
        rows = coloring._nzrows[keep] - n_obj
        cols = coloring._nzcols[keep]
        if self._lin_jac is not None:
            lr, lc = np.nonzero(self._lin_jac)
            self._lin_vals = self._lin_jac[lr, lc]
            rows = np.concatenate([rows, lr + n_nl])
            cols = np.concatenate([cols, lc])
        return rows.astype(np.int64), cols.astype(np.int64)

    # --- model evaluation ----------------------------------------------------

    def _evaluate(self, x):
        if self._x_last is not None and np.array_equal(x, self._x_last):
            return
        self._vectors['design_var'].set_data(x, driver_scaling=True)
        self._set_design_vars(driver_scaling=True)
        with RecordingDebugging(self._get_name(), self.iter_count, self):
            self._run_solve_nonlinear()
        self.iter_count += 1
        self._n_model_evals += 1
        self._x_last = np.array(x, copy=True)
        self._jac_x = None

    def _nonlinear_jacobian(self, x):
        """Objective gradient and nonlinear constraint rows at x (dense, from the
        colored total-derivative solve), cached per point."""
        self._evaluate(x)
        if self._jac_x is None:
            self._jac_x = np.asarray(self._compute_totals(
                of=[self._obj_name] + self._nl_cons, wrt=self._dv_names,
                return_format='array'))
            self._n_jac_evals += 1
        return self._jac_x

    def _guard(self, fn, x, fallback):
        # An exception must not unwind through IPOPT's C code: keep it, stop the
        # solve (NaN makes IPOPT give up or backtrack), re-raise after.
        if self._exc_info is not None:
            return fallback
        try:
            return fn(x)
        except Exception:
            self._exc_info = sys.exc_info()
            return fallback

    # --- cyipopt callbacks ---------------------------------------------------

    def objective(self, x):
        def f(x):
            self._evaluate(x)
            return float(self.get_objective_values(driver_scaling=True)[self._obj_name][0])
        return self._guard(f, x, np.nan)

    def gradient(self, x):
        return self._guard(lambda x: self._nonlinear_jacobian(x)[0].copy(), x,
                           np.full(x.size, np.nan))

    def constraints(self, x):
        def g(x):
            self._evaluate(x)
            values = self.get_constraint_values(driver_scaling=True)
            return np.concatenate([np.atleast_1d(values[c]).ravel()
                                   for c in self._nl_cons + self._lin_cons])
        return self._guard(g, x, np.full(self._n_constraints, np.nan))

    def jacobian(self, x):
        def jac(x):
            dense = self._nonlinear_jacobian(x)
            n_obj = self._objs[self._obj_name]['size']
            n_nl_nz = self._jac_rows.size - (self._lin_vals.size if self._lin_jac is not None
                                             else 0)
            r = self._jac_rows[:n_nl_nz] + n_obj
            c = self._jac_cols[:n_nl_nz]
            vals = dense[r, c]
            if self._lin_jac is not None:
                vals = np.concatenate([vals, self._lin_vals])
            return vals
        return self._guard(jac, x, np.full(self._jac_rows.size, np.nan))

    def jacobianstructure(self):
        return self._jac_rows, self._jac_cols

    def intermediate(self, alg_mod, iter_count, obj_value, inf_pr, inf_du, mu, d_norm,
                     regularization_size, alpha_du, alpha_pr, ls_trials):
        self._ipopt_iterations = iter_count
        return self._exc_info is None
