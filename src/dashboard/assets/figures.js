// edlopt dashboard: which figures a job (or a comparison) shows, built on
// charts.js. A "run" is {label, color, colors?, result?, iterations?, case}:
// one for a job page, several overlaid for compare. Pure but for what
// charts.js draws: the specs these functions return are tested in tests/js.
import * as C from './charts.js';
import { DEFAULT_PALETTE, isNum } from './format.js';

const BOUND = '#c5221f';
/** The colours of one run's several series: its own list, else the palette from its colour on. */
const colorsOf = (r) => (r.colors && r.colors.length ? r.colors : [r.color, ...DEFAULT_PALETTE.filter((c) => c !== r.color)]);

/** Constraint-phase stretches of an iteration history, as background bands. */
export function phaseBands(iters) {
  const bands = [];
  let start = null;
  iters.forEach((e, i) => {
    const c = e.phase === 'constraint';
    if (c && start === null) start = e.iteration;
    const next = iters[i + 1];
    if (start !== null && (!next || next.phase !== 'constraint')) {
      bands.push({ x0: start - 0.5, x1: e.iteration + 0.5, fill: C.SHADE.constraint, label: bands.length ? '' : 'constraint phase' });
      start = null;
    }
  });
  return bands;
}

/** What a stage's band says: its kind and its step. */
export function stageText(stage, stepS) {
  const kind = stage === 'presolve_bounded' ? 'bounded pre-solve' : 'pre-solve';
  return isNum(stepS) ? `${kind} ${stepS} s` : kind;
}

/**
 * The pre-solve stages of an iteration history as bands: one per run of
 * rows with the same stage and step (a restarted stage, its count going
 * back to 0, starts a band of its own). Main iterations get none; rows
 * from before stages were stored read as main.
 */
export function stageBands(iters) {
  const bands = [];
  let open = null;
  iters.forEach((e, i) => {
    const stage = e.stage || 'main';
    if (stage !== 'main' && !open) open = { x0: e.iteration - 0.5, stage, step: e.stage_step_s };
    const next = iters[i + 1];
    const ends = !next || (next.stage || 'main') !== stage || next.stage_step_s !== e.stage_step_s
      || (next.stage_iteration !== undefined && next.stage_iteration < e.stage_iteration);
    if (open && ends) {
      bands.push({ x0: open.x0, x1: e.iteration + 0.5, fill: bands.length % 2 ? C.SHADE.presolveAlt : C.SHADE.presolve,
        label: stageText(open.stage, open.step), labelRow: 1, labelColor: C.LABEL.presolve, stage: open.stage });
      open = null;
    }
  });
  return bands;
}

/** The entry target with its tolerance box (km), and the entry reached. */
export function entryMarks(run, tr, color) {
  const c = run.case || {};
  const e = c.entry || {};
  const s = c.solver || {};
  if (!isNum(e.x_m) || !isNum(e.y_m)) return { boxes: [], points: [] };
  const tx = (isNum(s.tolerance_x_m) ? s.tolerance_x_m : 5) / 1000;
  const ty = (isNum(s.tolerance_y_m) ? s.tolerance_y_m : 5) / 1000;
  const cv = (run.result && run.result.constraint_violation) || {};
  const miss = isNum(cv.x_m) && isNum(cv.y_m) ? ` (miss ${C.num(Math.hypot(cv.x_m, cv.y_m), 3)} m)` : '';
  const first = tr.t.length ? { x: tr.xkm[0], y: tr.ykm[0], color } : null;
  return {
    boxes: [{ x0: e.x_m / 1000 - tx, x1: e.x_m / 1000 + tx, y0: e.y_m / 1000 - ty, y1: e.y_m / 1000 + ty, color, label: `entry target ±${C.num(tx * 1000)} m${miss}` }],
    points: first ? [first] : [],
  };
}

/**
 * Trajectory figures of one or more results. `svg(slug)` gives the
 * server-drawn twin's address; `base` names the downloaded files.
 */
