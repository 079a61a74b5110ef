// edlopt dashboard: the comparison page (`/compare?jobs=a,b,...`): the
// designs side by side, the trajectories and histories overlaid.
import { api, iterationsAfter, studyOf } from './api.js';
import { figure } from './charts.js';
import { $, PALETTE, badge, copyLink, h, notice, swatch } from './dom.js';
import { ENUMS, isTerminal } from './enums.js';
import * as E from './entry3dof.js';
import * as F from './figures.js';
import { comparable as comparableJob, debounce, displayName, fmt, isNum, jobLabel, kilo, legendNames, plottable, sci, shortId, when, windText } from './format.js';

/** A job the comparison can draw (format.js: any finished job with a result and a trajectory). */
const comparable = (j) => comparableJob(j, ENUMS.terminal_statuses, ENUMS.no_trajectory_statuses);

export async function compareView() {
  const app = $('#app');
  const params = new URLSearchParams(location.search);
  let ids = (params.get('jobs') || '').split(',').map((s) => s.trim()).filter(Boolean);
  ids = ids.filter((v, i) => ids.indexOf(v) === i).slice(0, ENUMS.max_compare);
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
  // Short names: a study point is its swept values and its study's name;
  // a name two jobs share gets their short ids (legendNames).
  const studiesOf = await Promise.all(jobs.map((j) => (j && j.study_id ? studyOf(j.study_id) : null)));
  const names = legendNames(jobs.map((j, i) => j || { id: ids[i] }),
    jobs.map((j, i) => (j ? displayName(j, studiesOf[i]) : shortId(ids[i]))));
  const nameOf = (j) => names[jobs.indexOf(j)];
  const chips = h('div', { class: 'chips', id: 'compare-chips' }, ids.map((id, i) => {
    const j = jobs[i];
    return h('span', { class: `chip${comparable(j) ? '' : ' chip-off'}`, 'data-id': id }, swatch(i),
      j ? h('a', { href: `/jobs/${encodeURIComponent(id)}`, title: `${jobLabel(j)} (${id})` }, nameOf(j)) : h('span', { class: 'muted' }, `${shortId(id)} (not found)`),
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
      // Only jobs with a flown trajectory: not out of model, not failed
      // (a planar one has a mass, a 3-DOF one an objective value).
      const list = data.jobs.filter((j) => isTerminal(j.status) && (isNum(j.mass_kg) || isNum(j.objective_value))
        && !ENUMS.no_trajectory_statuses.includes(j.status));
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
  const converged = usable.filter(({ j }) => j.status === 'converged' && j.result_summary.mass_kg).map(({ j }) => j.result_summary.mass_kg.total).filter(isNum);
  const best = converged.length > 1 ? Math.min(...converged) : null;
  const R = (f) => (j) => (j.result_summary ? f(j.result_summary) : null);
  const K = (f) => (j) => f(j.case || {});
  // [label, value(job) -> number|string|Node|null, digits for numbers and
  // the difference, 'mass' for the ★ row]; the planar-only and the
  // 3-DOF-only rows are shown when a job of that kind is selected.
  const kinds = new Set(jobs.filter(Boolean).map((j) => (F.isEntry3dof(j) ? 'entry' : 'planar')));
  const only = (kind, rows) => (kinds.has(kind) ? rows : []);
  const finalRow = (key) => R((r) => r.final_state && r.final_state[key]);
  const rowsDef = [
    ['status', (j) => badge(j.status)],
    ['problem', (j) => j.problem],
    ...only('planar', [
      ['wind', K((c) => (F.isEntry3dof({ case: c }) ? '–' : windText(c.wind)))],
      ['Q bound glide (Pa)', K((c) => (c.constraints && isNum(c.constraints.q_max_pa) ? c.constraints.q_max_pa : 'none')), 0],
      ['Q bound parachute (Pa)', K((c) => (c.constraints && isNum(c.constraints.q_max_parachute_pa) ? c.constraints.q_max_parachute_pa : '–')), 0],
      ['cone half-angle δc (deg)', R((r) => r.design.cone_half_angle_deg), 3],
      ['parachute diameter D0 (m)', R((r) => r.design.parachute_diameter_m), 3],
      ['deployment ts (s)', R((r) => r.design.switch_time_s), 2],
      ['total mass (kg)', R((r) => r.mass_kg.total), 2, 'mass'],
      ['aeroshell (kg)', R((r) => r.mass_kg.aeroshell), 2],
      ['parachute (kg)', R((r) => r.mass_kg.parachute), 2],
      ['lander / payload (kg)', R((r) => r.mass_kg.lander_or_payload), 2],
    ]),
    ...only('entry', [
      ['objective', R((r) => (r.objective ? E.objectiveText(r.objective) : null))],
      ['objective value', R((r) => r.objective_value), 4],
      ['final latitude (deg)', finalRow('latitude_deg'), 4],
      ['final longitude (deg)', finalRow('longitude_deg'), 4],
      ['final altitude (m)', finalRow('altitude_m'), 1],
      ['final speed (m/s)', finalRow('speed_mps'), 2],
      ['heat-rate bound (W/m²)', K((c) => (F.isEntry3dof({ case: c }) ? (c.constraints && isNum(c.constraints.heat_rate_max_w_m2) ? c.constraints.heat_rate_max_w_m2 : 'none') : '–')), 0],
      ['re-flight at half step', R((r) => (r.reflight ? (r.reflight.meets_constraints ? '✓ meets constraints' : '✗ does not meet') : null))],
    ]),
    ['max Q (Pa)', R((r) => r.max_q_pa), 1],
    ['max heat rate (W/m²)', R((r) => r.max_heat_rate_w_m2), 0],
    ['heat load (kJ/m²)', R((r) => kilo(r.heat_load_j_m2)), 1],
    ['max load (g)', R((r) => r.max_load_g), 2],
    ['flight time (s)', R((r) => (isNum(r.flight_time_s) ? r.flight_time_s : r.final_time_s)), 2],
    ...only('planar', [
      ['entry error ψx (m)', R((r) => r.constraint_violation && r.constraint_violation.x_m), 3],
      ['entry error ψy (m)', R((r) => r.constraint_violation && r.constraint_violation.y_m), 3],
      ['entry error ψvx (m/s)', R((r) => r.constraint_violation && r.constraint_violation.vx_mps), 4],
    ]),
    ['iterations', R((r) => r.iterations), 0],
    ...only('planar', [['Γ', R((r) => r.gamma), 'sci']]),
    // The settings the result was computed with (its echo), else the case's.
    ...only('planar', [['solver direction', (j) => (F.isEntry3dof(j) ? '–' : ((j.result_summary && j.result_summary.solver) || (j.case && j.case.solver) || {}).direction || 'newton_cg (default)')]]),
    ['integration step (s)', (j) => ((j.result_summary && j.result_summary.solver) || (j.case && j.case.solver) || {}).step_s, 3],
    ['max iterations', (j) => ((j.result_summary && j.result_summary.solver) || (j.case && j.case.solver) || {}).max_iterations, 0],
    ...only('planar', [
      ['Q formulation', (j) => (F.isEntry3dof(j) ? '–' : (((j.case.constraints && j.case.constraints.q_formulation) || 'augmented_lagrangian').replace(/_/g, ' ')))],
      ['warm start', (j) => (F.isEntry3dof(j) ? '–' : (j.case.warm_start && j.case.warm_start.job_id ? shortId(j.case.warm_start.job_id) : 'none'))],
    ]),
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
        j ? h('a', { href: `/jobs/${encodeURIComponent(id)}`, title: jobLabel(j) }, nameOf(j)) : shortId(id),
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
    h('p', { class: 'sub' }, ref ? `Below each value: the difference from the reference, ${nameOf(ref)}.` : ''), table));

  const left = ids.filter((id, i) => !comparable(jobs[i]));
  if (left.length) {
    app.append(notice(`Left out of the figures (no trajectory to plot): ${left.map((id) => { const j = jobs[ids.indexOf(id)]; return j ? `${nameOf(j)} (${j.status.replace(/_/g, ' ')})` : shortId(id); }).join(', ')}.`));
  }
  if (usable.length < 1) return;
  // Planar and 3-DOF jobs are drawn on figures of their own kind: a mixed
  // selection gets both sets, each saying which jobs it leaves out.
  const planarJobs = usable.filter(({ j }) => !F.isEntry3dof(j));
  const entryJobs = usable.filter(({ j }) => F.isEntry3dof(j));
  const mixed = planarJobs.length && entryJobs.length;
  const namesOf = (list) => list.map(({ j }) => nameOf(j)).join(', ');
  if (mixed) {
    app.append(h('div', { class: 'notice', id: 'kinds-notice' },
      `Planar and 3-DOF jobs are not overlaid on one another. Planar figures: ${namesOf(planarJobs)} (not overlaid there: ${namesOf(entryJobs)}). `
      + `3-DOF figures: ${namesOf(entryJobs)} (not overlaid there: ${namesOf(planarJobs)}).`));
  }
  const jobsParam = usable.map(({ id }) => encodeURIComponent(id)).join(',');
  const svgOf = (kind) => (slug) => `/dashboard/compare/${slug}.svg?jobs=${jobsParam}${kind ? `&kind=${kind}` : ''}`;
  const help = h('p', { class: 'sub fig-help' }, 'Hover to read every job’s value · drag to zoom · wheel zooms · Alt+drag pans · double-click or Reset restores · click a legend entry to hide a job.');
  const results = await Promise.all(usable.map(({ id }) => api(`/v1/jobs/${encodeURIComponent(id)}/result`).catch(() => null)));
  const histories = await Promise.all(usable.map(({ id }) => iterationsAfter(id, null).catch(() => [])));
  const runOf = (k) => ({ label: nameOf(usable[k].j), color: PALETTE[usable[k].i % PALETTE.length], result: results[k], iterations: histories[k], case: usable[k].j.case });
  const indices = (list) => list.map((u) => usable.indexOf(u));
  // One kind's trajectory and convergence figures; `suffix` keeps the two kinds' boxes apart.
  const section = (list, { title, suffix, kind, draw, converge }) => {
    if (!list.length) return;
    const figs = h('div', { class: 'figs', id: `figures${suffix}` });
    const convBox = h('div', { class: 'figs', id: `convergence${suffix}` });
    app.append(h('h2', { class: 'section-title' }, title), help.cloneNode(true), figs,
      h('h2', { class: 'section-title' }, mixed ? `Convergence (${kind ? '3-DOF' : 'planar'} jobs)` : 'Convergence'), convBox);
    const opts = { svg: svgOf(kind), base: 'edlopt-compare' };
    const runs = indices(list).map(runOf).filter((r) => plottable(r.result));
    if (runs.length) figs.append(...draw(runs, opts).map((sp) => figure(sp).card));
    const convRuns = indices(list).map(runOf).filter((r) => r.iterations.length);
    if (convRuns.length) {
      // The server overlays the design and step histories; its convergence figure is one job's.
      const convSvg = (slug) => (slug === 'convergence' ? null : opts.svg(slug));
      convBox.append(...converge(convRuns, { svg: convSvg, base: 'edlopt-compare' }).map((sp) => figure(sp).card));
    }
  };
  section(planarJobs, { title: mixed ? 'Trajectories (planar jobs)' : 'Trajectories', suffix: '', kind: null, draw: F.trajectory, converge: F.convergence });
  section(entryJobs, { title: mixed ? 'Trajectories (3-DOF jobs)' : 'Trajectories', suffix: mixed ? '-3dof' : '', kind: 'entry_3dof', draw: F.entry3dof, converge: F.entryConvergence });
  app.dataset.final = '1';
}
