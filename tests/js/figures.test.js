// Unit tests of which figures a job or comparison shows: `node --test tests/js/`.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { convergence, phaseBands, trajectory } from '../../src/dashboard/assets/figures.js';

/** A short unpowered glide + parachute flight, stored landing first. */
function result(scale = 1) {
  const n = 6;
  const t = Array.from({ length: n }, (_, i) => -i * 10);
  return {
    trajectory: {
      t_s: t, x_m: t.map((v) => -v * 100 * scale), y_m: t.map((v) => -v * 50), vx_mps: t.map(() => 10), vy_mps: t.map(() => -5),
      theta_deg: t.map(() => 1), alpha_deg: t.map(() => 2), gamma_deg: t.map(() => -3), q_pa: t.map((v) => 100 - v), mach: t.map(() => 2),
      wind_mps: t.map(() => 0), heat_rate_w_m2: t.map(() => 5), load_g: t.map(() => 1), mass_kg: t.map(() => 900),
      throttle: [], thrust_direction_deg: [], phase: ['parachute', 'parachute', 'glide', 'glide', 'glide', 'glide'],
    },
    constraint_violation: { x_m: 0.1, y_m: 0.2, vx_mps: 0 },
  };
}
const caseOf = { entry: { x_m: 500, y_m: 250 }, constraints: { q_max_pa: 600, alpha_max_deg: 60 } };
const opts = { svg: (slug) => `/svg/${slug}`, base: 'b' };

test('one run without its own colour list draws every figure (no TypeError)', () => {
  // A comparison whose other job is left out passes one run with `color` only.
  const figs = trajectory([{ label: 'baseline', color: '#1F77B4', result: result(), case: caseOf }], opts);
  const airspeed = figs.find((f) => f.id === 'airspeed');
  assert.equal(airspeed.series.length, 2);
  assert.ok(airspeed.series.every((s) => typeof s.color === 'string' && s.color.startsWith('#')));
});

test('an unpowered job has no throttle or thrust-direction figure', () => {
  const ids = trajectory([{ label: 'a', color: '#1F77B4', result: result(), case: caseOf }], opts).map((f) => f.id);
  assert.ok(!ids.includes('throttle') && !ids.includes('thrust_direction'), ids.join(','));
  for (const id of ['altitude', 'q', 'heat_rate', 'load', 'mass', 'vx', 'vy', 'airspeed', 'wind', 'alpha', 'mach', 'pitch', 'gamma']) {
    assert.ok(ids.includes(id), id);
  }
});

test('a Q bound is drawn over the glide only', () => {
  const q = trajectory([{ label: 'a', color: '#1F77B4', result: result(), case: caseOf }], opts).find((f) => f.id === 'q');
  assert.equal(q.hlines.length, 1);
  assert.equal(q.hlines[0].y, 600);
  assert.equal(q.hlines[0].to, -10); // deployment: the first parachute node in ascending time
  assert.equal(q.bands[0].label, 'parachute');
});

test('constraint-phase iterations are shaded', () => {
  const iters = [0, 1, 2, 3, 4].map((i) => ({ iteration: i, phase: i < 2 ? 'constraint' : 'cost', cost: 10 - i, psi_norm: 1, gamma: 1, step_scale: 1, design: { cone_half_angle_deg: 60 } }));
  const bands = phaseBands(iters);
  assert.equal(bands.length, 1);
  assert.equal(bands[0].x0, -0.5);
  assert.equal(bands[0].x1, 1.5);
  const figs = convergence([{ label: 'a', color: '#1F77B4', iterations: iters }], opts);
  assert.deepEqual(figs.map((f) => f.id), ['cost', 'psi', 'cone', 'step']);
  assert.equal(figs[0].data[0].length, 5);
});