export function trajectory(runs, { svg, base }) {
  const single = runs.length === 1;
  const trs = runs.map((r) => C.ascending(r.result.trajectory));
  const tAll = trs.flatMap((t) => t.t.filter(isNum));
  const tMin = tAll.length ? Math.min(...tAll) : 0;
  // One spec per quantity; `pick(tr)` gives its y series, over the
  // trajectories `src` (the whole flights, or one phase of each).
  const timeFig = (id, title, yLabel, picks, extra = {}, src = trs) => {
    let data;
    let series;
    if (single) {
      const tr = src[0];
      data = [tr.t, ...picks.map((p) => p.pick(tr))];
      series = picks.map((p, i) => ({ label: p.label, color: p.color || colorsOf(runs[0])[i], dash: p.dash, scale: p.scale }));
    } else {
      const p = picks[0];
      data = C.joined(src.map((tr) => [tr.t, p.pick(tr)]));
      series = runs.map((r) => ({ label: r.label, color: r.color }));
    }
    return { id, title, xLabel: 'time t (s), landing at 0', yLabel, data, series, svgUrl: svg(extra.slug || id), fileBase: `${base}-${id}`, ...extra };
  };
  // The phases after the glide: shaded for one job (the parachute to the
  // ignition, the powered phase to the landing), marked at their start in
  // each job's colour for several.
  const ignition = (tr) => (tr.ignite ? tr.ignite.t : 0);
  const flightBands = (tr, at, end) => [
    tr.deploy && { x0: at(tr.deploy), x1: tr.ignite ? at(tr.ignite) : end, fill: C.SHADE.parachute, label: 'parachute' },
    tr.ignite && { x0: at(tr.ignite), x1: end, fill: C.SHADE.powered, label: 'powered', labelColor: C.LABEL.powered, labelRow: 1 },
  ].filter(Boolean);
  const deployBand = single ? flightBands(trs[0], (p) => p.t, 0) : [];
  const deployLines = single ? [] : trs.flatMap((tr, i) => [tr.deploy, tr.ignite]
    .filter(Boolean).map((p) => ({ x: p.t, color: runs[i].color, label: '' })));
  const phaseMarks = { bands: deployBand, vlines: deployLines };

  // Path bounds of the case: over the glide (to deployment) and over the
  // parachute phase. `name` and `unit` make the labels ("Q bound 450 Pa").
  const phaseLines = (glideKey, chuteKey, name, unit) => {
    const lines = [];
    runs.forEach((r, i) => {
      const k = (r.case && r.case.constraints) || {};
      const dep = trs[i].deploy ? trs[i].deploy.t : 0;
      const color = single ? BOUND : r.color;
      if (isNum(k[glideKey])) lines.push({ y: k[glideKey], label: `${name} ${k[glideKey]} ${unit}`, color, from: tMin, to: dep });
      if (isNum(k[chuteKey]) && trs[i].deploy) lines.push({ y: k[chuteKey], label: `parachute ${name} ${k[chuteKey]} ${unit}`, color, from: dep, to: ignition(trs[i]) });
    });
    return lines;
  };
  const qLines = phaseLines('q_max_pa', 'q_max_parachute_pa', 'Q bound', 'Pa');
  const heatLines = phaseLines('heat_rate_max_w_m2', 'heat_rate_max_parachute_w_m2', 'heat-rate bound', 'W/m²');
  const loadLines = phaseLines('load_max_g', 'load_max_parachute_g', 'load bound', 'g');
  // A figure some runs cannot draw (`has[i]` false): those runs are marked
  // in the legend with `remark`; a figure none can draw is not shown (an
  // unpowered job has no throttle panel).
  const gapFig = (has, remark, spec) => {
    if (!has.some(Boolean)) return null;
    if (single || has.every(Boolean)) return spec;
    return { ...spec, series: spec.series.map((s, i) => (has[i] ? s : { ...s, label: `${s.label} (${remark})` })) };
  };
  // A quantity results stored before it existed lack (heat rate, load, mass).
  const optionalFig = (key, what, spec) => gapFig(trs.map((tr) => tr[key].some(isNum)), `no ${what} stored`, spec);
  // A quantity of the powered phase, drawn over it (glide_parachute_powered only).
  const powered = trs.map((tr) => C.phaseOnly(tr, 'powered'));
  const poweredFig = (id, title, yLabel, label, key, extra = {}) => gapFig(powered.map((p) => p[key].some(isNum)), 'no powered phase',
    timeFig(id, title, yLabel, [{ label, pick: (t) => t[key] }], extra, powered));
  const aLines = [];
  runs.forEach((r, i) => {
    const a = r.case && r.case.constraints && r.case.constraints.alpha_max_deg;
    if (isNum(a) && (single || !aLines.some((l) => l.y === a))) {
      const color = single ? BOUND : runs[i].color;
      aLines.push({ y: a, label: `|α| bound ${a}°`, color }, { y: -a, label: '', color });
    }
  });

  // Altitude vs range: x is range (ascending along the flight).
  let alt;
  const marks = runs.map((r, i) => entryMarks(r, trs[i], single ? BOUND : r.color));
  // Overlaid jobs with one target: label it once.
  marks.forEach((m, i) => { if (i > 0 && m.boxes[0] && marks[0].boxes[0] && m.boxes[0].x0 === marks[0].boxes[0].x0 && m.boxes[0].y0 === marks[0].boxes[0].y0) m.boxes[0].label = ''; });
  if (!single && marks[0] && marks[0].boxes[0]) marks[0].boxes[0].label = marks[0].boxes[0].label.replace(/ \(miss.*\)$/, '');
  if (single) {
    const tr = trs[0];
    alt = { data: [tr.xkm, tr.ykm], series: [{ label: 'altitude y (km)', color: runs[0].color }] };
  } else {
    alt = { data: C.joined(trs.map((tr) => [tr.xkm, tr.ykm])), series: runs.map((r) => ({ label: r.label, color: r.color })) };
  }
  const altBands = single ? flightBands(trs[0], (p) => p.x, Math.max(...trs[0].xkm.filter(isNum))) : [];
  const altitude = {
    id: 'altitude', title: 'Altitude vs range', xLabel: 'range x (km)', yLabel: 'altitude y (km)', ...alt,
    boxes: marks.flatMap((m) => m.boxes), points: marks.flatMap((m) => m.points), bands: altBands,
    svgUrl: svg('altitude'), fileBase: `${base}-altitude`,
    note: 'The square marks the entry target and its tolerance box; zoom in (drag) to see the miss.',
  };

  const figs = [
    altitude,
    timeFig('q', 'Dynamic pressure vs time', 'Q (Pa)', [{ label: 'Q (Pa)', pick: (t) => t.q_pa }], { hlines: qLines, ...phaseMarks }),
    optionalFig('heat_rate_w_m2', 'heat rate', timeFig('heat_rate', 'Heat rate vs time', 'stagnation heat rate (W/m²)',
      [{ label: 'heat rate (W/m²)', pick: (t) => t.heat_rate_w_m2 }], { hlines: heatLines, ...phaseMarks })),
    optionalFig('load_g', 'sensed load', timeFig('load', 'Sensed load vs time', 'load (Earth g)',
      [{ label: 'load (g)', pick: (t) => t.load_g }], { hlines: loadLines, ...phaseMarks })),
    optionalFig('mass_kg', 'mass', timeFig('mass', 'Mass vs time', 'mass m (kg)',
      [{ label: 'mass (kg)', pick: (t) => t.mass_kg }], phaseMarks)),
    poweredFig('throttle', 'Throttle vs time (powered phase)', 'throttle u (0 to 1 of full thrust)', 'throttle u', 'throttle',
      { yRange: [-0.05, 1.05] }),
    poweredFig('thrust_direction', 'Thrust direction vs time (powered phase)', 'φ (deg from horizontal, + up)',
      'φ (deg)', 'thrust_direction_deg'),
    timeFig('vx', 'Horizontal velocity vx vs time', 'vx (m/s)', [{ label: 'vx (m/s)', pick: (t) => t.vx_mps }], { slug: 'velocity', ...phaseMarks }),
    timeFig('vy', 'Vertical velocity vy vs time', 'vy (m/s)', [{ label: 'vy (m/s)', pick: (t) => t.vy_mps }], { slug: 'velocity', ...phaseMarks }),
    timeFig('airspeed', single ? 'Airspeed and ground speed vs time' : 'Airspeed vs time', 'speed (m/s)', [
      { label: 'airspeed |v − w| (m/s)', pick: (t) => t.airspeed },
      { label: 'ground speed |v| (m/s)', pick: (t) => t.speed, dash: [5, 4] },
    ], phaseMarks),
    timeFig('wind', single ? 'Wind and altitude vs time' : 'Wind vs time', 'wind w (m/s, + along x)', [
      { label: 'wind w (m/s)', pick: (t) => t.wind_mps },
      { label: 'altitude y (km)', pick: (t) => t.ykm, dash: [5, 4], scale: 'y2' },
    ], { y2Label: single ? 'altitude y (km)' : undefined, ...phaseMarks }),
    timeFig('alpha', 'Angle of attack vs time', 'α (deg)', [{ label: 'α (deg)', pick: (t) => t.alpha_deg }], { hlines: aLines, ...phaseMarks }),
    timeFig('mach', 'Mach number vs time', 'Mach', [{ label: 'Mach', pick: (t) => t.mach }], phaseMarks),
    timeFig('pitch', 'Pitch angle vs time', 'θ (deg)', [{ label: 'θ (deg)', pick: (t) => t.theta_deg }], { slug: 'pitch', ...phaseMarks }),
    timeFig('gamma', 'Flight-path angle vs time', 'γ (deg)', [{ label: 'γ (deg)', pick: (t) => t.gamma_deg }], phaseMarks),
  ];
  return figs.filter(Boolean);
}

