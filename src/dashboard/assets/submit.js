// edlopt dashboard: the submit form (`/submit`): common fields and the
// case JSON kept in step, an outline that shows a refusal at its field.
import { api } from './api.js';
import { $, channel, h } from './dom.js';
import { ENUMS } from './enums.js';
import { debounce, flatten, locate, normPath, shortId, tidyCase } from './format.js';

export async function submitView() {
  const app = $('#app');
  const params = new URLSearchParams(location.search);
  app.append(h('div', { class: 'page-head' }, h('h1', null, 'New job'),
    h('span', { class: 'sub' }, 'set the common parameters, or paste a case JSON, open a file, or start from an example; every field is described in ',
      h('a', { href: '/docs/cases', target: '_blank', rel: 'noopener', id: 'cases-doc-link' }, 'the case format'))));
  const ta = h('textarea', { id: 'case-json', name: 'case', spellcheck: 'false', 'aria-label': 'case JSON',
    placeholder: '{\n  "name": "my case",\n  "problem": "glide",\n  "landing": { … },\n  "entry": { … }\n}' });
  const fileInput = h('input', { type: 'file', id: 'case-file', accept: '.json,application/json', class: 'hidden' });
  const fileBtn = h('button', { type: 'button', onclick: () => fileInput.click() }, 'Open file…');
  const exampleSel = h('select', { id: 'example', 'aria-label': 'load an example' }, h('option', { value: '' }, 'Load example…'));
  const formatBtn = h('button', { type: 'button', onclick: () => {
    try { ta.value = JSON.stringify(JSON.parse(ta.value), null, 2); outline(); } catch (_) { outline(); }
  } }, 'Format');
  const errBox = h('div', { id: 'submit-error', class: 'hidden', role: 'alert' });
  const submitBtn = h('button', { type: 'submit', class: 'primary', id: 'submit-case' }, 'Submit job');
  const state = h('span', { class: 'sub', id: 'submit-state' });
  const jsonState = h('span', { class: 'json-state', id: 'json-state', role: 'status' });
  const fileName = h('span', { class: 'sub', id: 'file-name' });
  const form = h('form', { id: 'submit-form', class: 'panel', novalidate: true },
    h('div', { class: 'editor-tools' }, fileBtn, fileInput, fileName, exampleSel, formatBtn),
    ta,
    errBox,
    h('div', { class: 'editor-tools', style: { marginTop: '10px' } }, submitBtn, jsonState, state));
  const outlineBody = h('tbody');
  const outlineMsg = h('div', { class: 'small muted', id: 'outline-msg' });
  const side = h('div', { class: 'panel' }, h('h2', null, 'Case outline'), outlineMsg,
    h('table', { class: 'outline', id: 'case-outline' }, outlineBody));
  const fields = caseFields(ta, () => outline());
  app.append(h('div', { class: 'submit-layout' }, h('div', { class: 'submit-fields' }, fields.panel), form, side));

  let lastError = null; // { field, rule, message }

  // Invalid JSON is blocked here: the button is off and says why.
  function gate(ok, why) {
    submitBtn.disabled = !ok;
    jsonState.textContent = ok ? '' : why;
    jsonState.classList.toggle('bad', !ok);
  }
  function outline() {
    const text = ta.value;
    ta.classList.toggle('invalid', !!lastError);
    if (!text.trim()) {
      outlineMsg.textContent = 'The fields of the case appear here as you type.';
      outlineBody.replaceChildren();
      gate(false, 'Write or load a case first.');
      fields.sync(null);
      return;
    }
    let parsed;
    try {
      parsed = JSON.parse(text);
      outlineMsg.textContent = '';
    } catch (e) {
      outlineMsg.replaceChildren(h('span', { style: { color: 'var(--bad)' } }, `Not valid JSON yet: ${e.message}`));
      outlineBody.replaceChildren();
      if (lastError) outlineBody.append(errorRow(lastError));
      ta.classList.add('invalid');
      gate(false, `Not valid JSON (${e.message}): fix it to submit.`);
      fields.sync(null);
      return;
    }
    const isObj = parsed !== null && typeof parsed === 'object' && !Array.isArray(parsed);
    gate(isObj, 'A case is a JSON object { … }.');
    fields.sync(isObj ? parsed : null);
    const rows = flatten(parsed, '', []);
    const errField = lastError ? normPath(lastError.field) : null;
    let hit = false;
    const trs = rows.map(([k, v]) => {
      const isErr = errField !== null && (normPath(k) === errField || normPath(k).startsWith(`${errField}.`));
      if (isErr && !hit) {
        hit = true;
        return h('tr', { class: 'err', 'data-field': k }, h('th', null, k), h('td', null, v, h('div', { class: 'msg' }, `✖ ${lastError.rule}`)));
      }
      return h('tr', { 'data-field': k }, h('th', null, k), h('td', { class: 'mono' }, v));
    });
    if (lastError && !hit) trs.unshift(errorRow(lastError));
    outlineBody.replaceChildren(...trs);
  }
  function errorRow(e) {
    return h('tr', { class: 'err', 'data-field': e.field }, h('th', null, e.field || '(case)'),
      h('td', { class: 'msg' }, `✖ ${e.rule || e.message}`));
  }
  // The button follows every keystroke (parsing a case is cheap); the
  // outline and the fields follow after a pause.
  ta.addEventListener('input', () => {
    const text = ta.value;
    if (!text.trim()) { gate(false, 'Write or load a case first.'); return; }
    try {
      const v = JSON.parse(text);
      gate(v !== null && typeof v === 'object' && !Array.isArray(v), 'A case is a JSON object { … }.');
    } catch (e) { gate(false, `Not valid JSON (${e.message}): fix it to submit.`); }
  });
  // An edit clears the refusal shown (not a late event for the text it was about).
  ta.addEventListener('input', debounce(() => {
    if (lastError && ta.value !== lastError.text) {
      lastError = null;
      errBox.classList.add('hidden');
      ta.classList.remove('invalid');
    }
    outline();
  }, 300));

  async function loadText(text, label) {
    ta.value = text;
    lastError = null;
    errBox.classList.add('hidden');
    fileName.textContent = label || '';
    outline();
  }
  fileInput.addEventListener('change', async () => {
    const f = fileInput.files && fileInput.files[0];
    if (f) loadText(await f.text(), f.name);
  });
  ta.addEventListener('dragover', (e) => { e.preventDefault(); ta.classList.add('dragging'); });
  ta.addEventListener('dragleave', () => ta.classList.remove('dragging'));
  ta.addEventListener('drop', async (e) => {
    e.preventDefault();
    ta.classList.remove('dragging');
    const f = e.dataTransfer && e.dataTransfer.files && e.dataTransfer.files[0];
    if (f) loadText(await f.text(), f.name);
  });

  let examples = [];
  try {
    examples = await api('/dashboard/examples.json');
    for (const ex of examples) exampleSel.append(h('option', { value: ex.name }, ex.name.replace(/_/g, ' ')));
  } catch (_) { /* no examples */ }
  exampleSel.addEventListener('change', () => {
    const ex = examples.find((x) => x.name === exampleSel.value);
    if (ex) loadText(ex.case, `example: ${ex.name}`);
    exampleSel.value = '';
  });

  const from = params.get('from');
  if (from) {
    try {
      const j = await api(`/v1/jobs/${encodeURIComponent(from)}`);
      const c = tidyCase(j.case);
      const warm = params.get('warm') === '1';
      c.name = `${c.name || ''} (${warm ? 'warm start' : 'edited'})`.trim();
      if (warm) c.warm_start = { job_id: from };
      else delete c.warm_start;
      loadText(JSON.stringify(c, null, 2), warm ? `warm start from job ${shortId(from)}` : `from job ${shortId(from)}`);
    } catch (e) { state.textContent = `could not load job ${from}: ${e.message}`; }
  } else if (params.get('example')) {
    const ex = examples.find((x) => x.name === params.get('example'));
    if (ex) loadText(ex.case, `example: ${ex.name}`);
  }
  outline();

  function showError(e) {
    lastError = { ...e, text: ta.value };
    const field = e.field || '(case)';
    errBox.replaceChildren(h('b', null, 'The case was refused. '),
      'Field ', h('code', { id: 'error-field' }, field), ' — rule: ', h('span', { id: 'error-rule' }, e.rule || ''),
      h('div', { class: 'small', style: { marginTop: '4px' } }, e.message || ''));
    errBox.className = 'field-error';
    ta.classList.add('invalid');
    outline();
    const range = locate(ta.value, e.field);
    if (range) {
      ta.focus();
      ta.setSelectionRange(range[0], range[1]);
      const before = ta.value.slice(0, range[0]).split('\n').length - 1;
      ta.scrollTop = Math.max(0, before * 18.75 - ta.clientHeight / 3);
    }
    const row = $('#case-outline tr.err');
    if (row) row.scrollIntoView({ block: 'nearest' });
  }

  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    try { JSON.parse(ta.value); } catch (e) { outline(); return; }
    submitBtn.disabled = true;
    state.textContent = 'submitting…';
    try {
      const r = await fetch('/v1/jobs', { method: 'POST', headers: { 'content-type': 'application/json' }, body: ta.value });
      const body = await r.json().catch(() => null);
      if (r.status === 201 && body && body.id) {
        state.textContent = 'queued, opening the job…';
        if (channel) channel.postMessage({ type: 'created', id: body.id });
        location.href = `/jobs/${encodeURIComponent(body.id)}`;
        return;
      }
      if (body && body.error === 'invalid_case') showError(body);
      else showError({ field: (body && body.field) || '(case)', rule: (body && body.error) || `HTTP ${r.status}`, message: (body && body.message) || r.statusText });
      state.textContent = '';
    } catch (e) {
      showError({ field: '(case)', rule: 'request failed', message: e.message });
      state.textContent = '';
    } finally {
      outline();
    }
  });
}

