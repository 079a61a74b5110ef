#!/usr/bin/env python3
"""Direct-collocation NLP of the edlopt problems glide, glide + parachute and glide + parachute +
powered landing (CasADi + IPOPT).

One solve per call, from one start built from the case's own design guess. The
model functions of the glide phase are those of glide_nlp.py (MODEL.md §2–§8);
this file adds the parachute phase (MODEL.md §3 temperature, §5 parachute mass,
§6.2 parachute drag with the K_CD line-length correction) and the two-phase NLP:

    minimise   m_v(delta_c, D0)  [+ penalty]  + w * integral_glide (d alpha/dt)^2 dt
    parachute  s in [0, s1]   (s = -t; s1 = -t_s1), alpha = 0, mass m_l + m_o
    glide      s in [s1, S],  alpha free in [-alpha_max, alpha_max], mass m_v
    continuity the state at the switch is one variable shared by both phases
    entry      psi(x(S)) = 0, Omega(x(S)) = 0, Omega <= 0 at every earlier node
    model      0 <= y <= 100 km; 0.1 <= Mach <= 2.6 in the parachute phase
    bounds     'constraint': Q <= Qmax at every glide node and midpoint (and in
               the parachute phase when q_max_parachute_pa is set), no penalty;
               'penalty':    KQ * hinge(Q - Qmax)^2 integrated, as src/dynamics.rs.

Problem glide_parachute_powered adds, before the parachute phase in s:

    powered    s in [0, s2]   (s2 = -t_s2, ignition: parachute cut, engine lit), states x, y, vx,
               vy, m; controls throttle u in [0, 1] and thrust direction phi (from the local
               horizontal, up +), T = u T_max; lander drag only; dm/dt = -T / (Isp g_E)
    parachute  s in [s2, s1], mass m_p = m_l + m_e + m_t + P + m_o (the glide flies m_p + m_a)
    masses     engines m_e = T_max / (T/W g_E), tanks m_t = f_t P, m(0) = m_l + m_e + m_t,
               propellant match m(s2) - m(0) - P = 0; design adds T_max and P
    cost       m_v + the glide's alpha-rate regulariser + the same weight on (d phi/dt)^2

Each phase: Hermite–Simpson (separated), N uniform intervals of its scaled duration,
alpha piecewise linear between glide nodes (the Rust simulator's reading of
`control.alpha_deg`; u and phi likewise between powered nodes, `control.throttle` and
`control.thrust_direction_deg` in the answer). Design and durations are carried as per-interval copies tied
by equalities (keeps the KKT matrix banded; see README.md).

Command line: python edl_nlp.py CASE.json [--out RESULT.json] [--check] ...
(`--help`). The result JSON holds the answer, IPOPT's statistics, the build and
solve wall times, and the answer written as a case (`answer_case`) for
`edlopt simulate`.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

T_PROCESS0 = time.perf_counter()

import casadi as ca  # noqa: E402
import numpy as np  # noqa: E402

from glide_nlp import (  # noqa: E402  the glide-phase model, shared
    DEFAULT_ALPHA_WEIGHT,
    DEFAULT_Q_WEIGHT,
    G0,
    MAX_DURATION_S,
    X_SCALE,
    Y_MAX_M,
    cone_coefficients,
    density,
    hinge_sq,
    pos,
    run_rust,
    wind_speed,
)

# MODEL.md §5 parachute system constants (src/model/vehicle.rs)
GORES = 72.0
CANOPY_AREAL_MASS = 0.0983
LINE_MASS = 0.00397
CANOPY_CLOTH_FRACTION = 0.875
PARACHUTE_SYSTEM_FACTOR = 1.8942
LANDER_DIAMETER_RATIO = 0.8
TRAILING_DISTANCE_RATIO = 8.5
INFLATED_DIAMETER_RATIO = 0.72
LANDER_CD = 1.18  # MODEL.md §6.2
MACH_MIN, MACH_MAX = 0.1, 2.6  # drag-fit range (MODEL.md §6.2)
GAS_R, GAMMA_GAS = 189.0, 1.297  # MODEL.md §2
# Alpha-rate regulariser weight (kg s / rad^2): the Rust coupled default
# (src/optimizer/settings.rs DEFAULT_ALPHA_RATE_WEIGHT); used for both problems here.
DEFAULT_RATE_WEIGHT = 0.1
# Bound on |d alpha/dt| (deg/s) in the first solve; when it ends active, solve() re-solves
# without it from that answer. Measured (README.md): without it, from the straight-line
# start, the coupled baseline ends on a branch that jumps alpha by ~73 deg to +60 deg inside
# one interval (3088.05 kg, re-flight miss 68-110 m) and the glide baseline at 45 deg on one
# that misses by 36 m (3083.818 kg); with it, 3087.656 and 3083.775 kg, re-flight within 2 m.
DEFAULT_RATE_MAX_DEG_S = 10.0
DEFAULT_Q_ROUNDING_PA = 1.0  # penalty form: C2 rounding as src/dynamics.rs Q_BOUND_ROUNDING_PA
DEFAULT_STEP = {"glide": 0.1, "glide_parachute": 0.025}  # src/simulator.rs default steps
T_SCALE = 100.0  # phase durations (s)
PARA_T_SCALE = 10.0
# Powered phase (problem glide_parachute_powered)
G_EARTH = 9.80665  # m/s^2: Isp and engine thrust-to-weight reference
POW_T_SCALE = 10.0  # powered-phase duration (s)
M_SCALE = 1.0e3  # the powered phase's mass state (kg)
TMAX_SCALE, PROP_SCALE = 1.0e4, 1.0e2  # design T_max (N), P (kg)
TMAX_RANGE_N, PROP_RANGE_KG = (100.0, 1.0e6), (0.0, 1.0e5)
MIN_PHASE_S = 1.0  # s2 >= 1 s and s1 - s2 >= 1 s (t_s1 < t_s2 < 0)
START_THROTTLE = 0.6
START_DEPLOY_MACH = 1.4  # powered start: deployment Mach number when D0 must be bisected


class Case:
    """The case JSON fields (CASES.md) both problems use."""

    def __init__(self, raw: dict, name: str):
        self.raw = raw
        self.name = raw.get("name", name)
        self.problem = raw.get("problem", "glide")
        if self.problem not in ("glide", "glide_parachute", "glide_parachute_powered"):
            raise SystemExit(f"unknown problem {self.problem!r}")
        self.coupled = self.problem in ("glide_parachute", "glide_parachute_powered")
        self.powered = self.problem == "glide_parachute_powered"

        def st(d):
            return np.array([d["x_m"], d["y_m"], d["vx_mps"], d["vy_mps"]], dtype=float)

        self.landing, self.entry = st(raw["landing"]), st(raw["entry"])
        veh, wind, con = raw.get("vehicle", {}), raw.get("wind", {}), raw.get("constraints", {})
        des = raw.get("design", {})
        self.volume_m3 = veh.get("volume_m3", 200.0)
        self.payload_mass_kg = veh.get("payload_mass_kg", 1000.0)
        self.lander_mass_kg = veh.get("lander_mass_kg", 950.0)
        self.areal_mass_kg_m2 = veh.get("aeroshell_areal_mass_kg_m2", 10.0)
        self.delta_guess_deg = des.get("cone_half_angle_deg", 23.0)
        self.d0_guess_m = des.get("parachute_diameter_m", 17.0)
        self.ts1_guess_s = des.get("switch_time_s", -17.7)
        # powered terminal phase (problem glide_parachute_powered)
        self.ts2_guess_s = des.get("ignition_time_s", -15.0)
        self.tmax_guess_n = des.get("max_thrust_n", 15000.0)
        self.prop_guess_kg = des.get("propellant_mass_kg")  # None: the start's burned mass
        self.isp_s = veh.get("engine_isp_s", 225.0)
        self.engine_tw = veh.get("engine_thrust_to_weight", 40.0)
        self.tank_fraction = veh.get("tank_mass_fraction", 0.10)
        self.fixed = des.get("fixed", [])
        self.wind_profile = wind.get("profile", "none")
        sign = 1.0 if wind.get("direction", "head") == "tail" else -1.0
        self.wind_factor = 0.0 if self.wind_profile == "none" else sign * float(wind.get("scale", 1.0))
        self.q_max_pa = con.get("q_max_pa")
        self.q_weight = con.get("q_weight") or DEFAULT_Q_WEIGHT
        self.q_max_parachute_pa = con.get("q_max_parachute_pa")
        self.q_weight_parachute = con.get("q_weight_parachute") or DEFAULT_Q_WEIGHT
        self.alpha_max_rad = math.radians(con.get("alpha_max_deg", 90.0))
        self.alpha_weight = DEFAULT_ALPHA_WEIGHT
        self.q_rounding_pa = DEFAULT_Q_ROUNDING_PA

    @staticmethod
    def load(path: str) -> "Case":
        with open(path) as fh:
            return Case(json.load(fh), os.path.basename(path))


# --------------------------------------------------------------------------
# Model additions for the parachute phase
# --------------------------------------------------------------------------
def temperature(y):
    """MODEL.md §3 temperature fits (src/model/atmosphere.rs)."""
    low = 214.0 + y * (0.50e-3 - 0.025e-6 * y)
    mid = 223.17 + y * (-1.9094e-3 + y * (9.1707e-9 + 1.3362e-14 * y))
    return ca.if_else(y <= 4000.0, low, ca.if_else(y <= 70_000.0, mid, 139.0))


def horner(x, c):
    acc = c[-1]
    for ci in reversed(c[:-1]):
        acc = acc * x + ci
    return acc


MACH_JOINS = (0.80563, 1.01123)
MACH_BRANCH_RANGE = ((MACH_MIN, MACH_JOINS[0]), MACH_JOINS, (MACH_JOINS[1], MACH_MAX))


def parachute_cd_mach(m, branch: int | None = None):
    """Viking fit C_Dpa(M) (MODEL.md §6.2, 3.19; src/model/aero.rs); one branch of it when
    `branch` is 0 (M <= 0.80563), 1 (M <= 1.01123) or 2."""
    low = 0.60355 + 0.0 * m
    mid = horner(m, [-16.599, 174.51, -633.3, 1060.9, -837.26, 252.28])
    high = horner(m, [0.79939, -5.7367, 12.214, -9.5059, 3.1789, -0.3893])
    if branch is not None:
        return (low, mid, high)[branch]
    return ca.if_else(m <= MACH_JOINS[0], low, ca.if_else(m <= MACH_JOINS[1], mid, high))


def line_length_correction(x):
    """K_CD(l_e / D0) (MODEL.md §6.2, 3.21)."""
    return ca.if_else(x >= 4.95, 1.08168, horner(x, [0.54707, 0.41093, -0.10055, 0.00795]))


def vehicle(case: Case, delta, d0, tmax=None, prop=None):
    """Areas and masses (MODEL.md §5; src/model/vehicle.rs). Glide problem: m_v = m_a + payload.
    Powered problem (tmax = T_max N, prop = loaded propellant P kg): engines
    m_e = T_max / (T/W * g_E), tanks m_t = f_t P, touchdown mass m_l + m_e + m_t, parachute-phase
    mass m_l + m_e + m_t + P + m_o, entry mass that + m_a."""
    d_a = (24.0 * case.volume_m3 * ca.tan(delta) / math.pi) ** (1.0 / 3.0)
    a_po = math.pi * d_a**2 / 4.0
    m_a = case.areal_mass_kg_m2 * a_po * (1.0 + 1.0 / ca.sin(delta))
    v = {"a_po": a_po, "m_a": m_a}
    if not case.coupled:
        v["m_entry"] = m_a + case.payload_mass_kg
        return v
    d_l = LANDER_DIAMETER_RATIO * d_a
    a_l = math.pi * d_l**2 / 4.0
    l_t = TRAILING_DISTANCE_RATIO * d_l
    l_e = ca.sqrt((INFLATED_DIAMETER_RATIO * d0 / 2.0) ** 2 + l_t**2)
    a_p = math.pi * d0**2 / 4.0
    m_c = CANOPY_CLOTH_FRACTION * CANOPY_AREAL_MASS * a_p
    m_le = GORES * LINE_MASS * l_e
    m_o = PARACHUTE_SYSTEM_FACTOR * (m_c + m_le)
    v.update(m_o=m_o, m_descent=case.lander_mass_kg + m_o, m_entry=case.lander_mass_kg + m_o + m_a,
             lander_drag_area=LANDER_CD * a_l, chute_area_kcd=line_length_correction(l_e / d0) * a_p)
    if case.powered:
        m_e = tmax / (case.engine_tw * G_EARTH)
        m_t = case.tank_fraction * prop
        m_td = case.lander_mass_kg + m_e + m_t
        v.update(m_engines=m_e, m_tanks=m_t, m_touchdown=m_td, m_descent=m_td + prop + m_o,
                 m_entry=m_td + prop + m_o + m_a)
    return v


def air(case: Case, x):
    w = wind_speed(case, x[1])
    vxl = x[2] - w
    v = ca.sqrt(vxl**2 + x[3] ** 2)
    return vxl, v, 0.5 * density(x[1]) * v**2


def glide_rates(case, x, alpha, delta, veh):
    """f and Q of the glide phase (MODEL.md §7; src/dynamics.rs Phase::Glide)."""
    vxl, v, q = air(case, x)
    cg, sg = vxl / v, x[3] / v
    cd, cl = cone_coefficients(delta, ca.cos(alpha), ca.sin(alpha))
    drag, lift = q * veh["a_po"] * cd, q * veh["a_po"] * cl
    m = veh["m_entry"]
    f = ca.vertcat(x[2], x[3], (-drag * cg - lift * sg) / m, (-drag * sg + lift * cg) / m - G0)
    return f, q


def parachute_rates(case, x, veh, branch: int | None = None):
    """f, Q and Mach of the parachute phase (MODEL.md §6.2, §7; src/dynamics.rs Phase::Parachute)."""
    vxl, v, q = air(case, x)
    mach = v / ca.sqrt(GAMMA_GAS * GAS_R * temperature(x[1]))
    drag = q * (veh["lander_drag_area"] + veh["chute_area_kcd"] * parachute_cd_mach(mach, branch))
    m = veh["m_descent"]
    f = ca.vertcat(x[2], x[3], -drag * vxl / v / m, -drag * x[3] / v / m - G0)
    return f, q, mach


def powered_rates(case, x, u, phi, tmax, veh):
    """f (5 states: x, y, vx, vy, m) and Q of the powered phase: the lander's drag alone (the
    parachute phase's lander term), thrust T = u T_max along (cos phi, sin phi), dm/dt = -T/(Isp g_E)."""
    vxl, v, q = air(case, x)
    drag = q * veh["lander_drag_area"]
    thrust = u * tmax
    m = x[4]
    f = ca.vertcat(x[2], x[3], (-drag * vxl / v + thrust * ca.cos(phi)) / m,
                   (-drag * x[3] / v + thrust * ca.sin(phi)) / m - G0, -thrust / (case.isp_s * G_EARTH))
    return f, q


