// edlopt dashboard. Plain JS, no build step; talks to the JSON API at /v1.
// The job and compare pages draw their figures in the browser from the stored
// series (figures.js on charts.js on the vendored uPlot); the server-drawn
// SVGs at /dashboard/plots/... stay as permalinks and exports, and the study
// pages (studies.js) show them inline.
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
  const PROBLEMS = ['glide', 'glide_parachute', 'glide_parachute_powered'];
  const FIG = window.EDLOPT_FIGURES;
  const PHASE_TEXT = { first_guess: 'first guess', constraint: 'constraint phase', cost: 'cost phase' };
  // Statuses whose result carries a flown trajectory worth plotting.
  const NO_TRAJECTORY = ['out_of_model', 'failed'];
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
  /** A value in thousands (J/m² to kJ/m², N to kN); null stays null. */
  const kilo = (v) => (isNum(v) ? v / 1000 : null);
  function sci(v) {
    if (!isNum(v)) return '–';
    if (v === 0) return '0';
    const a = Math.abs(v);
    return (a >= 0.01 && a < 10000) ? v.toPrecision(3) : v.toExponential(2);
  }
  /** A time in the browser's zone, with the zone named (the ISO time is the title). */
  function when(iso) {
    if (!iso) return '–';
    const d = new Date(iso);
    if (Number.isNaN(d.getTime())) return iso;
    const today = new Date();
    const time = d.toLocaleTimeString('en-GB', { hour12: false, timeZoneName: 'short' });
    if (d.toDateString() === today.toDateString()) return time;
    return `${d.toLocaleDateString('en-GB', { day: '2-digit', month: 'short' })} ${time}`;
  }
  function seconds(s) {
    if (!Number.isFinite(s) || s < 0) return '–';
    if (s < 60) return `${s.toFixed(1)} s`;
    return `${Math.floor(s / 60)} min ${String(Math.floor(s % 60)).padStart(2, '0')} s`;
  }
  function duration(a, b) {
    if (!a || !b) return '–';
    return seconds((new Date(b) - new Date(a)) / 1000);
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

  /**
   * Whether a result's design is the case's initial guess: no iteration ran
   * (e.g. the first guess left the model) and no pre-solve moved it. A warm
   * start or a pre-solve that already met the tolerances converges with 0
   * iterations: that is an answer.
   */
  function isInitialGuess(rs) {
    return rs.iterations === 0 && !(rs.presolve_iterations > 0) && rs.status !== 'converged';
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
      if (/^\|.*\|\s*$/.test(line)) {
        // A pipe table: header row, separator row, body rows.
        const cells = (l) => l.trim().replace(/^\||\|$/g, '').split(/(?<!\\)\|/).map((c) => c.trim().replace(/\\\|/g, '|'));
        const head = cells(line);
        i += 1;
        if (i < lines.length && /^\|[\s:|-]+\|\s*$/.test(lines[i])) i += 1;
        const body = [];
        while (i < lines.length && /^\|.*\|\s*$/.test(lines[i])) { body.push(cells(lines[i])); i += 1; }
        root.append(h('table', { class: 'grid md-table' },
          h('thead', null, h('tr', null, head.map((c) => h('th', null, mdInline(c))))),
          h('tbody', null, body.map((r) => h('tr', null, r.map((c) => h('td', null, mdInline(c))))))));
        continue;
      }
      const para = [];
      while (i < lines.length && lines[i].trim() && !/^(```|#{1,4}\s|\s*([-*+]|\d+[.)])\s+|\|)/.test(lines[i])) { para.push(lines[i]); i += 1; }
      const p = h('p');
      para.forEach((l, k) => { if (k) p.append(h('br')); p.append(...mdInline(l).map((n) => (n instanceof Node ? n : document.createTextNode(n)))); });
      root.append(p);
    }
    return root;
  }

  // ---------- sign-in ----------
  /**
   * Where sign-in may send the browser: a path of this origin, else `/`. The
   * server's rule (dashboard::is_local_path): one `/`, then not `/` or `\`
   * (`/\host` is `//host` to a browser), no backslash or control character;
   * and the resolved URL must still be this origin.
   */
  function localPath(next) {
    if (!next || next[0] !== '/' || next[1] === '/' || next.includes('\\')) return '/';
    if (/[\u0000-\u001f\u007f-\u009f]/.test(next)) return '/';
    const u = new URL(next, location.origin);
    return u.origin === location.origin ? u.pathname + u.search + u.hash : '/';
  }

  function signInView() {
    const app = $('#app');
    const params = new URLSearchParams(location.search);
    const safeNext = localPath(params.get('next'));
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

  // ---------- the case format (docs/cases.md, embedded) ----------
  async function casesDocView() {
    const app = $('#app');
    document.title = 'Case format · edlopt';
    try {
      const text = await api('/dashboard/assets/cases.md');
      const doc = renderMarkdown(text);
      doc.id = 'cases-doc';
      app.append(h('div', { class: 'panel doc' }, doc));
    } catch (e) {
      app.append(notice(`Could not load the case format: ${e.message}`, 'bad'));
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
    else if (p === '/docs/cases') { view = () => casesDocView(); }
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
      q: params.get('q') || '',
      sort: params.get('sort') || '',
      owner: params.get('owner') || '',
      tags: params.getAll('tag').filter(Boolean),
      offset: Math.max(0, parseInt(params.get('offset') || '0', 10) || 0),
    };
    /** The filters as query parameters (the address is the permalink). */
    const filterQuery = () => {
      const q = new URLSearchParams();
      for (const k of ['status', 'problem', 'name', 'q', 'sort', 'owner']) if (filter[k]) q.set(k, filter[k]);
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
    const search = h('input', { type: 'search', id: 'filter-name', placeholder: 'search name, id, wind, Q bound…',
      'aria-label': 'search by name, id prefix, problem, wind profile or direction, Q bound',
      title: 'terms that must all match: a name substring, an id prefix, the problem, the wind profile or direction, or a Q bound such as 400' });
    statusSel.value = filter.status;
    problemSel.value = filter.problem;
    search.value = filter.q || filter.name;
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
      filter.q = search.value.trim();
      filter.name = '';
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
      th('Created', 'created'), th('Owner', null), th('Tags', null));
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
      if (ph) ph.textContent = phase ? PHASE_TEXT[phase] || phase : '';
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
          h('span', { class: 'id' }, shortId(job.id))),
        h('td', { class: 'col-opt' }, job.problem),
        h('td', { class: 'status-cell' }),
        h('td', { class: 'num' }), h('td', { class: 'num col-opt' }), h('td', { class: 'num col-opt' }), h('td', { class: 'num col-opt' }),
        h('td', { class: 'num' }), h('td', { class: 'num' }),
        h('td', { title: job.created_at, class: 'small when' }, when(job.created_at)),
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
        progressCells(r.tr, d, r.job);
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
    const chute = c.problem === 'glide_parachute' || c.problem === 'glide_parachute_powered';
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
      // The heat-rate and load bounds, where the case sets them.
      isNum(k.heat_rate_max_w_m2) && ['heat-rate bound, glide (W/m²)', fmt(k.heat_rate_max_w_m2, 0)],
      chute && isNum(k.heat_rate_max_parachute_w_m2) && ['heat-rate bound, parachute (W/m²)', fmt(k.heat_rate_max_parachute_w_m2, 0)],
      isNum(k.load_max_g) && ['load bound, glide (g)', String(k.load_max_g)],
      chute && isNum(k.load_max_parachute_g) && ['load bound, parachute (g)', String(k.load_max_parachute_g)],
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
    // The powered phase's (glide_parachute_powered): absent for the other problems.
    const powered = isNum(d.ignition_time_s);
    const parts = [
      ['aeroshell', m.aeroshell, PALETTE[0]],
      ['parachute', m.parachute, PALETTE[1]],
      ['engines', m.engines, PALETTE[3]],
      ['tanks', m.tanks, PALETTE[4]],
      ['propellant', m.propellant, PALETTE[2]],
      [chute ? 'lander' : 'payload', m.lander_or_payload, PALETTE[7]],
    ].filter(([, v]) => isNum(v) && v > 0);
    const totalParts = parts.reduce((a, [, v]) => a + v, 0) || 1;
    const bar = h('div', { class: 'massbar', title: 'mass breakdown' },
      parts.map(([n, v, col]) => h('span', { title: `${n}: ${fmt(v, 1)} kg`, style: { width: `${(100 * v / totalParts).toFixed(2)}%`, background: col } })));
    const sw = (col) => h('span', { class: 'swatch', style: { background: col } });
    const active = (rs.active_bounds && rs.active_bounds.design) || [];
    const guess = isInitialGuess(rs);
    return h('div', { class: `panel${guess ? ' guess' : ''}`, id: 'result-panel' },
      h('div', { class: 'page-head', style: { marginBottom: '6px' } }, h('h2', { style: { margin: 0 } }, 'Result'), badge(rs.status),
        h('span', { class: 'sub' }, rs.stop_reason || '')),
      h('div', { class: 'result-grid' },
        h('div', null,
          h('h3', { id: 'design-heading' }, guess ? 'Initial guess (no iteration ran)' : 'Final design'),
          kvTable([
            ['cone half-angle δc (deg)', fmt(d.cone_half_angle_deg, 3), 'num'],
            chute && ['parachute diameter D0 (m)', fmt(d.parachute_diameter_m, 3), 'num'],
            isNum(d.switch_time_s) && ['deployment time ts (s)', fmt(d.switch_time_s, 2), 'num'],
            powered && ['ignition time t_s2 (s)', fmt(d.ignition_time_s, 2), 'num'],
            powered && ['max thrust T_max (kN)', fmt(kilo(d.max_thrust_n), 2), 'num'],
            powered && ['propellant P (kg)', fmt(d.propellant_mass_kg, 2), 'num'],
            active.length && ['active bounds', active.join(', ')],
          ])),
        h('div', null,
          h('h3', null, guess ? 'Mass of the initial guess' : 'Mass breakdown'),
          bar,
          kvTable([
            ['total (kg)', h('b', null, fmt(m.total, 2)), 'num'],
            [h('span', null, sw(PALETTE[0]), 'aeroshell (kg)'), fmt(m.aeroshell, 2), 'num'],
            chute && [h('span', null, sw(PALETTE[1]), 'parachute (kg)'), fmt(m.parachute, 2), 'num'],
            powered && [h('span', null, sw(PALETTE[3]), 'engines (kg)'), fmt(m.engines, 2), 'num'],
            powered && [h('span', null, sw(PALETTE[4]), 'tanks (kg)'), fmt(m.tanks, 2), 'num'],
            powered && [h('span', null, sw(PALETTE[2]), 'propellant (kg)'), fmt(m.propellant, 2), 'num'],
            [h('span', null, sw(PALETTE[7]), chute ? 'lander (kg)' : 'payload (kg)'), fmt(m.lander_or_payload, 2), 'num'],
          ])),
        h('div', null,
          h('h3', null, 'Solution'),
          kvTable([
            ['iterations', String(rs.iterations), 'num'],
            rs.presolve_iterations > 0 && ['pre-solve iterations', String(rs.presolve_iterations), 'num'],
            ['cost J (kg)', fmt(rs.cost, 3), 'num'],
            ['penalty (kg)', fmt(rs.penalty, 3), 'num'],
            ['Γ', sci(rs.gamma), 'num'],
            ['max Q (Pa)', fmt(rs.max_q_pa, 1), 'num'],
            // Null (–) in results stored before the heat rate and load existed.
            ['max heat rate (W/m²)', fmt(rs.max_heat_rate_w_m2, 0), 'num'],
            ['heat load (kJ/m²)', fmt(kilo(rs.heat_load_j_m2), 1), 'num'],
            ['max load (g)', fmt(rs.max_load_g, 2), 'num'],
            ['flight time (s)', fmt(rs.flight_time_s, 2), 'num'],
            rs.solver && ['step (s)', String(rs.solver.step_s), 'num'],
          ])),
        h('div', null,
          h('h3', null, 'Entry-state error ψ'),
          kvTable([
            ['x (m)', fmt(cv.x_m, 3), 'num'],
            ['y (m)', fmt(cv.y_m, 3), 'num'],
            ['vx (m/s)', fmt(cv.vx_mps, 4), 'num'],
            // The propellant burnt matches the loaded P: m(s2) − m(0) − P.
            powered && ['propellant match (kg)', sci(cv.propellant_kg), 'num'],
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

  /** Every page of a job's iteration history after `after` (all when null). */
  async function iterationsAfter(id, after) {
    const out = [];
    let next = after;
    for (;;) {
      const q = new URLSearchParams({ limit: '10000' });
      if (next !== null && next !== undefined) q.set('after', String(next));
      const page = await api(`/v1/jobs/${encodeURIComponent(id)}/iterations?${q}`);
      out.push(...page.iterations);
      if (page.next_after === null || page.next_after === undefined || !page.iterations.length) return out;
      next = page.next_after;
    }
  }

  /** Does this result carry a flown trajectory to plot? */
  const plottable = (rs) => !!rs && rs.trajectory && rs.trajectory.t_s && rs.trajectory.t_s.filter(isNum).length > 1;

  /** The notice that says why a job ended without a usable answer. */
  function endNotice(j, rs) {
    const reason = j.error || (rs && rs.stop_reason) || '';
    const text = {
      out_of_model: ['Out of the model', 'the trajectory left the range the vehicle and atmosphere models are valid for'],
      failed: ['Failed', 'the job could not be run'],
      cancelled: ['Cancelled', 'stopped before it converged; what is shown is the last iterate'],
      diverged: ['Diverged', 'the iteration diverged; what is shown is the last iterate'],
      infeasible: ['Infeasible', 'the entry constraints were not met; what is shown is the last iterate'],
      stalled: ['Stalled', 'the cost stopped improving before Γ met its tolerance'],
    }[j.status];
    if (!text) return null;
    const kind = j.status === 'stalled' || j.status === 'cancelled' ? '' : 'bad';
    return h('div', { class: `notice end-notice ${kind}`, id: 'end-notice', role: 'status' },
      h('div', { class: 'end-title' }, badge(j.status), ' ', h('b', null, text[0])),
      h('div', null, reason ? h('span', { id: 'end-reason' }, reason) : text[1]),
      rs && isInitialGuess(rs) ? h('div', { class: 'small' }, 'No iteration ran: the design shown is the initial guess.') : null);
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
    const msgs = h('div', { id: 'job-messages' });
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
    const warmBtn = h('a', { class: 'btn hidden', id: 'warm-start', href: `/submit?from=${enc}&warm=1`,
      title: 'a new job with this case that starts from this job’s design and control history' }, 'Warm start from this job');
    app.append(h('div', { class: 'page-head' },
      h('h1', { id: 'job-name' }, jobLabel(job)), statusBox,
      h('span', { class: 'sub mono', title: 'job id' }, id),
      h('span', { class: 'sub', id: 'job-owner', title: 'owner' }, `owner ${job.owner}`),
      job.study_id ? h('a', { class: 'study-link', id: 'job-study', href: `/studies/${encodeURIComponent(job.study_id)}` },
        `point ${job.study_index} of study ${shortId(job.study_id)}`) : null,
      h('span', { class: 'spacer' }),
      h('span', { class: 'head-actions' },
        copyLink(), cancelBtn, deleteBtn,
        h('a', { class: 'btn', href: `/compare?jobs=${enc}`, title: 'compare this job with others' }, 'Compare…'),
        canSubmit() ? warmBtn : null,
        canSubmit() ? h('a', { class: 'btn', href: `/submit?from=${enc}`, title: 'edit this case and submit it as a new job' }, 'Edit as new') : null)));

    const stat = (key, label, unit) => h('div', { class: 'stat', 'data-stat-box': key }, h('div', { class: 'k' }, label),
      h('div', { class: 'v' }, h('span', { 'data-stat': key }, '–'), unit ? h('span', { class: 'u' }, unit) : null));
    const stats = h('div', { class: 'stats' },
      stat('phase', 'phase'), stat('elapsed', 'elapsed'),
      stat('iteration', 'iteration'), stat('cost', 'cost J', 'kg'), stat('psi_norm', '|ψ| (scaled)'),
      stat('gamma', 'Γ'), stat('max_q_pa', 'max Q', 'Pa'));
    const convBox = h('div', { class: 'figs', id: 'convergence' });
    const convPanel = h('section', { class: 'panel conv-panel', id: 'convergence-panel' },
      h('div', { class: 'fig-head' }, h('h2', null, 'Convergence'),
        h('span', { class: 'sub' }, 'cost, |ψ|, Γ, design variables and step scale per iteration')),
      convBox);
    const resultBox = h('div', { id: 'result' });
    const figs = h('div', { class: 'figs', id: 'figures' });
    const times = h('div', { id: 'job-times' });
    const notes = annotationsPanel(job, editable, (j) => { job.tags = j.tags; job.note = j.note; job.annotation_version = j.annotation_version; });
    const side = h('aside', { class: 'job-side' },
      notes,
      h('div', { class: 'panel' }, h('h2', null, 'Case at a glance'), caseGlance(job.case)),
      h('div', { class: 'panel' }, h('h2', null, 'Run'), times, h('h3', null, 'Downloads'), downloads));
    const mainCol = h('div', { class: 'job-main' }, msgs, stats, resultBox);
    app.append(h('div', { class: 'job-layout' }, side, mainCol), convPanel, figs);

    const set = (k, v) => { const el = $(`[data-stat=${k}]`); if (el) el.textContent = v; };
    function setStats(p) {
      if (!p) return;
      if (isNum(p.iteration)) set('iteration', String(p.iteration));
      if ('cost' in p) set('cost', fmt(p.cost, 1));
      if ('psi_norm' in p) set('psi_norm', sci(p.psi_norm));
      if ('gamma' in p) set('gamma', sci(p.gamma));
      if (isNum(p.max_q_pa)) set('max_q_pa', fmt(p.max_q_pa, 1));
      if (p.phase && job.status === 'running') setPhase(p.phase);
    }
    function setPhase(ph) { set('phase', ph ? PHASE_TEXT[ph] || ph : '–'); }
    // Elapsed: ticks while the job runs, the solve time once it is over.
    let tick = null;
    function setElapsed() {
      const started = job.started_at ? new Date(job.started_at) : null;
      if (!started) { set('elapsed', job.status === 'queued' ? 'queued' : '–'); return; }
      const end = job.finished_at ? new Date(job.finished_at) : new Date();
      set('elapsed', seconds((end - started) / 1000));
    }
    function startTick() {
      if (tick) return;
      tick = setInterval(() => { if (isTerminal(job.status)) { clearInterval(tick); tick = null; } setElapsed(); }, 1000);
      window.addEventListener('pagehide', () => clearInterval(tick), { once: true });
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
      if (isTerminal(s)) setPhase(null);
    }
    const hasResult = () => !!job.result_summary;
    function setDownloads() {
      $$('a', downloads).forEach((a, i) => {
        const off = (i < 2 || i === 3) && !hasResult();
        a.classList.toggle('hidden', off);
      });
      warmBtn.classList.toggle('hidden', !(hasResult() && isTerminal(job.status) && !NO_TRAJECTORY.includes(job.status)));
    }

    // Convergence: the iteration history, fetched incrementally while running.
    const iters = [];
    let convFigs = null;
    const runOf = () => ({ label: jobLabel(job), color: PALETTE[0], colors: PALETTE, iterations: iters, case: job.case });
    const convOpts = { svg: (slug) => `/dashboard/plots/${enc}/${slug}.svg`, base: `edlopt-${shortId(id)}` };
    let convBusy = false;
    async function refreshIterations() {
      if (convBusy) return;
      convBusy = true;
      try {
        const more = await iterationsAfter(id, iters.length ? iters[iters.length - 1].iteration : null);
        iters.push(...more);
        drawConvergence();
      } catch (_) { /* the next progress event tries again */ } finally { convBusy = false; }
    }
    function drawConvergence() {
      if (!iters.length) {
        convPanel.classList.toggle('hidden', isTerminal(job.status));
        convBox.replaceChildren(h('p', { class: 'muted', id: 'conv-waiting' },
          job.status === 'queued' ? 'Queued: waiting for a free worker…' : 'Searching for the first guess… the first iteration appears here.'));
        convFigs = null;
        return;
      }
      convPanel.classList.remove('hidden');
      const specs = FIG.convergence([runOf()], convOpts);
      if (convFigs && convFigs.length === specs.length) {
        specs.forEach((sp, i) => convFigs[i].update(sp.data, { bands: sp.bands }));
      } else {
        convFigs = specs.map((sp) => window.EDLOPT_CHARTS.figure(sp));
        convBox.replaceChildren(...convFigs.map((f) => f.card));
      }
      convBox.dataset.iterations = String(iters.length);
    }
    const refreshConv = throttle(refreshIterations, 1000);

    async function renderFinal(j) {
      job = j;
      setStatus(j.status);
      setTimes(j);
      setElapsed();
      setDownloads();
      const rs = j.result_summary;
      const end = endNotice(j, rs);
      msgs.replaceChildren(...[end, j.error && !end ? notice(`Error: ${j.error}`, 'bad') : null].filter(Boolean));
      await refreshIterations();
      if (!rs) {
        resultBox.replaceChildren();
        figs.replaceChildren();
        app.dataset.final = '1';
        return;
      }
      setStats({ max_q_pa: rs.max_q_pa, cost: rs.cost, gamma: rs.gamma, iteration: rs.iterations });
      resultBox.replaceChildren(resultPanel(j, rs));
      let full = null;
      if (!NO_TRAJECTORY.includes(j.status)) {
        try { full = await api(`/v1/jobs/${enc}/result`); } catch (e) { msgs.append(notice(`Could not load the trajectory: ${e.message}`, 'bad')); }
      }
      if (plottable(full)) {
        const run = { label: jobLabel(j), color: PALETTE[0], colors: PALETTE, result: full, case: j.case };
        const specs = FIG.trajectory([run], { svg: (slug) => `/dashboard/plots/${enc}/${slug}.svg`, base: `edlopt-${shortId(id)}` });
        figs.replaceChildren(h('h2', { class: 'section-title' }, 'Trajectory'),
          h('p', { class: 'sub fig-help' }, 'Hover to read values · drag to zoom (Shift+drag: both axes) · wheel zooms · Alt+drag pans · double-click or Reset restores · PNG / CSV / SVG export each figure.'),
          ...specs.map((sp) => window.EDLOPT_CHARTS.figure(sp).card));
      } else {
        figs.replaceChildren();
      }
      app.dataset.final = '1';
    }

    setStatus(job.status);
    setTimes(job);
    setElapsed();
    setDownloads();
    setStats(job.progress);
    setPhase(job.phase);
    if (isTerminal(job.status)) {
      renderFinal(job);
      return;
    }
    startTick();
    refreshIterations();
    resultBox.replaceChildren(h('div', { class: 'panel' }, h('h2', null, 'Result'),
      h('p', { class: 'muted', id: 'waiting' }, job.status === 'queued' ? 'Queued: waiting for a free worker…' : 'Solving… the result and the trajectory figures appear when the job finishes.')));

    let done = false;
    const finish = async () => {
      if (done) return;
      done = true;
      try { await renderFinal(await api(`/v1/jobs/${enc}`)); } catch (e) { msgs.replaceChildren(notice(`Could not load the result: ${e.message}`, 'bad')); }
    };
    let pollTimer = null;
    const poll = () => {
      if (pollTimer) return;
      setLive('poll', 'polling');
      pollTimer = setInterval(async () => {
        try {
          const j = await api(`/v1/jobs/${enc}`);
          job.started_at = j.started_at;
          setStatus(j.status);
          setStats(j.progress);
          setPhase(j.phase);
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
        if (w) w.textContent = 'Solving… the result and the trajectory figures appear when the job finishes.';
        if (!iters.length) { setPhase('first_guess'); drawConvergence(); }
        api(`/v1/jobs/${enc}`).then((j) => { job.started_at = j.started_at; setTimes(j); setElapsed(); setPhase(j.phase); }).catch(() => {});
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
  /** A job the comparison can plot: it has a result with a flown trajectory. */
  const comparable = (j) => !!j && !!j.result_summary && isTerminal(j.status) && !NO_TRAJECTORY.includes(j.status) && j.result_summary.iterations > 0;

  async function compareView() {
    const app = $('#app');
    const params = new URLSearchParams(location.search);
    let ids = (params.get('jobs') || '').split(',').map((s) => s.trim()).filter(Boolean);
    ids = ids.filter((v, i) => ids.indexOf(v) === i).slice(0, MAX_COMPARE);
    const go = (list, ref) => {
      const q = new URLSearchParams();
      if (list.length) q.set('jobs', list.join(','));
      if (ref && list.includes(ref) && ref !== list[0]) q.set('ref', ref);
      location.href = `/compare${q.toString() ? `?${q.toString().replace(/%2C/g, ',')}` : ''}`;
    };

    app.append(h('div', { class: 'page-head' }, h('h1', null, 'Compare runs'),
      h('span', { class: 'sub' }, 'overlay the histories of two or more finished jobs; colours are the same in every figure'),
      h('span', { class: 'spacer' }), copyLink()));

    const jobs = await Promise.all(ids.map((id) => api(`/v1/jobs/${encodeURIComponent(id)}`).catch(() => null)));
    const chips = h('div', { class: 'chips', id: 'compare-chips' }, ids.map((id, i) => {
      const j = jobs[i];
      return h('span', { class: `chip${comparable(j) ? '' : ' chip-off'}`, 'data-id': id }, swatch(i),
        j ? h('a', { href: `/jobs/${encodeURIComponent(id)}`, title: id }, jobLabel(j)) : h('span', { class: 'muted' }, `${shortId(id)} (not found)`),
        j ? h('span', { class: 'mono small muted' }, `\u00a0${shortId(id)}`) : null,
        j && !comparable(j) ? h('span', { class: 'small excluded' }, ` (${j.status.replace(/_/g, ' ')}, no trajectory: left out)`) : null,
        h('button', { style: { marginLeft: '6px', padding: '0 6px' }, title: 'remove', onclick: () => go(ids.filter((x) => x !== id)) }, '×'));
    }));

    // Picker: finished jobs with a trajectory to add.
    const pickerBody = h('tbody');
    const picked = new Set(ids);
    const applyBtn = h('button', { class: 'primary', id: 'compare-apply', onclick: () => go([...picked]) }, 'Show comparison');
    const pickerFilter = h('input', { type: 'search', placeholder: 'search name, id, wind…', 'aria-label': 'search jobs to compare' });
    const picker = h('details', { class: 'panel', open: ids.length < 2, id: 'compare-picker' },
      h('summary', null, h('b', null, ids.length < 2 ? 'Pick at least two jobs' : 'Change selection')),
      h('div', { class: 'filters', style: { marginTop: '10px' } }, pickerFilter, applyBtn),
      h('div', { class: 'picker table-scroll' }, h('table', { class: 'jobs' },
        h('thead', null, h('tr', null, h('th', null, ''), h('th', null, 'Name'), h('th', null, 'Problem'), h('th', null, 'Status'),
          h('th', { class: 'num' }, 'Mass (kg)'), h('th', { class: 'num' }, 'Max Q (Pa)'), h('th', null, 'Created'))),
        pickerBody)));
    async function loadPicker() {
      const q = new URLSearchParams({ limit: '200' });
      if (pickerFilter.value.trim()) q.set('q', pickerFilter.value.trim());
      try {
        const data = await api(`/v1/jobs?${q}`);
        // Only jobs with a flown trajectory: not out of model, not failed.
        const list = data.jobs.filter((j) => isTerminal(j.status) && isNum(j.mass_kg) && !NO_TRAJECTORY.includes(j.status) && j.progress);
        pickerBody.replaceChildren(...(list.length ? list.map((j) => {
          const cb = h('input', { type: 'checkbox', class: 'pick', 'data-id': j.id });
          cb.checked = picked.has(j.id);
          cb.addEventListener('change', () => { if (cb.checked) picked.add(j.id); else picked.delete(j.id); applyBtn.disabled = picked.size < 2; });
          return h('tr', { 'data-id': j.id }, h('td', null, cb), h('td', { class: 'name' }, jobLabel(j), h('span', { class: 'id mono small muted' }, ` ${shortId(j.id)}`)),
            h('td', null, j.problem), h('td', null, badge(j.status)), h('td', { class: 'num' }, fmt(j.mass_kg, 1)),
            h('td', { class: 'num' }, fmt(j.max_q_pa, 1)), h('td', { class: 'small', title: j.created_at }, when(j.created_at)));
        }) : [h('tr', null, h('td', { colspan: 7, class: 'empty' }, 'No finished job with a trajectory yet.'))]));
        applyBtn.disabled = picked.size < 2;
      } catch (e) {
        pickerBody.replaceChildren(h('tr', null, h('td', { colspan: 7, class: 'empty' }, `Could not load jobs: ${e.message}`)));
      }
    }
    pickerFilter.addEventListener('input', debounce(loadPicker, 250));
    app.append(h('div', { class: 'panel' }, chips.childNodes.length ? chips : h('span', { class: 'muted' }, 'No job selected.')), picker);
    loadPicker();
    if (ids.length < 2) return;

    const usable = ids.map((id, i) => ({ id, i, j: jobs[i] })).filter(({ j }) => comparable(j));
    // The reference: `?ref=`, else the first comparable job.
    const refId = (usable.find((u) => u.id === params.get('ref')) || usable[0] || {}).id;
    const ref = jobs[ids.indexOf(refId)];
    // ★ lightest only among converged jobs: a mass that met no constraint is no answer.
    const converged = usable.filter(({ j }) => j.status === 'converged').map(({ j }) => j.result_summary.mass_kg.total).filter(isNum);
    const best = converged.length > 1 ? Math.min(...converged) : null;
    const windText = (c) => { const w = c.wind || {}; return !w.profile || w.profile === 'none' ? 'none' : `${w.profile.replace(/_/g, ' ')} × ${w.scale} ${w.direction}`; };
    const R = (f) => (j) => (j.result_summary ? f(j.result_summary) : null);
    const K = (f) => (j) => f(j.case || {});
    // [label, value(job) -> number|string|Node|null, digits for numbers and the difference]
    const rowsDef = [
      ['status', (j) => badge(j.status)],
      ['problem', (j) => j.problem],
      ['wind', K(windText)],
      ['Q bound glide (Pa)', K((c) => (c.constraints && isNum(c.constraints.q_max_pa) ? c.constraints.q_max_pa : 'none')), 0],
      ['Q bound parachute (Pa)', K((c) => (c.constraints && isNum(c.constraints.q_max_parachute_pa) ? c.constraints.q_max_parachute_pa : '–')), 0],
      ['cone half-angle δc (deg)', R((r) => r.design.cone_half_angle_deg), 3],
      ['parachute diameter D0 (m)', R((r) => r.design.parachute_diameter_m), 3],
      ['deployment ts (s)', R((r) => r.design.switch_time_s), 2],
      ['total mass (kg)', R((r) => r.mass_kg.total), 2, 'mass'],
      ['aeroshell (kg)', R((r) => r.mass_kg.aeroshell), 2],
      ['parachute (kg)', R((r) => r.mass_kg.parachute), 2],
      ['lander / payload (kg)', R((r) => r.mass_kg.lander_or_payload), 2],
      ['max Q (Pa)', R((r) => r.max_q_pa), 1],
      ['max heat rate (W/m²)', R((r) => r.max_heat_rate_w_m2), 0],
      ['heat load (kJ/m²)', R((r) => kilo(r.heat_load_j_m2)), 1],
      ['max load (g)', R((r) => r.max_load_g), 2],
      ['flight time (s)', R((r) => r.flight_time_s), 2],
      ['entry error ψx (m)', R((r) => r.constraint_violation && r.constraint_violation.x_m), 3],
      ['entry error ψy (m)', R((r) => r.constraint_violation && r.constraint_violation.y_m), 3],
      ['entry error ψvx (m/s)', R((r) => r.constraint_violation && r.constraint_violation.vx_mps), 4],
      ['iterations', R((r) => r.iterations), 0],
      ['Γ', R((r) => r.gamma), 'sci'],
      // The settings the result was computed with (its echo), else the case's.
      ['solver direction', (j) => ((j.result_summary && j.result_summary.solver) || (j.case && j.case.solver) || {}).direction || 'newton_cg (default)'],
      ['integration step (s)', (j) => ((j.result_summary && j.result_summary.solver) || (j.case && j.case.solver) || {}).step_s, 3],
      ['max iterations', (j) => ((j.result_summary && j.result_summary.solver) || (j.case && j.case.solver) || {}).max_iterations, 0],
      ['Q formulation', K((c) => ((c.constraints && c.constraints.q_formulation) || 'augmented_lagrangian').replace(/_/g, ' '))],
      ['warm start', K((c) => (c.warm_start && c.warm_start.job_id ? shortId(c.warm_start.job_id) : 'none'))],
    ];
    const show = (v, digits) => {
      if (v instanceof Node) return v;
      if (isNum(v)) return digits === 'sci' ? sci(v) : fmt(v, digits || 0);
      return v === null || v === undefined ? '–' : String(v);
    };
    const diff = (v, r, digits) => {
      if (!isNum(v) || !isNum(r) || digits === 'sci' || digits === undefined) return null;
      const d = v - r;
      const t = fmt(Math.abs(d), digits);
      if (Number(t.replace(/,/g, '')) === 0) return h('span', { class: 'delta zero' }, '±0');
      return h('span', { class: `delta ${d > 0 ? 'up' : 'down'}` }, `${d > 0 ? '+' : '−'}${t}`);
    };
    const refCol = ids.indexOf(refId);
    const table = h('table', { class: 'grid', id: 'compare-table' },
      h('thead', null, h('tr', null, h('th', null, ''), ids.map((id, i) => {
        const j = jobs[i];
        const isRef = id === refId;
        return h('th', { class: `num${isRef ? ' ref' : ''}${comparable(j) ? '' : ' excluded'}`, 'data-id': id }, swatch(i),
          j ? h('a', { href: `/jobs/${encodeURIComponent(id)}` }, jobLabel(j)) : shortId(id),
          h('div', { class: 'mono small muted', style: { fontWeight: 400 } }, shortId(id)),
          isRef ? h('div', { class: 'small ref-label' }, 'reference') : (comparable(j)
            ? h('button', { type: 'button', class: 'small set-ref', onclick: () => go(ids, id) }, 'use as reference') : h('div', { class: 'small excluded' }, 'no trajectory')));
      }))),
      h('tbody', null, rowsDef.map(([label, f, digits, kind]) => h('tr', { 'data-row': label }, h('th', null, label), ids.map((id, i) => {
        const j = jobs[i];
        if (!j) return h('td', { class: 'muted' }, '–');
        let v = null;
        try { v = f(j); } catch (_) { v = null; }
        let r = null;
        try { r = ref && i !== refCol ? f(ref) : null; } catch (_) { r = null; }
        const cell = h('td', { class: 'num' }, show(v, digits));
        if (kind === 'mass' && best !== null && v === best && j.status === 'converged') cell.append(' ', h('b', { title: 'lightest converged job', class: 'best' }, '★'));
        // A job without a trajectory gets no difference: it has no answer to compare.
        const dd = comparable(j) ? diff(v, r, digits) : null;
        if (dd) cell.append(h('br'), dd);
        return cell;
      })))));
    app.append(h('div', { class: 'panel table-scroll' }, h('h2', null, 'Designs side by side'),
      h('p', { class: 'sub' }, ref ? `Below each value: the difference from the reference, ${jobLabel(ref)}.` : ''), table));

    const left = ids.filter((id, i) => !comparable(jobs[i]));
    if (left.length) {
      app.append(notice(`Left out of the figures (no trajectory to plot): ${left.map((id) => { const j = jobs[ids.indexOf(id)]; return j ? `${jobLabel(j)} (${j.status.replace(/_/g, ' ')})` : shortId(id); }).join(', ')}.`));
    }
    if (usable.length < 1) return;
    const figs = h('div', { class: 'figs', id: 'figures' });
    const convBox = h('div', { class: 'figs', id: 'convergence' });
    app.append(h('h2', { class: 'section-title' }, 'Trajectories'),
      h('p', { class: 'sub fig-help' }, 'Hover to read every job’s value · drag to zoom · wheel zooms · Alt+drag pans · double-click or Reset restores · click a legend entry to hide a job.'),
      figs, h('h2', { class: 'section-title' }, 'Convergence'), convBox);
    const jobsParam = usable.map(({ id }) => encodeURIComponent(id)).join(',');
    const opts = { svg: (slug) => `/dashboard/compare/${slug}.svg?jobs=${jobsParam}`, base: 'edlopt-compare' };
    const results = await Promise.all(usable.map(({ id }) => api(`/v1/jobs/${encodeURIComponent(id)}/result`).catch(() => null)));
    const runs = usable.map(({ j, i }, k) => ({ label: jobLabel(j), color: PALETTE[i % PALETTE.length], result: results[k], case: j.case }))
      .filter((r) => plottable(r.result));
    if (runs.length) figs.append(...FIG.trajectory(runs, opts).map((sp) => window.EDLOPT_CHARTS.figure(sp).card));
    const histories = await Promise.all(usable.map(({ id }) => iterationsAfter(id, null).catch(() => [])));
    const convRuns = usable.map(({ j, i }, k) => ({ label: jobLabel(j), color: PALETTE[i % PALETTE.length], iterations: histories[k], case: j.case }))
      .filter((r) => r.iterations.length);
    if (convRuns.length) {
      // The server overlays the design and step histories; its convergence figure is one job's.
      const convSvg = (slug) => (slug === 'convergence' ? null : opts.svg(slug));
      convBox.append(...FIG.convergence(convRuns, { svg: convSvg, base: 'edlopt-compare' }).map((sp) => window.EDLOPT_CHARTS.figure(sp).card));
    }
    app.dataset.final = '1';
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
  /** A stored case in docs/cases.md's field order, without null (default) values. */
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

  /** The common case parameters as form fields, kept in step with the JSON. */
  function caseFields(ta, changed) {
    const F = [
      ['name', 'name', 'text'],
      ['problem', 'problem', PROBLEMS],
      ['wind.profile', 'wind profile', ['none', 'least_extreme', 'median_oscillatory', 'most_extreme']],
      ['wind.scale', 'wind scale (× profile)', 'number'],
      ['wind.direction', 'wind direction', ['head', 'tail']],
      ['constraints.q_max_pa', 'Q bound, glide (Pa; empty: none)', 'number'],
      ['constraints.q_max_parachute_pa', 'Q bound, parachute (Pa)', 'number'],
      ['constraints.alpha_max_deg', '|α| bound (deg)', 'number'],
      ['solver.step_s', 'integration step (s)', 'number'],
      ['solver.max_iterations', 'max iterations', 'number'],
      ['solver.direction', 'cost-step direction', ['', 'newton_cg', 'lbfgs', 'steepest_descent']],
      ['warm_start.job_id', 'warm start from job id', 'text'],
    ];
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
    const inputs = F.map(([path, label, kind]) => {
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
          // An empty bound is `null` (no bound); another empty number takes the default.
          v = raw === '' ? (path.startsWith('constraints.q_max') ? null : undefined) : Number(raw);
        } else {
          v = raw === '' ? undefined : raw;
        }
        put(o, path, v);
        ta.value = JSON.stringify(o, null, 2);
        changed();
      });
      return { path, input, row: h('label', { class: 'field' }, h('span', null, label), input) };
    });
    const msg = h('div', { class: 'small muted', id: 'fields-msg' });
    const panel = h('div', { class: 'panel', id: 'case-fields' }, h('h2', null, 'Common parameters'), msg, inputs.map((x) => x.row),
      h('p', { class: 'small muted' }, 'Everything else: the JSON editor (', h('a', { href: '/docs/cases', target: '_blank', rel: 'noopener' }, 'case format'), ').'));
    function sync(o) {
      const off = !o;
      msg.textContent = off ? 'Fix the JSON (or load a case) to use these fields.' : '';
      for (const { path, input } of inputs) {
        input.disabled = off;
        if (off || document.activeElement === input) continue;
        const v = get(o, path);
        input.value = v === null || v === undefined ? '' : String(v);
      }
    }
    return { panel, sync };
  }

  route();
})();