/**
 * Convergence figures of one or more iteration histories. `svg(slug)`
 * gives the server-drawn twin's address, or null where there is none.
 */
export function convergence(runs, { svg, base }) {
  const single = runs.length === 1;
  const chute = runs.some((r) => r.iterations.some((e) => e.design && isNum(e.design.parachute_diameter_m)));
  const it = (r) => r.iterations.map((e) => e.iteration);
  const get = (f) => (r) => r.iterations.map((e) => { const v = f(e); return isNum(v) ? v : null; });
  const stages = single ? stageBands(runs[0].iterations) : [];
  const bands = single ? [...stages, ...phaseBands(runs[0].iterations)] : [];
  const stageNote = stages.length ? ` Banded: the pre-solve stages (${[...new Set(stages.map((b) => b.label))].join(', ')}), then the case itself.` : '';
  const fig = (id, title, yLabel, picks, extra = {}) => {
    let data;
    let series;
    if (single) {
      const r = runs[0];
      data = [it(r), ...picks.map((p) => (p.positive ? C.positive(p.pick(r)) : p.pick(r)))];
      series = picks.map((p, i) => ({ label: p.label, color: p.color || colorsOf(r)[i], dash: p.dash, scale: p.scale }));
    } else {
      const p = picks[0];
      data = C.joined(runs.map((r) => [it(r), p.positive ? C.positive(p.pick(r)) : p.pick(r)]));
      series = runs.map((r) => ({ label: r.label, color: r.color }));
    }
    return { id, title, xLabel: 'iteration', yLabel, data, series, intX: true, bands, fileBase: `${base}-${id}`, svgUrl: svg(extra.slug || id), ...extra };
  };
  const figs = [
    fig('cost', 'Cost J per iteration', 'cost J (kg)', [{ label: 'cost J (kg)', pick: get((e) => e.cost) }],
      { slug: 'convergence', note: single ? `Shaded: constraint-only steps; then cost descent along the constraints.${stageNote}` : '' }),
  ];
  if (single) {
    figs.push(fig('psi', '|ψ| and Γ per iteration (log)', '|ψ| (scaled), Γ', [
      { label: '|ψ| (scaled)', pick: get((e) => e.psi_norm), positive: true },
      { label: 'Γ', pick: get((e) => e.gamma), positive: true },
    ], { slug: 'convergence', logY: true }));
  } else {
    figs.push(fig('psi', '|ψ| per iteration (log)', '|ψ| (scaled)', [{ label: '|ψ|', pick: get((e) => e.psi_norm), positive: true }], { slug: 'convergence', logY: true }));
    figs.push(fig('gamma-conv', 'Γ per iteration (log)', 'Γ', [{ label: 'Γ', pick: get((e) => e.gamma), positive: true }], { slug: 'convergence', logY: true }));
  }
  figs.push(fig('cone', 'Cone half-angle δc per iteration', 'δc (deg)', [{ label: 'δc (deg)', pick: get((e) => e.design && e.design.cone_half_angle_deg) }]));
  if (chute && single) {
    figs.push(fig('chute', 'Parachute diameter D0 and deployment time t_s1 per iteration', 'D0 (m)', [
      { label: 'D0 (m)', pick: get((e) => e.design && e.design.parachute_diameter_m) },
      { label: 't_s1 (s)', pick: get((e) => e.design && e.design.switch_time_s), scale: 'y2', dash: [5, 4] },
    ], { y2Label: 't_s1 (s)' }));
  } else if (chute) {
    // D0 and t_s1 share one server figure, side by side (like vx and vy).
    figs.push(fig('d0', 'Parachute diameter D0 per iteration', 'D0 (m)', [{ label: 'D0', pick: get((e) => e.design && e.design.parachute_diameter_m) }], { slug: 'chute' }));
    figs.push(fig('ts', 'Deployment time t_s1 per iteration', 't_s1 (s)', [{ label: 't_s1', pick: get((e) => e.design && e.design.switch_time_s) }], { slug: 'chute' }));
  }
  figs.push(fig('step', 'Step scale per iteration (log)', 'step scale', [{ label: 'step scale', pick: get((e) => e.step_scale), positive: true }], { logY: true }));
  return figs;
}