def omega(case, x):
    e = case.entry
    return (x[2] ** 2 + x[3] ** 2 + 2.0 * G0 * x[1]) - (e[2] ** 2 + e[3] ** 2 + 2.0 * G0 * e[1])


# --------------------------------------------------------------------------
# The NLP
# --------------------------------------------------------------------------
class Nlp:
    pass


def parachute_nodes_s(nlp, durations) -> np.ndarray:
    """The s of the parachute nodes (landing .. switch) for sub-phase durations."""
    s = [0.0]
    for k in range(nlp.n_para):
        s.append(s[-1] + durations[nlp.sub_of[k]] * nlp.width[k])
    return np.array(s)


def build(case: Case, n_glide: int, para_subphases: list[tuple[int, int]], q_form: str = "constraint",
          rate_weight: float = DEFAULT_RATE_WEIGHT, rate_max_deg_s: float | None = None,
          objective: str = "mass", ipopt_options: dict | None = None, n_powered: int = 0) -> Nlp:
    """The NLP. q_form 'constraint' | 'penalty'. objective 'mass' | 'minmaxq' (minimise the
    glide's peak Q, the entry constraints and boxes kept: the floor of an unreachable bound).
    n_powered: intervals of the powered phase (problem glide_parachute_powered only)."""
    t0 = time.perf_counter()
    sym = ca.SX.sym
    coupled = case.coupled
    powered = case.powered
    npow = n_powered if powered else 0
    # The parachute phase as sub-phases, one per branch of the drag fit it crosses, in
    # order from landing (or ignition): [(branch, intervals), ...]. Each sub-phase uses its branch's
    # polynomial (no if_else: smooth, so Hermite-Simpson keeps its order) and bounds the
    # Mach number to the branch's range; a node shared by two sub-phases is thereby at the
    # join. This assumes the Mach number is monotone in the phase (true when it decelerates).
    subs = para_subphases if coupled else []
    sub_of = [j for j, (_, nj) in enumerate(subs) for _ in range(nj)]
    width = [1.0 / subs[j][1] for j in sub_of]
    npar = len(sub_of)
    scale = ca.DM(X_SCALE)
    scale5 = ca.DM(list(X_SCALE) + [M_SCALE])
    minmax = objective == "minmaxq"
    # Per-interval copies: [delta (rad), D0 (m) / 10, duration / scale, qbar / 100 Pa]
    # (+ [T_max / 1e4 N, P / 100 kg] in the powered problem)
    ncopy = 6 if powered else 4
    P = [sym(f"P_{k}", ncopy) for k in range(npow + npar + n_glide)]
    # powered phase: nodes 0..npow-1 (0 = touchdown; 5 states), midpoints, controls [u, phi] at
    # nodes 0..npow; node npow is (Xp_0, Mend): the ignition state shared with the parachute phase
    Xw = [sym(f"Xw_{k}", 5) for k in range(npow)]
    Xwm = [sym(f"Xwm_{k}", 5) for k in range(npow)]
    Uw = [sym(f"Uw_{k}", 2) for k in range(npow + 1)] if powered else []
    Mend = sym("Mend") if powered else None
    Xp = [sym(f"Xp_{k}", 4) for k in range(npar)]  # parachute nodes 0..Np-1 (0 = landing / ignition)
    Xpm = [sym(f"Xpm_{k}", 4) for k in range(npar)]
    Xg = [sym(f"Xg_{k}", 4) for k in range(n_glide + 1)]  # glide nodes; Xg_0 = switch (or landing)
    Xgm = [sym(f"Xgm_{k}", 4) for k in range(n_glide)]
    U = [sym(f"U_{k}") for k in range(n_glide + 1)]

    def design(p):
        if powered:
            return p[0], p[1] * 10.0, p[4] * TMAX_SCALE, p[5] * PROP_SCALE
        return p[0], p[1] * 10.0

    xs, asym, ds, d0s = sym("x", 4), sym("a"), sym("d"), sym("d0")
    dsyms = [ds, d0s]
    if powered:
        tms, prs = sym("tmax"), sym("prop")
        dsyms += [tms, prs]
        veh_s = vehicle(case, ds, d0s, tms, prs)
    else:
        veh_s = vehicle(case, ds, d0s)
    fg, qg = glide_rates(case, xs, asym, ds, veh_s)
    Fg = ca.Function("fg", [xs, asym] + dsyms, [-fg, qg])
    if coupled:
        Fps = []
        for b, _ in subs:
            fp, qp, mp = parachute_rates(case, xs, veh_s, b)
            Fps.append(ca.Function(f"fp{b}", [xs] + dsyms, [-fp, qp, mp]))
    if powered:
        x5, us, phs = sym("x5", 5), sym("u"), sym("phi")
        fw, qw = powered_rates(case, x5, us, phs, tms, veh_s)
        Fw = ca.Function("fw", [x5, us, phs] + dsyms, [-fw, qw])
        Mtd = ca.Function("mtd", dsyms, [veh_s["m_touchdown"]])

    g, lbg, ubg = [], [], []

    def add(expr, lo, hi):
        g.append(expr)
        n = expr.shape[0] if hasattr(expr, "shape") else 1
        lbg.extend([lo] * n)
        ubg.extend([hi] * n)

    penalty, smooth = 0.0, 0.0
    rate_rows = []
    qmax, qmaxp = case.q_max_pa, case.q_max_parachute_pa
    q_glide, q_para, mach_para, q_pow = [], [], [], []

    def q_bound(q, bound, weight, h_weight, p):
        """Constraint or penalty term for one point; returns the penalty contribution."""
        if minmax and bound == "glide":
            add((q - p[3] * 100.0) / 100.0, -np.inf, 0.0)
            return 0.0
        b = qmax if bound == "glide" else qmaxp
        if b is None:
            return 0.0
        if q_form == "constraint":
            add(q / b - 1.0, -np.inf, 0.0)
            return 0.0
        w = case.q_weight if bound == "glide" else case.q_weight_parachute
        return h_weight * w * hinge_sq(q - b, case.q_rounding_pa)

    # The copies' components that are free (fixed ones are not linked: no empty rows).
    free = [0] if "cone_half_angle_deg" not in case.fixed else []
    if coupled and "parachute_diameter_m" not in case.fixed:
        free.append(1)
    free.append(2)  # the glide duration is always free
    if minmax:
        free.append(3)
    if powered:
        free += [i for i, f in ((4, "max_thrust_n"), (5, "propellant_mass_kg")) if f not in case.fixed]
    k_all = 0  # index into P
    # ---- powered phase: s in [0, s2] ----
    for k in range(npow):
        p = P[k_all]
        dv = design(p)
        h = p[2] * POW_T_SCALE / npow
        xa = Xw[k] * scale5
        xb = (Xw[k + 1] if k + 1 < npow else ca.vertcat(Xp[0], Mend)) * scale5
        xm = Xwm[k] * scale5
        um = 0.5 * (Uw[k] + Uw[k + 1])  # u, phi piecewise linear between nodes
        fa, qa = Fw(xa, Uw[k][0], Uw[k][1], *dv)
        fb, qb = Fw(xb, Uw[k + 1][0], Uw[k + 1][1], *dv)
        fm, qm = Fw(xm, um[0], um[1], *dv)
        add((xm - (0.5 * (xa + xb) + h / 8.0 * (fa - fb))) / scale5, 0.0, 0.0)
        add((xb - xa - h / 6.0 * (fa + 4.0 * fm + fb)) / scale5, 0.0, 0.0)
        q_pow += ([qa] if k == 0 else []) + [qm, qb]
        if k == 0:  # touchdown mass m(0) = m_l + m_e + m_t
            add((xa[4] - Mtd(*dv)) / M_SCALE, 0.0, 0.0)
        if k + 1 == npow:  # propellant match m(s2) - m(0) - P = 0 (with m(0) = m_l + m_e + m_t)
            add((xb[4] - Mtd(*dv) - dv[3]) / M_SCALE, 0.0, 0.0)
        add(omega(case, xb) / 1e5, -np.inf, 0.0)
        smooth += rate_weight * (Uw[k + 1][1] - Uw[k][1]) ** 2 / h  # w * integral (d phi/dt)^2 dt
        nxt = P[k_all + 1]
        add(ca.vertcat(*[nxt[i] - p[i] for i in free if i != 2]), 0.0, 0.0)
        if k + 1 < npow:
            add(nxt[2] - p[2], 0.0, 0.0)
        k_all += 1
    if powered:  # s1 - s2 >= MIN_PHASE_S: the parachute sub-phase durations' sum
        add(ca.vertcat(sum(P[npow + sub_of.index(j)][2] for j in range(len(subs))) * PARA_T_SCALE),
            MIN_PHASE_S, np.inf)
    # ---- parachute phase: s in [s2, s1] (s2 = 0 without a powered phase) ----
    for k in range(npar):
        p = P[k_all]
        dv = design(p)
        h = p[2] * PARA_T_SCALE * width[k]
        Fp = Fps[sub_of[k]]
        mlo, mhi = MACH_BRANCH_RANGE[subs[sub_of[k]][0]]
        xa = Xp[k] * scale
        xb = (Xp[k + 1] if k + 1 < npar else Xg[0]) * scale
        xm = Xpm[k] * scale
        fa, qa, ma = Fp(xa, *dv)
        fb, qb, mb = Fp(xb, *dv)
        fm, qm, mm = Fp(xm, *dv)
        add((xm - (0.5 * (xa + xb) + h / 8.0 * (fa - fb))) / scale, 0.0, 0.0)
        add((xb - xa - h / 6.0 * (fa + 4.0 * fm + fb)) / scale, 0.0, 0.0)
        # the first node of each sub-phase too: a node shared by two sub-phases is at the join
        for mach in ([ma] if (k == 0 or sub_of[k - 1] != sub_of[k]) else []) + [mm, mb]:
            add(mach, mlo, mhi)
        q_para += ([qa] if k == 0 else []) + [qm, qb]
        mach_para += ([ma] if k == 0 else []) + [mm, mb]
        if q_form == "constraint" or qmaxp is None:
            for qq in ([qa] if k == 0 else []) + [qm, qb]:
                q_bound(qq, "para", None, 0.0, p)
        else:
            pa, pm, pb = (q_bound(qq, "para", None, 1.0, p) for qq in (qa, qm, qb))
            penalty += h / 6.0 * (pa + 4.0 * pm + pb)
        add(omega(case, xb) / 1e5, -np.inf, 0.0)
        nxt = P[k_all + 1]
        add(ca.vertcat(*[nxt[i] - p[i] for i in free if i != 2]), 0.0, 0.0)
        if k + 1 < npar and sub_of[k + 1] == sub_of[k]:
            add(nxt[2] - p[2], 0.0, 0.0)
        k_all += 1
    # ---- glide phase: s in [s1, S] ----
    for k in range(n_glide):
        p = P[k_all]
        dv = design(p)
        h = p[2] * T_SCALE / n_glide
        xa, xb, xm = Xg[k] * scale, Xg[k + 1] * scale, Xgm[k] * scale
        um = 0.5 * (U[k] + U[k + 1])
        fa, qa = Fg(xa, U[k], *dv)
        fb, qb = Fg(xb, U[k + 1], *dv)
        fm, qm = Fg(xm, um, *dv)
        add((xm - (0.5 * (xa + xb) + h / 8.0 * (fa - fb))) / scale, 0.0, 0.0)
        add((xb - xa - h / 6.0 * (fa + 4.0 * fm + fb)) / scale, 0.0, 0.0)
        q_glide += ([qa] if k == 0 else []) + [qm, qb]
        if q_form == "constraint" or minmax or qmax is None:
            for qq in ([qa] if k == 0 else []) + [qm, qb]:
                q_bound(qq, "glide", None, 0.0, p)
        else:
            pa, pm, pb = (q_bound(qq, "glide", None, 1.0, p) for qq in (qa, qm, qb))
            penalty += h / 6.0 * (pa + 4.0 * pm + pb)
        if k + 1 < n_glide:
            add(omega(case, xb) / 1e5, -np.inf, 0.0)
            nxt = P[k_all + 1]
            add(ca.vertcat(*[nxt[i] - p[i] for i in free]), 0.0, 0.0)
        if rate_max_deg_s is not None:  # |d alpha/dt| <= rate: bounds of g, released by solve()
            rate_rows.append(len(lbg))
            add((U[k + 1] - U[k]) / h, -math.radians(rate_max_deg_s), math.radians(rate_max_deg_s))
        smooth += rate_weight * (U[k + 1] - U[k]) ** 2 / h
        k_all += 1
    xN = Xg[n_glide] * scale
    e = case.entry
    add(ca.vertcat(xN[0] - e[0], xN[1] - e[1], xN[2] - e[2]) / X_SCALE[:3], 0.0, 0.0)
    add(omega(case, xN) / 1e5, 0.0, 0.0)

    veh0 = vehicle(case, *design(P[0]))
    mass = veh0["m_entry"]
    J = (P[0][3] * 100.0 if minmax else mass + penalty) + smooth

    # ---- variables and bounds ----
    w, lbx, ubx = [], [], []

    def var(v, lo, hi):
        w.append(v)
        lbx.extend(lo)
        ubx.extend(hi)

    xlo = list(np.array([-np.inf, 0.0, -np.inf, -np.inf]) / X_SCALE)
    xhi = list(np.array([np.inf, Y_MAX_M, np.inf, np.inf]) / X_SCALE)
    land = list(case.landing / X_SCALE)
    d_lo, d_hi = math.radians(1.0), math.radians(80.0)
    fixd = "cone_half_angle_deg" in case.fixed
    dg = math.radians(case.delta_guess_deg)
    dlims = ([dg], [dg]) if fixd else ([d_lo], [d_hi])
    if coupled and "parachute_diameter_m" not in case.fixed:
        d0lims = ([0.1 / 10.0], [100.0 / 10.0])
    else:
        d0lims = ([case.d0_guess_m / 10.0],) * 2
    qlims = ([0.0], [100.0]) if minmax else ([0.0], [0.0])
    if coupled and "switch_time_s" in case.fixed:
        raise SystemExit("a fixed switch time is not modelled here")
    if powered and "ignition_time_s" in case.fixed:
        raise SystemExit("a fixed ignition time is not modelled here")
    plims = ([], [])  # powered: T_max, P
    if powered:
        for f, (lo, hi), sc, guess in (("max_thrust_n", TMAX_RANGE_N, TMAX_SCALE, case.tmax_guess_n),
                                       ("propellant_mass_kg", PROP_RANGE_KG, PROP_SCALE, case.prop_guess_kg)):
            if f in case.fixed:
                if guess is None:
                    raise SystemExit(f"design.{f} is fixed but not given")
                lo = hi = guess
            plims[0].append(lo / sc)
            plims[1].append(hi / sc)
    s1lims = ([0.01 / PARA_T_SCALE], [MAX_DURATION_S / PARA_T_SCALE])  # each sub-phase's duration
    amax = case.alpha_max_rad
    if powered:
        x5lo, x5hi = xlo + [1.0 / M_SCALE], xhi + [np.inf]
        land5 = (land + [-np.inf], land + [np.inf])  # touchdown: x, y, vx, vy fixed, mass by constraint
        s2lims = ([MIN_PHASE_S / POW_T_SCALE], [MAX_DURATION_S / POW_T_SCALE])
        ulims = ([0.0, -2.0 * math.pi], [1.0, 2.0 * math.pi])  # throttle box; phi (rad) wide
        for k in range(npow):
            var(P[k], dlims[0] + d0lims[0] + s2lims[0] + qlims[0] + plims[0],
                dlims[1] + d0lims[1] + s2lims[1] + qlims[1] + plims[1])
            var(Xw[k], land5[0] if k == 0 else x5lo, land5[1] if k == 0 else x5hi)
            var(Uw[k], ulims[0], ulims[1])
            var(Xwm[k], x5lo, x5hi)
        var(Mend, [1.0 / M_SCALE], [np.inf])
        var(Uw[npow], ulims[0], ulims[1])
    for k in range(npar):
        var(P[npow + k], dlims[0] + d0lims[0] + s1lims[0] + qlims[0] + plims[0],
            dlims[1] + d0lims[1] + s1lims[1] + qlims[1] + plims[1])
        fixed0 = k == 0 and not powered
        var(Xp[k], land if fixed0 else xlo, land if fixed0 else xhi)
        var(Xpm[k], xlo, xhi)
    for k in range(n_glide):
        var(P[npow + npar + k], dlims[0] + d0lims[0] + [1.0 / T_SCALE] + qlims[0] + plims[0],
            dlims[1] + d0lims[1] + [MAX_DURATION_S / T_SCALE] + qlims[1] + plims[1])
        var(Xg[k], land if (k == 0 and not coupled) else xlo, land if (k == 0 and not coupled) else xhi)
        var(U[k], [-amax], [amax])
        var(Xgm[k], xlo, xhi)
    var(Xg[n_glide], xlo, xhi)
    var(U[n_glide], [-amax], [amax])
    wv = ca.vertcat(*w)

    opts = {"print_time": False, "record_time": True, "ipopt.sb": "yes", "ipopt.print_level": 0,
            "ipopt.max_iter": 3000, "ipopt.tol": 1e-8}
    opts.update(ipopt_options or {})
    nlp = Nlp()
    t_ns = time.perf_counter()
    nlp.solver = ca.nlpsol("edl", "ipopt", {"x": wv, "f": J, "g": ca.vertcat(*g)}, opts)
    nlp.nlpsol_setup_s = time.perf_counter() - t_ns
    nlp.case, nlp.n_glide, nlp.n_para, nlp.n_pow = case, n_glide, npar, npow
    nlp.subs, nlp.sub_of, nlp.width = subs, sub_of, width
    nlp.rate_rows, nlp.rate_max_deg_s = np.array(rate_rows, int), rate_max_deg_s
    nlp.lbx, nlp.ubx = np.array(lbx, float), np.array(ubx, float)
    nlp.lbg, nlp.ubg = np.array(lbg, float), np.array(ubg, float)
    nlp.w = wv
    nlp.syms = dict(P=P, Xp=Xp, Xpm=Xpm, Xg=Xg, Xgm=Xgm, U=U, Xw=Xw, Xwm=Xwm, Uw=Uw, Mend=Mend)
    nlp.xp = ca.horzcat(*(Xp + [Xg[0]])) * ca.repmat(scale, 1, npar + 1) if coupled else ca.DM.zeros(4, 0)
    outs = [mass, penalty, smooth, ca.vertcat(*q_glide), ca.vertcat(*q_para) if q_para else ca.DM.zeros(0),
            ca.vertcat(*mach_para) if mach_para else ca.DM.zeros(0)]
    nlp.report = ca.Function("report", [wv], outs)
    if powered:
        xw_all = ca.horzcat(*[x * scale5 for x in Xw], ca.vertcat(Xp[0], Mend) * scale5)
        smooth_phi = sum(rate_weight * (Uw[k + 1][1] - Uw[k][1]) ** 2 / (P[k][2] * POW_T_SCALE / npow)
                         for k in range(npow))
        nlp.report_powered = ca.Function(
            "report_powered", [wv],
            [xw_all, ca.horzcat(*Uw), ca.vertcat(*q_pow), smooth_phi,
             veh0["m_engines"], veh0["m_tanks"], veh0["m_touchdown"], veh0["m_descent"], veh0["m_o"], veh0["m_a"],
             Mend * M_SCALE - Xw[0][4] * M_SCALE - design(P[0])[3]])
    nlp.n_var, nlp.n_con = wv.shape[0], len(lbg)
    nlp.build_s = time.perf_counter() - t0
    return nlp


