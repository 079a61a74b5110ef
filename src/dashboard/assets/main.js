// edlopt dashboard: the entry module. Plain ES modules served as they are
// (no build step); the page talks to the JSON API at /v1. Routes the one
// HTML shell by path.
import { $, $$, notice } from './dom.js';
import { compareView } from './compare.js';
import { jobView } from './job.js';
import { jobsView } from './jobs.js';
import { casesDocView } from './markdown.js';
import { studiesView } from './studies.js';
import { newStudyView } from './studyform.js';
import { submitView } from './submit.js';
import { loadMe, signInView, signOut } from './team.js';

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
  else if (p === '/studies/new') { nav = 'studies'; view = () => newStudyView(); }
  else if (p === '/studies' || p.startsWith('/studies/')) { nav = 'studies'; view = () => studiesView(p); }
  else view = () => { $('#app').append(notice('No such page.', 'bad')); };
  $$('.topbar nav a').forEach((a) => a.classList.toggle('active', a.dataset.nav === nav));
  const signOutBtn = $('#sign-out');
  if (signOutBtn) signOutBtn.addEventListener('click', signOut);
  if (p === '/signin') { view(); return; }
  loadMe().then(view, (e) => {
    if (e.status !== 401) $('#app').append(notice(`Could not reach the server: ${e.message}`, 'bad'));
  });
}

route();
