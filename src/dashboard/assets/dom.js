// edlopt dashboard: building the page (elements, badges, panels). User
// text only ever becomes text nodes.
import { DEFAULT_PALETTE } from './format.js';

/** The palette comes in a <meta> (the CSP allows no inline script). */
const SERVER_PALETTE = (() => {
  try { return JSON.parse(document.querySelector('meta[name="edlopt-palette"]').content); } catch (_) { return null; }
})();
export const PALETTE = SERVER_PALETTE && SERVER_PALETTE.length ? SERVER_PALETTE : DEFAULT_PALETTE;

/** Tabs of this dashboard tell each other about new jobs. */
export const channel = ('BroadcastChannel' in window) ? new BroadcastChannel('edlopt') : null;

export const $ = (sel, root = document) => root.querySelector(sel);
export const $$ = (sel, root = document) => Array.from(root.querySelectorAll(sel));

/** Element builder: h('td', {class: 'num'}, 'text', child, ...). */
export function h(tag, attrs, ...children) {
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

export const badge = (status) => h('span', { class: `badge st-${status}`, 'data-status': status }, status.replace(/_/g, ' '));
export const swatch = (i) => h('span', { class: 'swatch', style: { background: PALETTE[i % PALETTE.length] } });

export function notice(text, kind = '') {
  return h('div', { class: `notice ${kind}` }, text);
}

export function kvTable(rows) {
  return h('table', { class: 'kv' }, h('tbody', null,
    rows.filter(Boolean).map(([k, v, cls]) => h('tr', null, h('th', null, k), h('td', { class: cls || '' }, v)))));
}

/** The "live" indicator of the top bar: on, polling, or off. */
export function setLive(state, text) {
  const el = $('#live');
  if (!el) return;
  el.classList.remove('hidden');
  el.classList.toggle('on', state === 'on');
  el.classList.toggle('poll', state === 'poll');
  $('#live-text').textContent = text;
}

/** A "copy link" control for the current page (a permalink). */
export function copyLink() {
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
export function tagChips(tags, { onRemove = null, list = '/' } = {}) {
  const what = list === '/studies' ? 'studies' : 'jobs';
  return h('span', { class: 'tags' }, (tags || []).map((t) => h('span', { class: 'tag', 'data-tag': t },
    h('a', { href: `${list}?tag=${encodeURIComponent(t)}`, title: `${what} tagged ${t}` }, t),
    onRemove ? h('button', { type: 'button', class: 'tag-x', title: `remove ${t}`, onclick: () => onRemove(t) }, '×') : null)));
}
