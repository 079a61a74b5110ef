// edlopt dashboard: the "New study" form's pure part: which paths of a
// case can be swept, how values parse, how many points a sweep makes. No
// DOM (tests/js).

/** Sections a study may not sweep (docs/studies.md). */
const NOT_SWEPT = ['control', 'warm_start'];
/** Bounds a case may leave unset (null: no bound) and a study may still sweep. */
const OPTIONAL_BOUNDS = ['constraints.q_max_pa', 'constraints.q_max_parachute_pa', 'constraints.heat_rate_max_w_m2',
  'constraints.heat_rate_max_parachute_w_m2', 'constraints.load_max_g', 'constraints.load_max_parachute_g'];

/** The dotted paths of a case's numeric fields, and its unset bounds, sorted. */
export function sweepPaths(c) {
  const out = new Set();
  const walk = (v, prefix) => {
    if (typeof v === 'number' && Number.isFinite(v)) { out.add(prefix); return; }
    if (v && typeof v === 'object' && !Array.isArray(v)) {
      for (const [k, x] of Object.entries(v)) {
        const p = prefix ? `${prefix}.${k}` : k;
        if (!prefix && NOT_SWEPT.includes(k)) continue;
        walk(x, p);
      }
    }
  };
  walk(c, '');
  for (const b of OPTIONAL_BOUNDS) out.add(b);
  if (!(c && c.problem && c.problem !== 'glide')) {
    for (const p of [...out]) if (/parachute/.test(p)) out.delete(p);
  }
  return [...out].sort();
}

/** "1000, 800 600" -> {values: [1000, 800, 600]}; {error, index} for the first that is no number. */
export function parseValues(text) {
  const parts = String(text).split(/[\s,;]+/).filter(Boolean);
  if (!parts.length) return { error: 'give at least one value' };
  const values = [];
  for (const [i, p] of parts.entries()) {
    const v = Number(p);
    if (!Number.isFinite(v)) return { error: `${JSON.stringify(p)} is not a number`, index: i };
    values.push(v);
  }
  return { values };
}

/** Points of a grid: the product of its parameters' value counts. */
export const gridCount = (parameters) => parameters.reduce((n, p) => n * p.values.length, 1);

/**
 * A threshold search's checks, and about how many attempts it makes at
 * most when every step succeeds ((max - start) / step, plus the start).
 */
export function thresholdAttempts({ start, step, min_step: minStep, max }) {
  if (!(step > 0)) return { error: { field: 'sweep.step', rule: 'must be positive' } };
  if (!(minStep > 0) || minStep > step) return { error: { field: 'sweep.min_step', rule: 'must be positive and at most step' } };
  if (!(max > start)) return { error: { field: 'sweep.max', rule: 'must be above start' } };
  return { attempts: Math.ceil((max - start) / step - 1e-9) + 1 };
}
