// Unit tests of the dashboard's pure functions: `node --test tests/js/`.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  comparable, displayName, duration, flatten, fmt, fragmentToken, isInitialGuess, jobLabel, kilo, legendNames,
  localPath, locate, normPath, pathName, plottable, sci, seconds, tidyCase, valueText, windText,
} from '../../src/dashboard/assets/format.js';

test('fmt rounds to its digits, groups thousands, and dashes no value', () => {
  assert.equal(fmt(1234.567, 1), '1,234.6');
  assert.equal(fmt(-0.04, 1), '0.0');
  assert.equal(fmt(2, 0), '2');
  assert.equal(fmt(null), '–');
  assert.equal(fmt(NaN), '–');
  assert.equal(fmt(Infinity), '–');
});

test('sci keeps three digits and switches to exponents outside [0.01, 1e4)', () => {
  assert.equal(sci(0), '0');
  assert.equal(sci(0.5), '0.500');
  assert.equal(sci(12345), '1.23e+4');
  assert.equal(sci(0.000123), '1.23e-4');
  assert.equal(sci(undefined), '–');
});

test('kilo divides by a thousand and keeps null', () => {
  assert.equal(kilo(2500), 2.5);
  assert.equal(kilo(null), null);
});

test('seconds and duration read as the page shows them', () => {
  assert.equal(seconds(12.34), '12.3 s');
  assert.equal(seconds(245), '4 min 05 s');
  assert.equal(seconds(-1), '–');
  assert.equal(duration('2026-01-01T00:00:00Z', '2026-01-01T00:01:01.5Z'), '1 min 01 s');
  assert.equal(duration(null, '2026-01-01T00:00:00Z'), '–');
});

test('a job without a name is labelled by its short id', () => {
  assert.equal(jobLabel({ id: '0123456789abcdef', name: '  ' }), '01234567');
  assert.equal(jobLabel({ id: '0123456789abcdef', name: 'glide' }), 'glide');
});

test('swept values read with the unit their path names', () => {
  assert.equal(valueText('constraints.q_max_pa', 600), '600 Pa');
  assert.equal(valueText('constraints.alpha_max_deg', 45), '45°');
  assert.equal(valueText('wind.scale', 0.5), '0.5');
  assert.equal(valueText('wind.profile', 'most_extreme'), 'most_extreme');
  assert.equal(valueText('constraints.q_max_pa', null), 'none');
  assert.equal(pathName('constraints.q_max_pa'), 'Qmax');
  assert.equal(pathName('solver.max_iterations'), 'max iterations');
});

test('a study point is named by its swept values and its study', () => {
  const study = { name: 'Table 6-3', paths: ['constraints.q_max_pa'], points: [{ index: 0, values: { 'constraints.q_max_pa': 1000 } }, { index: 2, values: { 'constraints.q_max_pa': 600 } }] };
  const job = { id: 'abcdef0123', name: 'Table 6-3 · constraints.q_max_pa=600 (glide_parachute baseline)', study_id: 's1', study_index: 2 };
  assert.equal(displayName(job, study), 'Qmax 600 Pa · Table 6-3');
  // Not a study point, or its study unknown: the job's own label.
  assert.equal(displayName({ id: 'abcdef0123', name: 'x' }, study), 'x');
  assert.equal(displayName(job, null), job.name);
  assert.equal(displayName({ ...job, study_index: 7 }, study), job.name);
});

test('legend names that two jobs share get their short ids', () => {
  const jobs = [{ id: 'aaaaaaaa1' }, { id: 'bbbbbbbb2' }, { id: 'cccccccc3' }];
  assert.deepEqual(legendNames(jobs, ['base', 'base', 'other']), ['base (aaaaaaaa)', 'base (bbbbbbbb)', 'other']);
});

test('sign-in goes back only to a path of this origin', () => {
  const o = 'http://127.0.0.1:8080';
  assert.equal(localPath('/jobs/a?x=1#f', o), '/jobs/a?x=1#f');
  for (const bad of [null, '', '//evil.example', '/\\evil', 'https://evil.example', 'javascript:alert(1)', '/\t/evil', '/a\\b']) {
    assert.equal(localPath(bad, o), '/', String(bad));
  }
});

test('the sign-in link carries its token in the fragment', () => {
  assert.equal(fragmentToken('#token=edl_abc'), 'edl_abc');
  assert.equal(fragmentToken('#token=%20edl_abc%20'), 'edl_abc');
  assert.equal(fragmentToken(''), null);
  assert.equal(fragmentToken('#other=1'), null);
});

