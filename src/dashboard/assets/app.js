// edlopt dashboard. Plain JS, no build step; talks to the JSON API at /v1 and
// draws no charts itself: every figure is an SVG drawn by the server
// (plotters) at /dashboard/plots/... and /dashboard/compare/...
'use strict';

(() => {
  // The palette comes in a <meta> (the CSP allows no inline script).
  const SERVER_PALETTE = (() => {
    try { return JSON.parse(document.querySelector('meta[name="edlopt-palette"]').content); } catch (_) { return null; }
  })();
  const PALETTE = SERVER_PALETTE && SERVER_PALETTE.length
    ? SERVER_PALETTE
    : ['#1F77B4', '#FF7F0E', '#2CA02C', '#D62728', '#9467BD', '#8C564B', '#E377C2', '#7F7F7F', '#BCBD22', '#17BECF'];
  const STATUSES = ['queued', 'running', 'converged', 'stalled', 'infeasible', 'diverged', 'out_of_model', 'cancelled', 'failed'];
  const PROBLEMS = ['glide', 'glide_parachute'];
  // The thesis' appendix set, in page order; velocity (vx | vy) spans the row.
  const FIGURES = [
    { slug: 'altitude', title: 'Altitude vs range' },
    { slug: 'q', title: 'Dynamic pressure vs time' },
    { slug: 'velocity', title: 'Velocity components vs time: vx (left), vy (right)', wide: true },
    { slug: 'alpha', title: 'Angle of attack vs time' },
    { slug: 'mach', title: 'Mach number vs time' },
    { slug: 'pitch', title: 'Pitch angle vs time' },
    { slug: 'gamma', title: 'Flight-path angle vs time' },
  ];
  const PAGE_SIZE = 50;
  const MAX_COMPARE = 10;
  const isTerminal = (s) => s !== 'queued' && s !== 'running';
  const channel = ('BroadcastChannel' in window) ? new BroadcastChannel('edlopt') : null;

  // ---------- small helpers ----------
  const $ = (sel, root = document) => root.querySelector(sel);
  const $$ = (sel, root = document) => Array.from(root.querySelectorAll(sel));

  /** Element builder: h('td', {class: 'num'}, 'text', child, ...). */
  function h(tag, attrs, ...children) {
    const el = document.createElement(tag);
    if (attrs) {
      for (const [k, v] of Object.entries(attrs)) {
        if (v === null || v === undefined || v === false) continue;
        if (k === 'class') el.className = v;
        else if (k === 'dataset') Object.assign(el.dataset, v);
        else if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
        else if (k === 'style' && typeof v === 'object') Object.assign(el.style, v);
        else if (v === true) el.setAttribute(k, '');
        else el.setAttribute(k, String(v));
      }
    }
    for (const c of children.flat()) {
      if (c === null || c === undefined || c === false) continue;
      el.append(c instanceof Node ? c : document.createTextNode(String(c)));
    }
    return el;
  }

  /** Send the visitor to the sign-in page, coming back here afterwards. */
  function toSignIn() {
    if (location.pathname === '/signin') return;
    location.href = `/signin?next=${encodeURIComponent(location.pathname + location.search)}`;
  }

  async function api(path, opts = {}) {
    // Same-origin fetches carry the HttpOnly session cookie; the browser adds
    // the Origin header the server's CSRF check wants on POST/PATCH/DELETE.
    const r = await fetch(path, { cache: 'no-store', credentials: 'same-origin', ...opts });
    const ct = r.headers.get('content-type') || '';
    const body = ct.includes('json') ? await r.json().catch(() => null) : await r.text();
    if (r.status === 401 && !opts.noRedirect) toSignIn();
    if (!r.ok) {
      const e = new Error((body && body.message) || `${r.status} ${r.statusText}`);
      e.status = r.status;
      e.body = body;
      throw e;
    }
    return body;
  }

  const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
  function fmt(v, digits = 1) {
    if (!isNum(v)) return '–';
    if (Math.abs(v) < 0.5 * 10 ** -digits) v = 0;
    return v.toLocaleString('en-GB', { minimumFractionDigits: digits, maximumFractionDigits: digits });
  }
  function sci(v) {
    if (!isNum(v)) return '–';
    if (v === 0) return '0';
    const a = Math.abs(v);
    return (a >= 0.01 && a < 10000) ? v.toPrecision(3) : v.toExponential(2);
  }
  function when(iso) {
    if (!iso) return '–';
    const d = new Date(iso);
    if (Number.isNaN(d.getTime())) return iso;
    const today = new Date();
    const time = d.toLocaleTimeString('en-GB', { hour12: false });
    if (d.toDateString() === today.toDateString()) return time;
    return `${d.toLocaleDateString('en-GB', { day: '2-digit', month: 'short' })} ${time}`;
  }
  function duration(a, b) {
    if (!a || !b) return '–';
    const s = (new Date(b) - new Date(a)) / 1000;
    if (!Number.isFinite(s)) return '–';
    if (s < 60) return `${s.toFixed(1)} s`;
    return `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
  }
  const shortId = (id) => String(id).slice(0, 8);
  const jobLabel = (j) => (j.name && j.name.trim()) ? j.name : shortId(j.id);
  const badge = (status) => h('span', { class: `badge st-${status}`, 'data-status': status }, status.replace(/_/g, ' '));
  const swatch = (i) => h('span', { class: 'swatch', style: { background: PALETTE[i % PALETTE.length] } });

  function setLive(state, text) {
    const el = $('#live');
    if (!el) return;
    el.classList.remove('hidden');
    el.classList.toggle('on', state === 'on');
    el.classList.toggle('poll', state === 'poll');
    $('#live-text').textContent = text;
  }

  /** Call fn at most once per `ms`, with a trailing call. */
  function throttle(fn, ms) {
    let last = 0;
    let timer = null;
    return function throttled() {
      const now = Date.now();
      const wait = last + ms - now;
      if (wait <= 0) {
        last = now;
        fn();
      } else if (!timer) {
        timer = setTimeout(() => { timer = null; last = Date.now(); fn(); }, wait);
      }
    };
  }
  function debounce(fn, ms) {
    let t = null;
    return (...args) => { clearTimeout(t); t = setTimeout(() => fn(...args), ms); };
  }

  /** Fetch an SVG figure and put it inline into `box` (so its paths are in the DOM). */
  async function loadPlot(box, url) {
    if (box.dataset.busy === '1') { box.dataset.again = '1'; return; }
    box.dataset.busy = '1';
    if (!box.firstChild) box.dataset.state = 'loading';
    try {
      const r = await fetch(url, { cache: 'no-store' });
      const text = await r.text();
      if (text.trim().startsWith('<svg')) {
        box.innerHTML = text;
      } else {
        box.textContent = text;
      }
      box.dataset.state = r.ok ? 'ok' : (r.status === 409 ? 'pending' : 'error');
    } catch (e) {
      box.dataset.state = 'error';
      box.textContent = `figure failed to load: ${e.message}`;
    } finally {
      box.dataset.busy = '0';
      if (box.dataset.again === '1') {
        box.dataset.again = '0';
        loadPlot(box, url);
      }
    }
  }

  function figureCard(title, url, { wide = false, figure = '' } = {}) {
    const box = h('div', { class: 'plot', 'data-figure': figure, 'data-state': 'loading' });
    const card = h('section', { class: `fig${wide ? ' wide' : ''}` },
      h('div', { class: 'fig-head' }, h('h2', null, title),
        h('a', { href: url, target: '_blank', rel: 'noopener', title: 'open the SVG on its own' }, 'SVG ↗')),
      box);
    return { card, box };
  }

  function notice(text, kind = '') {
    return h('div', { class: `notice ${kind}` }, text);
  }

  function kvTable(rows) {
    return h('table', { class: 'kv' }, h('tbody', null,
      rows.filter(Boolean).map(([k, v, cls]) => h('tr', null, h('th', null, k), h('td', { class: cls || '' }, v)))));
  }

  // ---------- identity (issue 13) ----------
  /** {name, role, auth} of the signed-in token (or local/admin with auth off). */
  let ME = { name: '', role: 'viewer', auth: 'on' };
  const RANK = { viewer: 0, editor: 1, admin: 2 };
  const canSubmit = () => RANK[ME.role] >= 1;
  const mayEdit = (job) => ME.role === 'admin' || (ME.role === 'editor' && job.owner === ME.name);
  async function loadMe() {
    ME = await api('/v1/whoami');
    const u = $('#user');
    if (ME.auth === 'on') {
      $('#whoami').replaceChildren(h('span', { class: 'who-name' }, ME.name), ' ', h('span', { class: 'muted small' }, `(${ME.role})`));
      u.classList.remove('hidden');
    }
    $$('[data-nav=submit]').forEach((a) => a.classList.toggle('hidden', !canSubmit()));
  }
  async function signOut() {
    try { await fetch('/dashboard/session', { method: 'DELETE', credentials: 'same-origin' }); } catch (_) { /* signed out anyway */ }
    location.href = '/signin';
  }

  /** A "copy link" control for the current page (a permalink). */
  function copyLink() {
    const btn = h('button', { type: 'button', id: 'copy-link', class: 'copy-link', title: 'copy a link to this view' }, 'Copy link');
    btn.dataset.url = location.href;
    btn.addEventListener('click', async () => {
      const url = location.href;
      btn.dataset.url = url;
      try {
        await navigator.clipboard.writeText(url);
        btn.textContent = '✓ Link copied';
      } catch (_) {
        // No clipboard (permissions): show the link selected for Ctrl+C.
        const inp = h('input', { class: 'copy-url', readonly: true, value: url, id: 'copy-url' });
        btn.after(inp);
        inp.select();
        btn.textContent = 'Copy the link';
      }
      setTimeout(() => { btn.textContent = 'Copy link'; }, 2500);
    });
    return btn;
  }

  /** Tag chips; a click lists the jobs (or, with `list: '/studies'`, the studies) with that tag. */
  function tagChips(tags, { onRemove = null, list = '/' } = {}) {
    const what = list === '/studies' ? 'studies' : 'jobs';
    return h('span', { class: 'tags' }, (tags || []).map((t) => h('span', { class: 'tag', 'data-tag': t },
      h('a', { href: `${list}?tag=${encodeURIComponent(t)}`, title: `${what} tagged ${t}` }, t),
      onRemove ? h('button', { type: 'button', class: 'tag-x', title: `remove ${t}`, onclick: () => onRemove(t) }, '×') : null)));
  }

  // ---------- sanitised markdown ----------
  // Builds DOM nodes from a small markdown subset (headings, paragraphs,
  // lists, code, emphasis, links). User text only ever becomes text nodes;
  // links keep http(s), mailto and same-site targets only.
  const SAFE_URL = /^(https?:\/\/|mailto:|\/(?!\/)|#)/i;
  function mdInline(text) {
    const out = [];
    const re = /(`[^`]+`)|(\*\*[^*]+\*\*)|(\*[^*\s][^*]*\*|_[^_\s][^_]*_)|(\[[^\]]+\]\([^)\s]+\))/;
    let rest = text;
    while (rest) {
      const m = rest.match(re);
      if (!m) { out.push(rest); break; }
      if (m.index) out.push(rest.slice(0, m.index));
      const tok = m[0];
      if (m[1]) out.push(h('code', null, tok.slice(1, -1)));
      else if (m[2]) out.push(h('strong', null, mdInline(tok.slice(2, -2))));
      else if (m[3]) out.push(h('em', null, mdInline(tok.slice(1, -1))));
      else {
        const lm = tok.match(/^\[([^\]]+)\]\(([^)\s]+)\)$/);
        const url = lm[2];
        if (SAFE_URL.test(url)) out.push(h('a', { href: url, rel: 'noopener noreferrer nofollow', target: '_blank' }, mdInline(lm[1])));
        else out.push(tok);
      }
      rest = rest.slice(m.index + tok.length);
    }
    return out;
  }
  function renderMarkdown(src) {
    const root = h('div', { class: 'md' });
    const lines = String(src || '').replace(/\r\n?/g, '\n').split('\n');
    let i = 0;
    while (i < lines.length) {
      const line = lines[i];
      if (/^```/.test(line)) {
        const code = [];
        i += 1;
        while (i < lines.length && !/^```/.test(lines[i])) { code.push(lines[i]); i += 1; }
        i += 1;
        root.append(h('pre', null, h('code', null, code.join('\n'))));
        continue;
      }
      const hm = line.match(/^(#{1,4})\s+(.*)$/);
      if (hm) { root.append(h(`h${Math.min(6, hm[1].length + 2)}`, null, mdInline(hm[2]))); i += 1; continue; }
      if (/^\s*([-*+]|\d+[.)])\s+/.test(line)) {
        const ordered = /^\s*\d/.test(line);
        const list = h(ordered ? 'ol' : 'ul');
        while (i < lines.length && /^\s*([-*+]|\d+[.)])\s+/.test(lines[i])) {
          list.append(h('li', null, mdInline(lines[i].replace(/^\s*([-*+]|\d+[.)])\s+/, ''))));
          i += 1;
        }
        root.append(list);
        continue;
      }
      if (!line.trim()) { i += 1; continue; }
      const para = [];
      while (i < lines.length && lines[i].trim() && !/^(```|#{1,4}\s|\s*([-*+]|\d+[.)])\s+)/.test(lines[i])) { para.push(lines[i]); i += 1; }
      const p = h('p');
      para.forEach((l, k) => { if (k) p.append(h('br')); p.append(...mdInline(l).map((n) => (n instanceof Node ? n : document.createTextNode(n)))); });
      root.append(p);
    }
    return root;
  }

  // ---------- sign-in ----------
  function signInView() {
    const app = $('#app');
    const params = new URLSearchParams(location.search);
    const next = params.get('next');
    const safeNext = next && next.startsWith('/') && !next.startsWith('//') ? next : '/';
    const input = h('input', { type: 'password', id: 'signin-token', placeholder: 'edl_…', autocomplete: 'off', 'aria-label': 'API token', size: 60 });
    const msg = h('div', { id: 'signin-message' });
    const go = async () => {
      msg.replaceChildren();
      try {
        await api('/dashboard/session', { method: 'POST', noRedirect: true, headers: { 'content-type': 'application/json' }, body: JSON.stringify({ token: input.value.trim() }) });
        location.href = safeNext;
      } catch (e) {
        msg.replaceChildren(notice(`Sign-in failed: ${e.message}`, 'bad'));
      }
    };
    const form = h('form', { id: 'signin-form', class: 'panel' },
      h('h1', null, 'Sign in'),
      h('p', { class: 'muted' }, 'Paste an API token (edlopt token create … prints one; a new server prints the admin token and a sign-in link). The dashboard keeps an HttpOnly session cookie, never the token.'),
      h('div', { class: 'filters' }, input, h('button', { class: 'primary', type: 'submit', id: 'signin-submit' }, 'Sign in')),
      msg);
    form.addEventListener('submit', (ev) => { ev.preventDefault(); go(); });
    app.append(form);
    // The sign-in URL carries the token in the fragment (never sent to a server).
    const frag = new URLSearchParams(location.hash.slice(1));
    if (frag.get('token')) {
      input.value = frag.get('token');
      history.replaceState(null, '', location.pathname + location.search);
      go();
    } else {
      input.focus();
    }
  }

  // ---------- router ----------
  function route() {
    const p = location.pathname.replace(/\/+$/, '') || '/';
    let nav = '';
    let view;
    let m;
    if (p === '/' || p === '/dashboard') { nav = 'jobs'; view = () => jobsView(); }
    else if ((m = p.match(/^\/jobs\/([^/]+)$/))) { nav = 'jobs'; view = () => jobView(decodeURIComponent(m[1])); }
    else if (p === '/compare') { nav = 'compare'; view = () => compareView(); }
    else if (p === '/submit') { nav = 'submit'; view = () => submitView(); }
    else if (p === '/signin') { view = () => signInView(); }
    else if (window.EDLOPT_STUDIES && (p === '/studies' || p.startsWith('/studies/'))) {
      nav = 'studies';
      view = () => window.EDLOPT_STUDIES.view(p, { h, api, fmt, notice, loadPlot, figureCard, kvTable, badge, when, setLive, isTerminal, $,
        me: () => ME, mayEdit, copyLink, tagChips, annotationsPanel });
    }
    else view = () => { $('#app').append(notice('No such page.', 'bad')); };
    $$('.topbar nav a').forEach((a) => a.classList.toggle('active', a.dataset.nav === nav));
    const signOutBtn = $('#sign-out');
    if (signOutBtn) signOutBtn.addEventListener('click', signOut);
    if (p === '/signin') { view(); return; }
    loadMe().then(view, (e) => {
      if (e.status !== 401) $('#app').append(notice(`Could not reach the server: ${e.message}`, 'bad'));
    });
  }

  // ---------- jobs view ----------
  function jobsView() {
    const app = $('#app');
    const params = new URLSearchParams(location.search);
    const filter = {
      status: params.get('status') || '',
      problem: params.get('problem') || '',
      name: params.get('name') || '',
      owner: params.get('owner') || '',
      tags: params.getAll('tag').filter(Boolean),
      offset: Math.max(0, parseInt(params.get('offset') || '0', 10) || 0),
    };
    /** The filters as query parameters (the address is the permalink). */
    const filterQuery = () => {
      const q = new URLSearchParams();
      for (const k of ['status', 'problem', 'name', 'owner']) if (filter[k]) q.set(k, filter[k]);
      for (const t of filter.tags) q.append('tag', t);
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
      h('option', { value: '' }, 'all statuses'), STATUSES.map((s) => h('option', { value: s }, s.replace(/_/g, ' '))));
    const problemSel = h('select', { id: 'filter-problem', 'aria-label': 'problem' },
      h('option', { value: '' }, 'all problems'), PROBLEMS.map((s) => h('option', { value: s }, s)));
    const search = h('input', { type: 'search', id: 'filter-name', placeholder: 'search name…', 'aria-label': 'search by name' });
    statusSel.value = filter.status;
    problemSel.value = filter.problem;
    search.value = filter.name;
    const mine = h('input', { type: 'checkbox', id: 'filter-mine' });
    mine.checked = !!filter.owner && filter.owner === ME.name;
    const ownerBox = h('span', { id: 'filter-owner' });
    const tagBox = h('span', { id: 'filter-tags' });
    const showFilterChips = () => {
      ownerBox.replaceChildren(filter.owner && filter.owner !== ME.name
        ? h('span', { class: 'tag' }, `owner: ${filter.owner}`, h('button', { type: 'button', class: 'tag-x', onclick: () => { filter.owner = ''; applyFilters(); } }, '×')) : '');
      tagBox.replaceChildren(filter.tags.length ? tagChips(filter.tags, { onRemove: (t) => { filter.tags = filter.tags.filter((x) => x !== t); applyFilters(); } }) : '');
    };
    const applyFilters = () => {
      filter.status = statusSel.value;
      filter.problem = problemSel.value;
      filter.name = search.value.trim();
      if (mine.checked) filter.owner = ME.name;
      else if (filter.owner === ME.name) filter.owner = '';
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
      ME.auth === 'on' ? h('label', { class: 'inline' }, mine, 'mine') : null,
      ownerBox, tagBox));

    const tbody = h('tbody', { id: 'jobs-body' });
    const table = h('table', { class: 'jobs', id: 'jobs-table' },
      h('thead', null, h('tr', null,
        h('th', { title: 'select to compare' }, ''),
        h('th', null, 'Name'), h('th', null, 'Problem'), h('th', null, 'Status'),
        h('th', { class: 'num' }, 'Iter.'), h('th', { class: 'num' }, 'Cost (kg)'),
        h('th', { class: 'num' }, '|ψ|'), h('th', { class: 'num' }, 'Γ'),
        h('th', { class: 'num' }, 'Mass (kg)'), h('th', { class: 'num' }, 'Max Q (Pa)'),
        h('th', null, 'Created'), h('th', null, 'Owner'), h('th', null, 'Tags'))),
      tbody);
    const pager = h('div', { class: 'pager' });
    app.append(h('div', { class: 'panel', style: { padding: '0' } }, table), pager);

    function progressCells(tr, p) {
      const c = tr.cells;
      c[4].textContent = p && isNum(p.iteration) ? String(p.iteration) : '–';
      c[5].textContent = p ? fmt(p.cost, 1) : '–';
      c[6].textContent = p ? sci(p.psi_norm) : '–';
      c[7].textContent = p ? sci(p.gamma) : '–';
    }
    function fillRow(tr, job) {
      tr.dataset.status = job.status;
      tr.cells[3].replaceChildren(badge(job.status));
      progressCells(tr, job.progress);
      tr.cells[8].textContent = fmt(job.mass_kg, 1);
      tr.cells[9].textContent = fmt(job.max_q_pa, 1);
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
          h('span', { class: 'id' }, shortId(job.id))),
        h('td', null, job.problem),
        h('td', null),
        h('td', { class: 'num' }), h('td', { class: 'num' }), h('td', { class: 'num' }), h('td', { class: 'num' }),
        h('td', { class: 'num' }), h('td', { class: 'num' }),
        h('td', { title: job.created_at, class: 'small' }, when(job.created_at)),
        h('td', { class: 'owner small' }), h('td', { class: 'tags-cell' }));
      fillRow(tr, job);
      return tr;
    }
    function updateCompare() {
      compareBtn.disabled = selected.size < 2 || selected.size > MAX_COMPARE;
      compareBtn.textContent = selected.size ? `Compare selected (${selected.size})` : 'Compare selected';
    }

    let loading = null;
    async function reload() {
      if (loading) { loading.again = true; return; }
      loading = { again: false };
      try {
        const q = filterQuery();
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
          trs.push(h('tr', null, h('td', { colspan: 13, class: 'empty' },
            total ? 'No jobs on this page.' : (filter.status || filter.problem || filter.name || filter.owner || filter.tags.length
              ? 'No job matches these filters.' : 'No jobs yet. Submit a case with “New job”.'))));
        }
        tbody.replaceChildren(...trs);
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
        tbody.replaceChildren(h('tr', null, h('td', { colspan: 13, class: 'empty' }, `Could not load jobs: ${e.message}`)));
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
    let pollTimer = null;
    function startPolling() {
      if (pollTimer) return;
      setLive('poll', 'polling');
      pollTimer = setInterval(reload, 4000);
    }
    if ('EventSource' in window) {
      const es = new EventSource('/dashboard/events');
      let failures = 0;
      es.addEventListener('hello', () => { failures = 0; setLive('on', 'live'); reload(); });
      es.addEventListener('job', (ev) => {
        const d = JSON.parse(ev.data);
        const r = rows.get(d.id);
        if (!r) { reloadSoon(); return; }
        if (filter.status && filter.status !== d.status) { reloadSoon(); return; }
        r.job.status = d.status;
        fillRow(r.tr, r.job);
        if (isTerminal(d.status)) refreshRow(d.id);
      });
      es.addEventListener('progress', (ev) => {
        const d = JSON.parse(ev.data);
        const r = rows.get(d.id);
        if (!r) return;
        r.job.progress = d;
        if (r.job.status === 'queued') { r.job.status = 'running'; fillRow(r.tr, r.job); }
        progressCells(r.tr, d);
      });
      es.addEventListener('resync', reloadSoon);
      es.onerror = () => {
        failures += 1;
        if (es.readyState === EventSource.CLOSED || failures > 5) {
          es.close();
          startPolling();
        } else {
          setLive('off', 'reconnecting…');
        }
      };
    } else {
      startPolling();
    }
    if (channel) channel.onmessage = () => reloadSoon();
    reload();
  }

  // ---------- job view ----------
  function caseGlance(c) {
    const rows = [['x', 'x_m', 'm'], ['y', 'y_m', 'm'], ['vx', 'vx_mps', 'm/s'], ['vy', 'vy_mps', 'm/s']];
    const states = h('table', { class: 'grid small' },
      h('thead', null, h('tr', null, h('th', null, ''), h('th', { class: 'num' }, 'landing (t = 0)'), h('th', { class: 'num' }, 'entry target'))),
      h('tbody', null, rows.map(([n, k, u]) => h('tr', null, h('th', null, `${n} (${u})`),
        h('td', { class: 'num' }, fmt(c.landing && c.landing[k], 2)),
        h('td', { class: 'num' }, k === 'vy_mps' ? h('span', { class: 'muted', title: 'not constrained' }, fmt(c.entry && c.entry[k], 2)) : fmt(c.entry && c.entry[k], 2))))));
    const d = c.design || {};
    const chute = c.problem === 'glide_parachute';
    const fixed = (d.fixed || []);
    const w = c.wind || {};
    const k = c.constraints || {};
    const s = c.solver || {};
    const solverRows = Object.entries(s).filter(([, v]) => v !== null && v !== undefined)
      .map(([key, v]) => [key, typeof v === 'number' ? String(v) : String(v)]);
    const design = [
      ['cone half-angle δc (deg)', `${fmt(d.cone_half_angle_deg, 2)}${fixed.includes('cone_half_angle_deg') ? ' (fixed)' : ''}`],
      chute && ['parachute diameter D0 (m)', `${fmt(d.parachute_diameter_m, 2)}${fixed.includes('parachute_diameter_m') ? ' (fixed)' : ''}`],
      chute && ['switch time ts (s)', `${fmt(d.switch_time_s, 2)}${fixed.includes('switch_time_s') ? ' (fixed)' : ''}`],
    ];
    const cons = [
      ['Q bound, glide (Pa)', isNum(k.q_max_pa) ? fmt(k.q_max_pa, 0) : 'none'],
      isNum(k.q_weight) && ['K_Q', String(k.q_weight)],
      chute && ['Q bound, parachute (Pa)', isNum(k.q_max_parachute_pa) ? fmt(k.q_max_parachute_pa, 0) : 'none'],
      chute && isNum(k.q_weight_parachute) && ['K_Qp', String(k.q_weight_parachute)],
      ['|α| bound (deg)', fmt(k.alpha_max_deg, 0)],
    ];
    const ws = c.warm_start && c.warm_start.job_id;
    return h('div', null,
      kvTable([['problem', chute ? 'glide + parachute (ch. 6)' : 'glide (ch. 5)'],
        ['wind', w.profile === 'none' || !w.profile ? 'none' : `${w.profile.replace(/_/g, ' ')} × ${w.scale}, ${w.direction}`],
        ws && ['warm start', h('a', { href: `/jobs/${encodeURIComponent(ws)}` }, shortId(ws))],
        c.control && c.control.alpha_deg && ['α guess', `${c.control.alpha_deg.length} points`]]),
      h('h3', null, 'Boundary states'), states,
      h('h3', null, 'Design guess'), kvTable(design),
      h('h3', null, 'Constraints'), kvTable(cons),
      solverRows.length ? [h('h3', null, 'Solver'), kvTable(solverRows)] : null,
      h('details', { style: { marginTop: '10px' } }, h('summary', { class: 'small muted' }, 'case JSON'),
        h('pre', { class: 'mono small', style: { overflow: 'auto', maxHeight: '320px' } }, JSON.stringify(c, null, 2))));
  }

  function resultPanel(job, rs) {
    const m = rs.mass_kg || {};
    const d = rs.design || {};
    const cv = rs.constraint_violation || {};
    const chute = isNum(d.parachute_diameter_m);
    const parts = [
      ['aeroshell', m.aeroshell, PALETTE[0]],
      ['parachute', m.parachute, PALETTE[1]],
      [chute ? 'lander' : 'payload', m.lander_or_payload, PALETTE[7]],
    ].filter(([, v]) => isNum(v) && v > 0);
    const totalParts = parts.reduce((a, [, v]) => a + v, 0) || 1;
    const bar = h('div', { class: 'massbar', title: 'mass breakdown' },
      parts.map(([n, v, col]) => h('span', { title: `${n}: ${fmt(v, 1)} kg`, style: { width: `${(100 * v / totalParts).toFixed(2)}%`, background: col } })));
    const sw = (col) => h('span', { class: 'swatch', style: { background: col } });
    const active = (rs.active_bounds && rs.active_bounds.design) || [];
    return h('div', { class: 'panel', id: 'result-panel' },
      h('div', { class: 'page-head', style: { marginBottom: '6px' } }, h('h2', { style: { margin: 0 } }, 'Result'), badge(rs.status),
        h('span', { class: 'sub' }, rs.stop_reason || '')),
      h('div', { class: 'result-grid' },
        h('div', null,
          h('h3', null, 'Final design'),
          kvTable([
            ['cone half-angle δc (deg)', fmt(d.cone_half_angle_deg, 3), 'num'],
            chute && ['parachute diameter D0 (m)', fmt(d.parachute_diameter_m, 3), 'num'],
            isNum(d.switch_time_s) && ['deployment time ts (s)', fmt(d.switch_time_s, 2), 'num'],
            active.length && ['active bounds', active.join(', ')],
          ])),
        h('div', null,
          h('h3', null, 'Mass breakdown'),
          bar,
          kvTable([
            ['total (kg)', h('b', null, fmt(m.total, 2)), 'num'],
            [h('span', null, sw(PALETTE[0]), 'aeroshell (kg)'), fmt(m.aeroshell, 2), 'num'],
            chute && [h('span', null, sw(PALETTE[1]), 'parachute (kg)'), fmt(m.parachute, 2), 'num'],
            [h('span', null, sw(PALETTE[7]), chute ? 'lander (kg)' : 'payload (kg)'), fmt(m.lander_or_payload, 2), 'num'],
          ])),
        h('div', null,
          h('h3', null, 'Solution'),
          kvTable([
            ['iterations', String(rs.iterations), 'num'],
            ['cost J (kg)', fmt(rs.cost, 3), 'num'],
            ['penalty (kg)', fmt(rs.penalty, 3), 'num'],
            ['Γ', sci(rs.gamma), 'num'],
            ['max Q (Pa)', fmt(rs.max_q_pa, 1), 'num'],
            ['flight time (s)', fmt(rs.flight_time_s, 2), 'num'],
            rs.solver && ['step (s)', String(rs.solver.step_s), 'num'],
          ])),
        h('div', null,
          h('h3', null, 'Entry-state error ψ'),
          kvTable([
            ['x (m)', fmt(cv.x_m, 3), 'num'],
            ['y (m)', fmt(cv.y_m, 3), 'num'],
            ['vx (m/s)', fmt(cv.vx_mps, 4), 'num'],
          ]))));
  }

  /**
   * Tags (chips) and the markdown note of a job or (`kind: 'study'`) a
   * study, editable by whoever may. One panel for both resources.
   */
  function annotationsPanel(job, editable, onSaved, kind = 'job') {
    const enc = encodeURIComponent(job.id);
    const base = kind === 'study' ? `/v1/studies/${enc}` : `/v1/jobs/${enc}`;
    const list = kind === 'study' ? '/studies' : '/';
    const panel = h('div', { class: 'panel', id: 'annotations' });
    const msg = h('div', { id: 'annotations-message' });
    async function save(patch) {
      try {
        const a = await api(base, { method: 'PATCH', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ ...patch, version: job.annotation_version }) });
        onSaved(a);
        msg.replaceChildren();
        draw();
        return true;
      } catch (e) {
        if (e.status === 409 && e.body && e.body.current) {
          onSaved(e.body.current);
          draw();
          msg.replaceChildren(notice('Someone else changed these annotations meanwhile: this is their version; apply your change again.', 'bad'));
        } else {
          msg.replaceChildren(notice(`Not saved: ${e.body && e.body.field ? `${e.body.field}: ` : ''}${e.message}`, 'bad'));
        }
        return false;
      }
    }
    function draw() {
      const tags = tagChips(job.tags, editable ? { list, onRemove: (t) => save({ tags: job.tags.filter((x) => x !== t) }) } : { list });
      tags.id = `${kind}-tags`;
      const addTag = editable ? h('form', { id: 'tag-form', class: 'inline-form' },
        h('input', { id: 'tag-input', placeholder: 'add tag…', size: 12, 'aria-label': 'add a tag', maxlength: 64 }),
        h('button', { type: 'submit' }, '+')) : null;
      if (addTag) {
        addTag.addEventListener('submit', (ev) => {
          ev.preventDefault();
          const v = $('#tag-input', addTag).value.trim();
          if (v) save({ tags: [...job.tags, v] });
        });
      }
      const note = renderMarkdown(job.note);
      note.id = `${kind}-note`;
      if (!job.note) note.append(h('p', { class: 'muted' }, 'No note.'));
      const editBtn = editable ? h('button', { type: 'button', id: 'edit-note' }, '✎ Edit note') : null;
      if (editBtn) {
        editBtn.addEventListener('click', () => {
          const ta = h('textarea', { id: 'note-input', rows: 8, class: 'mono small', 'aria-label': 'note (markdown)' });
          ta.value = job.note;
          const saveBtn = h('button', { type: 'button', class: 'primary', id: 'save-note' }, 'Save note');
          saveBtn.addEventListener('click', () => save({ note: ta.value }));
          const cancel = h('button', { type: 'button', onclick: draw }, 'Cancel');
          note.replaceWith(h('div', { id: 'note-editor' }, ta, h('div', null, saveBtn, ' ', cancel, h('span', { class: 'muted small' }, ' markdown: # heading, **bold**, *italic*, `code`, - list, [link](address)'))));
          editBtn.remove();
          ta.focus();
        });
      }
      panel.replaceChildren(...[h('h2', null, 'Tags and note'),
        h('div', { class: 'tag-row' }, tags, addTag), note, editBtn, msg,
        h('p', { class: 'small muted' }, h('a', { href: `${base}/history`, target: '_blank', rel: 'noopener' }, 'history (who did what)'))].filter(Boolean));
    }
    draw();
    return panel;
  }

  async function jobView(id) {
    const app = $('#app');
    const enc = encodeURIComponent(id);
    let job;
    try {
      job = await api(`/v1/jobs/${enc}`);
    } catch (e) {
      app.append(notice(e.status === 404 ? `No job with id ${id}.` : `Could not load the job: ${e.message}`, 'bad'));
      return;
    }
    document.title = `${jobLabel(job)} · edlopt`;
    const statusBox = h('span', { id: 'job-status' }, badge(job.status));
    const editable = mayEdit(job);
    const cancelBtn = h('button', { class: `danger${editable ? '' : ' hidden'}`, id: 'cancel-job', onclick: async () => {
      cancelBtn.disabled = true;
      try { await api(`/v1/jobs/${enc}/cancel`, { method: 'POST' }); } catch (e) { msgs.replaceChildren(notice(`Cancel failed: ${e.message}`, 'bad')); cancelBtn.disabled = false; }
    } }, '■ Cancel');
    const dl = (href, text, name) => h('a', { class: 'btn', href, download: name }, '↓ ', text);
    const downloads = h('div', { class: 'downloads', id: 'downloads' },
      dl(`/v1/jobs/${enc}/result`, 'result JSON', `edlopt-${shortId(id)}-result.json`),
      dl(`/v1/jobs/${enc}/trajectory`, 'trajectory CSV', `edlopt-${shortId(id)}-trajectory.csv`),
      dl(`/v1/jobs/${enc}/iterations?format=csv`, 'iterations CSV', `edlopt-${shortId(id)}-iterations.csv`),
      dl(`/v1/jobs/${enc}/export`, 'bundle (edlopt-bundle/1)', `edlopt-${shortId(id)}.edlopt-bundle.json`));
    // Delete: a second click confirms.
    const deleteBtn = h('button', { class: `danger${editable ? '' : ' hidden'}`, id: 'delete-job', onclick: async () => {
      if (deleteBtn.dataset.armed !== '1') {
        deleteBtn.dataset.armed = '1';
        deleteBtn.textContent = 'Confirm delete';
        setTimeout(() => { deleteBtn.dataset.armed = '0'; deleteBtn.textContent = 'Delete'; }, 4000);
        return;
      }
      try {
        await api(`/v1/jobs/${enc}`, { method: 'DELETE' });
        location.href = '/';
      } catch (e) { msgs.replaceChildren(notice(`Delete failed: ${e.message}`, 'bad')); }
    } }, 'Delete');
    app.append(h('div', { class: 'page-head' },
      h('h1', { id: 'job-name' }, jobLabel(job)), statusBox,
      h('span', { class: 'sub mono', title: 'job id' }, id),
      h('span', { class: 'sub', id: 'job-owner', title: 'owner' }, `owner ${job.owner}`),
      job.study_id ? h('a', { class: 'study-link', id: 'job-study', href: `/studies/${encodeURIComponent(job.study_id)}` },
        `point ${job.study_index} of study ${shortId(job.study_id)}`) : null,
      h('span', { class: 'spacer' }),
      copyLink(),
      cancelBtn,
      deleteBtn,
      h('a', { class: 'btn', href: `/compare?jobs=${enc}`, title: 'compare this job with others' }, 'Compare…'),
      h('a', { class: 'btn', href: `/submit?from=${enc}`, title: 'edit this case and submit it as a new job' }, 'Edit as new')));

    const stat = (key, label, unit) => h('div', { class: 'stat' }, h('div', { class: 'k' }, label),
      h('div', { class: 'v' }, h('span', { 'data-stat': key }, '–'), unit ? h('span', { class: 'u' }, unit) : null));
    const stats = h('div', { class: 'stats' },
      stat('iteration', 'iteration'), stat('cost', 'cost J', 'kg'), stat('psi_norm', '|ψ| (scaled)'),
      stat('gamma', 'Γ'), stat('max_q_pa', 'max Q', 'Pa'));
    const msgs = h('div', { id: 'job-messages' });
    const conv = figureCard('Convergence: cost, |ψ| and Γ per iteration', `/dashboard/plots/${enc}/convergence.svg`, { figure: 'convergence' });
    const resultBox = h('div', { id: 'result' });
    const figs = h('div', { class: 'figs', id: 'figures' });
    const times = h('div', { id: 'job-times' });
    const notes = annotationsPanel(job, editable, (j) => { job.tags = j.tags; job.note = j.note; job.annotation_version = j.annotation_version; });
    const side = h('aside', { class: 'job-side' },
      notes,
      h('div', { class: 'panel' }, h('h2', null, 'Case at a glance'), caseGlance(job.case)),
      h('div', { class: 'panel' }, h('h2', null, 'Run'), times, h('h3', null, 'Downloads'), downloads));
    conv.card.classList.add('wide');
    const mainCol = h('div', { class: 'job-main' }, stats, msgs, conv.card, resultBox);
    app.append(h('div', { class: 'job-layout' }, side, mainCol), figs);

    function setStats(p) {
      if (!p) return;
      const set = (k, v) => { const el = $(`[data-stat=${k}]`); if (el) el.textContent = v; };
      if (isNum(p.iteration)) set('iteration', String(p.iteration));
      if ('cost' in p) set('cost', fmt(p.cost, 1));
      if ('psi_norm' in p) set('psi_norm', sci(p.psi_norm));
      if ('gamma' in p) set('gamma', sci(p.gamma));
      if (isNum(p.max_q_pa)) set('max_q_pa', fmt(p.max_q_pa, 1));
    }
    function setTimes(j) {
      times.replaceChildren(kvTable([
        ['created', h('span', { title: j.created_at }, when(j.created_at))],
        ['started', h('span', { title: j.started_at || '' }, when(j.started_at))],
        ['finished', h('span', { title: j.finished_at || '' }, when(j.finished_at))],
        ['solve time', duration(j.started_at, j.finished_at)],
        j.attempts > 1 && ['attempts', String(j.attempts)],
      ]));
    }
    function setStatus(s) {
      job.status = s;
      statusBox.replaceChildren(badge(s));
      cancelBtn.classList.toggle('hidden', isTerminal(s) || !editable);
    }
    const hasResult = () => !!job.result_summary;
    function setDownloads() {
      $$('a', downloads).forEach((a, i) => {
        const off = (i < 2 || i === 3) && !hasResult();
        a.classList.toggle('hidden', off);
      });
    }
    const refreshConv = throttle(() => loadPlot(conv.box, conv.box.dataset.url), 1500);
    conv.box.dataset.url = `/dashboard/plots/${enc}/convergence.svg`;

    function renderFinal(j) {
      job = j;
      setStatus(j.status);
      setTimes(j);
      setDownloads();
      loadPlot(conv.box, conv.box.dataset.url);
      const rs = j.result_summary;
      if (j.error) msgs.replaceChildren(notice(`Error: ${j.error}`, 'bad'));
      if (!rs) {
        resultBox.replaceChildren(h('div', { class: 'panel' }, h('h2', null, 'Result'),
          h('p', { class: 'muted' }, `No result: the job ended as ${j.status}.`)));
        return;
      }
      setStats({ max_q_pa: rs.max_q_pa, cost: rs.cost, gamma: rs.gamma, iteration: rs.iterations });
      resultBox.replaceChildren(resultPanel(j, rs));
      figs.replaceChildren(...FIGURES.map((f) => {
        const c = figureCard(f.title, `/dashboard/plots/${enc}/${f.slug}.svg`, { figure: f.slug, wide: !!f.wide });
        loadPlot(c.box, `/dashboard/plots/${enc}/${f.slug}.svg`);
        return c.card;
      }));
      app.dataset.final = '1';
    }

    setStatus(job.status);
    setTimes(job);
    setDownloads();
    setStats(job.progress);
    loadPlot(conv.box, conv.box.dataset.url);
    if (isTerminal(job.status)) {
      renderFinal(job);
      return;
    }
    resultBox.replaceChildren(h('div', { class: 'panel' }, h('h2', null, 'Result'),
      h('p', { class: 'muted', id: 'waiting' }, job.status === 'queued' ? 'Queued: waiting for a free worker…' : 'Solving… the figures appear when the job finishes.')));

    let done = false;
    const finish = async () => {
      if (done) return;
      done = true;
      try { renderFinal(await api(`/v1/jobs/${enc}`)); } catch (e) { msgs.replaceChildren(notice(`Could not load the result: ${e.message}`, 'bad')); }
    };
    let pollTimer = null;
    const poll = () => {
      if (pollTimer) return;
      setLive('poll', 'polling');
      pollTimer = setInterval(async () => {
        try {
          const j = await api(`/v1/jobs/${enc}`);
          setStatus(j.status);
          setStats(j.progress);
          refreshConv();
          if (isTerminal(j.status)) { clearInterval(pollTimer); finish(); }
        } catch (_) { /* keep polling */ }
      }, 2000);
    };
    if (!('EventSource' in window)) { poll(); return; }
    const es = new EventSource(`/v1/jobs/${enc}/events`);
    let failures = 0;
    es.onopen = () => { failures = 0; setLive('on', 'live'); };
    es.addEventListener('progress', (ev) => {
      const p = JSON.parse(ev.data);
      if (job.status === 'queued') setStatus('running');
      setStats(p);
      refreshConv();
    });
    es.addEventListener('status', (ev) => {
      const s = JSON.parse(ev.data).status;
      setStatus(s);
      if (s === 'running') {
        const w = $('#waiting');
        if (w) w.textContent = 'Solving… the figures appear when the job finishes.';
        api(`/v1/jobs/${enc}`).then(setTimes).catch(() => {});
      }
    });
    es.addEventListener('done', () => { es.close(); setLive('on', 'finished'); finish(); });
    es.onerror = () => {
      failures += 1;
      if (done) return;
      if (es.readyState === EventSource.CLOSED || failures > 5) { es.close(); poll(); } else setLive('off', 'reconnecting…');
    };
  }

  // ---------- compare view ----------
  async function compareView() {
    const app = $('#app');
    const params = new URLSearchParams(location.search);
    let ids = (params.get('jobs') || '').split(',').map((s) => s.trim()).filter(Boolean);
    ids = ids.filter((v, i) => ids.indexOf(v) === i).slice(0, MAX_COMPARE);
    const go = (list) => { location.href = list.length ? `/compare?jobs=${list.map(encodeURIComponent).join(',')}` : '/compare'; };

    app.append(h('div', { class: 'page-head' }, h('h1', null, 'Compare runs'),
      h('span', { class: 'sub' }, 'overlay the histories of two or more finished jobs; colours are the same in every figure'),
      h('span', { class: 'spacer' }), copyLink()));

    const jobs = await Promise.all(ids.map((id) => api(`/v1/jobs/${encodeURIComponent(id)}`).catch(() => null)));
    const chips = h('div', { class: 'chips', id: 'compare-chips' }, ids.map((id, i) => {
      const j = jobs[i];
      return h('span', { class: 'chip', 'data-id': id }, swatch(i),
        j ? h('a', { href: `/jobs/${encodeURIComponent(id)}`, title: id }, jobLabel(j)) : h('span', { class: 'muted' }, `${shortId(id)} (not found)`),
        j ? h('span', { class: 'mono small muted' }, `\u00a0${shortId(id)}`) : null,
        j && !j.result_summary ? h('span', { class: 'muted small' }, ` (${j.status}, no result)`) : null,
        h('button', { style: { marginLeft: '6px', padding: '0 6px' }, title: 'remove', onclick: () => go(ids.filter((x) => x !== id)) }, '×'));
    }));

    // Picker: finished jobs to add.
    const pickerBody = h('tbody');
    const picked = new Set(ids);
    const applyBtn = h('button', { class: 'primary', id: 'compare-apply', onclick: () => go([...picked]) }, 'Show comparison');
    const pickerFilter = h('input', { type: 'search', placeholder: 'search name…' });
    const picker = h('details', { class: 'panel', open: ids.length < 2, id: 'compare-picker' },
      h('summary', null, h('b', null, ids.length < 2 ? 'Pick at least two jobs' : 'Change selection')),
      h('div', { class: 'filters', style: { marginTop: '10px' } }, pickerFilter, applyBtn),
      h('div', { class: 'picker' }, h('table', { class: 'jobs' },
        h('thead', null, h('tr', null, h('th', null, ''), h('th', null, 'Name'), h('th', null, 'Problem'), h('th', null, 'Status'),
          h('th', { class: 'num' }, 'Mass (kg)'), h('th', { class: 'num' }, 'Max Q (Pa)'), h('th', null, 'Created'))),
        pickerBody)));
    async function loadPicker() {
      const q = new URLSearchParams({ limit: '200' });
      if (pickerFilter.value.trim()) q.set('name', pickerFilter.value.trim());
      try {
        const data = await api(`/v1/jobs?${q}`);
        const list = data.jobs.filter((j) => isTerminal(j.status) && isNum(j.mass_kg));
        pickerBody.replaceChildren(...(list.length ? list.map((j) => {
          const cb = h('input', { type: 'checkbox', class: 'pick', 'data-id': j.id });
          cb.checked = picked.has(j.id);
          cb.addEventListener('change', () => { if (cb.checked) picked.add(j.id); else picked.delete(j.id); applyBtn.disabled = picked.size < 2; });
          return h('tr', null, h('td', null, cb), h('td', { class: 'name' }, jobLabel(j), h('span', { class: 'id mono small muted' }, ` ${shortId(j.id)}`)),
            h('td', null, j.problem), h('td', null, badge(j.status)), h('td', { class: 'num' }, fmt(j.mass_kg, 1)),
            h('td', { class: 'num' }, fmt(j.max_q_pa, 1)), h('td', { class: 'small', title: j.created_at }, when(j.created_at)));
        }) : [h('tr', null, h('td', { colspan: 7, class: 'empty' }, 'No finished job with a result yet.'))]));
        applyBtn.disabled = picked.size < 2;
      } catch (e) {
        pickerBody.replaceChildren(h('tr', null, h('td', { colspan: 7, class: 'empty' }, `Could not load jobs: ${e.message}`)));
      }
    }
    pickerFilter.addEventListener('input', debounce(loadPicker, 250));
    app.append(h('div', { class: 'panel' }, chips.childNodes.length ? chips : h('span', { class: 'muted' }, 'No job selected.')), picker);
    loadPicker();
    if (ids.length < 2) return;

    // Designs side by side.
    const withRes = jobs.map((j, i) => ({ j, i })).filter(({ j }) => j && j.result_summary);
    const masses = withRes.map(({ j }) => j.result_summary.mass_kg.total).filter(isNum);
    const best = masses.length ? Math.min(...masses) : null;
    const cell = (j, f) => {
      if (!j) return h('td', { class: 'muted' }, '–');
      try { const v = f(j, j.result_summary || null, j.case || {}); return v instanceof Node ? h('td', { class: 'num' }, v) : h('td', { class: 'num' }, v); } catch (_) { return h('td', { class: 'num muted' }, '–'); }
    };
    const R = (j, f) => (j.result_summary ? f(j.result_summary) : '–');
    const windText = (c) => { const w = c.wind || {}; return !w.profile || w.profile === 'none' ? 'none' : `${w.profile.replace(/_/g, ' ')} × ${w.scale} ${w.direction}`; };
    const rowsDef = [
      ['status', (j) => badge(j.status)],
      ['problem', (j) => j.problem],
      ['wind', (j, r, c) => windText(c)],
      ['Q bound glide (Pa)', (j, r, c) => (isNum(c.constraints && c.constraints.q_max_pa) ? fmt(c.constraints.q_max_pa, 0) : 'none')],
      ['Q bound parachute (Pa)', (j, r, c) => (isNum(c.constraints && c.constraints.q_max_parachute_pa) ? fmt(c.constraints.q_max_parachute_pa, 0) : '–')],
      ['cone half-angle δc (deg)', (j) => R(j, (r) => fmt(r.design.cone_half_angle_deg, 3))],
      ['parachute diameter D0 (m)', (j) => R(j, (r) => fmt(r.design.parachute_diameter_m, 3))],
      ['deployment ts (s)', (j) => R(j, (r) => fmt(r.design.switch_time_s, 2))],
      ['total mass (kg)', (j) => R(j, (r) => {
        const v = r.mass_kg.total;
        const t = fmt(v, 2);
        const unique = masses.filter((x) => x === best).length === 1;
        return best !== null && v === best && unique && masses.length > 1 ? h('b', { title: 'lightest' }, `${t} ★`) : t;
      })],
      ['aeroshell (kg)', (j) => R(j, (r) => fmt(r.mass_kg.aeroshell, 2))],
      ['parachute (kg)', (j) => R(j, (r) => fmt(r.mass_kg.parachute, 2))],
      ['lander / payload (kg)', (j) => R(j, (r) => fmt(r.mass_kg.lander_or_payload, 2))],
      ['max Q (Pa)', (j) => R(j, (r) => fmt(r.max_q_pa, 1))],
      ['flight time (s)', (j) => R(j, (r) => fmt(r.flight_time_s, 2))],
      ['iterations', (j) => R(j, (r) => String(r.iterations))],
      ['Γ', (j) => R(j, (r) => sci(r.gamma))],
    ];
    const table = h('table', { class: 'grid', id: 'compare-table' },
      h('thead', null, h('tr', null, h('th', null, ''), ids.map((id, i) => h('th', { class: 'num' }, swatch(i),
        jobs[i] ? h('a', { href: `/jobs/${encodeURIComponent(id)}` }, jobLabel(jobs[i])) : shortId(id),
        h('div', { class: 'mono small muted', style: { fontWeight: 400 } }, shortId(id)))))),
      h('tbody', null, rowsDef.map(([label, f]) => h('tr', null, h('th', null, label), ids.map((_, i) => cell(jobs[i], f))))));
    app.append(h('div', { class: 'panel', style: { overflowX: 'auto' } }, h('h2', null, 'Designs side by side'), table));

    if (withRes.length < 2) {
      app.append(notice('Fewer than two of these jobs have a result: the figures show what there is.'));
    }
    const jobsParam = ids.map(encodeURIComponent).join(',');
    const figs = h('div', { class: 'figs', id: 'figures', style: { marginTop: '14px' } }, FIGURES.map((f) => {
      const url = `/dashboard/compare/${f.slug}.svg?jobs=${jobsParam}`;
      const c = figureCard(f.title, url, { figure: f.slug, wide: !!f.wide });
      loadPlot(c.box, url);
      return c.card;
    }));
    app.append(figs);
  }

  // ---------- submit view ----------
  function flatten(v, prefix, out) {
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
  /** A stored case in CASES.md's field order, without null (default) values. */
  function tidyCase(c) {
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
  const normPath = (p) => String(p || '').replace(/\[(\d+)\]/g, '.$1').replace(/^\./, '');

  /** Character range of a field's key in the JSON text (best effort). */
  function locate(text, field) {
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

  async function submitView() {
    const app = $('#app');
    const params = new URLSearchParams(location.search);
    app.append(h('div', { class: 'page-head' }, h('h1', null, 'New job'),
      h('span', { class: 'sub' }, 'paste a case JSON, open a file, or start from an example; see CASES.md for the fields')));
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
    const fileName = h('span', { class: 'sub', id: 'file-name' });
    const form = h('form', { id: 'submit-form', class: 'panel', novalidate: true },
      h('div', { class: 'editor-tools' }, fileBtn, fileInput, fileName, exampleSel, formatBtn),
      ta,
      errBox,
      h('div', { class: 'editor-tools', style: { marginTop: '10px' } }, submitBtn, state));
    const outlineBody = h('tbody');
    const outlineMsg = h('div', { class: 'small muted', id: 'outline-msg' });
    const side = h('div', { class: 'panel' }, h('h2', null, 'Case outline'), outlineMsg,
      h('table', { class: 'outline', id: 'case-outline' }, outlineBody));
    app.append(h('div', { class: 'submit-layout' }, form, side));

    let lastError = null; // { field, rule, message }

    function outline() {
      const text = ta.value;
      ta.classList.toggle('invalid', !!lastError);
      if (!text.trim()) {
        outlineMsg.textContent = 'The fields of the case appear here as you type.';
        outlineBody.replaceChildren();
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
        return;
      }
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
        c.name = `${c.name || ''} (edited)`.trim();
        loadText(JSON.stringify(c, null, 2), `from job ${shortId(from)}`);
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
        submitBtn.disabled = false;
      }
    });
  }

  route();
})();
