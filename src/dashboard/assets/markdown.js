// edlopt dashboard: sanitised markdown, for notes and the case format page.
// Builds DOM nodes from a small markdown subset (headings, paragraphs,
// lists, tables, code, emphasis, links). User text only ever becomes text
// nodes; links keep http(s), mailto and same-site targets only.
import { api } from './api.js';
import { $, h, notice } from './dom.js';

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
export function renderMarkdown(src) {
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

/** The case format (docs/cases.md, embedded in the binary). */
export async function casesDocView() {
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