/** The study figures: what each plots of a point row, and its axis title. */
export const STUDY_FIGURES = [
  { id: 'mass', title: 'Total mass', yLabel: 'total mass (kg)', pick: (p) => p.mass_kg },
  { id: 'cone_half_angle_deg', title: 'Cone half-angle δc', yLabel: 'cone half-angle δc (deg)', pick: (p) => p.design && p.design.cone_half_angle_deg },
  { id: 'parachute_diameter_m', title: 'Parachute diameter D0', yLabel: 'parachute diameter D0 (m)', pick: (p) => p.design && p.design.parachute_diameter_m, parachute: true },
  { id: 'switch_time_s', title: 'Deployment time t_s1', yLabel: 'deployment time t_s1 (s)', pick: (p) => p.design && p.design.switch_time_s, parachute: true },
  { id: 'max_q_pa', title: 'Max dynamic pressure', yLabel: 'max dynamic pressure (Pa)', pick: (p) => p.max_q_pa },
];

/**
 * How a study's swept values lie on the x axis. A value a decade or more
 * above all the others (the "no bound" point of a bound sweep: 100 kPa
 * beside 400–1000 Pa) is drawn apart, as a reference line, so the others
 * spread across the figure; the rest go on a log axis where they still span
 * a decade or more.
 */
