// edlopt dashboard: the team. Who is signed in and what they may do, the
// sign-in page, and the tags and note of a job or study.
import { api } from './api.js';
import { $, $$, h, notice, tagChips } from './dom.js';
import { ENUMS } from './enums.js';
import { fragmentToken, localPath } from './format.js';
import { renderMarkdown } from './markdown.js';

/** {name, role, auth} of the signed-in token (or local/admin with auth off). */
let ME = { name: '', role: 'viewer', auth: 'on' };
export const me = () => ME;
/** A role's rank: its place in the server's list (viewer, editor, admin). */
const rank = (role) => ENUMS.roles.indexOf(role);
export const canSubmit = () => rank(ME.role) >= rank('editor');
export const mayEdit = (job) => ME.role === 'admin' || (ME.role === 'editor' && job.owner === ME.name);

export async function loadMe() {
  ME = await api('/v1/whoami');
  const u = $('#user');
  if (ME.auth === 'on') {
    $('#whoami').replaceChildren(h('span', { class: 'who-name' }, ME.name), ' ', h('span', { class: 'muted small' }, `(${ME.role})`));
    u.classList.remove('hidden');
  }
  $$('[data-nav=submit]').forEach((a) => a.classList.toggle('hidden', !canSubmit()));
}

export async function signOut() {
  try { await fetch('/dashboard/session', { method: 'DELETE', credentials: 'same-origin' }); } catch (_) { /* signed out anyway */ }
  location.href = '/signin';
}

export function signInView() {
  const app = $('#app');
  const params = new URLSearchParams(location.search);
  const safeNext = localPath(params.get('next'), location.origin);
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
  // The sign-in link carries the token in the fragment (never sent to a
  // server). Opened in a tab already on /signin only the fragment changes:
  // no page load, a `hashchange`.
  const fromFragment = () => {
    const token = fragmentToken(location.hash);
    if (!token) return false;
    input.value = token;
    history.replaceState(null, '', location.pathname + location.search);
    go();
    return true;
  };
  window.addEventListener('hashchange', fromFragment);
  if (!fromFragment()) input.focus();
}

/**
 * Tags (chips) and the markdown note of a job or (`kind: 'study'`) a
 * study, editable by whoever may. One panel for both resources.
 */
export function annotationsPanel(job, editable, onSaved, kind = 'job') {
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