/**
 * The common case parameters as form fields, kept in step with the JSON.
 * Each field is for the planar cases, the 3-DOF (`entry_3dof`) ones, or
 * both; the case's `problem` picks which are shown.
 */
function caseFields(ta, changed) {
  const PLANAR = 'planar';
  const ENTRY = 'entry_3dof';
  const BOTH = [PLANAR, ENTRY];
  const F = [
    ['name', 'name', 'text', BOTH],
    ['problem', 'problem', ENUMS.problems, BOTH],
    ['wind.profile', 'wind profile', ENUMS.wind_profiles, [PLANAR]],
    ['wind.scale', 'wind scale (× profile)', 'number', [PLANAR]],
    ['wind.direction', 'wind direction', ENUMS.wind_directions, [PLANAR]],
    ['constraints.q_max_pa', 'Q bound, glide (Pa; empty: none)', 'number', [PLANAR]],
    ['constraints.q_max_parachute_pa', 'Q bound, parachute (Pa)', 'number', [PLANAR]],
    ['constraints.alpha_max_deg', '|α| bound (deg)', 'number', [PLANAR]],
    ['objective', 'objective', ENUMS.entry_3dof_objectives || [], [ENTRY]],
    ['stop', 'stop when this terminal field is reached', ENUMS.entry_3dof_fields || [], [ENTRY]],
    ['controls.node_interval_s', 'control node interval (s)', 'number', [ENTRY]],
    ['controls.max_time_s', 'longest flight (s)', 'number', [ENTRY]],
    ['controls.bank.min_deg', 'bank min (deg)', 'number', [ENTRY]],
    ['controls.bank.max_deg', 'bank max (deg)', 'number', [ENTRY]],
    ['constraints.heat_rate_max_w_m2', 'heat-rate bound (W/m²; empty: none)', 'number', [ENTRY]],
    ['constraints.q_max_pa', 'Q bound (Pa; empty: none)', 'number', [ENTRY]],
    ['constraints.load_max_g', 'load bound (g; empty: none)', 'number', [ENTRY]],
    ['solver.step_s', 'integration step (s)', 'number', BOTH],
    ['solver.max_iterations', 'max iterations', 'number', BOTH],
    ['solver.direction', 'cost-step direction', ['', ...ENUMS.solver_directions], [PLANAR]],
    ['warm_start.job_id', 'warm start from job id', 'text', [PLANAR]],
  ];
  const kindOf = (o) => (o && o.problem === ENTRY ? ENTRY : PLANAR);
  const get = (o, path) => path.split('.').reduce((a, k) => (a && typeof a === 'object' ? a[k] : undefined), o);
  const put = (o, path, v) => {
    const keys = path.split('.');
    let cur = o;
    keys.slice(0, -1).forEach((k) => { if (!cur[k] || typeof cur[k] !== 'object') cur[k] = {}; cur = cur[k]; });
    const last = keys[keys.length - 1];
    if (v === undefined) delete cur[last]; else cur[last] = v;
    // An emptied optional section goes away (warm_start: {} is not a case).
    if (keys.length > 1 && !Object.keys(cur).length && keys[0] !== 'constraints') delete o[keys[0]];
  };
  const inputs = F.map(([path, label, kind, kinds]) => {
    const input = Array.isArray(kind)
      ? h('select', { 'data-field': path }, kind.map((o) => h('option', { value: o }, o ? o.replace(/_/g, ' ') : '(default)')))
      : h('input', { type: kind === 'number' ? 'number' : 'text', step: 'any', 'data-field': path });
    input.addEventListener('change', () => {
      let o;
      try { o = JSON.parse(ta.value || '{}'); } catch (_) { return; }
      if (!o || typeof o !== 'object' || Array.isArray(o)) return;
      const raw = input.value.trim();
      let v;
      if (kind === 'number') {
        // An empty planar Q bound is `null` (no bound); another empty number
        // takes the default (a 3-DOF bound left out is none).
        v = raw === '' ? (path.startsWith('constraints.q_max') && kindOf(o) === PLANAR ? null : undefined) : Number(raw);
      } else {
        v = raw === '' ? undefined : raw;
      }
      put(o, path, v);
      ta.value = JSON.stringify(o, null, 2);
      changed();
    });
    return { path, input, kinds, row: h('label', { class: 'field', 'data-kinds': kinds.join(' ') }, h('span', null, label), input) };
  });
  const msg = h('div', { class: 'small muted', id: 'fields-msg' });
  const panel = h('div', { class: 'panel', id: 'case-fields' }, h('h2', null, 'Common parameters'), msg, inputs.map((x) => x.row),
    h('p', { class: 'small muted' }, 'Everything else: the JSON editor (', h('a', { href: '/docs/cases', target: '_blank', rel: 'noopener' }, 'case format'), ').'));
  function sync(o) {
    const off = !o;
    msg.textContent = off ? 'Fix the JSON (or load a case) to use these fields.' : '';
    const kind = kindOf(o);
    panel.dataset.kind = kind;
    for (const { path, input, kinds, row } of inputs) {
      row.classList.toggle('hidden', !kinds.includes(kind));
      input.disabled = off || !kinds.includes(kind);
      if (off || document.activeElement === input) continue;
      const v = get(o, path);
      input.value = v === null || v === undefined ? '' : String(v);
    }
  }
  return { panel, sync };
}