export function sweepAxis(values) {
  const xs = [...new Set(values.filter(isNum))].sort((a, b) => a - b);
  const apart = [];
  // Apart only when the others lie within a decade: an evenly logarithmic
  // sweep (1, 10, 100, 1000) goes on a log axis whole.
  const n = xs.length;
  if (n > 2 && xs[0] > 0 && xs[n - 1] >= 10 * xs[n - 2] && xs[n - 2] < 10 * xs[0]) apart.push(xs.pop());
  const log = xs.length > 2 && xs[0] > 0 && xs[xs.length - 1] >= 10 * xs[0];
  return { apart, log };
}

/** A swept value with the unit its path names ("600 Pa"). */
const withUnit = (path, v) => {
  const leaf = String(path || '').split('.').pop();
  if (leaf.endsWith('_pa')) return `${v} Pa`;
  if (leaf.endsWith('_deg')) return `${v}°`;
  return String(v);
};

/**
 * The interactive figures of a study: each quantity against the first
 * swept path, one line per value of the second. `st` is the study's JSON
 * (`GET /v1/studies/{id}`), `colors` the palette, `svg(slug)` the
 * server-drawn twin. Points without a result are left out; a value drawn
 * apart (sweepAxis) is a dashed line labelled with it ("no bound" for a
 * bound of 100 kPa or more).
 */
export function study(st, { colors, svg, base }) {
  const paths = st.paths || [];
  const [xPath, linePath] = paths;
  const chute = !!(st.base_case && st.base_case.problem && st.base_case.problem !== 'glide');
  const points = (st.points || []).filter((p) => p.values && isNum(p.values[xPath]) && isNum(p.mass_kg));
  // No point has finished yet: nothing to draw (and no line to join).
  if (!points.length) return [];
  const axis = sweepAxis(points.map((p) => p.values[xPath]));
  const isApart = (p) => axis.apart.includes(p.values[xPath]);
  const lineValues = linePath ? [...new Set(points.map((p) => p.values[linePath]))].sort((a, b) => a - b) : [null];
  const t = st.threshold;
  const apartLabel = (x) => (/_pa$/.test(xPath) && x >= 1e5 ? `no bound (${withUnit(xPath, x)})` : withUnit(xPath, x));
  return STUDY_FIGURES.filter((f) => !f.parachute || chute).map((f) => {
    const lines = lineValues.map((lv, i) => {
      const mine = points.filter((p) => (lv === null || p.values[linePath] === lv) && isNum(f.pick(p)));
      const main = mine.filter((p) => !isApart(p)).sort((a, b) => a.values[xPath] - b.values[xPath]);
      return {
        label: linePath ? `${linePath} = ${lv}` : f.yLabel,
        color: colors[i % colors.length],
        xs: main.map((p) => p.values[xPath]),
        ys: main.map((p) => f.pick(p)),
        apart: mine.filter(isApart).map((p) => ({ x: p.values[xPath], y: f.pick(p) })),
      };
    });
    const data = lines.length === 1 ? [lines[0].xs, lines[0].ys] : C.joined(lines.map((l) => [l.xs, l.ys]));
    const hlines = lines.flatMap((l) => l.apart.map((a) => ({ y: a.y, color: l.color, label: `${apartLabel(a.x)}: ${C.num(a.y)}` })));
    const vlines = t && isNum(t.largest_succeeded) && !axis.apart.includes(t.largest_succeeded)
      ? [{ x: t.largest_succeeded, color: BOUND, label: `threshold ${withUnit(xPath, t.largest_succeeded)}` }] : [];
    return {
      id: `study-${f.id}`, title: `${f.title} vs ${xPath}`, xLabel: xPath, yLabel: f.yLabel, data,
      series: lines.map((l) => ({ label: l.label, color: l.color, points: true })),
      logX: axis.log, hlines, vlines, svgUrl: svg(f.id), fileBase: `${base}-${f.id}`,
      note: axis.apart.length ? `Dashed, drawn apart: ${axis.apart.map(apartLabel).join(', ')}, a decade above the other values.` : '',
    };
  }).filter((spec) => spec.data[0].length || spec.hlines.length);
}

