// edlopt dashboard: studies, the list (`/studies`) and one study's page
// (`/studies/{id}`): its points, their results and the figures against the
// swept value.
import { api } from './api.js';
import { figure } from './charts.js';
import { $, PALETTE, badge, copyLink, h, kvTable, notice, setLive, tagChips } from './dom.js';
import * as F from './figures.js';
import { when } from './format.js';
import { every, follow } from './live.js';
import { annotationsPanel, canSubmit, mayEdit, me as whoami } from './team.js';

const num = (v, d) => (typeof v === 'number' && Number.isFinite(v) ? v.toFixed(d) : '–');
const countsText = (c) => Object.entries(c || {}).map(([k, n]) => `${n} ${k.replace(/_/g, ' ')}`).join(', ') || '–';
const thresholdText = (t) => {
  if (!t) return '–';
  const ok = t.largest_succeeded === null || t.largest_succeeded === undefined ? 'none yet' : String(t.largest_succeeded);
  const ff = t.first_failed ? `; first failed ${t.first_failed.value} (${t.first_failed.status.replace(/_/g, ' ')})` : '';
  return `largest succeeded ${ok}${ff}${t.finished ? '' : ' (searching…)'}`;
};

// How a point started: a threshold attempt's `guess` / `warm`; a chained
// point retried from the guess says which attempt its row reports.
const startNote = (p) => {
  if (p.retry_job_id) return p.start === 'guess' ? 'retried: the guess kept' : 'retried: warm kept';
  return p.start || '';
};

async function listView() {
  const me = whoami();
  const app = $('#app');
  document.title = 'Studies · edlopt';
  // The filters live in the address: it is the list's permalink.
  const params = new URLSearchParams(location.search);
  const filter = { owner: params.get('owner') || '', tags: params.getAll('tag').filter(Boolean) };
  const filterQuery = () => {
    const q = new URLSearchParams();
    if (filter.owner) q.set('owner', filter.owner);
    for (const t of filter.tags) q.append('tag', t);
    return q;
  };
  const body = h('tbody', { id: 'studies-body' });
  const count = h('span', { class: 'sub', id: 'studies-count' }, '');
  app.append(h('div', { class: 'page-head' }, h('h1', null, 'Studies'), count,
    h('span', { class: 'sub' }, 'sweeps and thresholds; submit with POST /v1/studies or edlopt study (docs/studies.md)'),
    h('span', { class: 'spacer' }), copyLink(),
    canSubmit() ? h('a', { class: 'btn primary', id: 'new-study', href: '/studies/new' }, 'New study') : null));
  const mine = h('input', { type: 'checkbox', id: 'filter-mine' });
  mine.checked = !!filter.owner && filter.owner === me.name;
  const ownerBox = h('span', { id: 'filter-owner' });
  const tagBox = h('span', { id: 'filter-tags' });
  const apply = () => {
    if (mine.checked) filter.owner = me.name;
    else if (filter.owner === me.name) filter.owner = '';
    const q = filterQuery();
    history.replaceState(null, '', `/studies${q.toString() ? `?${q}` : ''}`);
    const cl = $('#copy-link');
    if (cl) cl.dataset.url = location.href;
    showFilters();
    reload();
  };
  const showFilters = () => {
    ownerBox.replaceChildren(filter.owner && filter.owner !== me.name
      ? h('span', { class: 'tag' }, `owner: ${filter.owner}`, h('button', { type: 'button', class: 'tag-x', onclick: () => { filter.owner = ''; apply(); } }, '×')) : '');
    tagBox.replaceChildren(filter.tags.length ? tagChips(filter.tags, { list: '/studies', onRemove: (t) => { filter.tags = filter.tags.filter((x) => x !== t); apply(); } }) : '');
  };
  mine.addEventListener('change', apply);
  showFilters();
  app.append(h('div', { class: 'filters', id: 'studies-filters' },
    me.auth === 'on' ? h('label', { class: 'inline' }, mine, 'mine') : null, ownerBox, tagBox));
  const cols = ['name', 'kind', 'status', 'points', 'counts', 'threshold', 'created', 'owner', 'tags'];
  app.append(h('div', { class: 'panel' }, h('table', { class: 'jobs', id: 'studies' },
    h('thead', null, h('tr', null, cols.map((c) => h('th', null, c)))),
    body)));
  const row = (s) => h('tr', { 'data-id': s.id },
    h('td', { class: 'name' }, h('a', { href: `/studies/${encodeURIComponent(s.id)}` }, s.name || s.id.slice(0, 8)), h('span', { class: 'id' }, s.id)),
    h('td', null, s.kind), h('td', null, badge(s.status)), h('td', { class: 'num' }, String(s.total_points)),
    h('td', null, countsText(s.counts)), h('td', null, s.kind === 'threshold' ? thresholdText(s.threshold) : '–'),
    h('td', { title: s.created_at }, when(s.created_at)),
    h('td', { class: 'owner' }, h('a', { href: `/studies?owner=${encodeURIComponent(s.owner)}`, title: `studies of ${s.owner}` }, s.owner)),
    // A chip adds its tag to the filter (click to filter, as on the jobs list).
    h('td', null, tagChips(s.tags, { list: '/studies' })));
  body.addEventListener('click', (ev) => {
    const a = ev.target.closest('.tag a');
    if (!a) return;
    ev.preventDefault();
    const t = a.closest('.tag').dataset.tag;
    if (!filter.tags.includes(t)) filter.tags.push(t);
    apply();
  });
  async function reload() {
    let v;
    try { v = await api(`/v1/studies?limit=200${filterQuery().toString() ? `&${filterQuery()}` : ''}`); } catch (e) { body.replaceChildren(h('tr', null, h('td', { colspan: cols.length }, `Could not load studies: ${e.message}`))); return; }
    count.textContent = `${v.total} stud${v.total === 1 ? 'y' : 'ies'}`;
    if (!v.studies.length) { body.replaceChildren(h('tr', null, h('td', { colspan: cols.length }, filterQuery().toString() ? 'No study matches these filters.' : 'No studies yet.'))); return; }
    body.replaceChildren(...v.studies.map(row));
  }
  await reload();
  const timer = setInterval(() => { if (!document.hidden) reload(); }, 3000);
  window.addEventListener('pagehide', () => clearInterval(timer), { once: true });
}