test('a "no bound" point a decade above the others is drawn apart', async () => {
  const { study, sweepAxis } = await import('../../src/dashboard/assets/figures.js');
  assert.deepEqual(sweepAxis([100000, 1000, 800, 600, 400]), { apart: [100000], log: false });
  assert.deepEqual(sweepAxis([1, 10, 100, 1000]), { apart: [], log: true });
  assert.deepEqual(sweepAxis([400, 600]), { apart: [], log: false });
  const path = 'constraints.q_max_pa';
  const pt = (i, q, m) => ({ index: i, values: { [path]: q }, status: 'converged', mass_kg: m, max_q_pa: Math.min(q, 1100), design: { cone_half_angle_deg: 19, parachute_diameter_m: 13, switch_time_s: -30 } });
  const st = {
    paths: [path], base_case: { problem: 'glide_parachute' },
    points: [pt(0, 100000, 3088), pt(1, 1000, 3090), pt(2, 800, 3094), pt(3, 600, 3110), pt(4, 400, 3160), { index: 5, values: { [path]: 300 }, status: 'infeasible', mass_kg: null }],
  };
  const figs = study(st, { colors: ['#1F77B4', '#FF7F0E'], svg: (s) => `/svg/${s}`, base: 'b' });
  assert.deepEqual(figs.map((f) => f.id), ['study-mass', 'study-cone_half_angle_deg', 'study-parachute_diameter_m', 'study-switch_time_s', 'study-max_q_pa']);
  const mass = figs[0];
  // The curve spans 400-1000 Pa: the whole x range of the figure.
  assert.deepEqual(mass.data[0], [400, 600, 800, 1000]);
  assert.deepEqual(mass.data[1], [3160, 3110, 3094, 3090]);
  assert.equal(mass.logX, false);
  assert.equal(mass.hlines.length, 1);
  assert.equal(mass.hlines[0].y, 3088);
  assert.match(mass.hlines[0].label, /^no bound \(100000 Pa\)/);
  assert.equal(mass.series[0].points, true);
  // A glide study has no parachute figures.
  const glide = study({ ...st, base_case: { problem: 'glide' } }, { colors: ['#000'], svg: () => '', base: 'b' });
  assert.equal(glide.length, 3);
});

test('a study without a finished point has no figures yet, whatever its parameters', async () => {
  const { study } = await import('../../src/dashboard/assets/figures.js');
  const q = 'constraints.q_max_pa';
  const w = 'wind.scale';
  const waiting = (i, status) => ({ index: i, values: { [q]: 550, [w]: i * 0.5 }, status, mass_kg: null });
  const opts = { colors: ['#000'], svg: () => '', base: 'b' };
  // Two swept parameters (one line per value of the second): the page's
  // first render of a fresh grid study, which must not throw.
  assert.deepEqual(study({ paths: [q, w], base_case: { problem: 'glide' }, points: [waiting(0, 'running'), waiting(1, 'queued')] }, opts), []);
  assert.deepEqual(study({ paths: [q], base_case: { problem: 'glide' }, points: [waiting(0, 'queued')] }, opts), []);
});

test('pre-solve stages become bands, one per stage and step, labelled; main rows get none', async () => {
  const { convergence, stageBands } = await import('../../src/dashboard/assets/figures.js');
  const row = (i, stage, k, step, phase = 'cost') => ({ iteration: i, stage, stage_iteration: k, stage_step_s: step, phase, cost: 3000 - i, psi_norm: 1, gamma: 1, step_scale: 1, design: { cone_half_angle_deg: 19 } });
  const iters = [row(0, 'presolve', 0, 0.1), row(1, 'presolve', 1, 0.1), row(2, 'presolve', 0, 0.05),
    row(3, 'presolve_bounded', 0, 0.05), row(4, 'presolve_bounded', 1, 0.05), row(5, 'presolve_bounded', 0, 0.05), row(6, 'main', 0, 0.025)];
  const bands = stageBands(iters);
  assert.deepEqual(bands.map((b) => [b.x0, b.x1, b.label]), [
    [-0.5, 1.5, 'pre-solve 0.1 s'], [1.5, 2.5, 'pre-solve 0.05 s'],
    [2.5, 4.5, 'bounded pre-solve 0.05 s'], [4.5, 5.5, 'bounded pre-solve 0.05 s'],
  ]);
  // Rows stored before stages were: main, no band.
  assert.deepEqual(stageBands([{ iteration: 0, phase: 'cost' }, { iteration: 1, phase: 'cost' }]), []);
  const [cost] = convergence([{ label: 'a', color: '#000', colors: ['#000'], iterations: iters }], { svg: () => '', base: 'b' });
  assert.equal(cost.bands.filter((b) => b.stage).length, 4);
  assert.match(cost.note, /pre-solve stages \(pre-solve 0\.1 s, pre-solve 0\.05 s, bounded pre-solve 0\.05 s\)/);
});
