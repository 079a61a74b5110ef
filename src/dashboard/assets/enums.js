// edlopt dashboard: the server's vocabularies (job statuses, problems,
// phases, roles, ...), loaded once from /dashboard/enums.json, which the
// server derives from its Rust enums: the page never re-declares a list.

async function load() {
  const r = await fetch('/dashboard/enums.json', { cache: 'no-store', credentials: 'same-origin' });
  if (!r.ok) throw new Error(`the dashboard's enums did not load: ${r.status}`);
  return r.json();
}

/**
 * {job_statuses, terminal_statuses, no_trajectory_statuses, problems,
 * parachute_problems, solve_phases, presolve_stages, roles, study_statuses,
 * study_kinds, wind_profiles, wind_directions, solver_directions, max_compare}.
 */
export const ENUMS = await load();

export const isTerminal = (s) => ENUMS.terminal_statuses.includes(s);

/** How a solve phase reads in the page. */
export const PHASE_TEXT = { first_guess: 'first guess', presolve: 'pre-solve', constraint: 'constraint phase', cost: 'cost phase' };
export const phaseText = (p) => (p ? PHASE_TEXT[p] || p.replace(/_/g, ' ') : '–');