# --------------------------------------------------------------------------
# The start: the case's own design guess, simulated parachute phase, straight-line glide
# --------------------------------------------------------------------------
def rk4_backward(F, x0, s_len, h):
    """RK4 of dx/ds = F(x)[0] from x0 over s in [0, s_len]; samples and F(x)[1] at each."""
    n = max(1, int(math.ceil(s_len / h)))
    h = s_len / n
    x = np.array(x0, float)
    xs_out, aux_out = [x.copy()], [np.array(F(x)[1]).ravel()]
    for _ in range(n):
        k1 = np.array(F(x)[0]).ravel()
        k2 = np.array(F(x + h / 2 * k1)[0]).ravel()
        k3 = np.array(F(x + h / 2 * k2)[0]).ravel()
        k4 = np.array(F(x + h * k3)[0]).ravel()
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        xs_out.append(x.copy())
        aux_out.append(np.array(F(x)[1]).ravel())
    return np.linspace(0.0, s_len, n + 1), np.array(xs_out).T, np.array(aux_out).T


def simulate_parachute(case: Case, delta, d0, s1, h=0.025, x0=None, tmax=None, prop=None):
    """RK4 of the parachute phase backward from landing (or from x0, the ignition state) for s1
    seconds (numpy via CasADi); the powered problem's parachute mass from tmax and prop."""
    xs = ca.SX.sym("x", 4)
    veh = vehicle(case, delta, d0, tmax, prop) if case.powered else vehicle(case, delta, d0)
    fp, _, mach = parachute_rates(case, xs, veh)
    if case.powered:  # one CasADi call per simulation (the powered start simulates up to ~80 times)
        sim, ts = rk4_map(-fp, xs, ca.SX.sym("p", 0), s1, h)
        xsim = np.array(sim(x0, ca.DM.zeros(0)))
        mach = np.array(ca.Function("m", [xs], [mach]).map(xsim.shape[1])(xsim)).ravel()
        return ts, xsim, mach
    F = ca.Function("f", [xs], [-fp, mach])
    ts, xsim, mach = rk4_backward(F, case.landing if x0 is None else x0, s1, h)
    return ts, xsim, mach.ravel()