async function studyView(id) {
  const app = $('#app');
  const enc = encodeURIComponent(id);
  let st;
  try { st = await api(`/v1/studies/${enc}`); } catch (e) {
    app.append(notice(e.status === 404 ? `No study with id ${id}.` : `Could not load the study: ${e.message}`, 'bad'));
    return;
  }
  document.title = `${st.name || id.slice(0, 8)} · edlopt`;
  const statusBox = h('span', { id: 'study-status' }, badge(st.status));
  const msgs = h('div');
  const editable = mayEdit(st);
  const cancelBtn = h('button', { class: `danger${editable ? '' : ' hidden'}`, id: 'cancel-study', onclick: async () => {
    cancelBtn.disabled = true;
    try { await api(`/v1/studies/${enc}/cancel`, { method: 'POST' }); refresh(); } catch (e) { msgs.replaceChildren(notice(`Cancel failed: ${e.message}`, 'bad')); cancelBtn.disabled = false; }
  } }, '■ Cancel');
  // Delete (the study and its child jobs): a second click confirms.
  const deleteBtn = h('button', { class: `danger${editable ? '' : ' hidden'}`, id: 'delete-study', onclick: async () => {
    if (deleteBtn.dataset.armed !== '1') {
      deleteBtn.dataset.armed = '1';
      deleteBtn.textContent = 'Confirm delete';
      setTimeout(() => { deleteBtn.dataset.armed = '0'; deleteBtn.textContent = 'Delete'; }, 4000);
      return;
    }
    try { await api(`/v1/studies/${enc}`, { method: 'DELETE' }); location.href = '/studies'; } catch (e) { msgs.replaceChildren(notice(`Delete failed: ${e.message}`, 'bad')); }
  } }, 'Delete');
  app.append(h('div', { class: 'page-head' }, h('h1', { id: 'study-name' }, st.name || id), statusBox,
    h('span', { class: 'sub mono' }, id),
    h('span', { class: 'sub', id: 'study-owner', title: 'owner' }, `owner ${st.owner}`),
    h('span', { class: 'spacer' }), copyLink(), cancelBtn, deleteBtn,
    h('a', { class: 'btn', href: `/v1/studies/${enc}/results?format=csv`, download: `edlopt-study-${id.slice(0, 8)}.csv` }, '↓ results CSV'),
    h('a', { class: 'btn', href: `/v1/studies/${enc}/results`, target: '_blank' }, 'results JSON')));
  const summary = h('div', { id: 'study-summary' });
  const head = h('thead');
  const body = h('tbody');
  const table = h('table', { class: 'grid', id: 'study-results' }, head, body);
  const figs = h('div', { class: 'figs', id: 'study-figures' });
  // Tags and the sanitised-markdown note: the job page's panel, for a study.
  const notes = annotationsPanel(st, editable, (a) => { st.tags = a.tags; st.note = a.note; st.annotation_version = a.annotation_version; }, 'study');
  app.append(msgs, h('div', { class: 'panel' }, summary), notes, h('div', { class: 'panel' }, h('h2', null, 'Results'), h('div', { class: 'table-scroll results-box', id: 'study-results-box' }, table)), figs);
  // The figures, drawn in the browser from the points (figures.js): built
  // once there is data, updated in place (keeping a zoom) as points arrive.
  const figOpts = { colors: PALETTE, svg: (slug) => `/dashboard/studies/${enc}/${slug}.svg`, base: `edlopt-study-${id.slice(0, 8)}` };
  let charts = new Map();
  function drawFigures(s) {
    const specs = F.study(s, figOpts);
    const same = specs.length === charts.size && specs.every((sp) => charts.has(sp.id) && charts.get(sp.id).series === sp.series.length && charts.get(sp.id).logX === sp.logX);
    if (same) {
      for (const sp of specs) charts.get(sp.id).fig.update(sp.data, { hlines: sp.hlines, vlines: sp.vlines, note: sp.note });
      return;
    }
    charts = new Map(specs.map((sp) => [sp.id, { fig: figure(sp), series: sp.series.length, logX: sp.logX }]));
    figs.replaceChildren(...(specs.length ? [h('p', { class: 'sub fig-help' }, 'Hover to read values · drag to zoom · double-click or Reset restores · PNG / CSV / SVG export each figure.')] : []),
      ...[...charts.values()].map((c) => c.fig.card));
  }

  function render(s) {
    // The annotations panel owns tags, note and version (a refresh must not
    // undo an edit made meanwhile): keep them on the one study object.
    Object.assign(st, { ...s, tags: st.tags, note: st.note, annotation_version: st.annotation_version });
    statusBox.replaceChildren(badge(s.status));
    cancelBtn.classList.toggle('hidden', !editable || s.status === 'finished' || s.status === 'cancelled');
    const sweep = s.sweep || {};
    summary.replaceChildren(h('h2', null, 'Study'), kvTable([
      ['kind', s.kind + (sweep.kind === 'grid' && sweep.warm_start === 'chain' ? ' (chained warm starts)' : '')],
      ['swept', (s.paths || []).join(' × ')],
      ['base case', s.base_case ? `${s.base_case.name} (${s.base_case.problem})` : '–'],
      ['points', `${s.total_points}: ${countsText(s.counts)}`],
      s.kind === 'threshold' && ['threshold', h('span', { id: 'study-threshold' }, thresholdText(s.threshold))],
      ['created', h('span', { title: s.created_at }, when(s.created_at))],
      ['finished', h('span', { title: s.finished_at || '' }, when(s.finished_at))],
    ]));
    const paths = s.paths || [];
    head.replaceChildren(h('tr', null, h('th', null, '#'), paths.map((p) => h('th', { class: 'num mono' }, p)),
      ['status', 'mass (kg)', 'δc (deg)', 'D0 (m)', 't_s1 (s)', 'max Q (Pa)', 'iterations', 'wall (s)', 'job', 'attempts'].map((c) => h('th', null, c))));
    body.replaceChildren(...(s.points || []).map((p) => {
      const d = p.design || {};
      const best = s.threshold && s.threshold.largest_succeeded_job_id && s.threshold.largest_succeeded_job_id === p.job_id;
      return h('tr', { 'data-index': String(p.index), class: best ? 'best' : '' }, h('td', { class: 'num' }, String(p.index)),
        paths.map((q) => h('td', { class: 'num' }, String(p.values[q]))),
        h('td', null, badge(p.status), startNote(p) ? h('span', { class: 'sub' }, ` ${startNote(p)}`) : null),
        h('td', { class: 'num' }, num(p.mass_kg, 2)), h('td', { class: 'num' }, num(d.cone_half_angle_deg, 3)),
        h('td', { class: 'num' }, num(d.parachute_diameter_m, 2)), h('td', { class: 'num' }, num(d.switch_time_s, 2)),
        h('td', { class: 'num' }, num(p.max_q_pa, 1)), h('td', { class: 'num' }, p.iterations === null || p.iterations === undefined ? '–' : String(p.iterations)),
        h('td', { class: 'num', title: (p.attempt_job_ids || []).length > 1 ? 'the sum of the wall times of its attempts' : '' }, num(p.wall_s, 1)),
        h('td', null, p.job_id ? h('a', { class: 'mono', href: `/jobs/${encodeURIComponent(p.job_id)}` }, p.job_id.slice(0, 8)) : '–'),
        // Every job the point ran (a retried chained point: both), each linked.
        h('td', { class: 'attempts' }, (p.attempt_job_ids || []).flatMap((j, k) => [k ? ' ' : '',
          h('a', { class: 'mono small', href: `/jobs/${encodeURIComponent(j)}`, 'data-attempt': String(k + 1) }, `${k + 1}: ${j.slice(0, 8)}`)])));
    }));
    drawFigures(s);
  }
  // One read at a time; a refresh asked for during a read runs after it
  // (the read may predate the event that asked).
  let busy = null;
  let again = false;
  async function refresh() {
    if (busy) { again = true; return busy; }
    busy = (async () => {
      do {
        again = false;
        try { render(await api(`/v1/studies/${enc}`)); } catch (e) { msgs.replaceChildren(notice(`Refresh failed: ${e.message}`, 'bad')); }
      } while (again);
    })();
    try { await busy; } finally { busy = null; }
  }
  try { render(st); } catch (e) { msgs.replaceChildren(notice(`Could not show the study: ${e.message}`, 'bad')); }
  const over = () => st.status === 'finished' || st.status === 'cancelled';
  if (over()) return;
  // Live: a point's or the study's event re-reads the study (a burst of
  // events, once); while the stream is down the page polls instead, and a
  // (re)connection catches up on what the gap missed.
  let pending = null;
  const soon = () => { if (!pending) pending = setTimeout(() => { pending = null; refresh(); }, 300); };
  const stream = follow(`/v1/studies/${enc}/events`, {
    onOpen: soon,
    onPoll: () => {
      const stop = every(2000, async () => { await refresh(); if (over()) { stop(); setLive('on', 'finished'); } });
      return stop;
    },
    done: over,
    on: {
      point: soon,
      status: soon,
      done: () => { stream.close(); setLive('on', 'finished'); refresh(); },
    },
  });
}

/** `/studies` and `/studies/{id}`. */
export function studiesView(p) {
  const m = p.match(/^\/studies\/([^/]+)$/);
  if (m) studyView(decodeURIComponent(m[1]));
  else listView();
}
