#!/usr/bin/env python3
"""Direct-collocation NLP of both edlopt problems, glide and glide + parachute (CasADi + IPOPT).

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

Each phase: Hermite–Simpson (separated), N uniform intervals of its scaled duration,
alpha piecewise linear between glide nodes (the Rust simulator's reading of
`control.alpha_deg`). Design and durations are carried as per-interval copies tied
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


class Case:
    """The case JSON fields (CASES.md) both problems use."""

    def __init__(self, raw: dict, name: str):
        self.raw = raw
        self.name = raw.get("name", name)
        self.problem = raw.get("problem", "glide")
        if self.problem not in ("glide", "glide_parachute"):
            raise SystemExit(f"unknown problem {self.problem!r}")
        self.coupled = self.problem == "glide_parachute"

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


def vehicle(case: Case, delta, d0):
    """Areas and masses (MODEL.md §5; src/model/vehicle.rs). Glide problem: m_v = m_a + payload."""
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
          objective: str = "mass", ipopt_options: dict | None = None) -> Nlp:
    """The NLP. q_form 'constraint' | 'penalty'. objective 'mass' | 'minmaxq' (minimise the
    glide's peak Q, the entry constraints and boxes kept: the floor of an unreachable bound)."""
    t0 = time.perf_counter()
    sym = ca.SX.sym
    coupled = case.coupled
    # The parachute phase as sub-phases, one per branch of the drag fit it crosses, in
    # order from landing: [(branch, intervals), ...]. Each sub-phase uses its branch's
    # polynomial (no if_else: smooth, so Hermite-Simpson keeps its order) and bounds the
    # Mach number to the branch's range; a node shared by two sub-phases is thereby at the
    # join. This assumes the Mach number is monotone in the phase (true when it decelerates).
    subs = para_subphases if coupled else []
    sub_of = [j for j, (_, nj) in enumerate(subs) for _ in range(nj)]
    width = [1.0 / subs[j][1] for j in sub_of]
    npar = len(sub_of)
    scale = ca.DM(X_SCALE)
    minmax = objective == "minmaxq"
    # Per-interval copies: [delta (rad), D0 (m) / 10, duration / scale, qbar / 100 Pa]
    P = [sym(f"P_{k}", 4) for k in range(npar + n_glide)]
    Xp = [sym(f"Xp_{k}", 4) for k in range(npar)]  # parachute nodes 0..Np-1 (0 = landing)
    Xpm = [sym(f"Xpm_{k}", 4) for k in range(npar)]
    Xg = [sym(f"Xg_{k}", 4) for k in range(n_glide + 1)]  # glide nodes; Xg_0 = switch (or landing)
    Xgm = [sym(f"Xgm_{k}", 4) for k in range(n_glide)]
    U = [sym(f"U_{k}") for k in range(n_glide + 1)]

    def design(p):
        return p[0], p[1] * 10.0

    xs, asym, ds, d0s = sym("x", 4), sym("a"), sym("d"), sym("d0")
    veh_s = vehicle(case, ds, d0s)
    fg, qg = glide_rates(case, xs, asym, ds, veh_s)
    Fg = ca.Function("fg", [xs, asym, ds, d0s], [-fg, qg])
    if coupled:
        Fps = []
        for b, _ in subs:
            fp, qp, mp = parachute_rates(case, xs, veh_s, b)
            Fps.append(ca.Function(f"fp{b}", [xs, ds, d0s], [-fp, qp, mp]))

    g, lbg, ubg = [], [], []

    def add(expr, lo, hi):
        g.append(expr)
        n = expr.shape[0] if hasattr(expr, "shape") else 1
        lbg.extend([lo] * n)
        ubg.extend([hi] * n)

    penalty, smooth = 0.0, 0.0
    rate_rows = []
    qmax, qmaxp = case.q_max_pa, case.q_max_parachute_pa
    q_glide, q_para, mach_para = [], [], []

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
    k_all = 0  # index into P
    # ---- parachute phase: s in [0, s1] ----
    for k in range(npar):
        p = P[k_all]
        d, d0 = design(p)
        h = p[2] * PARA_T_SCALE * width[k]
        Fp = Fps[sub_of[k]]
        mlo, mhi = MACH_BRANCH_RANGE[subs[sub_of[k]][0]]
        xa = Xp[k] * scale
        xb = (Xp[k + 1] if k + 1 < npar else Xg[0]) * scale
        xm = Xpm[k] * scale
        fa, qa, ma = Fp(xa, d, d0)
        fb, qb, mb = Fp(xb, d, d0)
        fm, qm, mm = Fp(xm, d, d0)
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
        d, d0 = design(p)
        h = p[2] * T_SCALE / n_glide
        xa, xb, xm = Xg[k] * scale, Xg[k + 1] * scale, Xgm[k] * scale
        um = 0.5 * (U[k] + U[k + 1])
        fa, qa = Fg(xa, U[k], d, d0)
        fb, qb = Fg(xb, U[k + 1], d, d0)
        fm, qm = Fg(xm, um, d, d0)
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

    d_0, d0_0 = design(P[0])
    mass = vehicle(case, d_0, d0_0)["m_entry"]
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
    s1lims = ([0.01 / PARA_T_SCALE], [MAX_DURATION_S / PARA_T_SCALE])  # each sub-phase's duration
    amax = case.alpha_max_rad
    for k in range(npar):
        var(P[k], dlims[0] + d0lims[0] + s1lims[0] + qlims[0], dlims[1] + d0lims[1] + s1lims[1] + qlims[1])
        var(Xp[k], land if k == 0 else xlo, land if k == 0 else xhi)
        var(Xpm[k], xlo, xhi)
    for k in range(n_glide):
        var(P[npar + k], dlims[0] + d0lims[0] + [1.0 / T_SCALE] + qlims[0],
            dlims[1] + d0lims[1] + [MAX_DURATION_S / T_SCALE] + qlims[1])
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
    nlp.case, nlp.n_glide, nlp.n_para = case, n_glide, npar
    nlp.subs, nlp.sub_of, nlp.width = subs, sub_of, width
    nlp.rate_rows, nlp.rate_max_deg_s = np.array(rate_rows, int), rate_max_deg_s
    nlp.lbx, nlp.ubx = np.array(lbx, float), np.array(ubx, float)
    nlp.lbg, nlp.ubg = np.array(lbg, float), np.array(ubg, float)
    nlp.w = wv
    nlp.syms = dict(P=P, Xp=Xp, Xpm=Xpm, Xg=Xg, Xgm=Xgm, U=U)
    nlp.xp = ca.horzcat(*(Xp + [Xg[0]])) * ca.repmat(scale, 1, npar + 1) if coupled else ca.DM.zeros(4, 0)
    outs = [mass, penalty, smooth, ca.vertcat(*q_glide), ca.vertcat(*q_para) if q_para else ca.DM.zeros(0),
            ca.vertcat(*mach_para) if mach_para else ca.DM.zeros(0)]
    nlp.report = ca.Function("report", [wv], outs)
    nlp.n_var, nlp.n_con = wv.shape[0], len(lbg)
    nlp.build_s = time.perf_counter() - t0
    return nlp


# --------------------------------------------------------------------------
# The start: the case's own design guess, simulated parachute phase, straight-line glide
# --------------------------------------------------------------------------
def simulate_parachute(case: Case, delta, d0, s1, h=0.025):
    """RK4 of the parachute phase backward from landing for s1 seconds (numpy via CasADi)."""
    xs = ca.SX.sym("x", 4)
    fp, _, mach = parachute_rates(case, xs, vehicle(case, delta, d0))
    F = ca.Function("f", [xs], [-fp, mach])
    n = max(1, int(math.ceil(s1 / h)))
    h = s1 / n
    x = case.landing.copy()
    xs_out, mach_out = [x.copy()], [float(F(x)[1])]
    for _ in range(n):
        k1 = np.array(F(x)[0]).ravel()
        k2 = np.array(F(x + h / 2 * k1)[0]).ravel()
        k3 = np.array(F(x + h / 2 * k2)[0]).ravel()
        k4 = np.array(F(x + h * k3)[0]).ravel()
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        xs_out.append(x.copy())
        mach_out.append(float(F(x)[1]))
    return np.linspace(0.0, s1, n + 1), np.array(xs_out).T, np.array(mach_out)


def parachute_start(case: Case, n_slow: int, n_fast: int):
    """The coupled start's parachute phase: the case's design guess (D0 shrunk by 0.8 until the
    Mach number stays in the fit's range, as src/optimizer/driver.rs fit_parachute_to_model),
    simulated backward from landing for -t_s1; the sub-phases it crosses, with their durations.
    Returns (d0, s1, ts, xsim, subphases [(branch, intervals)], durations)."""
    delta, d0, s1 = math.radians(case.delta_guess_deg), case.d0_guess_m, -case.ts1_guess_s
    for _ in range(20):
        ts, xsim, mach = simulate_parachute(case, delta, d0, s1)
        if mach.max() <= MACH_MAX and mach.min() > MACH_MIN and np.isfinite(xsim).all():
            break
        d0 *= 0.8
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
    bounds.append(s1)
    durations = list(np.diff(bounds))
    subs = [(b, n_slow if b == b_seq[0] else n_fast) for b in b_seq]
    return d0, s1, ts, xsim, subs, durations


def initial_point(nlp: Nlp, alpha_deg: float, glide_time_s: float, pstart=None) -> tuple[np.ndarray, str]:
    """The start. Design = the case's guess (delta_c, D0, t_s1). Coupled: the parachute phase
    simulated with that design (`parachute_start`); glide: every state on a straight line from
    the switch (or landing) state to the entry state over glide_time_s, constant alpha."""
    case = nlp.case
    sy = nlp.syms
    delta = math.radians(case.delta_guess_deg)
    d0 = case.d0_guess_m
    vals = {}
    alpha = max(-case.alpha_max_rad, min(case.alpha_max_rad, math.radians(alpha_deg)))
    desc = []
    if case.coupled:
        d0, s1, ts, xsim, subs, durations = pstart
        tn = parachute_nodes_s(nlp, durations)
        tm = 0.5 * (tn[:-1] + tn[1:])
        at = lambda t: np.array([np.interp(t, ts, row) for row in xsim]) / X_SCALE[:, None]
        xn, xm = at(tn), at(tm)
        for k in range(nlp.n_para):
            vals[id(sy["P"][k])] = [delta, d0 / 10.0, durations[nlp.sub_of[k]] / PARA_T_SCALE, 0.0]
            vals[id(sy["Xp"][k])] = xn[:, k]
            vals[id(sy["Xpm"][k])] = xm[:, k]
        x_start = xsim[:, -1]
        desc.append(f"parachute phase simulated (RK4 0.025 s) with delta_c {case.delta_guess_deg:g} deg, "
                    f"D0 {d0:g} m, t_s1 {-s1:g} s (drag-fit branches {[b for b, _ in subs]}, "
                    f"durations {[round(float(d), 2) for d in durations]} s)")
    else:
        x_start = case.landing
    ng = nlp.n_glide
    tau = np.linspace(0.0, 1.0, ng + 1)
    taum = 0.5 * (tau[:-1] + tau[1:])
    line = lambda t: (x_start[:, None] + (case.entry - x_start)[:, None] * t[None, :]) / X_SCALE[:, None]
    xn, xm = line(tau), line(taum)
    for k in range(ng):
        vals[id(sy["P"][nlp.n_para + k])] = [delta, d0 / 10.0, glide_time_s / T_SCALE, 0.0]
        vals[id(sy["Xgm"][k])] = xm[:, k]
    for k in range(ng + 1):
        vals[id(sy["Xg"][k])] = xn[:, k]
        vals[id(sy["U"][k])] = [alpha]
    desc.append(f"glide: straight line to the entry state over {glide_time_s:g} s, alpha {math.degrees(alpha):g} deg, "
                f"delta_c {case.delta_guess_deg:g} deg")
    # Assemble in the order of nlp.w
    x0 = []
    order = []
    for k in range(nlp.n_para):
        order += [sy["P"][k], sy["Xp"][k], sy["Xpm"][k]]
    for k in range(ng):
        order += [sy["P"][nlp.n_para + k], sy["Xg"][k], sy["U"][k], sy["Xgm"][k]]
    order += [sy["Xg"][ng], sy["U"][ng]]
    for v in order:
        x0 += list(np.ravel(vals[id(v)]))
    x0 = np.array(x0, float)
    assert x0.size == nlp.n_var
    return np.clip(x0, nlp.lbx, nlp.ubx), "; ".join(desc)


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
    durs = [P[2, nlp.sub_of.index(j)] * PARA_T_SCALE for j in range(len(nlp.subs))]
    s1 = sum(durs)
    out["parachute_durations_s"] = durs
    tg = P[2, nlp.n_para] * T_SCALE
    out.update(switch_s=s1, glide_time_s=tg, flight_time_s=s1 + tg)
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
    if nlp.case.coupled:
        res["parachute_s"] = list(parachute_nodes_s(nlp, a["parachute_durations_s"]))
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
    pts = sorted(zip(res["alpha_t_s"], res["alpha_deg"]))
    raw["control"] = {"alpha_deg": [[float(t), float(max(-90.0, min(90.0, a)))] for t, a in pts]}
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
    opts = {"ipopt.print_level": args.print_level, "ipopt.max_cpu_time": args.max_cpu, **extra}
    if args.alpha_rate_max is None:
        args.alpha_rate_max = DEFAULT_RATE_MAX_DEG_S
    rate_max = args.alpha_rate_max if args.alpha_rate_max > 0 else None
    pstart = parachute_start(case, args.N_para, args.N_para_fast) if case.coupled else None
    nlp = build(case, args.N_glide, pstart[4] if pstart else [], args.q_formulation, args.rate_weight,
                rate_max, args.objective, opts)
    gt = args.start_glide_time or (160.0 if case.coupled else 180.0)
    x0, start = initial_point(nlp, args.start_alpha, gt, pstart)
    res = solve(nlp, x0, not args.keep_rate_bound)
    res.update(case=args.case, problem=case.problem, N_glide=args.N_glide, N_para=nlp.n_para,
               q_formulation=args.q_formulation, objective=args.objective, rate_weight=args.rate_weight,
               alpha_rate_max_deg_s=args.alpha_rate_max or None, start=start,
               n_variables=nlp.n_var, n_constraints=nlp.n_con, build_s=nlp.build_s,
               nlpsol_setup_s=nlp.nlpsol_setup_s, casadi=ca.__version__)
    res["process_to_solved_s"] = time.perf_counter() - T_PROCESS0
    if args.check and args.edlopt:
        steps = args.check_step or [DEFAULT_STEP[case.problem], DEFAULT_STEP[case.problem] / 2]
        res["reflight"] = reflight(args.edlopt, case, res, steps)
    summary = {k: res[k] for k in ("status", "iterations", "stages", "mass_kg", "delta_deg", "D0_m", "switch_time_s",
                                   "max_q_glide_pa", "max_q_parachute_pa", "mach_parachute_range",
                                   "max_alpha_rate_deg_s", "max_abs_alpha_deg", "regulariser_kg", "penalty_kg",
                                   "flight_time_s", "build_s", "nlpsol_wall_s", "qbar_pa")}
    print(json.dumps(summary))
    for c in res.get("reflight", []):
        print(json.dumps(c))
    if args.out:
        with open(args.out, "w") as fh:
            json.dump(res, fh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