def powered_start(case: Case, h=0.025, throttle: float = START_THROTTLE) -> dict:
    """The powered problem's start: from touchdown, backward for s2 = -t_s2 with throttle 0.6 and
    the thrust opposite the air-relative velocity (phi = gamma + pi), T_max the case's guess, the
    touchdown mass m_l + m_e + m_t. The burn rate is u T_max / (Isp g_E), so the burned mass is
    0.6 T_max s2 / (Isp g_E) whatever the trajectory: it is the propellant guess when the case has
    none (then the start meets the propellant match)."""
    delta, d0 = math.radians(case.delta_guess_deg), case.d0_guess_m
    s2, tmax = -case.ts2_guess_s, case.tmax_guess_n
    if s2 < MIN_PHASE_S or -case.ts1_guess_s < s2 + MIN_PHASE_S:
        raise SystemExit("design guess: need t_s1 < t_s2 < 0 (s2 >= 1 s, s1 - s2 >= 1 s)")
    burned = throttle * tmax * s2 / (case.isp_s * G_EARTH)
    prop = burned if case.prop_guess_kg is None else float(case.prop_guess_kg)
    veh = vehicle(case, delta, d0, tmax, prop)
    m_td = float(veh["m_touchdown"])
    x5 = ca.SX.sym("x", 5)
    vxl = x5[2] - wind_speed(case, x5[1])
    phi = ca.atan2(x5[3], vxl) + math.pi
    fw, q = powered_rates(case, x5, throttle, phi, tmax, veh)
    F = ca.Function("fw", [x5], [-fw, ca.vertcat(phi, q)])
    ts, xsim, aux = rk4_backward(F, np.append(case.landing, m_td), s2, h)
    return {"s2": s2, "tmax": tmax, "prop": prop, "throttle": throttle, "burned": float(xsim[4, -1] - xsim[4, 0]),
            "ts": ts, "x": xsim, "phi": aux[0], "q": aux[1]}


