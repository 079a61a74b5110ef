#!/usr/bin/env python3
"""Independent direct-collocation benchmark of the edlopt glide problem (CasADi + IPOPT).

The same problem as the Rust optimiser (src/dynamics.rs, src/simulator.rs):

    minimise   J = m_v(delta_c) + integral_0^S L(x, alpha, delta_c) ds
    subject to dx/ds = -f(x, alpha, delta_c)        (time before landing s = -t)
               x(0)  = landing state                 (fixed)
               Omega(x(S)) = 0                       (energy cutoff, MODEL.md §8, 4.29)
               psi(x(S))   = 0                       (x, y, vx at entry, MODEL.md §8, 4.30)
               Omega(x(s)) <= 0 for s < S            (S is the *first* cutoff crossing)
               0 <= y <= 100 km                      (atmosphere model range, MODEL.md §3)

over the cone half-angle delta_c, the flight time S and the angle-of-attack
history alpha(s). The running cost L is the Rust one:

    L = KQ * pos(Q - Qmax)^2 + K_alpha * pos(|alpha| - alpha_max)^2

Transcription: Hermite-Simpson (separated form: midpoint states are
variables) on N uniform intervals of the normalised time tau = s / S in
[0, 1]; the control at the N+1 nodes, piecewise linear in between (so its
midpoint value is the mean of the two node values); the cost integral by
Simpson's rule on the same points. The control is alpha (not pitch theta):
the aerodynamic coefficients depend on alpha directly, so the NLP needs no
atan2 of the state, and theta = alpha + gamma_f is recovered afterwards.

Two additions that the Rust problem does not have, both reported per answer
so that one can see whether they matter (see DEFAULT_SMOOTH_WEIGHT and
DEFAULT_ALPHA_RATE_MAX_DEG_S): a tiny regulariser 1e-3 kg s/rad^2 * integral
(d alpha/ds)^2 ds in the NLP objective, and a bound |d alpha/dt| <= 10 deg/s.

Usage (see README.md):  python glide_nlp.py CASE.json [CASE.json ...] --N 150 300 600
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

# --------------------------------------------------------------------------
# Constants (MODEL.md section named beside each; values as in src/model/*.rs)
# --------------------------------------------------------------------------
G0 = 3.7176  # Mars gravity, m/s^2 (MODEL.md §1, 4.1)
PIKE_GAMMA = 1.3  # ratio of specific heats in Pike's cone formula (MODEL.md §6.1)
NEWTONIAN_K = 2.0  # Newtonian constant k (MODEL.md §6.1)
DEFAULT_Q_WEIGHT = 4.0  # KQ, kg/(Pa^2 s) (src/simulator.rs DEFAULT_Q_WEIGHT, CASES.md)
DEFAULT_ALPHA_WEIGHT = 1.0e5  # K_alpha, kg/(rad^2 s) (src/simulator.rs DEFAULT_ALPHA_WEIGHT)
WIND_PROFILE_TOP_M = 35_000.0  # winds held above this (MODEL.md §4)
Y_MAX_M = 100_000.0  # atmosphere model top (MODEL.md §3)
MAX_DURATION_S = 2000.0  # longest flight the simulator tries (src/simulator.rs MAX_DURATION_S)

# Scales that bring the decision variables to order one (IPOPT works in these).
X_SCALE = np.array([1.0e4, 1.0e4, 1.0e2, 1.0e2])  # x, y (m); vx, vy (m/s)
S_SCALE = 100.0  # flight time (s)

# Control-smoothness regulariser weight (kg s / rad^2) on integral (d alpha/ds)^2 ds.
# Not part of the Rust cost. Where J does not depend on alpha (the whole glide
# baseline; the unconstrained arcs of a Q-bound case) the NLP optimum is not
# unique, and IPOPT otherwise lands on alpha histories with ~100 deg jumps
# inside one interval: the collocation integrates those badly (the miss on
# re-simulation then shrinks only like 1/N). 1e-3 costs ~1e-5 kg on a smooth
# history and ~0.01 kg on such a jump.
DEFAULT_SMOOTH_WEIGHT = 1.0e-3
# Bound on |d alpha/dt| (deg/s), also not in the Rust problem. Without it IPOPT
# often ends on a history that flips alpha by ~105 deg (between two angles of
# nearly equal drag and opposite lift) inside one interval, which the regulariser
# alone does not stop; the re-simulated miss is then hundreds of metres. Every
# answer reports its largest rate: where the bound is active (10.0 deg/s) the
# answer is optimal for the rate-limited problem only (still a feasible point
# of the Rust problem; once, glide baseline N = 150 from line:0, a poor one).
DEFAULT_ALPHA_RATE_MAX_DEG_S = 10.0


# --------------------------------------------------------------------------
# The case
# --------------------------------------------------------------------------
@dataclass
class Case:
    """The fields of a case JSON (CASES.md) that the glide problem uses."""

    name: str
    landing: np.ndarray  # [x, y, vx, vy] at t = 0
    entry: np.ndarray  # [x, y, vx, vy] target at entry
    volume_m3: float = 200.0
    payload_mass_kg: float = 1000.0
    areal_mass_kg_m2: float = 10.0
    delta_guess_deg: float = 23.0
    wind_profile: str = "none"
    wind_factor: float = 0.0  # signed: + tail, - head (MODEL.md §4)
    q_max_pa: float | None = None
    q_weight: float = DEFAULT_Q_WEIGHT
    q_rounding_pa: float = 0.0  # 0: pos()^2 as in /tmp/edlopt-ref; > 0: C2 rounding as in src/dual.rs
    alpha_max_rad: float = math.pi / 2
    alpha_weight: float = DEFAULT_ALPHA_WEIGHT
    raw: dict = field(default_factory=dict)

    @staticmethod
    def load(path: str) -> "Case":
        with open(path) as fh:
            raw = json.load(fh)
        if raw.get("problem") != "glide":
            raise SystemExit(f"{path}: only problem 'glide' is modelled here")

        def state(d):
            return np.array([d["x_m"], d["y_m"], d["vx_mps"], d["vy_mps"]], dtype=float)

        veh = raw.get("vehicle", {})
        wind = raw.get("wind", {})
        con = raw.get("constraints", {})
        profile = wind.get("profile", "none")
        sign = 1.0 if wind.get("direction", "head") == "tail" else -1.0
        factor = 0.0 if profile == "none" else sign * float(wind.get("scale", 1.0))
        q_weight = con.get("q_weight")
        return Case(
            name=raw.get("name", os.path.basename(path)),
            landing=state(raw["landing"]),
            entry=state(raw["entry"]),
            volume_m3=veh.get("volume_m3", 200.0),
            payload_mass_kg=veh.get("payload_mass_kg", 1000.0),
            areal_mass_kg_m2=veh.get("aeroshell_areal_mass_kg_m2", 10.0),
            delta_guess_deg=raw.get("design", {}).get("cone_half_angle_deg", 23.0),
            wind_profile=profile,
            wind_factor=factor,
            q_max_pa=con.get("q_max_pa"),
            q_weight=DEFAULT_Q_WEIGHT if q_weight is None else float(q_weight),
            alpha_max_rad=math.radians(con.get("alpha_max_deg", 90.0)),
            raw=raw,
        )


# --------------------------------------------------------------------------
# Physical model (CasADi expressions; energy_cutoff also works on numpy rows)
# --------------------------------------------------------------------------
def density(y):
    """COSPAR density fits, three exponentials (MODEL.md §3, 3.24; src/model/atmosphere.rs)."""
    low = 0.015569 * ca.exp(-0.088574e-3 * y)
    mid = 0.022405 * ca.exp(-0.104572e-3 * y)
    high = 0.074733 * ca.exp(-0.130080e-3 * y)
    return ca.if_else(y <= 22_750.0, low, ca.if_else(y < 47_230.0, mid, high))


def wind_speed(case: Case, y):
    """Horizontal wind W(y), + x positive (MODEL.md §4, 3.26; src/model/wind.rs).

    The profile is held at its 35 km value above 35 km, then multiplied by the
    signed scale factor (tail +, head -).
    """
    if case.wind_profile == "none" or case.wind_factor == 0.0:
        return 0.0 * y
    yc = ca.fmin(y, WIND_PROFILE_TOP_M)
    if case.wind_profile == "least_extreme":
        w = 17.365 + 1.9811e-3 * yc - 0.08380e-6 * yc**2
    elif case.wind_profile == "most_extreme":
        w = 58.875 + 8.284e-3 * yc - 0.06968e-6 * yc**2
    elif case.wind_profile == "median_oscillatory":
        w = 40.0 + 30.0 * ca.sin(2.0 * math.pi * (yc - 5000.0) / 30_000.0)
    else:
        raise SystemExit(f"unknown wind profile {case.wind_profile!r}")
    return case.wind_factor * w


def aeroshell(case: Case, delta):
    """Base area A_po and glide-phase mass m_v = m_a + payload (MODEL.md §5, 3.1, 3.4–3.5)."""
    d_a = (24.0 * case.volume_m3 * ca.tan(delta) / math.pi) ** (1.0 / 3.0)
    area = math.pi * d_a**2 / 4.0
    m_a = case.areal_mass_kg_m2 * area * (1.0 + 1.0 / ca.sin(delta))
    return area, m_a + case.payload_mass_kg


def cone_coefficients(delta, cos_a, sin_a):
    """Newtonian sharp cone (Pike), C_D and C_L (MODEL.md §6.1, 3.14–3.17; src/model/aero.rs)."""
    g = PIKE_GAMMA
    cdo = 2.0 * (g + 1.0) * (g + 7.0) / (g + 3.0) ** 2 * ca.sin(delta) ** 2
    k = NEWTONIAN_K
    c2, s2 = cos_a**2, sin_a**2
    cd = cdo * (2.5 * c2 * cos_a - 1.5 * cos_a) + 1.5 * k * cos_a * s2
    cl = cdo * (0.5 * sin_a - 2.5 * c2 * sin_a) + 0.5 * k * (2.0 * c2 * sin_a - s2 * sin_a)
    return cd, cl


def pos(v):
    return ca.fmax(v, 0.0)


def hinge_sq(u, delta: float):
    """pos(u)^2 (delta = 0), or its C2 rounding over (-delta, delta) (`Scalar::smooth_hinge_sq`
    in src/dual.rs, 'C2-rounded Q-bound penalty': zero below -delta, (u + delta)^3 / (6 delta)
    inside, u^2 + delta^2 / 3 above)."""
    if delta <= 0.0:
        return pos(u) ** 2
    return ca.if_else(u <= -delta, 0.0,
                      ca.if_else(u < delta, (u + delta) ** 3 / (6.0 * delta), u**2 + delta**2 / 3.0))


def rates(case: Case, x, alpha, delta):
    """Physical-time derivative f(x) and running cost L (MODEL.md §2, §7, §8; src/dynamics.rs `rates`).

    x = [x, y, vx, vy] with inertial velocities; alpha = theta - gamma_f.
    """
    w = wind_speed(case, x[1])
    vxl = x[2] - w  # air-relative horizontal velocity (§2)
    v = ca.sqrt(vxl**2 + x[3] ** 2)  # air-relative speed (§2)
    q = 0.5 * density(x[1]) * v**2  # dynamic pressure (§2)
    cos_g, sin_g = vxl / v, x[3] / v  # gamma_f = atan2(vy, vxl) (§2)
    cd, cl = cone_coefficients(delta, ca.cos(alpha), ca.sin(alpha))
    area, mass = aeroshell(case, delta)
    drag, lift = q * area * cd, q * area * cl
    f = ca.vertcat(
        x[2],
        x[3],
        (-drag * cos_g - lift * sin_g) / mass,  # §7
        (-drag * sin_g + lift * cos_g) / mass - G0,
    )
    penalty = 0.0 * q
    if case.q_max_pa is not None:  # Q bound, pos()^2 penalty (MODEL.md §8, 4.8–4.10)
        penalty += case.q_weight * hinge_sq(q - case.q_max_pa, case.q_rounding_pa)
    # |alpha| bound penalty (ALGORITHM.md §6, thesis 7.1); inactive at the default 90 deg.
    penalty += case.alpha_weight * pos(ca.fabs(alpha) - case.alpha_max_rad) ** 2
    return f, penalty, q


def energy_cutoff(case: Case, x):
    """Omega = (v^2 + 2 g0 y) - (v_f^2 + 2 g0 y_f) with inertial velocities (MODEL.md §8, 4.29)."""
    e = case.entry
    return (x[2] ** 2 + x[3] ** 2 + 2.0 * G0 * x[1]) - (e[2] ** 2 + e[3] ** 2 + 2.0 * G0 * e[1])


def terminal_constraints(case: Case, x):
    """psi = [x - x_f, y - y_f, vx - vx_f] (MODEL.md §8, 4.30)."""
    e = case.entry
    return ca.vertcat(x[0] - e[0], x[1] - e[1], x[2] - e[2])


# --------------------------------------------------------------------------
# The NLP: Hermite-Simpson collocation, free final time
# --------------------------------------------------------------------------
@dataclass
class Nlp:
    case: Case
    n: int
    solver: ca.Function
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    unpack: ca.Function  # w -> (delta, S, X nodes, Xm midpoints, U nodes), physical units
    pack: ca.Function  # (delta, S / S_SCALE, X / X_SCALE nodes, midpoints, U nodes) -> w
    report: ca.Function  # w -> (mass, penalty, Q at all points)
    build_s: float


def build_nlp(case: Case, n: int, ipopt_options: dict | None = None,
              smooth_weight: float = DEFAULT_SMOOTH_WEIGHT,
              alpha_rate_max_deg_s: float | None = DEFAULT_ALPHA_RATE_MAX_DEG_S) -> Nlp:
    """Build the Hermite-Simpson NLP with N = n intervals (the solver; no initial point).

    Variables, interval by interval k = 0..N-1: delta_k, S_k, the node state X_k,
    the node alpha U_k, the midpoint state Xm_k; then X_N, U_N. delta_k and S_k
    are copies tied by delta_{k+1} = delta_k, S_{k+1} = S_k: with a single
    delta and S every defect depends on them, the KKT matrix gets two dense
    rows and MUMPS' fill-in blew up on some iterates (150 s instead of 1 s at
    N = 300); with the copies the KKT matrix is banded.

    smooth_weight (kg s / rad^2) weights the control-smoothness regulariser
    integral (d alpha / ds)^2 ds that is added to the NLP objective (see
    DEFAULT_SMOOTH_WEIGHT); mass and penalty are reported without it.
    """
    t_build = time.perf_counter()
    sym = ca.SX.sym
    d = [sym(f"delta_{k}") for k in range(n)]  # cone half-angle (rad), copies
    sv = [sym(f"S_{k}") for k in range(n)]  # flight time / S_SCALE, copies
    X = [sym(f"X_{k}", 4) for k in range(n + 1)]  # node states / X_SCALE
    U = [sym(f"U_{k}") for k in range(n + 1)]  # node alpha (rad)
    Xm = [sym(f"Xm_{k}", 4) for k in range(n)]  # midpoint states / X_SCALE
    scale = ca.DM(X_SCALE)

    # dX/ds = -f and the running cost L at one point (SX, inlined).
    xsym, asym, dsym = sym("x", 4), sym("a"), sym("d")
    f_sym, l_sym, q_sym = rates(case, xsym, asym, dsym)
    rhs = ca.Function("rhs", [xsym, asym, dsym], [-f_sym, l_sym, q_sym])

    node = [rhs(X[k] * scale, U[k], d[min(k, n - 1)]) for k in range(n + 1)]
    g, lbg, ubg = [], [], []
    penalty, smooth, q_all = 0.0, 0.0, [node[k][2] for k in range(n + 1)]
    for k in range(n):
        h = sv[k] * S_SCALE / n
        # alpha is piecewise linear in s (the Rust simulator's reading of a
        # control history): its midpoint value is the mean of the node values.
        # A free midpoint control (the textbook 'separated' form) lets node and
        # midpoint alphas zig-zag wherever the cost does not care (the glide
        # baseline's cost depends on delta_c alone): a history no
        # piecewise-linear re-simulation reproduces.
        um = 0.5 * (U[k] + U[k + 1])
        fm, lm, qm = rhs(Xm[k] * scale, um, d[k])
        q_all.append(qm)
        xa, xb = X[k] * scale, X[k + 1] * scale
        fa, fb = node[k][0], node[k + 1][0]
        # Hermite-Simpson: cubic-Hermite midpoint and Simpson defects, scaled by X_SCALE.
        g += [(Xm[k] * scale - (0.5 * (xa + xb) + h / 8.0 * (fa - fb))) / scale,
              (xb - xa - h / 6.0 * (fa + 4.0 * fm + fb)) / scale]
        lbg += [0.0] * 8
        ubg += [0.0] * 8
        if k + 1 < n:  # the copies agree
            g += [d[k + 1] - d[k], sv[k + 1] - sv[k]]
            lbg += [0.0, 0.0]
            ubg += [0.0, 0.0]
        if alpha_rate_max_deg_s is not None:  # |d alpha/ds| <= rate on every interval
            du, lim = U[k + 1] - U[k], math.radians(alpha_rate_max_deg_s) * h
            g += [du - lim, du + lim]
            lbg += [-np.inf, 0.0]
            ubg += [0.0, np.inf]
        if k > 0:  # Omega < 0 before the cutoff: S is the first crossing
            g.append(energy_cutoff(case, xa) / 1e5)
            lbg.append(-np.inf)
            ubg.append(0.0)
        penalty += h / 6.0 * (node[k][1] + 4.0 * lm + node[k + 1][1])
        # Piecewise-linear alpha: integral (d alpha/ds)^2 ds = sum (dU)^2 / h.
        smooth += smooth_weight * (U[k + 1] - U[k]) ** 2 / h
    xN = X[n] * scale
    g += [terminal_constraints(case, xN) / X_SCALE[:3], energy_cutoff(case, xN) / 1e5]  # psi, Omega
    lbg += [0.0] * 4
    ubg += [0.0] * 4
    _, mass = aeroshell(case, d[0])
    J = mass + penalty + smooth

    w, lbx, ubx = [], [], []
    # Bounds; the landing state is fixed through equal bounds on node 0.
    xlo = np.array([-np.inf, 0.0, -np.inf, -np.inf]) / X_SCALE  # 0 <= y <= 100 km (MODEL.md §3)
    xhi = np.array([np.inf, Y_MAX_M, np.inf, np.inf]) / X_SCALE
    amax = math.pi  # alpha in [-180, 180] deg only removes the 2 pi ambiguity
    for k in range(n + 1):
        if k < n:
            w += [d[k], sv[k]]
            lbx += [math.radians(1.0), 10.0 / S_SCALE]
            ubx += [math.radians(80.0), MAX_DURATION_S / S_SCALE]  # simulator MAX_DURATION_S
        w += [X[k], U[k]]
        lo, hi = (case.landing / X_SCALE,) * 2 if k == 0 else (xlo, xhi)
        lbx += list(lo) + [-amax]
        ubx += list(hi) + [amax]
        if k < n:
            w.append(Xm[k])
            lbx += list(xlo)
            ubx += list(xhi)
    w = ca.vertcat(*w)

    opts = {"ipopt.print_level": 0, "print_time": False, "record_time": True, "ipopt.sb": "yes",
            "ipopt.max_iter": 3000, "ipopt.tol": 1e-8}
    opts.update(ipopt_options or {})
    solver = ca.nlpsol("glide", "ipopt", {"x": w, "f": J, "g": ca.vertcat(*g)}, opts)
    unpack = ca.Function("unpack", [w], [d[0], sv[0] * S_SCALE, ca.horzcat(*X) * ca.repmat(scale, 1, n + 1),
                                         ca.horzcat(*Xm) * ca.repmat(scale, 1, n), ca.horzcat(*U)])
    report = ca.Function("report", [w], [mass, penalty, smooth, ca.horzcat(*q_all)])
    pack = ca.Function("pack", [d[0], sv[0], ca.horzcat(*X), ca.horzcat(*Xm), ca.horzcat(*U)],
                       [ca.vertcat(*[v for k in range(n + 1) for v in
                                     ([d[0], sv[0], X[k], U[k], Xm[k]] if k < n else [X[k], U[k]])])])
    return Nlp(case, n, solver, np.array(lbx), np.array(ubx), np.array(lbg), np.array(ubg),
               unpack, pack, report, time.perf_counter() - t_build)


# --------------------------------------------------------------------------
# Initial guesses (no information from any optimiser's answer)
# --------------------------------------------------------------------------
@dataclass
class Guess:
    name: str
    delta_rad: float
    s: np.ndarray  # increasing sample times, s[0] = 0, s[-1] = the guessed flight time S
    x: np.ndarray  # 4 x len(s) states at s
    alpha: np.ndarray  # alpha (rad) at s
    seconds: float = 0.0  # time taken to make it


def straight_line_guess(case: Case, alpha_deg: float = 0.0, flight_time_s: float = 180.0) -> Guess:
    """Every state on a straight line from landing to entry, constant alpha, the case's
    cone-angle guess, 180 s of flight (MODEL.md §9: 'flight time about 180 s')."""
    tau = np.array([0.0, 1.0])
    x = case.landing[:, None] + (case.entry - case.landing)[:, None] * tau[None, :]
    return Guess(f"line(alpha={alpha_deg:g})", math.radians(case.delta_guess_deg), tau * flight_time_s, x,
                 math.radians(alpha_deg) * np.ones(2))


# The Rust default first guess (src/optimizer/driver.rs `default_alpha_guess`):
# alpha linear in time from alpha_landing at t = 0 to alpha_entry at t = -200 s
# (held beyond), the pair from this grid whose simulated trajectory misses the
# entry state least, miss = |psi / (1000 m, 1000 m, 10 m/s)| + penalty / 10 kg.
GUESS_SPAN_S = 200.0
GUESS_ALPHAS_DEG = [-60, -50, -40, -30, -20, -10, 0, 5, 10, 15, 20, 25, 30, 40, 50, 60, 70]
GUESS_STEP_S = 0.1  # the Rust glide default step


def rust_default_guess(case: Case) -> Guess:
    """Rust's built-in first guess, simulated here (RK4, h = 0.1 s, all 289 pairs at once),
    and the states of the chosen simulated trajectory as the NLP's initial point."""
    t0 = time.perf_counter()
    delta = math.radians(case.delta_guess_deg)
    pairs = np.array([(a0, a1) for a0 in GUESS_ALPHAS_DEG for a1 in GUESS_ALPHAS_DEG], dtype=float)
    a_land, a_entry = np.radians(pairs[:, 0]), np.radians(pairs[:, 1])
    m = len(pairs)
    h = GUESS_STEP_S
    # One RK4 step of [x; penalty integral] in s as one CasADi function, mapped over the pairs.
    zs, ssym, a0s, a1s = ca.SX.sym("z", 5), ca.SX.sym("s"), ca.SX.sym("a0"), ca.SX.sym("a1")

    def alpha_at(s, a0, a1):  # t = -s: a0 at s = 0, a1 at s = 200 s, held beyond
        return a0 + (a1 - a0) * ca.fmin(s / GUESS_SPAN_S, 1.0)

    def k(z, s):
        f, l, _ = rates(case, z[:4], alpha_at(s, a0s, a1s), delta)
        return ca.vertcat(-f, l)

    k1 = k(zs, ssym)
    k2 = k(zs + h / 2 * k1, ssym + h / 2)
    k3 = k(zs + h / 2 * k2, ssym + h / 2)
    k4 = k(zs + h * k3, ssym + h)
    rk4 = ca.Function("rk4", [zs, ssym, a0s, a1s], [zs + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
    step_all = rk4.map(m)

    def omega(z):  # energy_cutoff() on numpy rows (one column per candidate)
        return energy_cutoff(case, z)

    z0 = np.vstack([np.tile(case.landing[:, None], (1, m)), np.zeros((1, m))])  # state + penalty
    z = z0.copy()
    active = np.ones(m, bool)
    miss = np.full(m, np.inf)
    s = 0.0
    with np.errstate(all="ignore"):
        while active.any() and s < MAX_DURATION_S:
            zn = np.array(step_all(z, s, a_land[None, :], a_entry[None, :]))
            bad = active & (~np.isfinite(zn).all(0) | (zn[1] < 0.0) | (zn[1] > Y_MAX_M))
            active &= ~bad
            om0, om1 = omega(z), omega(zn)
            hit = active & (om1 >= 0.0)
            if hit.any():  # cutoff inside this step: linear interpolation is enough for a guess
                frac = om0[hit] / (om0[hit] - om1[hit])
                zf = z[:, hit] + frac * (zn[:, hit] - z[:, hit])
                psi = (zf[:3] - case.entry[:3, None]) / np.array([1000.0, 1000.0, 10.0])[:, None]
                miss[hit] = np.sqrt((psi**2).sum(0)) + zf[4] / 10.0
                active &= ~hit
            z = np.where(active[None, :], zn, z)
            s += h
    ok = np.maximum(np.abs(a_land), np.abs(a_entry)) < case.alpha_max_rad
    miss[~ok] = np.inf
    best = int(np.argmin(miss))  # first minimum in loop order, as the Rust strict '<'
    # Re-simulate the chosen pair, keeping the states.
    a0, a1 = a_land[best], a_entry[best]
    z, s, traj_s, traj_z = z0[:, 0].copy(), 0.0, [0.0], [z0[:, 0].copy()]
    while s < MAX_DURATION_S:
        zn = np.array(rk4(z, s, a0, a1)).ravel()
        if omega(zn) >= 0.0:
            frac = omega(z) / (omega(z) - omega(zn))
            traj_s.append(s + frac * h)
            traj_z.append(z + frac * (zn - z))
            break
        z, s = zn, s + h
        traj_s.append(s)
        traj_z.append(z)
    ts = np.array(traj_s)
    al = a0 + (a1 - a0) * np.minimum(ts / GUESS_SPAN_S, 1.0)
    return Guess(f"rust-default(alpha {pairs[best, 0]:g} -> {pairs[best, 1]:g} deg)", delta, ts,
                 np.array(traj_z)[:, :4].T, al, time.perf_counter() - t0)


def initial_point(nlp: Nlp, guess: Guess) -> np.ndarray:
    """The NLP variable vector of a guess, interpolated onto the collocation grid."""
    n = nlp.n
    S = guess.s[-1]
    tau = guess.s / S
    tau_n = np.linspace(0.0, 1.0, n + 1)
    tau_m = (tau_n[:-1] + tau_n[1:]) / 2
    at = lambda t: np.array([np.interp(t, tau, row) for row in guess.x]) / X_SCALE[:, None]
    w = nlp.pack(guess.delta_rad, S / S_SCALE, at(tau_n), at(tau_m), np.interp(tau_n, tau, guess.alpha)[None, :])
    return np.array(w).ravel()


@dataclass
class Solution:
    case: Case
    n: int
    status: str
    success: bool
    iterations: int
    wall_s: float  # IPOPT call, from the solver's own timer
    proc_s: float
    py_wall_s: float  # around the Python call
    t_split: dict
    delta_deg: float
    flight_time_s: float
    mass_kg: float
    penalty_kg: float
    smooth_kg: float  # the regulariser's share of the NLP objective
    cost_kg: float  # J = mass + penalty (without the regulariser)
    max_q_pa: float
    s: np.ndarray  # all points (nodes and midpoints) in order
    x: np.ndarray  # 4 x (2N+1)
    alpha: np.ndarray  # rad, 2N+1


def solve(nlp: Nlp, x0: np.ndarray) -> Solution:
    t0 = time.perf_counter()
    r = nlp.solver(x0=x0, lbx=nlp.lbx, ubx=nlp.ubx, lbg=nlp.lbg, ubg=nlp.ubg)
    py_wall = time.perf_counter() - t0
    st = nlp.solver.stats()
    w = r["x"]
    delta, S, Xn, Xm, Un = (np.array(v) for v in nlp.unpack(w))
    Um = 0.5 * (Un[:, :-1] + Un[:, 1:])
    delta, S = delta.item(), S.item()
    mass, penalty, smooth, Q = (np.array(v) for v in nlp.report(w))
    mass, penalty, smooth = mass.item(), penalty.item(), smooth.item()
    n = nlp.n
    # Interleave nodes and midpoints: s_0, s_1/2, s_1, ...
    s = np.linspace(0.0, S, 2 * n + 1)
    x = np.zeros((4, 2 * n + 1))
    x[:, 0::2], x[:, 1::2] = Xn, Xm
    alpha = np.zeros(2 * n + 1)
    alpha[0::2], alpha[1::2] = Un.ravel(), Um.ravel()
    split = {k[len("t_wall_"):]: v for k, v in st.items() if k.startswith("t_wall_") and k != "t_wall_total"}
    return Solution(
        case=nlp.case, n=n, status=st["return_status"], success=bool(st["success"]),
        iterations=int(st["iter_count"]), wall_s=st["t_wall_total"], proc_s=st["t_proc_total"],
        py_wall_s=py_wall, t_split=split,
        delta_deg=math.degrees(delta), flight_time_s=S, mass_kg=mass,
        penalty_kg=penalty, smooth_kg=smooth, cost_kg=mass + penalty, max_q_pa=float(np.max(Q)),
        s=s, x=x, alpha=alpha,
    )


# --------------------------------------------------------------------------
# Cross-check against the Rust simulator
# --------------------------------------------------------------------------
def crosscheck_case(sol: Solution, step_s: float | None = None) -> dict:
    """A copy of the case flown with the NLP's delta_c and alpha(t), t = -s <= 0 (CASES.md):
    `design.cone_half_angle_deg` and `control.alpha_deg` at the collocation nodes
    (alpha is piecewise linear between them in the NLP as in the Rust simulator)."""
    raw = json.loads(json.dumps(sol.case.raw))
    raw["name"] = f"{sol.case.name} [IPOPT N={sol.n} answer]"
    raw.setdefault("design", {})["cone_half_angle_deg"] = sol.delta_deg
    t = -sol.s[0::2][::-1]  # nodes, increasing from -S to 0
    a = np.degrees(sol.alpha[0::2][::-1])
    raw["control"] = {"alpha_deg": [[float(ti), float(ai)] for ti, ai in zip(t, a)]}
    if step_s is not None:
        raw.setdefault("solver", {})["step_s"] = step_s
    return raw


def run_rust(binary: str, args: list[str], case_json: dict) -> tuple[dict | None, str, float]:
    """Run `binary ARGS CASE.json`; returns (result JSON or None, stderr, wall seconds)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
        json.dump(case_json, fh)
        path = fh.name
    try:
        t0 = time.perf_counter()
        env = dict(os.environ, RUST_BACKTRACE="0")
        p = subprocess.run([binary, *args, path], capture_output=True, text=True, env=env)
        wall = time.perf_counter() - t0
    finally:
        os.unlink(path)
    if p.returncode != 0:
        return None, (p.stderr.strip().splitlines() or ["(no message)"])[0], wall
    return json.loads(p.stdout), p.stderr.strip(), wall


def make_guess(case: Case, spec: str) -> Guess:
    """'rust' (the Rust default first guess) or 'line:A' (straight line, constant alpha A deg)."""
    if spec == "rust":
        return rust_default_guess(case)
    if spec.startswith("line:"):
        return straight_line_guess(case, float(spec[len("line:"):]))
    raise SystemExit(f"unknown guess {spec!r}: use 'rust' or 'line:ALPHA_DEG'")


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------
def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    default_cases = [os.path.join(here, "..", "..", "examples", c)
                     for c in ("glide_baseline.json", "glide_qmax400.json")]
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("cases", nargs="*", default=default_cases, help="case JSON files (glide problem)")
    p.add_argument("--N", type=int, nargs="+", default=[150, 300, 600], help="collocation intervals")
    p.add_argument("--guess", nargs="+", default=["line:0", "line:40", "rust"],
                   help="initial guesses: 'line:ALPHA_DEG' (straight line, constant alpha) or 'rust'")
    p.add_argument("--repeat", type=int, default=3, help="solves per (case, guess, N); the median is reported")
    p.add_argument("--alpha-rate-max", type=float, default=DEFAULT_ALPHA_RATE_MAX_DEG_S,
                   help="bound on |d alpha/dt| (deg/s); <= 0 for none")
    p.add_argument("--smooth-weight", type=float, default=DEFAULT_SMOOTH_WEIGHT,
                   help="weight (kg s/rad^2) of the regulariser integral (d alpha/ds)^2 ds")
    p.add_argument("--q-rounding", type=float, default=0.0, metavar="PA",
                   help="C2-round the Q-bound penalty over Qmax +- PA (0: the pos()^2 form of /tmp/edlopt-ref)")
    p.add_argument("--max-cpu", type=float, default=120.0, help="ipopt.max_cpu_time per solve (s)")
    p.add_argument("--print-level", type=int, default=0, help="ipopt.print_level (0 for timing)")
    p.add_argument("--edlopt", default=os.environ.get("EDLOPT", "/tmp/edlopt-ref"),
                   help="edlopt binary for the cross-check ('' to skip)")
    p.add_argument("--check-step", type=float, nargs="*", default=[0.1, 0.02],
                   help="Rust integration steps (s) for the cross-check")
    p.add_argument("--rust-solve", action="store_true",
                   help="also time `edlopt solve` on each case (--repeat times)")
    p.add_argument("--write-case", metavar="DIR", help="write each answer as a case JSON into DIR")
    p.add_argument("--json", metavar="FILE", help="write all measurements to FILE")
    args = p.parse_args(argv)
    rate = args.alpha_rate_max if args.alpha_rate_max and args.alpha_rate_max > 0 else None
    have_rust = bool(args.edlopt) and os.path.exists(args.edlopt)

    rows, rust_rows = [], []
    print(f"casadi {ca.__version__}; load average {os.getloadavg()}", flush=True)
    for path in args.cases:
        case = Case.load(path)
        case.q_rounding_pa = args.q_rounding
        cname = os.path.basename(path)
        if args.rust_solve and have_rust:
            walls, res = [], None
            for _ in range(args.repeat):
                res, err, wall = run_rust(args.edlopt, ["solve"], case.raw)
                walls.append(wall)
            rr = {"case": cname, "wall_s": statistics.median(walls), "wall_runs_s": walls}
            if res is not None:
                rr.update(status=res["status"], iterations=res["iterations"],
                          delta_deg=res["design"]["cone_half_angle_deg"], mass_kg=res["mass_kg"]["total"],
                          penalty_kg=res["penalty"], max_q_pa=res["max_q_pa"], flight_time_s=res["flight_time_s"])
            rust_rows.append(rr)
            print(f"{cname:22s} edlopt solve: {rr}", flush=True)
        for gspec in args.guess:
            guess = make_guess(case, gspec)
            for n in args.N:
                nlp = build_nlp(case, n, {"ipopt.print_level": args.print_level, "ipopt.max_cpu_time": args.max_cpu},
                                smooth_weight=args.smooth_weight, alpha_rate_max_deg_s=rate)
                x0 = initial_point(nlp, guess)
                load_before = os.getloadavg()[0]
                sols = [solve(nlp, x0) for _ in range(args.repeat)]
                sol = sols[-1]
                med = lambda f: statistics.median(f(v) for v in sols)
                evals = lambda v: sum(v.t_split.values())
                a_nodes = np.degrees(sol.alpha[0::2])
                row = {
                    "case": cname, "guess": guess.name, "guess_s": guess.seconds, "N": n,
                    "status": sol.status, "success": all(v.success for v in sols),
                    "iterations": sol.iterations, "build_s": nlp.build_s,
                    "ipopt_wall_s": med(lambda v: v.wall_s), "ipopt_proc_s": med(lambda v: v.proc_s),
                    "ipopt_wall_runs_s": [v.wall_s for v in sols],
                    "load_1min": [load_before, os.getloadavg()[0]],  # before / after the solves
                    "fun_eval_wall_s": med(evals), "split_s": {k: statistics.median(v.t_split[k] for v in sols)
                                                              for k in sol.t_split},
                    "delta_deg": sol.delta_deg, "mass_kg": sol.mass_kg, "penalty_kg": sol.penalty_kg,
                    "cost_kg": sol.cost_kg, "regulariser_kg": sol.smooth_kg, "max_q_pa": sol.max_q_pa,
                    "flight_time_s": sol.flight_time_s,
                    "max_abs_alpha_deg": float(np.abs(a_nodes).max()),
                    "max_alpha_rate_deg_s": float(np.abs(np.diff(a_nodes)).max() / (sol.flight_time_s / n)),
                    "crosscheck": [],
                }
                print(f"{cname:22s} {guess.name:32s} N={n:4d} {sol.status:26s} it={sol.iterations:4d} "
                      f"wall={row['ipopt_wall_s']:.3f}s proc={row['ipopt_proc_s']:.3f}s "
                      f"delta={sol.delta_deg:.4f} mass={sol.mass_kg:.3f} pen={sol.penalty_kg:.4f} "
                      f"maxQ={sol.max_q_pa:.2f} S={sol.flight_time_s:.2f} "
                      f"load={row['load_1min'][0]:.2f}/{row['load_1min'][1]:.2f}", flush=True)
                if args.write_case:
                    os.makedirs(args.write_case, exist_ok=True)
                    tag = gspec.replace(":", "")
                    out = os.path.join(args.write_case, f"{os.path.splitext(cname)[0]}_{tag}_N{n}.json")
                    with open(out, "w") as fh:
                        json.dump(crosscheck_case(sol), fh, indent=1)
                for h in (args.check_step if have_rust else []):
                    r, err, _ = run_rust(args.edlopt, ["simulate", "--format", "json"], crosscheck_case(sol, h))
                    if r is None:
                        c = {"step_s": h, "error": err}
                        print(f"    rust simulate h={h}: refused: {err}", flush=True)
                    else:
                        v = r["constraint_violation"]
                        c = {"step_s": h, "psi_x_m": v["x_m"], "psi_y_m": v["y_m"], "psi_vx_mps": v["vx_mps"],
                             "mass_kg": r["mass_kg"]["total"], "penalty_kg": r["penalty"],
                             "max_q_pa": r["max_q_pa"], "flight_time_s": r["flight_time_s"]}
                        print(f"    rust simulate h={h}: psi x {v['x_m']:+.3f} m, y {v['y_m']:+.3f} m, "
                              f"vx {v['vx_mps']:+.5f} m/s; penalty {r['penalty']:.4f} kg, "
                              f"max Q {r['max_q_pa']:.2f} Pa, flight {r['flight_time_s']:.2f} s", flush=True)
                    row["crosscheck"].append(c)
                rows.append(row)

    print_tables(rows, rust_rows)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"casadi": ca.__version__, "load_avg_end": os.getloadavg(),
                       "alpha_rate_max_deg_s": rate, "smooth_weight": args.smooth_weight,
                       "solves": rows, "edlopt_solve": rust_rows}, fh, indent=1)
    return 0


def print_tables(rows: list[dict], rust_rows: list[dict]) -> None:
    print()
    print("| case | guess | N | IPOPT status | iter | wall (s) | t_proc (s) | of which f/g/H evals (s) "
          "| delta_c (deg) | mass (kg) | penalty (kg) | max Q (Pa) | S (s) | max abs(dalpha/dt) (deg/s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['case']} | {r['guess']} | {r['N']} | {r['status']} | {r['iterations']} | "
              f"{r['ipopt_wall_s']:.3f} | {r['ipopt_proc_s']:.3f} | {r['fun_eval_wall_s']:.3f} | "
              f"{r['delta_deg']:.4f} | {r['mass_kg']:.3f} | {r['penalty_kg']:.4f} | {r['max_q_pa']:.2f} | "
              f"{r['flight_time_s']:.2f} | {r['max_alpha_rate_deg_s']:.1f} |")
    if any(r["crosscheck"] for r in rows):
        print()
        print("| case | guess | N | Rust step (s) | psi x (m) | psi y (m) | psi vx (m/s) | Rust penalty (kg) "
              "| Rust max Q (Pa) | Rust flight (s) |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            for c in r["crosscheck"]:
                if "error" in c:
                    print(f"| {r['case']} | {r['guess']} | {r['N']} | {c['step_s']} | refused: {c['error']} |||||")
                    continue
                print(f"| {r['case']} | {r['guess']} | {r['N']} | {c['step_s']} | {c['psi_x_m']:+.3f} | "
                      f"{c['psi_y_m']:+.3f} | {c['psi_vx_mps']:+.5f} | {c['penalty_kg']:.4f} | "
                      f"{c['max_q_pa']:.2f} | {c['flight_time_s']:.2f} |")
    if rust_rows:
        print()
        print("| case | edlopt solve status | iter | wall (s, median) | delta_c (deg) | mass (kg) | penalty (kg) "
              "| max Q (Pa) |")
        print("|---|---|---|---|---|---|---|---|")
        for r in rust_rows:
            print(f"| {r['case']} | {r.get('status')} | {r.get('iterations')} | {r['wall_s']:.3f} | "
                  f"{r.get('delta_deg', float('nan')):.4f} | {r.get('mass_kg', float('nan')):.3f} | "
                  f"{r.get('penalty_kg', float('nan')):.4f} | {r.get('max_q_pa', float('nan')):.2f} |")


if __name__ == "__main__":
    sys.exit(main())
