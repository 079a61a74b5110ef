// edlopt dashboard: pure functions (numbers, times, names, case JSON). No
// DOM and no fetch, so `node --test tests/js` runs them as they are.

/** The figures' colours when the server sends none (dashboard::plots::PALETTE). */
export const DEFAULT_PALETTE = ['#1F77B4', '#FF7F0E', '#2CA02C', '#D62728', '#9467BD', '#8C564B', '#E377C2', '#7F7F7F', '#BCBD22', '#17BECF'];

export const isNum = (v) => typeof v === 'number' && Number.isFinite(v);

/** A number with `digits` decimals (en-GB grouping); '–' for no value. */
export function fmt(v, digits = 1) {
  if (!isNum(v)) return '–';
  if (Math.abs(v) < 0.5 * 10 ** -digits) v = 0;
  return v.toLocaleString('en-GB', { minimumFractionDigits: digits, maximumFractionDigits: digits });
}

/** A value in thousands (J/m² to kJ/m², N to kN); null stays null. */
export const kilo = (v) => (isNum(v) ? v / 1000 : null);

/** Three significant digits, exponent notation outside [0.01, 10000). */
export function sci(v) {
  if (!isNum(v)) return '–';
  if (v === 0) return '0';
  const a = Math.abs(v);
  return (a >= 0.01 && a < 10000) ? v.toPrecision(3) : v.toExponential(2);
}

/** A time in the browser's zone, with the zone named (the ISO time is the title). */
export function when(iso, now = new Date()) {
  if (!iso) return '–';
  const d = new Date(iso);
  if (Number.isNaN(d.getTime())) return iso;
  const time = d.toLocaleTimeString('en-GB', { hour12: false, timeZoneName: 'short' });
  if (d.toDateString() === now.toDateString()) return time;
  return `${d.toLocaleDateString('en-GB', { day: '2-digit', month: 'short' })} ${time}`;
}

/** A duration: "12.3 s" under a minute, else "4 min 05 s". */
export function seconds(s) {
  if (!Number.isFinite(s) || s < 0) return '–';
  if (s < 60) return `${s.toFixed(1)} s`;
  return `${Math.floor(s / 60)} min ${String(Math.floor(s % 60)).padStart(2, '0')} s`;
}

/** The time between two ISO instants. */
export function duration(a, b) {
  if (!a || !b) return '–';
  return seconds((new Date(b) - new Date(a)) / 1000);
}

export const shortId = (id) => String(id).slice(0, 8);

/** A job's or study's full label: its name, else its short id. */
export const jobLabel = (j) => ((j.name && j.name.trim()) ? j.name : shortId(j.id));

/**
 * A value as a study point's name writes it: units the field name carries
 * ("q_max_pa" 600 -> "600 Pa"), else the bare value.
 */
const UNIT_OF = [[/_pa$/, 'Pa'], [/_kpa$/, 'kPa'], [/_deg$/, '°'], [/_m$/, 'm'], [/_s$/, 's'], [/_kg$/, 'kg'], [/_g$/, 'g'], [/_w_m2$/, 'W/m²']];
export function valueText(path, v) {
  const leaf = String(path).split('.').pop();
  const unit = (UNIT_OF.find(([re]) => re.test(leaf)) || [])[1];
  const shown = typeof v === 'number' ? String(Number(v.toPrecision(6))) : (v === null ? 'none' : String(v));
  if (!unit || typeof v !== 'number') return shown;
  return unit === '°' ? `${shown}°` : `${shown} ${unit}`;
}

/** "constraints.q_max_pa" -> "Qmax"; other paths: their last word, spaced. */
const PATH_NAMES = {
  q_max_pa: 'Qmax', q_max_parachute_pa: 'Qmax parachute', alpha_max_deg: '|α|max', heat_rate_max_w_m2: 'heat rate max',
  load_max_g: 'load max', scale: 'wind scale', profile: 'wind', direction: 'wind from', step_s: 'step', cone_half_angle_deg: 'δc',
};
export function pathName(path) {
  const leaf = String(path).split('.').pop();
  return PATH_NAMES[leaf] || leaf.replace(/_/g, ' ');
}

/**
 * The short display name of a job: a study point's swept values and its
 * study ("Qmax 600 Pa · Table 6-3"); any other job's label. `study` is the
 * study's JSON ({name, paths, points: [{index, values}]}) when known.
 */
export function displayName(job, study) {
  if (!job.study_id || !study) return jobLabel(job);
  const point = (study.points || []).find((p) => p.index === job.study_index);
  if (!point || !point.values) return jobLabel(job);
  const paths = study.paths || Object.keys(point.values);
  const swept = paths.filter((p) => p in point.values)
    .map((p) => `${pathName(p)} ${valueText(p, point.values[p])}`).join(', ');
  const name = (study.name && study.name.trim()) ? study.name : shortId(job.study_id);
  return swept ? `${swept} · ${name}` : jobLabel(job);
}

/**
 * Legend names of several jobs drawn together: each one's display name; a
 * name two share gets its short id, so the legend tells them apart.
 */
export function legendNames(jobs, names) {
  return jobs.map((j, i) => {
    const n = names[i];
    return names.filter((m) => m === n).length > 1 ? `${n} (${shortId(j.id)})` : n;
  });
}