test('a 0-iteration result is the initial guess only when nothing moved it', () => {
  assert.equal(isInitialGuess({ iterations: 0, presolve_iterations: 0, status: 'out_of_model' }), true);
  assert.equal(isInitialGuess({ iterations: 0, presolve_iterations: 116, status: 'converged' }), false);
  assert.equal(isInitialGuess({ iterations: 0, presolve_iterations: 0, status: 'converged' }), false);
  assert.equal(isInitialGuess({ iterations: 3, status: 'stalled' }), false);
});

test('any finished job with a trajectory compares, whatever its iteration count', () => {
  const terminal = ['converged', 'stalled', 'out_of_model', 'failed', 'cancelled'];
  const none = ['out_of_model', 'failed'];
  const baseline = { status: 'converged', result_summary: { iterations: 0, presolve_iterations: 116 } };
  assert.equal(comparable(baseline, terminal, none), true);
  assert.equal(comparable({ status: 'running', result_summary: { iterations: 4 } }, terminal, none), false);
  assert.equal(comparable({ status: 'out_of_model', result_summary: { iterations: 0 } }, terminal, none), false);
  assert.equal(comparable({ status: 'cancelled', result_summary: null }, terminal, none), false);
  assert.equal(comparable(null, terminal, none), false);
  assert.equal(plottable({ trajectory: { t_s: [0, -1, -2] } }), true);
  assert.equal(plottable({ trajectory: { t_s: [0] } }), false);
});

test('a case flattens into outline rows and tidies into the documented order', () => {
  assert.deepEqual(flatten({ a: { b: 1, c: [1, 2] }, d: 'x', e: {} }), [['a.b', '1'], ['a.c', '[1,2]'], ['d', '"x"'], ['e', '{}']]);
  assert.deepEqual(Object.keys(tidyCase({ solver: { step_s: 0.1 }, name: 'n', wind: null, problem: 'glide', design: {} })), ['name', 'problem', 'solver']);
  assert.equal(normPath('a[0].b'), 'a.0.b');
  const text = '{\n  "constraints": {\n    "q_max_pa": 5\n  }\n}';
  const [from, to] = locate(text, 'constraints.q_max_pa');
  assert.equal(text.slice(from, to), '"q_max_pa"');
  assert.equal(locate(text, 'nowhere'), null);
});

test('a wind reads as one line', () => {
  assert.equal(windText({ profile: 'none' }), 'none');
  assert.equal(windText(undefined), 'none');
  assert.equal(windText({ profile: 'least_extreme', scale: 1, direction: 'head' }), 'least extreme × 1 head');
});

test('a new study sweeps the case numeric fields, its unset bounds too', async () => {
  const { gridCount, parseValues, sweepPaths, thresholdAttempts } = await import('../../src/dashboard/assets/studyspec.js');
  const glide = { problem: 'glide', constraints: { q_max_pa: null, alpha_max_deg: 90 }, wind: { profile: 'none', scale: 1 }, control: { alpha_deg: [[0, 1]] }, solver: { step_s: 0.05 } };
  const paths = sweepPaths(glide);
  for (const p of ['constraints.q_max_pa', 'constraints.alpha_max_deg', 'wind.scale', 'solver.step_s']) assert.ok(paths.includes(p), p);
  assert.ok(!paths.some((p) => p.startsWith('control') || p.includes('parachute')), paths.join(','));
  assert.ok(sweepPaths({ ...glide, problem: 'glide_parachute' }).includes('constraints.q_max_parachute_pa'));
  assert.deepEqual(parseValues('1000, 800 600;400'), { values: [1000, 800, 600, 400] });
  assert.deepEqual(parseValues('1, x'), { error: '"x" is not a number', index: 1 });
  assert.equal(parseValues(' ').error, 'give at least one value');
  assert.equal(gridCount([{ values: [1, 2, 3] }, { values: [4, 5] }]), 6);
  assert.deepEqual(thresholdAttempts({ start: 0, step: 0.05, min_step: 0.01, max: 1 }), { attempts: 21 });
  assert.equal(thresholdAttempts({ start: 0, step: 0, min_step: 0.01, max: 1 }).error.field, 'sweep.step');
  assert.equal(thresholdAttempts({ start: 0, step: 0.05, min_step: 0.1, max: 1 }).error.field, 'sweep.min_step');
  assert.equal(thresholdAttempts({ start: 1, step: 0.05, min_step: 0.01, max: 1 }).error.field, 'sweep.max');
});
