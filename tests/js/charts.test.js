// Unit tests of the figures' axes and data shaping: `node --test tests/js/`.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { ascending, intSplits, logValues, num, phaseOnly, positive, tightRange, toCsv } from '../../src/dashboard/assets/charts.js';

test('a constant series gets a range its ticks tell apart', () => {
  // No wind: 0 all along. The range must not be a nanometre ("0, 0, 0").
  const [lo, hi] = tightRange(null, 0, 0);
  assert.ok(hi - lo >= 1, `${lo}..${hi}`);
  const [a, b] = tightRange(null, 3000, 3000);
  assert.ok(b - a > 1 && a < 3000 && b > 3000, `${a}..${b}`);
  // A moving series hugs its data with 5 % padding.
  assert.deepEqual(tightRange(null, 10, 20), [9.5, 20.5]);
  assert.deepEqual(tightRange(null, null, 3), [0, 1]);
});

test('iteration axes tick on whole iterations', () => {
  assert.deepEqual(intSplits(null, 0, 0, 3, 0.5), [0, 1, 2, 3]);
  assert.deepEqual(intSplits(null, 0, -0.5, 10, 2.5), [0, 3, 6, 9]);
});

test('log axes label the powers of ten only', () => {
  assert.deepEqual(logValues(null, [0.001, 0.002, 0.01, 1, 50, 1e5, -1]), ['1e-3', '', '0.01', '1', '', '1e5', '']);
});

test('read-outs round to their digits', () => {
  assert.equal(num(1234.56789), '1234.57');
  assert.equal(num(0.0001234), '1.234e-4');
  assert.equal(num(null), '–');
  assert.deepEqual(positive([1, 0, -1, null, 2]), [1, null, null, null, 2]);
});

test('a stored trajectory (landing first) is drawn in ascending time', () => {
  const tr = {
    t_s: [0, -1, -2], x_m: [3000, 2000, 1000], y_m: [0, 500, 1000], vx_mps: [3, 4, 0], vy_mps: [4, 0, 0],
    wind_mps: [0, 0, 0], phase: ['powered', 'parachute', 'glide'],
  };
  const a = ascending(tr);
  assert.deepEqual(a.t, [-2, -1, 0]);
  assert.deepEqual(a.xkm, [1, 2, 3]);
  assert.deepEqual(a.speed, [0, 4, 5]);
  assert.deepEqual(a.deploy, { t: -1, x: 2 });
  assert.deepEqual(a.ignite, { t: 0, x: 3 });
  // A column the result lacks comes out as nulls.
  assert.deepEqual(a.heat_rate_w_m2, [null, null, null]);
  assert.deepEqual(phaseOnly(a, 'powered').t, [0]);
});

test('a figure exports its data as CSV', () => {
  const csv = toCsv({ xLabel: 't (s)', series: [{ label: 'Q "Pa"' }], data: [[0, 1], [5, null]] });
  assert.equal(csv, '"t (s)","Q ""Pa"""\n0,5\n1,\n');
});