// ---------- entry_3dof (3-DOF entry over a round, rotating planet) ----------

/** Whether a job (or its case) poses the 3-DOF entry problem. */
export const isEntry3dof = (j) => !!j && (j.problem === 'entry_3dof' || (j.case && j.case.problem === 'entry_3dof'));

/**
 * The heat load (J/m²) from the start at every node: the trapezoid rule
 * over the heat-rate column (the server's figure integrates the same way;
 * the result's `heat_load_j_m2` is the flight's own integral). A node
 * without a value adds nothing.
 */
export function heatLoad(t, q) {
  const out = [];
  let sum = 0;
  const n = Math.min(t.length, q.length);
  for (let k = 0; k < n; k += 1) {
    if (k > 0 && [q[k], q[k - 1], t[k], t[k - 1]].every(isNum)) sum += 0.5 * (q[k] + q[k - 1]) * (t[k] - t[k - 1]);
    out.push(sum);
  }
  return out;
}

/** A 3-DOF trajectory's columns in stored order (t from 0 at the initial state), in the figures' units. */
export function entryColumns(tr) {
  const col = (k) => (tr && Array.isArray(tr[k]) ? tr[k].map((v) => (isNum(v) ? v : null)) : []);
  const t = col('t_s');
  const heat = col('heat_rate_w_m2');
  return {
    t,
    lon: col('longitude_deg'),
    lat: col('latitude_deg'),
    hkm: col('altitude_m').map((v) => (isNum(v) ? v / 1000 : null)),
    vkms: col('speed_mps').map((v) => (isNum(v) ? v / 1000 : null)),
    bank: col('bank_deg'),
    alpha: col('alpha_deg'),
    gamma: col('flight_path_deg'),
    q: col('q_pa'),
    heat,
    heatLoadMJ: heatLoad(t, heat).map((v) => v / 1e6),
    load: col('load_g'),
    mach: col('mach'),
  };
}

/**
 * The lines a 3-DOF figure draws for one case: the control bounds the case
 * sets (not the solver's defaults), the path bounds, the flight-path
 * angle's terminal target. Mirrors `levels` in plots/entry.rs.
 */
export function entryLevels(id, c) {
  const k = (c && c.constraints) || {};
  const ctl = (c && c.controls) || {};
  const control = (name, s) => [
    s && isNum(s.min_deg) && { y: s.min_deg, label: `${name} min ${s.min_deg}°` },
    s && isNum(s.max_deg) && { y: s.max_deg, label: `${name} max ${s.max_deg}°` },
    s && isNum(s.fixed_deg) && { y: s.fixed_deg, label: `${name} fixed ${s.fixed_deg}°` },
  ].filter(Boolean);
  const one = (v, label) => (isNum(v) ? [{ y: v, label: label(v) }] : []);
  const target = (f) => (c && c.terminal && c.terminal[f] && isNum(c.terminal[f].value) ? c.terminal[f].value : null);
  switch (id) {
    case 'bank': return control('bank', ctl.bank);
    case 'alpha': return control('α', ctl.alpha);
    case 'heat_rate': return one(k.heat_rate_max_w_m2, (v) => `heat-rate bound ${Math.round(v)} W/m²`);
    case 'q': return one(k.q_max_pa, (v) => `Q bound ${Math.round(v)} Pa`);
    case 'load': return one(k.load_max_g, (v) => `load bound ${v} g`);
    case 'gamma': return one(target('flight_path_deg'), (v) => `terminal target ${v}°`);
    default: return [];
  }
}