/** Call fn at most once per `ms`, with a trailing call. */
export function throttle(fn, ms, now = () => Date.now()) {
  let last = 0;
  let timer = null;
  return function throttled() {
    const t = now();
    const wait = last + ms - t;
    if (wait <= 0) {
      last = t;
      fn();
    } else if (!timer) {
      timer = setTimeout(() => { timer = null; last = now(); fn(); }, wait);
    }
  };
}

export function debounce(fn, ms) {
  let t = null;
  return (...args) => { clearTimeout(t); t = setTimeout(() => fn(...args), ms); };
}

/**
 * Where sign-in may send the browser: a path of `origin`, else `/`. The
 * server's rule (dashboard::is_local_path): one `/`, then not `/` or `\`
 * (`/\host` is `//host` to a browser), no backslash or control character;
 * and the resolved URL must still be this origin.
 */
export function localPath(next, origin) {
  if (!next || next[0] !== '/' || next[1] === '/' || next.includes('\\')) return '/';
  if (/[\u0000-\u001f\u007f-\u009f]/.test(next)) return '/';
  const u = new URL(next, origin);
  return u.origin === origin ? u.pathname + u.search + u.hash : '/';
}

/** The token a sign-in link carries in its fragment (`#token=...`), else null. */
export function fragmentToken(hash) {
  const t = new URLSearchParams(String(hash || '').replace(/^#/, '')).get('token');
  return t && t.trim() ? t.trim() : null;
}

/**
 * Whether a result's design is the case's initial guess: no iteration ran
 * (e.g. the first guess left the model) and no pre-solve moved it. A warm
 * start or a pre-solve that already met the tolerances converges with 0
 * iterations: that is an answer.
 */
export function isInitialGuess(rs) {
  return rs.iterations === 0 && !(rs.presolve_iterations > 0) && rs.status !== 'converged';
}

/** Does this result carry a flown trajectory to plot? */
export const plottable = (rs) => !!rs && !!rs.trajectory && !!rs.trajectory.t_s && rs.trajectory.t_s.filter(isNum).length > 1;

/**
 * A job the comparison can draw: finished, with a result, in a status whose
 * result carries a flown trajectory (`noTrajectory`: the statuses that do
 * not). Iteration counts do not matter: a pre-solved or warm-started job
 * converges in 0 main iterations and is an answer.
 */
export function comparable(j, terminal, noTrajectory) {
  return !!j && !!j.result_summary && terminal.includes(j.status) && !noTrajectory.includes(j.status);
}

/** Flatten a JSON value into [path, shown value] rows (the case outline). */
export function flatten(v, prefix = '', out = []) {
  if (v !== null && typeof v === 'object' && !Array.isArray(v)) {
    const keys = Object.keys(v);
    if (!keys.length && prefix) out.push([prefix, '{}']);
    for (const k of keys) flatten(v[k], prefix ? `${prefix}.${k}` : k, out);
  } else if (Array.isArray(v)) {
    const simple = v.every((x) => x === null || typeof x !== 'object');
    if (simple) out.push([prefix, JSON.stringify(v)]);
    else v.forEach((x, i) => flatten(x, `${prefix}[${i}]`, out));
  } else {
    out.push([prefix, v === null ? 'null' : (typeof v === 'string' ? `"${v}"` : String(v))]);
  }
  return out;
}

/** A stored case in docs/cases.md's field order, without null (default) values. */
export function tidyCase(c) {
  const ORDER = ['name', 'problem', 'landing', 'entry', 'vehicle', 'design', 'control', 'wind', 'constraints', 'solver', 'warm_start'];
  const clean = (v) => {
    if (Array.isArray(v)) return v.map(clean);
    if (v && typeof v === 'object') {
      const o = {};
      for (const [k, x] of Object.entries(v)) if (x !== null && x !== undefined) o[k] = clean(x);
      return o;
    }
    return v;
  };
  const out = {};
  const keys = [...ORDER.filter((k) => k in c), ...Object.keys(c).filter((k) => !ORDER.includes(k))];
  for (const k of keys) {
    const v = clean(c[k]);
    if (v === null || v === undefined) continue;
    if (typeof v === 'object' && !Array.isArray(v) && !Object.keys(v).length) continue;
    out[k] = v;
  }
  return out;
}

/** "a[0].b" -> "a.0.b". */
export const normPath = (p) => String(p || '').replace(/\[(\d+)\]/g, '.$1').replace(/^\./, '');

/** Character range of a field's key in the JSON text (best effort). */
export function locate(text, field) {
  const segs = normPath(field).split('.').filter((s) => s && !/^\d+$/.test(s));
  let idx = 0;
  let found = -1;
  for (const s of segs) {
    const i = text.indexOf(`"${s}"`, idx);
    if (i < 0) break;
    found = i;
    idx = i + s.length + 2;
  }
  return found < 0 ? null : [found, idx];
}

/** A wind spec as one line ("least extreme × 1 head"). */
export function windText(w) {
  const x = w || {};
  return !x.profile || x.profile === 'none' ? 'none' : `${x.profile.replace(/_/g, ' ')} × ${x.scale} ${x.direction}`;
}
