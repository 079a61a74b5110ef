// edlopt dashboard: the "New study" form (`/studies/new`): a base case (an
// example, a job's case, or pasted JSON), a grid or a threshold over paths
// picked from the case's numeric fields, the point count as you type, and
// the study checked here before it is sent (the server checks it again).
import { api } from './api.js';
import { $, h, notice } from './dom.js';
import { ENUMS } from './enums.js';
import { shortId, tidyCase } from './format.js';
import { gridCount, parseValues, sweepPaths, thresholdAttempts } from './studyspec.js';

export async function newStudyView() {
  const app = $('#app');
  document.title = 'New study · edlopt';
  const params = new URLSearchParams(location.search);
  app.append(h('div', { class: 'page-head' }, h('h1', null, 'New study'),
    h('span', { class: 'sub' }, 'a sweep (grid) or a feasibility threshold over a base case; see docs/studies.md')));
  const caseBox = h('textarea', { id: 'study-case', class: 'mono small', rows: 10, spellcheck: 'false', 'aria-label': 'base case JSON' });
  const exampleSel = h('select', { id: 'study-example', 'aria-label': 'base case from an example' }, h('option', { value: '' }, 'Base case from an example…'));
  const name = h('input', { id: 'study-name', placeholder: 'study name', size: 40, maxlength: 200 });
  const kind = h('select', { id: 'study-kind', 'aria-label': 'kind' }, ENUMS.study_kinds.map((k) => h('option', { value: k }, k)));
  const chain = h('select', { id: 'study-warm', 'aria-label': 'warm start' }, h('option', { value: 'none' }, 'independent points'), h('option', { value: 'chain' }, 'chained (each from the previous answer)'));
  const pathSel = (id) => h('select', { id, class: 'path-select', 'aria-label': 'swept path' });
  const rows = [0, 1].map((i) => ({
    path: pathSel(`grid-path-${i}`),
    values: h('input', { id: `grid-values-${i}`, placeholder: i ? '(optional) e.g. 0, 0.5, 1' : 'e.g. 1000, 800, 600, 400', size: 30 }),
  }));
  const th = {
    path: pathSel('threshold-path'),
    start: h('input', { id: 'threshold-start', type: 'number', step: 'any', value: '0' }),
    step: h('input', { id: 'threshold-step', type: 'number', step: 'any', value: '0.05' }),
    min_step: h('input', { id: 'threshold-min-step', type: 'number', step: 'any', value: '0.01' }),
    max: h('input', { id: 'threshold-max', type: 'number', step: 'any', value: '1' }),
  };
  const count = h('div', { id: 'study-count', role: 'status', class: 'json-state' });
  const errBox = h('div', { id: 'study-error', role: 'alert' });
  const submitBtn = h('button', { type: 'submit', class: 'primary', id: 'submit-study' }, 'Submit study');
  const gridPanel = h('div', { id: 'grid-fields' }, h('label', { class: 'field' }, h('span', null, 'points'), chain),
    rows.map((r, i) => h('div', { class: 'filters' }, h('span', null, `parameter ${i + 1}`), r.path, r.values)));
  const thPanel = h('div', { id: 'threshold-fields', class: 'hidden' },
    h('div', { class: 'filters' }, th.path),
    ['start', 'step', 'min_step', 'max'].map((k) => h('label', { class: 'field' }, h('span', null, k.replace('_', ' ')), th[k])));
  const form = h('form', { id: 'study-form', class: 'panel', novalidate: true },
    h('div', { class: 'filters' }, name),
    h('h2', null, 'Base case'), h('div', { class: 'editor-tools' }, exampleSel), caseBox,
    h('h2', null, 'Sweep'), h('label', { class: 'field' }, h('span', null, 'kind'), kind), gridPanel, thPanel,
    h('div', { class: 'editor-tools', style: { marginTop: '10px' } }, submitBtn, count), errBox);
  app.append(form);

  let base = null;
  /** The base case's sweepable paths into every path picker (keeping a choice that is still there). */
  function fillPaths() {
    const paths = base ? sweepPaths(base) : [];
    for (const sel of [...rows.map((r) => r.path), th.path]) {
      const keep = sel.value;
      const optional = sel !== rows[0].path && sel !== th.path;
      sel.replaceChildren(h('option', { value: '' }, optional ? '(none)' : 'swept path…'), paths.map((p) => h('option', { value: p }, p)));
      if (paths.includes(keep)) sel.value = keep;
    }
    if (!rows[0].path.value && paths.includes('constraints.q_max_pa')) rows[0].path.value = 'constraints.q_max_pa';
    if (!th.path.value && paths.includes('wind.scale')) th.path.value = 'wind.scale';
  }
  /** The study as it would be sent, or {field, rule} for what to fix first. */
  function build() {
    try { base = JSON.parse(caseBox.value); } catch (e) { base = null; return { error: { field: 'base_case', rule: `not valid JSON: ${e.message}` } }; }
    if (!base || typeof base !== 'object' || Array.isArray(base)) return { error: { field: 'base_case', rule: 'a case is a JSON object' } };
    if (kind.value === 'threshold') {
      const v = {};
      for (const k of ['start', 'step', 'min_step', 'max']) {
        v[k] = Number(th[k].value);
        if (th[k].value.trim() === '' || !Number.isFinite(v[k])) return { error: { field: `sweep.${k}`, rule: 'must be a number' } };
      }
      if (!th.path.value) return { error: { field: 'sweep.path', rule: 'pick the swept path' } };
      const n = thresholdAttempts(v);
      if (n.error) return { error: n.error };
      return { body: { name: name.value, base_case: base, sweep: { kind: 'threshold', path: th.path.value, ...v } }, count: `at most about ${n.attempts} attempts` };
    }
    const parameters = [];
    for (const [i, r] of rows.entries()) {
      if (!r.path.value && !r.values.value.trim()) continue;
      if (!r.path.value) return { error: { field: `sweep.parameters[${i}].path`, rule: 'pick the swept path' } };
      const vals = parseValues(r.values.value);
      if (vals.error) return { error: { field: `sweep.parameters[${i}].values${vals.index === undefined ? '' : `[${vals.index}]`}`, rule: vals.error } };
      parameters.push({ path: r.path.value, values: vals.values });
    }
    if (!parameters.length) return { error: { field: 'sweep.parameters', rule: 'give at least one swept path and its values' } };
    const n = gridCount(parameters);
    if (n > 1000) return { error: { field: 'sweep.parameters', rule: `${n} points: at most 1000` } };
    return { body: { name: name.value, base_case: base, sweep: { kind: 'grid', warm_start: chain.value, parameters } }, count: `${n} point${n === 1 ? '' : 's'}` };
  }
  let lastPaths = '';
  function check() {
    thPanel.classList.toggle('hidden', kind.value !== 'threshold');
    gridPanel.classList.toggle('hidden', kind.value === 'threshold');
    const b = build();
    const sig = base ? JSON.stringify(sweepPaths(base)) : '';
    if (sig !== lastPaths) { lastPaths = sig; fillPaths(); }
    submitBtn.disabled = !!b.error;
    count.textContent = b.error ? `${b.error.field}: ${b.error.rule}` : b.count;
    count.classList.toggle('bad', !!b.error);
    return b;
  }
  form.addEventListener('input', check);
  form.addEventListener('change', check);

  let examples = [];
  try {
    examples = await api('/dashboard/examples.json');
    for (const ex of examples) exampleSel.append(h('option', { value: ex.name }, ex.name.replace(/_/g, ' ')));
  } catch (_) { /* no examples */ }
  exampleSel.addEventListener('change', () => {
    const ex = examples.find((x) => x.name === exampleSel.value);
    if (ex) { caseBox.value = ex.case; if (!name.value) name.value = `${ex.name.replace(/_/g, ' ')} study`; }
    exampleSel.value = '';
    check();
  });
  const from = params.get('from');
  if (from) {
    try {
      const j = await api(`/v1/jobs/${encodeURIComponent(from)}`);
      const c = tidyCase(j.case);
      delete c.warm_start;
      caseBox.value = JSON.stringify(c, null, 2);
      name.value = `${c.name || shortId(from)} study`;
    } catch (e) { errBox.replaceChildren(notice(`could not load job ${from}: ${e.message}`, 'bad')); }
  } else if (examples.length) {
    caseBox.value = examples[0].case;
  }
  check();

  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    const b = check();
    if (b.error) return;
    submitBtn.disabled = true;
    errBox.replaceChildren();
    try {
      const st = await api('/v1/studies', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(b.body) });
      location.href = `/studies/${encodeURIComponent(st.id)}`;
    } catch (e) {
      const body = e.body || {};
      errBox.replaceChildren(h('div', { class: 'field-error' }, h('b', null, 'The study was refused. '),
        'Field ', h('code', { id: 'study-error-field' }, body.field || '(study)'), ' — ', body.rule || e.message));
      submitBtn.disabled = false;
    }
  });
}