/** An (x, y) curve with x ascending at its ends (uPlot reads the x range off the first and last x). */
export function oriented(xs, ys) {
  const first = xs.find(isNum);
  const last = [...xs].reverse().find(isNum);
  return isNum(first) && isNum(last) && first > last ? [[...xs].reverse(), [...ys].reverse()] : [xs, ys];
}

/** Why a run cannot be drawn on a 3-DOF figure, or null. */
function entryGap(id, r, cols) {
  if (cols.t.filter(isNum).length < 2) return 'no trajectory';
  if ((id === 'heat_rate' || id === 'heat_load') && !isNum(r.result.max_heat_rate_w_m2)) return 'no heat-rate model';
  if (id === 'mach' && !cols.mach.some(isNum)) return 'no Mach';
  return null;
}

/**
 * The figures of one or more 3-DOF results: the ground track, altitude
 * against speed (the terminal target marked), bank and angle of attack
 * with the bounds the case sets, heat rate with its bound and heat load
 * (where the case has a heat-rate model), dynamic pressure, sensed load,
 * Mach (an atmosphere with a temperature) and flight-path angle.
 * `svg(slug)` gives the server-drawn twin's address; `base` names the
 * downloaded files. A figure no run can draw is not shown; one some runs
 * cannot draw names them in its legend.
 */
export function entry3dof(runs, { svg, base }) {
  const single = runs.length === 1;
  const cols = runs.map((r) => entryColumns(r.result.trajectory));
  const boundColor = (i) => (single ? BOUND : runs[i].color);
  const dedup = (lines) => lines.filter((l, i) => lines.findIndex((m) => m.label === l.label) === i);
  const xyFig = (id, title, xLabel, yLabel, pick, extra = {}) => {
    const curves = cols.map((c) => oriented(...pick(c)));
    const data = single ? curves[0] : C.joined(curves);
    const series = single ? [{ label: yLabel, color: runs[0].color }] : runs.map((r) => ({ label: r.label, color: r.color }));
    const starts = cols.map((c, i) => {
      const [xs, ys] = pick(c);
      return isNum(xs[0]) && isNum(ys[0]) ? { x: xs[0], y: ys[0], color: runs[i].color } : null;
    }).filter(Boolean);
    return { id, title, xLabel, yLabel, data, series, points: starts, svgUrl: svg(id), fileBase: `${base}-${id}`, ...extra };
  };
  const timeFig = (id, title, yLabel, pick, extra = {}) => {
    const gaps = runs.map((r, i) => entryGap(id, r, cols[i]));
    if (gaps.every(Boolean)) return null;
    const data = single ? [cols[0].t, pick(cols[0])] : C.joined(cols.map((c, i) => [c.t, gaps[i] ? c.t.map(() => null) : pick(c)]));
    const series = single ? [{ label: yLabel, color: runs[0].color }]
      : runs.map((r, i) => ({ label: gaps[i] ? `${r.label} (${gaps[i]})` : r.label, color: r.color }));
    const hlines = dedup(runs.flatMap((r, i) => (gaps[i] ? [] : entryLevels(id, r.case).map((l) => ({ ...l, color: boundColor(i) })))));
    return { id, title, xLabel: 'time t (s) from the initial state', yLabel, data, series, hlines, svgUrl: svg(id), fileBase: `${base}-${id}`, ...extra };
  };
  // The terminal altitude and speed targets (km, km/s) with their tolerances.
  const targetBoxes = runs.map((r, i) => {
    const t = (r.case && r.case.terminal) || {};
    const v = t.speed_mps;
    const hgt = t.altitude_m;
    if (!(v && isNum(v.value) && hgt && isNum(hgt.value))) return null;
    const tv = isNum(v.tolerance) ? v.tolerance : 0;
    const th = isNum(hgt.tolerance) ? hgt.tolerance : 0;
    return { x0: (v.value - tv) / 1000, x1: (v.value + tv) / 1000, y0: (hgt.value - th) / 1000, y1: (hgt.value + th) / 1000,
      color: boundColor(i), label: i === 0 ? `terminal target ${v.value} m/s, ${hgt.value / 1000} km` : '' };
  }).filter(Boolean);
  const figs = [
    xyFig('ground_track', 'Ground track', 'longitude (deg)', 'latitude (deg)', (c) => [c.lon, c.lat],
      { note: 'Latitude against longitude (equirectangular); the dot is the initial state.', wide: false }),
    xyFig('altitude_speed', 'Altitude vs speed', 'planet-relative speed V (km/s)', 'altitude h (km)', (c) => [c.vkms, c.hkm],
      { boxes: targetBoxes, note: targetBoxes.length ? 'The square marks the terminal altitude and speed; the dot the initial state.' : 'The dot is the initial state.' }),
    timeFig('bank', 'Bank angle vs time', 'bank σ (deg)', (c) => c.bank),
    timeFig('alpha', 'Angle of attack vs time', 'α (deg)', (c) => c.alpha),
    timeFig('heat_rate', 'Heat rate vs time', 'heat rate (W/m²)', (c) => c.heat),
    timeFig('heat_load', 'Heat load vs time', 'heat load (MJ/m²)', (c) => c.heatLoadMJ,
      { note: single && isNum(runs[0].result.heat_load_j_m2) ? `Total ${C.num(runs[0].result.heat_load_j_m2 / 1e6, 3)} MJ/m² (the flight's integral).` : '' }),
    timeFig('q', 'Dynamic pressure vs time', 'Q (Pa)', (c) => c.q),
    timeFig('load', 'Sensed load vs time', 'load (Earth g)', (c) => c.load),
    timeFig('mach', 'Mach number vs time', 'Mach', (c) => c.mach),
    timeFig('gamma', 'Flight-path angle vs time', 'γ (deg)', (c) => c.gamma),
  ];
  return figs.filter(Boolean);
}

