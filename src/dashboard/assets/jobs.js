// edlopt dashboard: the jobs list (`/`), live over one SSE stream; its
// filters and sort live in the address (the list's permalink).
import { api, studyOf } from './api.js';
import { $, $$, badge, channel, copyLink, h, tagChips } from './dom.js';
import { ENUMS, isTerminal, phaseText } from './enums.js';
import { debounce, displayName, fmt, isNum, jobLabel, sci, shortId, when } from './format.js';
import { every, follow } from './live.js';
import { me } from './team.js';

const PAGE_SIZE = 50;

export function jobsView() {
  const app = $('#app');
  const params = new URLSearchParams(location.search);
  const filter = {
    status: params.get('status') || '',
    problem: params.get('problem') || '',
    name: params.get('name') || '',
    q: params.get('q') || '',
    sort: params.get('sort') || '',
    owner: params.get('owner') || '',
    tags: params.getAll('tag').filter(Boolean),
    // Study points are hidden unless asked for (`study_points=include`) or
    // one study's are listed (`study_id`).
    studyPoints: params.get('study_points') === 'include' || !!params.get('study_id'),
    studyId: params.get('study_id') || '',
    offset: Math.max(0, parseInt(params.get('offset') || '0', 10) || 0),
  };
  /** The filters as query parameters (the address is the permalink). */
  const filterQuery = () => {
    const q = new URLSearchParams();
    for (const k of ['status', 'problem', 'name', 'q', 'sort', 'owner']) if (filter[k]) q.set(k, filter[k]);
    for (const t of filter.tags) q.append('tag', t);
    if (filter.studyId) q.set('study_id', filter.studyId);
    else if (filter.studyPoints) q.set('study_points', 'include');
    return q;
  };
  /** The list's query to the API: the address's, study points left out unless shown. */
  const apiQuery = () => {
    const q = filterQuery();
    if (!filter.studyPoints) q.set('study_points', 'exclude');
    else q.delete('study_points');
    return q;
  };
  const selected = new Set();
  const rows = new Map(); // id -> { tr, job }
  let total = 0;

  const count = h('span', { class: 'sub', id: 'jobs-count' }, '');
  const compareBtn = h('button', { class: 'primary', id: 'compare-selected', disabled: true,
    onclick: () => { location.href = `/compare?jobs=${[...selected].map(encodeURIComponent).join(',')}`; } }, 'Compare selected');
  app.append(h('div', { class: 'page-head' }, h('h1', null, 'Jobs'), count, h('span', { class: 'spacer' }),
    copyLink(), compareBtn));

  const statusSel = h('select', { id: 'filter-status', 'aria-label': 'status' },
    h('option', { value: '' }, 'all statuses'), ENUMS.job_statuses.map((s) => h('option', { value: s }, s.replace(/_/g, ' '))));
  const problemSel = h('select', { id: 'filter-problem', 'aria-label': 'problem' },
    h('option', { value: '' }, 'all problems'), ENUMS.problems.map((s) => h('option', { value: s }, s)));
  const search = h('input', { type: 'search', id: 'filter-name', placeholder: 'search name, id, wind, Q bound…',
    'aria-label': 'search by name, id prefix, problem, wind profile or direction, Q bound',
    title: 'terms that must all match: a name substring, an id prefix, the problem, the wind profile or direction, or a Q bound such as 400' });
  statusSel.value = filter.status;
  problemSel.value = filter.problem;
  search.value = filter.q || filter.name;
  const hidePoints = h('input', { type: 'checkbox', id: 'filter-hide-points' });
  hidePoints.checked = !filter.studyPoints;
  hidePoints.disabled = !!filter.studyId;
  hidePoints.addEventListener('change', () => { filter.studyPoints = !hidePoints.checked; applyFilters(); });
  const mine = h('input', { type: 'checkbox', id: 'filter-mine' });
  mine.checked = !!filter.owner && filter.owner === me().name;
  const ownerBox = h('span', { id: 'filter-owner' });
  const tagBox = h('span', { id: 'filter-tags' });
  const showFilterChips = () => {
    ownerBox.replaceChildren(filter.owner && filter.owner !== me().name
      ? h('span', { class: 'tag' }, `owner: ${filter.owner}`, h('button', { type: 'button', class: 'tag-x', onclick: () => { filter.owner = ''; applyFilters(); } }, '×')) : '');
    tagBox.replaceChildren(filter.tags.length ? tagChips(filter.tags, { onRemove: (t) => { filter.tags = filter.tags.filter((x) => x !== t); applyFilters(); } }) : '');
  };
  const applyFilters = () => {
    filter.status = statusSel.value;
    filter.problem = problemSel.value;
    filter.q = search.value.trim();
    filter.name = '';
    if (mine.checked) filter.owner = me().name;
    else if (filter.owner === me().name) filter.owner = '';
    filter.offset = 0;
    const q = filterQuery();
    history.replaceState(null, '', `/${q.toString() ? `?${q}` : ''}`);
    const cl = $('#copy-link');
    if (cl) cl.dataset.url = location.href;
    showFilterChips();
    reload();
  };
  mine.addEventListener('change', applyFilters);
  showFilterChips();
  statusSel.addEventListener('change', applyFilters);
  problemSel.addEventListener('change', applyFilters);
  search.addEventListener('input', debounce(applyFilters, 250));
  app.append(h('div', { class: 'filters' },
    h('label', { class: 'inline' }, 'Status', statusSel),
    h('label', { class: 'inline' }, 'Problem', problemSel),
    search,
    me().auth === 'on' ? h('label', { class: 'inline' }, mine, 'mine') : null,
    h('label', { class: 'inline', title: 'leave out the jobs studies run (their study pages list them)' }, hidePoints, 'hide study points'),
    filter.studyId ? h('span', { class: 'tag' }, `study: ${shortId(filter.studyId)}`,
      h('button', { type: 'button', class: 'tag-x', onclick: () => { filter.studyId = ''; hidePoints.disabled = false; applyFilters(); } }, '×')) : null,
    ownerBox, tagBox));

  const tbody = h('tbody', { id: 'jobs-body' });
  // Sortable headers (server-side, so the order spans every page): a click
  // sorts ascending, a second click descending; the order is in the address.
  const sortKey = () => filter.sort.replace(/^-/, '') || 'created';
  const sortDesc = () => (filter.sort ? filter.sort.startsWith('-') : true);
  const th = (label, key, cls = '') => {
    if (!key) return h('th', { class: cls }, label);
    const btn = h('button', { type: 'button', class: 'sort', 'data-sort': key, title: `sort by ${label}` }, label, h('span', { class: 'arrow' }));
    btn.addEventListener('click', () => {
      const same = sortKey() === key;
      const desc = same ? !sortDesc() : key === 'created';
      filter.sort = key === 'created' && desc ? '' : `${desc ? '-' : ''}${key}`;
      applyFilters();
    });
    return h('th', { class: cls, 'data-sort-key': key }, btn);
  };
  const headRow = h('tr', null,
    h('th', { title: 'select to compare' }, ''),
    th('Name', 'name'), th('Problem', 'problem', 'col-opt'), th('Status', 'status'),
    th('Iter.', 'iteration', 'num'), th('Cost (kg)', null, 'num col-opt'),
    th('|ψ|', null, 'num col-opt'), th('Γ', null, 'num col-opt'),
    th('Mass (kg)', 'mass_kg', 'num'), th('Max Q (Pa)', 'max_q_pa', 'num'),
    th('Created', 'created'), th('Owner', null), th('Tags', null), th('Study', null, 'col-opt'));
  const showSort = () => {
    $$('th[data-sort-key]', headRow).forEach((c) => {
      const on = c.dataset.sortKey === sortKey();
      c.setAttribute('aria-sort', on ? (sortDesc() ? 'descending' : 'ascending') : 'none');
      $('.arrow', c).textContent = on ? (sortDesc() ? ' ▼' : ' ▲') : '';
    });
  };
  const table = h('table', { class: 'jobs', id: 'jobs-table' }, h('thead', null, headRow), tbody);
  const pager = h('div', { class: 'pager' });
  app.append(h('div', { class: 'panel table-scroll', style: { padding: '0' } }, table), pager);

  /** Live columns; a running job's mass and max Q are its latest iterate's. */
  function progressCells(tr, p, job) {
    const c = tr.cells;
    c[4].textContent = p && isNum(p.iteration) ? String(p.iteration) : '–';
    c[5].textContent = p ? fmt(p.cost, 1) : '–';
    c[6].textContent = p ? sci(p.psi_norm) : '–';
    c[7].textContent = p ? sci(p.gamma) : '–';
    const live = !isNum(job.mass_kg) && !isTerminal(job.status) && p;
    c[8].textContent = fmt(isNum(job.mass_kg) ? job.mass_kg : (live ? p.mass_kg : null), 1);
    c[9].textContent = fmt(isNum(job.max_q_pa) ? job.max_q_pa : (live ? p.max_q_pa : null), 1);
    c[8].classList.toggle('live-val', !!live);
    c[9].classList.toggle('live-val', !!live);
    if (live) { c[8].title = 'latest iterate (running)'; c[9].title = 'latest iterate (running)'; }
    const phase = job.status === 'running' ? ((p && p.phase) || job.phase || 'first_guess') : null;
    const ph = $('.phase', c[3]);
    if (ph) ph.textContent = phase ? phaseText(phase) : '';
  }
  function fillRow(tr, job) {
    tr.dataset.status = job.status;
    tr.cells[3].replaceChildren(badge(job.status), h('span', { class: 'phase small muted' }));
    progressCells(tr, job.progress, job);
    if (job.owner !== undefined) tr.cells[11].textContent = job.owner;
    if (job.tags !== undefined) tr.cells[12].replaceChildren(tagChips(job.tags));
  }
  function makeRow(job) {
    const cb = h('input', { type: 'checkbox', 'aria-label': `select ${jobLabel(job)}`, class: 'pick' });
    cb.checked = selected.has(job.id);
    cb.addEventListener('change', () => {
      if (cb.checked) selected.add(job.id); else selected.delete(job.id);
      updateCompare();
    });
    const tr = h('tr', { 'data-id': job.id },
      h('td', null, cb),
      h('td', { class: 'name' }, h('a', { href: `/jobs/${encodeURIComponent(job.id)}` }, jobLabel(job)),
        // The problem column is hidden on narrow screens: a 3-DOF job says so by its name.
        job.problem === 'entry_3dof' ? h('span', { class: 'kind-3dof', title: 'entry_3dof: 3-DOF entry over a round, rotating planet' }, '3-DOF') : null,
        h('span', { class: 'id' }, shortId(job.id))),
      h('td', { class: 'col-opt' }, job.problem),
      h('td', { class: 'status-cell' }),
      h('td', { class: 'num' }), h('td', { class: 'num col-opt' }), h('td', { class: 'num col-opt' }), h('td', { class: 'num col-opt' }),
      h('td', { class: 'num' }), h('td', { class: 'num' }),
      h('td', { title: job.created_at, class: 'small when' }, when(job.created_at)),
      h('td', { class: 'owner small' }), h('td', { class: 'tags-cell' }),
      h('td', { class: 'study-cell small col-opt' }, job.study_id
        ? h('a', { href: `/studies/${encodeURIComponent(job.study_id)}`, title: `point ${job.study_index} of study ${job.study_id}` }, shortId(job.study_id)) : ''));
    fillRow(tr, job);
    if (job.study_id) nameStudyPoint(tr, job);
    return tr;
  }
  /** A study point's short name ("Qmax 600 Pa · Table 6-3"); its full name is the title. */
  async function nameStudyPoint(tr, job) {
    const st = await studyOf(job.study_id);
    if (!st) return;
    const a = $('td.name a', tr);
    a.textContent = displayName(job, st);
    a.title = jobLabel(job);
    const sc = $('td.study-cell a', tr);
    if (sc) sc.textContent = jobLabel(st);
  }
  function updateCompare() {
    compareBtn.disabled = selected.size < 2 || selected.size > ENUMS.max_compare;
    compareBtn.textContent = selected.size ? `Compare selected (${selected.size})` : 'Compare selected';
  }

  let loading = null;
  async function reload() {
    if (loading) { loading.again = true; return; }
    loading = { again: false };
    try {
      const q = apiQuery();
      q.set('limit', String(PAGE_SIZE));
      q.set('offset', String(filter.offset));
      const data = await api(`/v1/jobs?${q}`);
      total = data.total;
      // Reuse the rows already shown (keeps their nodes, checkboxes, focus).
      const old = new Map(rows);
      rows.clear();
      const trs = data.jobs.map((j) => {
        const prev = old.get(j.id);
        const tr = prev ? prev.tr : makeRow(j);
        if (prev) fillRow(tr, j);
        rows.set(j.id, { tr, job: j });
        return tr;
      });
      if (!trs.length) {
        trs.push(h('tr', null, h('td', { colspan: 14, class: 'empty' },
          total ? 'No jobs on this page.' : (filter.status || filter.problem || filter.name || filter.q || filter.owner || filter.tags.length
            ? 'No job matches these filters.' : 'No jobs yet. Submit a case with “New job”.'))));
      }
      tbody.replaceChildren(...trs);
      showSort();
      count.textContent = `${total} job${total === 1 ? '' : 's'}`;
      const from = total ? filter.offset + 1 : 0;
      const to = Math.min(filter.offset + PAGE_SIZE, total);
      pager.replaceChildren(h('span', null, `showing ${from}–${to} of ${total}`),
        h('span', null,
          h('button', { disabled: filter.offset === 0, onclick: () => { filter.offset = Math.max(0, filter.offset - PAGE_SIZE); reload(); } }, '← newer'),
          ' ',
          h('button', { disabled: to >= total, onclick: () => { filter.offset += PAGE_SIZE; reload(); } }, 'older →')));
      app.dataset.loaded = '1';
    } catch (e) {
      tbody.replaceChildren(h('tr', null, h('td', { colspan: 14, class: 'empty' }, `Could not load jobs: ${e.message}`)));
    } finally {
      const again = loading.again;
      loading = null;
      if (again) reload();
    }
  }
  const reloadSoon = debounce(reload, 200);

  async function refreshRow(id) {
    try {
      const j = await api(`/v1/jobs/${encodeURIComponent(id)}`);
      const r = rows.get(id);
      if (!r) return;
      if ((filter.status && j.status !== filter.status)) { reloadSoon(); return; }
      r.job = j;
      fillRow(r.tr, j);
    } catch (_) { reloadSoon(); }
  }

  // Live: one SSE stream for the whole list; polling only if it fails for good.
  follow('/dashboard/events', {
    onPoll: () => every(4000, reload),
    on: {
      hello: () => reload(),
      job: (d) => {
        const r = rows.get(d.id);
        if (!r) { reloadSoon(); return; }
        if (filter.status && filter.status !== d.status) { reloadSoon(); return; }
        r.job.status = d.status;
        fillRow(r.tr, r.job);
        if (isTerminal(d.status)) refreshRow(d.id);
      },
      progress: (d) => {
        const r = rows.get(d.id);
        if (!r) return;
        r.job.progress = d;
        if (r.job.status === 'queued') { r.job.status = 'running'; fillRow(r.tr, r.job); }
        progressCells(r.tr, d, r.job);
      },
      resync: () => reloadSoon(),
    },
  });
  if (channel) channel.onmessage = () => reloadSoon();
  reload();
}