def powered_parachute_start(case: Case, n_slow: int, n_fast: int, throttle: float = START_THROTTLE,
                            deploy_mach: float = START_DEPLOY_MACH):
    """`powered_start` then `parachute_start` from its end state. In a wind this can fail: at
    touchdown in a tail wind the air-relative velocity is nearly horizontal, so is the thrust
    opposite it, nothing holds the lander up and the backward start flies underground (half the
    most-extreme tail wind: y -788 m after 15 s); steering opposite the ground-relative velocity
    instead, the wind's drag drives vx to -95 m/s backward and no D0 keeps the parachute phase's
    Mach number in range. Then the start is built in still air (the same recipe, wind off: the
    glide's straight line is no flight either); the NLP flies the case's wind."""
    pw = powered_start(case, throttle=throttle)
    why = None
    if pw["x"][1].min() < 0.0:
        why = f"flies underground (y {pw['x'][1].min():.0f} m)"
    else:
        try:
            return pw, parachute_start(case, n_slow, n_fast, pw, deploy_mach)
        except SystemExit as e:
            why = str(e)
    if case.wind_factor == 0.0:
        raise SystemExit(f"no powered start: {why}")
    calm = Case(dict(case.raw, wind={"profile": "none"}), case.name)
    pw = powered_start(calm, throttle=throttle)
    pw["start_fallback"] = why
    return pw, parachute_start(calm, n_slow, n_fast, pw, deploy_mach)