/**
 * Convergence figures of 3-DOF jobs. Their iteration rows carry the SQP's
 * objective f as `cost`, the largest terminal miss (in tolerances) as
 * `psi_norm`, the step's norm (rad) as `gamma` and the line search's step
 * as `step_scale`; they have no design parameters.
 */
export function entryConvergence(runs, { svg, base }) {
  const single = runs.length === 1;
  const it = (r) => r.iterations.map((e) => e.iteration);
  const get = (k) => (r) => r.iterations.map((e) => (isNum(e[k]) ? e[k] : null));
  const fig = (id, title, yLabel, picks, extra = {}) => {
    let data;
    let series;
    if (single) {
      const r = runs[0];
      data = [it(r), ...picks.map((p) => (p.positive ? C.positive(p.pick(r)) : p.pick(r)))];
      series = picks.map((p, i) => ({ label: p.label, color: colorsOf(r)[i], dash: p.dash }));
    } else {
      const p = picks[0];
      data = C.joined(runs.map((r) => [it(r), p.positive ? C.positive(p.pick(r)) : p.pick(r)]));
      series = runs.map((r) => ({ label: r.label, color: r.color }));
    }
    return { id, title, xLabel: 'iteration', yLabel, data, series, intX: true, fileBase: `${base}-${id}`, svgUrl: svg(extra.slug || id), ...extra };
  };
  const miss = { label: 'largest terminal miss (tolerances)', pick: get('psi_norm'), positive: true };
  // The 3-DOF fields of an iteration sit under its `entry`.
  const getEntry = (k) => (r) => r.iterations.map((e) => (e.entry && isNum(e.entry[k]) ? e.entry[k] : null));
  const step = { label: 'step norm (rad)', pick: getEntry('step_norm_rad'), positive: true, dash: [5, 4] };
  const figs = [fig('cost', 'SQP objective f per iteration', 'f (scaled objective)', [{ label: 'f', pick: get('cost') }], { slug: 'convergence' })];
  if (single) {
    figs.push(fig('psi', 'Terminal miss and step norm per iteration (log)', 'miss (tolerances), step (rad)', [miss, step], { slug: 'convergence', logY: true }));
  } else {
    figs.push(fig('psi', 'Terminal miss per iteration (log)', 'miss (tolerances)', [miss], { slug: 'convergence', logY: true }));
    figs.push(fig('gamma-conv', 'Step norm per iteration (log)', 'step norm (rad)', [step], { slug: 'convergence', logY: true }));
  }
  figs.push(fig('step', 'Step scale per iteration (log)', 'step scale', [{ label: 'step scale', pick: get('step_scale'), positive: true }], { logY: true }));
  return figs;
}
