// edlopt dashboard: the JSON API client. Same-origin fetches carry the
// HttpOnly session cookie; the browser adds the Origin header the server's
// CSRF check wants on POST/PATCH/DELETE.

/** Send the visitor to the sign-in page, coming back here afterwards. */
export function toSignIn() {
  if (location.pathname === '/signin') return;
  location.href = `/signin?next=${encodeURIComponent(location.pathname + location.search)}`;
}

/** Fetch `path`; the parsed JSON (or text) body, or an Error with `status` and `body`. */
export async function api(path, opts = {}) {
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

/** A JSON body request (POST, PATCH, ...). */
export function send(method, path, body, opts = {}) {
  return api(path, { method, headers: { 'content-type': 'application/json' }, body: JSON.stringify(body), ...opts });
}

/** Every page of a job's iteration history after `after` (all when null). */
export async function iterationsAfter(id, after) {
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

/** Studies by id, each fetched once per page (display names of study points). */
const studies = new Map();
export function studyOf(id) {
  if (!studies.has(id)) studies.set(id, api(`/v1/studies/${encodeURIComponent(id)}`).catch(() => null));
  return studies.get(id);
}