def rk4_map(f, x, p, s_len, h):
    """A CasADi Function (x0, p) -> samples (n+1 columns) of RK4 on dx/ds = f(x, p) over
    [0, s_len], n = ceil(s_len / h) steps: one call per simulation."""
    n = max(1, int(math.ceil(s_len / h)))
    h = s_len / n
    F = ca.Function("f", [x, p], [f])
    k1 = F(x, p)
    k2 = F(x + h / 2 * k1, p)
    k3 = F(x + h / 2 * k2, p)
    k4 = F(x + h * k3, p)
    step = ca.Function("step", [x, p], [x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
    run = step.mapaccum("run", n)
    x0, p0 = ca.MX.sym("x0", x.shape[0]), ca.MX.sym("p0", p.shape[0])
    return ca.Function("sim", [x0, p0], [ca.horzcat(x0, run(x0, p0))]), np.linspace(0.0, s_len, n + 1)


def parachute_d0_bisection(case: Case, delta, s_len, kw, mach_target=START_DEPLOY_MACH, h=0.025):
    """The powered start's D0 when the shrink loop fails. Backward from a near-terminal ignition
    state the parachute phase is unstable: above the terminal speed it speeds up exponentially
    (Mach > 2.6 for a large D0), below it slows through zero (Mach < 0.1 for a small D0). Bisect
    log D0 in [0.1, 100] m for a deployment Mach number mach_target at s1: the forward reading is a
    deployment at that Mach number, a quick deceleration and a long near-terminal descent."""
    xs, d0s = ca.SX.sym("x", 4), ca.SX.sym("d0")
    veh = vehicle(case, delta, d0s, kw["tmax"], kw["prop"])
    fp, _, mach = parachute_rates(case, xs, veh)
    sim, _ = rk4_map(-fp, xs, d0s, s_len, h)
    machf = ca.Function("mach", [xs], [mach]).map(sim.size_out(0)[1])
    lo, hi = math.log(0.1), math.log(100.0)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        with np.errstate(all="ignore"):
            xsim = np.array(sim(kw["x0"], math.exp(mid)))
            m = np.array(machf(xsim)).ravel()
        fast = not np.isfinite(m).all() or m.max() > 10.0 or (m.min() > MACH_MIN and m[-1] > mach_target)
        if fast:
            hi = mid  # too much drag backward: a smaller canopy
        else:
            lo = mid
        if hi - lo < 1e-10:
            break
    return math.exp(0.5 * (lo + hi))


def parachute_start(case: Case, n_slow: int, n_fast: int, pw: dict | None = None,
                    deploy_mach: float = START_DEPLOY_MACH):
    """The coupled start's parachute phase: the case's design guess (D0 shrunk by 0.8 until the
    Mach number stays in the fit's range, as src/optimizer/driver.rs fit_parachute_to_model),
    simulated backward from landing (powered problem: from the end state of `powered_start`,
    for s1 - s2) for -t_s1; the sub-phases it crosses, with their durations.
    Returns (d0, s1, ts, xsim, subphases [(branch, intervals)], durations); ts from 0 at the
    phase's landing end."""
    delta, d0, s1 = math.radians(case.delta_guess_deg), case.d0_guess_m, -case.ts1_guess_s
    kw = {} if pw is None else {"x0": pw["x"][:4, -1], "tmax": pw["tmax"], "prop": pw["prop"]}
    s_len = s1 - (pw["s2"] if pw else 0.0)
    ok = lambda xsim, mach: mach.max() <= MACH_MAX and mach.min() > MACH_MIN and np.isfinite(xsim).all()
    for _ in range(20):
        with np.errstate(all="ignore"):
            ts, xsim, mach = simulate_parachute(case, delta, d0, s_len, **kw)
        if ok(xsim, mach):
            break
        d0 *= 0.8
    if pw is not None and not ok(xsim, mach):
        d0 = parachute_d0_bisection(case, delta, s_len, kw, deploy_mach)
        pw["deploy_mach"] = deploy_mach
        ts, xsim, mach = simulate_parachute(case, delta, d0, s_len, **kw)
        if not ok(xsim, mach):
            v = float(np.hypot(kw["x0"][2] - float(wind_speed(case, kw["x0"][1])), kw["x0"][3]))
            raise SystemExit(
                f"no parachute start found: for no D0 in 0.1-100 m does the backward parachute phase "
                f"({s_len:g} s from the powered start's end, air speed {v:.1f} m/s at {kw['x0'][1]:.0f} m) keep "
                f"its Mach number in 0.1-2.6 and reach Mach {deploy_mach:g}: change the design guess "
                f"(t_s1, t_s2, T_max) or --start-throttle / --start-deploy-mach")
    # The branch at each sample; sub-phases = the runs of one branch (Mach assumed monotone).
    br = np.searchsorted(MACH_JOINS, mach, side="left")  # 0 if M <= 0.80563, 1 if <= 1.01123, else 2
    bounds, b_seq = [0.0], [int(br[0])]
    for i in range(1, len(br)):
        if br[i] != b_seq[-1]:
            if br[i] < b_seq[-1]:
                raise SystemExit("the start's parachute Mach number is not monotone: not modelled")
            # the crossing time, by linear interpolation of M
            for b in range(b_seq[-1], int(br[i])):
                mj = MACH_JOINS[b]
                t = ts[i - 1] + (mj - mach[i - 1]) / (mach[i] - mach[i - 1]) * (ts[i] - ts[i - 1])
                bounds.append(t)
                b_seq.append(b + 1)
    bounds.append(s_len)
    durations = list(np.diff(bounds))
    subs = [(b, n_slow if b == b_seq[0] else n_fast) for b in b_seq]
    return d0, s1, ts, xsim, subs, durations


def initial_point(nlp: Nlp, alpha_deg: float, glide_time_s: float, pstart=None, pw=None) -> tuple[np.ndarray, str]:
    """The start. Design = the case's guess (delta_c, D0, t_s1). Coupled: the parachute phase
    simulated with that design (`parachute_start`); glide: every state on a straight line from
    the switch (or landing) state to the entry state over glide_time_s, constant alpha.
    Powered: the powered phase simulated first (`powered_start`, T_max and P the guesses), the
    parachute phase from its end state."""
    case = nlp.case
    sy = nlp.syms
    delta = math.radians(case.delta_guess_deg)
    d0 = case.d0_guess_m
    vals = {}
    alpha = max(-case.alpha_max_rad, min(case.alpha_max_rad, math.radians(alpha_deg)))
    desc = []
    npw = nlp.n_pow
    extra = [pw["tmax"] / TMAX_SCALE, pw["prop"] / PROP_SCALE] if case.powered else []
    if case.powered:
        d0 = pstart[0]
        tn = pw["s2"] * np.linspace(0.0, 1.0, npw + 1)
        tm = 0.5 * (tn[:-1] + tn[1:])
        sc5 = np.append(X_SCALE, M_SCALE)[:, None]
        atw = lambda t: np.array([np.interp(t, pw["ts"], row) for row in pw["x"]]) / sc5
        xn, xm = atw(tn), atw(tm)
        phin = np.interp(tn, pw["ts"], pw["phi"])
        for k in range(npw):
            vals[id(sy["P"][k])] = [delta, d0 / 10.0, pw["s2"] / POW_T_SCALE, 0.0] + extra
            vals[id(sy["Xw"][k])] = xn[:, k]
            vals[id(sy["Xwm"][k])] = xm[:, k]
        for k in range(npw + 1):
            vals[id(sy["Uw"][k])] = [pw["throttle"], phin[k]]
        vals[id(sy["Mend"])] = [xn[4, npw]]
        if "start_fallback" in pw:
            desc.append(f"STILL-AIR START (in the case's wind the start {pw['start_fallback']}); the powered "
                        "and parachute phases below are simulated with the wind off")
        desc.append(f"powered phase simulated (RK4 0.025 s) from touchdown, throttle {pw['throttle']:g}, thrust "
                    f"opposite the air-relative velocity, T_max {pw['tmax']:g} N, t_s2 {-pw['s2']:g} s, "
                    f"propellant {pw['prop']:.3f} kg (burned {pw['burned']:.3f} kg)")
    if case.coupled:
        d0, s1, ts, xsim, subs, durations = pstart
        tn = parachute_nodes_s(nlp, durations)
        tm = 0.5 * (tn[:-1] + tn[1:])
        at = lambda t: np.array([np.interp(t, ts, row) for row in xsim]) / X_SCALE[:, None]
        xn, xm = at(tn), at(tm)
        for k in range(nlp.n_para):
            vals[id(sy["P"][npw + k])] = [delta, d0 / 10.0, durations[nlp.sub_of[k]] / PARA_T_SCALE, 0.0] + extra
            vals[id(sy["Xp"][k])] = xn[:, k]
            vals[id(sy["Xpm"][k])] = xm[:, k]
        x_start = xsim[:, -1]
        how = (" (D0 bisected for deployment Mach %g: the guess' shrink loop failed)" % pw["deploy_mach"]
               if case.powered and pw.get("deploy_mach") is not None else "")
        desc.append(f"parachute phase simulated (RK4 0.025 s) with delta_c {case.delta_guess_deg:g} deg, "
                    f"D0 {d0:g} m{how}, t_s1 {-s1:g} s (drag-fit branches {[b for b, _ in subs]}, "
                    f"durations {[round(float(d), 2) for d in durations]} s)")
    else:
        x_start = case.landing
    ng = nlp.n_glide
    tau = np.linspace(0.0, 1.0, ng + 1)
    taum = 0.5 * (tau[:-1] + tau[1:])
    line = lambda t: (x_start[:, None] + (case.entry - x_start)[:, None] * t[None, :]) / X_SCALE[:, None]
    xn, xm = line(tau), line(taum)
    for k in range(ng):
        vals[id(sy["P"][npw + nlp.n_para + k])] = [delta, d0 / 10.0, glide_time_s / T_SCALE, 0.0] + extra
        vals[id(sy["Xgm"][k])] = xm[:, k]
    for k in range(ng + 1):
        vals[id(sy["Xg"][k])] = xn[:, k]
        vals[id(sy["U"][k])] = [alpha]
    desc.append(f"glide: straight line to the entry state over {glide_time_s:g} s, alpha {math.degrees(alpha):g} deg, "
                f"delta_c {case.delta_guess_deg:g} deg")
    return assemble(nlp, vals), "; ".join(desc)


def assemble(nlp: Nlp, vals: dict) -> np.ndarray:
    """The start vector in the order of nlp.w from {id(symbol): values}, clipped to the bounds."""
    sy, npw, ng = nlp.syms, nlp.n_pow, nlp.n_glide
    x0 = []
    order = []
    for k in range(npw):
        order += [sy["P"][k], sy["Xw"][k], sy["Uw"][k], sy["Xwm"][k]]
    if npw:
        order += [sy["Mend"], sy["Uw"][npw]]
    for k in range(nlp.n_para):
        order += [sy["P"][npw + k], sy["Xp"][k], sy["Xpm"][k]]
    for k in range(ng):
        order += [sy["P"][npw + nlp.n_para + k], sy["Xg"][k], sy["U"][k], sy["Xgm"][k]]
    order += [sy["Xg"][ng], sy["U"][ng]]
    for v in order:
        x0 += list(np.ravel(vals[id(v)]))
    x0 = np.array(x0, float)
    assert x0.size == nlp.n_var
    return np.clip(x0, nlp.lbx, nlp.ubx)


def warm_point(nlp: Nlp, res: dict) -> tuple[np.ndarray, str]:
    """Powered problem: the start from a previous result JSON of the same case (`--warm`), e.g. to
    refine the mesh inside one basin: the design, durations and the node histories of all three
    phases interpolated (linearly in s) onto this NLP's nodes and midpoints. The parachute
    sub-phases must be the same branches (the result's `parachute_subphases`)."""
    case, sy, npw, ng = nlp.case, nlp.syms, nlp.n_pow, nlp.n_glide
    if [b for b, _ in res["parachute_subphases"]] != [b for b, _ in nlp.subs]:
        raise SystemExit("--warm: the result's parachute sub-phases are other drag-fit branches")
    delta, d0 = math.radians(res["delta_deg"]), res["D0_m"]
    extra = [res["max_thrust_n"] / TMAX_SCALE, res["propellant_mass_kg"] / PROP_SCALE]
    s2, durs = -res["ignition_time_s"], res["parachute_durations_s"]
    s1 = -res["switch_time_s"]
    tg = res["glide_time_s"]
    vals = {}

    def interp(s_new, s_old, rows):
        return np.array([np.interp(s_new, s_old, r) for r in np.atleast_2d(rows)])

    # powered: nodes at s = -t (increasing from touchdown)
    so = -np.array(res["powered_t_s"])
    xo = np.vstack([np.array(res["powered_x"]), np.array(res["powered_mass_kg"])[None, :]])
    uo = np.vstack([res["powered_throttle"], np.radians(res["powered_thrust_direction_deg"])])
    sc5 = np.append(X_SCALE, M_SCALE)[:, None]
    tn = s2 * np.linspace(0.0, 1.0, npw + 1)
    tm = 0.5 * (tn[:-1] + tn[1:])
    xn, xm, un = interp(tn, so, xo) / sc5, interp(tm, so, xo) / sc5, interp(tn, so, uo)
    for k in range(npw):
        vals[id(sy["P"][k])] = [delta, d0 / 10.0, s2 / POW_T_SCALE, 0.0] + extra
        vals[id(sy["Xw"][k])] = xn[:, k]
        vals[id(sy["Xwm"][k])] = xm[:, k]
    for k in range(npw + 1):
        vals[id(sy["Uw"][k])] = un[:, k]
    vals[id(sy["Mend"])] = [xn[4, npw]]
    # parachute: the result's nodes (s from ignition), this NLP's sub-phase meshes
    so, xo = np.array(res["parachute_s"]), np.array(res["parachute_x"])
    tn = s2 + parachute_nodes_s(nlp, durs)
    tm = 0.5 * (tn[:-1] + tn[1:])
    xn, xm = interp(tn, so, xo) / X_SCALE[:, None], interp(tm, so, xo) / X_SCALE[:, None]
    for k in range(nlp.n_para):
        vals[id(sy["P"][npw + k])] = [delta, d0 / 10.0, durs[nlp.sub_of[k]] / PARA_T_SCALE, 0.0] + extra
        vals[id(sy["Xp"][k])] = xn[:, k]
        vals[id(sy["Xpm"][k])] = xm[:, k]
    # glide
    so = -np.array(res["alpha_t_s"])
    xo, ao = np.array(res["glide_x"]), np.radians(res["alpha_deg"])
    tn = s1 + tg * np.linspace(0.0, 1.0, ng + 1)
    tm = 0.5 * (tn[:-1] + tn[1:])
    xn, xm, an = interp(tn, so, xo) / X_SCALE[:, None], interp(tm, so, xo) / X_SCALE[:, None], np.interp(tn, so, ao)
    for k in range(ng):
        vals[id(sy["P"][npw + nlp.n_para + k])] = [delta, d0 / 10.0, tg / T_SCALE, 0.0] + extra
        vals[id(sy["Xgm"][k])] = xm[:, k]
    for k in range(ng + 1):
        vals[id(sy["Xg"][k])] = xn[:, k]
        vals[id(sy["U"][k])] = [an[k]]
    return assemble(nlp, vals), f"warm start from {res.get('case')} (N_powered {res.get('N_powered')}, " \
        f"N_glide {res.get('N_glide')}, N_para {res.get('N_para')}; {res['mass_kg']:.6f} kg)"


# --------------------------------------------------------------------------
# Solve and report
# --------------------------------------------------------------------------
def unpack(nlp: Nlp, w: np.ndarray) -> dict:
    sy = nlp.syms
    f = ca.Function("u", [nlp.w], [ca.horzcat(*sy["P"]),
                                   ca.horzcat(*sy["Xg"]), ca.horzcat(*sy["U"]),
                                   ca.horzcat(*sy["Xp"]) if sy["Xp"] else ca.DM.zeros(4, 0)])
    P, Xg, U, Xp = (np.array(v) for v in f(w))
    p0 = P[:, 0]
    out = {"delta_deg": math.degrees(p0[0]), "D0_m": p0[1] * 10.0 if nlp.case.coupled else None,
           "qbar_pa": p0[3] * 100.0}
    npw = nlp.n_pow
    s2 = P[2, 0] * POW_T_SCALE if npw else 0.0  # ignition (0 without a powered phase)
    durs = [P[2, npw + nlp.sub_of.index(j)] * PARA_T_SCALE for j in range(len(nlp.subs))]
    s1 = s2 + sum(durs)
    out["parachute_durations_s"] = durs
    tg = P[2, npw + nlp.n_para] * T_SCALE
    out.update(ignition_s=s2, switch_s=s1, glide_time_s=tg, flight_time_s=s1 + tg)
    if npw:
        out.update(max_thrust_n=p0[4] * TMAX_SCALE, propellant_mass_kg=p0[5] * PROP_SCALE,
                   s_powered=s2 * np.linspace(0.0, 1.0, npw + 1))
    out["s_glide"] = s1 + tg * np.linspace(0.0, 1.0, nlp.n_glide + 1)
    out["alpha_rad"] = U.ravel()
    out["Xg"] = Xg * X_SCALE[:, None]
    return out


def solve(nlp: Nlp, x0: np.ndarray, release_rate: bool = True) -> dict:
    """One IPOPT solve; with a rate bound that ends active and release_rate, a second solve
    from the first one's answer (x and multipliers) with the bound removed. Times: both."""
    t0 = time.perf_counter()
    r = nlp.solver(x0=x0, lbx=nlp.lbx, ubx=nlp.ubx, lbg=nlp.lbg, ubg=nlp.ubg)
    stages = [dict(nlp.solver.stats(), wall=time.perf_counter() - t0)]
    if release_rate and nlp.rate_rows.size:
        a = unpack(nlp, np.array(r["x"]).ravel())
        rate = np.abs(np.diff(np.degrees(a["alpha_rad"]))).max() / (a["glide_time_s"] / nlp.n_glide)
        if rate > 0.99 * nlp.rate_max_deg_s:
            lbg, ubg = nlp.lbg.copy(), nlp.ubg.copy()
            lbg[nlp.rate_rows], ubg[nlp.rate_rows] = -np.inf, np.inf
            t1 = time.perf_counter()
            r = nlp.solver(x0=r["x"], lam_x0=r["lam_x"], lam_g0=r["lam_g"], lbx=nlp.lbx, ubx=nlp.ubx,
                           lbg=lbg, ubg=ubg)
            stages.append(dict(nlp.solver.stats(), wall=time.perf_counter() - t1))
    solve_s = time.perf_counter() - t0
    st = stages[-1]
    w = np.array(r["x"]).ravel()
    a = unpack(nlp, w)
    mass, pen, smooth, qg, qp, mp = (np.array(v).ravel() for v in nlp.report(w))
    alpha_deg = np.degrees(a["alpha_rad"])
    hg = a["glide_time_s"] / nlp.n_glide
    g = np.array(r["g"]).ravel()
    viol = float(np.max(np.concatenate([nlp.lbg - g, g - nlp.ubg, [0.0]])))
    res = {
        "status": st["return_status"], "success": bool(st["success"]),
        "iterations": sum(int(v["iter_count"]) for v in stages),
        "stages": [{"status": v["return_status"], "iterations": int(v["iter_count"]), "wall_s": v["wall"]}
                   for v in stages],
        "nlpsol_wall_s": solve_s, "ipopt_t_wall_total_s": sum(v.get("t_wall_total", 0.0) for v in stages),
        "mass_kg": float(mass[0]), "penalty_kg": float(pen[0]), "regulariser_kg": float(smooth[0]),
        "objective": float(r["f"]), "max_constraint_violation_scaled": viol,
        "delta_deg": a["delta_deg"], "D0_m": a["D0_m"],
        "switch_time_s": -a["switch_s"] if nlp.case.coupled else None,
        "flight_time_s": a["flight_time_s"], "glide_time_s": a["glide_time_s"],
        "max_q_glide_pa": float(qg.max()), "max_q_parachute_pa": float(qp.max()) if qp.size else None,
        "max_q_pa": float(max(qg.max(), qp.max() if qp.size else 0.0)),
        "mach_parachute_range": [float(mp.min()), float(mp.max())] if mp.size else None,
        "max_abs_alpha_deg": float(np.abs(alpha_deg).max()),
        "max_alpha_rate_deg_s": float(np.abs(np.diff(alpha_deg)).max() / hg),
        "qbar_pa": a["qbar_pa"],
        "alpha_t_s": list(-a["s_glide"]), "alpha_deg": list(alpha_deg),
    }
    if nlp.case.powered:
        xw, uw, qw, *sc = (np.array(v) for v in nlp.report_powered(w))
        smooth_phi, m_e, m_t, m_td, m_p, m_o, m_a, resid = (v.item() for v in sc)
        phi_deg = np.degrees(uw[1])
        hw = a["ignition_s"] / nlp.n_pow
        res.update(
            ignition_time_s=-a["ignition_s"], max_thrust_n=float(a["max_thrust_n"]),
            propellant_mass_kg=float(a["propellant_mass_kg"]),
            masses_kg={"entry": float(mass[0]), "aeroshell": float(m_a), "parachute": float(m_o),
                       "lander": nlp.case.lander_mass_kg, "engines": float(m_e), "tanks": float(m_t),
                       "propellant": float(a["propellant_mass_kg"]), "touchdown": float(m_td),
                       "parachute_phase": float(m_p)},
            propellant_match_residual_kg=float(resid), propellant_burned_kg=float(xw[4, -1] - xw[4, 0]),
            regulariser_phi_kg=float(smooth_phi),
            max_q_powered_pa=float(qw.max()),
            max_thrust_direction_rate_deg_s=float(np.abs(np.diff(phi_deg)).max() / hw),
            powered_t_s=list(-a["s_powered"]), powered_throttle=uw[0].tolist(),
            powered_thrust_direction_deg=phi_deg.tolist(), powered_mass_kg=xw[4].tolist(),
            powered_x=xw[:4].tolist(), powered_duration_s=a["ignition_s"], glide_x=a["Xg"].tolist())
    if nlp.case.coupled:
        res["parachute_s"] = list(a["ignition_s"] + parachute_nodes_s(nlp, a["parachute_durations_s"]))
        res["parachute_subphases"] = nlp.subs
        res["parachute_durations_s"] = a["parachute_durations_s"]
        res["parachute_x"] = np.array(ca.Function("xp", [nlp.w], [nlp.xp])(w)).tolist()
    res["answer_case"] = answer_case(nlp.case, res)
    return res


def answer_case(case: Case, res: dict, step_s: float | None = None) -> dict:
    """A copy of the case with the answer's design and `control.alpha_deg` (glide nodes, t increasing)."""
    raw = json.loads(json.dumps(case.raw))
    raw["name"] = f"{case.name} [IPOPT answer]"
    d = raw.setdefault("design", {})
    d["cone_half_angle_deg"] = res["delta_deg"]
    if case.coupled:
        d["parachute_diameter_m"] = res["D0_m"]
        d["switch_time_s"] = res["switch_time_s"]
    if case.powered:
        d["ignition_time_s"] = res["ignition_time_s"]
        d["max_thrust_n"] = res["max_thrust_n"]
        d["propellant_mass_kg"] = res["propellant_mass_kg"]
    pts = sorted(zip(res["alpha_t_s"], res["alpha_deg"]))
    raw["control"] = {"alpha_deg": [[float(t), float(max(-90.0, min(90.0, a)))] for t, a in pts]}
    if case.powered:  # the powered phase's node schedules, t from t_s2 to 0 (piecewise linear)
        tw = res["powered_t_s"]
        raw["control"]["throttle"] = [[float(t), float(min(1.0, max(0.0, u)))]
                                      for t, u in sorted(zip(tw, res["powered_throttle"]))]
        raw["control"]["thrust_direction_deg"] = [[float(t), float(p)]
                                                  for t, p in sorted(zip(tw, res["powered_thrust_direction_deg"]))]
    if step_s is not None:
        raw.setdefault("solver", {})["step_s"] = step_s
    return raw


def reflight(binary: str, case: Case, res: dict, steps: list[float]) -> list[dict]:
    """`edlopt simulate` of the answer at each step: the entry miss psi, mass, max Q."""
    out = []
    for h in steps:
        r, err, _ = run_rust(binary, ["simulate", "--format", "json"], answer_case(case, res, h))
        if r is None:
            out.append({"step_s": h, "error": err})
            continue
        v = r["constraint_violation"]
        out.append({"step_s": h, "psi_x_m": v["x_m"], "psi_y_m": v["y_m"], "psi_vx_mps": v["vx_mps"],
                    "mass_kg": r["mass_kg"]["total"], "penalty_kg": r["penalty"], "max_q_pa": r["max_q_pa"],
                    "flight_time_s": r["flight_time_s"]})
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case")
    p.add_argument("--N-glide", type=int, default=150, help="glide intervals")
    p.add_argument("--N-para", type=int, default=30,
                   help="intervals of the parachute sub-phase at landing (drag-fit branch M <= 0.806)")
    p.add_argument("--N-para-fast", type=int, default=8,
                   help="intervals of each further parachute sub-phase (the fit's other branches)")
    p.add_argument("--N-powered", type=int, default=40,
                   help="intervals of the powered phase (problem glide_parachute_powered)")
    p.add_argument("--q-formulation", choices=["constraint", "penalty"], default="constraint")
    p.add_argument("--objective", choices=["mass", "minmaxq"], default="mass",
                   help="minmaxq: minimise the glide's peak Q (the floor of an unreachable bound)")
    p.add_argument("--rate-weight", type=float, default=DEFAULT_RATE_WEIGHT,
                   help="alpha-rate regulariser weight w (kg s/rad^2), w * integral (dalpha/dt)^2 dt")
    p.add_argument("--alpha-rate-max", type=float, default=None,
                   help="bound on |dalpha/dt| (deg/s) for the first solve; 0: none (default 10)")
    p.add_argument("--keep-rate-bound", action="store_true",
                   help="do not re-solve without the rate bound when it ends active")
    p.add_argument("--start-alpha", type=float, default=40.0, help="the start's constant glide alpha (deg)")
    p.add_argument("--start-glide-time", type=float, default=None,
                   help="the start's glide duration (s); default 180 (glide) / 160 (coupled)")
    p.add_argument("--start-throttle", type=float, default=START_THROTTLE,
                   help="powered problem: the start's constant throttle (default 0.6)")
    p.add_argument("--start-deploy-mach", type=float, default=START_DEPLOY_MACH,
                   help="powered problem: the deployment Mach number D0 is bisected for when the guess' D0 "
                        "shrink loop fails (default 1.4: all three drag-fit branches; < 0.806: the low one alone)")
    p.add_argument("--warm", metavar="RESULT.json",
                   help="powered problem: start from this earlier result of the same case (mesh refinement)")
    p.add_argument("--max-cpu", type=float, default=300.0)
    p.add_argument("--print-level", type=int, default=0)
    p.add_argument("--ipopt", nargs="*", default=[], metavar="KEY=VALUE", help="extra IPOPT options")
    p.add_argument("--out", help="write the result JSON here")
    p.add_argument("--check", action="store_true", help="re-fly the answer with `edlopt simulate`")
    p.add_argument("--edlopt", default=os.environ.get("EDLOPT", ""))
    p.add_argument("--check-step", type=float, nargs="*", default=None,
                   help="re-flight steps (s); default the Rust default step and half of it")
    args = p.parse_args(argv)

    case = Case.load(args.case)
    extra = {}
    for kv in args.ipopt:
        k, v = kv.split("=", 1)
        try:
            v = int(v)
        except ValueError:
            try:
                v = float(v)
            except ValueError:
                pass
        extra["ipopt." + k] = v
    # --warm: a start at a solution; a small barrier and bound push keep IPOPT in its basin (measured,
    # README.md: with the defaults the tail-wind answer refined to N_powered 80 fell into another minimum)
    warm_opts = ({"ipopt.mu_init": 1e-6, "ipopt.bound_push": 1e-9, "ipopt.bound_frac": 1e-9}
                 if args.warm else {})
    opts = {"ipopt.print_level": args.print_level, "ipopt.max_cpu_time": args.max_cpu, **warm_opts, **extra}
    if args.alpha_rate_max is None:
        args.alpha_rate_max = DEFAULT_RATE_MAX_DEG_S
    rate_max = args.alpha_rate_max if args.alpha_rate_max > 0 else None
    pw = warm = None
    if args.warm and not case.powered:
        raise SystemExit("--warm is for the problem glide_parachute_powered only")
    if args.warm:
        with open(args.warm) as fh:
            warm = json.load(fh)
        subs = [(b, args.N_para if j == 0 else args.N_para_fast)
                for j, (b, _) in enumerate(warm["parachute_subphases"])]
        pstart = (None, None, None, None, subs, None)
    elif case.powered:
        pw, pstart = powered_parachute_start(case, args.N_para, args.N_para_fast, args.start_throttle,
                                             args.start_deploy_mach)
    else:
        pstart = parachute_start(case, args.N_para, args.N_para_fast) if case.coupled else None
    nlp = build(case, args.N_glide, pstart[4] if pstart else [], args.q_formulation, args.rate_weight,
                rate_max, args.objective, opts, args.N_powered)
    gt = args.start_glide_time or (160.0 if case.coupled else 180.0)
    x0, start = warm_point(nlp, warm) if warm else initial_point(nlp, args.start_alpha, gt, pstart, pw)
    res = solve(nlp, x0, not args.keep_rate_bound)
    if case.powered:
        res["N_powered"] = args.N_powered
    res.update(case=args.case, problem=case.problem, N_glide=args.N_glide, N_para=nlp.n_para,
               q_formulation=args.q_formulation, objective=args.objective, rate_weight=args.rate_weight,
               alpha_rate_max_deg_s=args.alpha_rate_max or None, start=start,
               n_variables=nlp.n_var, n_constraints=nlp.n_con, build_s=nlp.build_s,
               nlpsol_setup_s=nlp.nlpsol_setup_s, casadi=ca.__version__)
    res["process_to_solved_s"] = time.perf_counter() - T_PROCESS0
    if args.check and case.powered:
        print("--check: `edlopt simulate` does not fly glide_parachute_powered yet; no re-flight", file=sys.stderr)
        res["reflight"] = [{"skipped": "edlopt simulate does not support glide_parachute_powered yet"}]
    elif args.check and args.edlopt:
        steps = args.check_step or [DEFAULT_STEP[case.problem], DEFAULT_STEP[case.problem] / 2]
        res["reflight"] = reflight(args.edlopt, case, res, steps)
    summary = {k: res[k] for k in ("status", "iterations", "stages", "mass_kg", "delta_deg", "D0_m", "switch_time_s",
                                   "max_q_glide_pa", "max_q_parachute_pa", "mach_parachute_range",
                                   "max_alpha_rate_deg_s", "max_abs_alpha_deg", "regulariser_kg", "penalty_kg",
                                   "flight_time_s", "build_s", "nlpsol_wall_s", "qbar_pa")}
    if case.powered:
        summary.update({k: res[k] for k in ("ignition_time_s", "max_thrust_n", "propellant_mass_kg", "masses_kg",
                                            "propellant_match_residual_kg", "max_q_powered_pa",
                                            "max_thrust_direction_rate_deg_s", "regulariser_phi_kg")})
    print(json.dumps(summary))
    for c in res.get("reflight", []):
        print(json.dumps(c))
    if args.out:
        with open(args.out, "w") as fh:
            json.dump(res, fh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
