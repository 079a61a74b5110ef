// edlopt dashboard: live updates. One EventSource per page; after repeated
// failures the page falls back to polling (`onPoll`), and the top bar says
// which it is doing.
import { setLive } from './dom.js';

/**
 * Follow the SSE stream at `url`. `on` maps event names to handlers of the
 * parsed data; `done()` says the page no longer needs the stream (a late
 * error is then no reason to poll). Returns {close}.
 */
export function follow(url, { on = {}, onOpen = null, onPoll, done = () => false, maxFailures = 5 }) {
  if (!('EventSource' in window)) {
    setLive('poll', 'polling');
    onPoll();
    return { close() {} };
  }
  const es = new EventSource(url);
  let failures = 0;
  es.onopen = () => {
    failures = 0;
    setLive('on', 'live');
    if (onOpen) onOpen();
  };
  for (const [name, fn] of Object.entries(on)) {
    es.addEventListener(name, (ev) => {
      let data = null;
      try { data = JSON.parse(ev.data); } catch (_) { data = null; }
      fn(data);
    });
  }
  es.onerror = () => {
    failures += 1;
    if (done()) return;
    if (es.readyState === EventSource.CLOSED || failures > maxFailures) {
      es.close();
      setLive('poll', 'polling');
      onPoll();
    } else {
      setLive('off', 'reconnecting…');
    }
  };
  window.addEventListener('pagehide', () => es.close(), { once: true });
  return { close: () => es.close() };
}

/** Call `fn` every `ms` while the page is visible; returns a stop function. */
export function every(ms, fn) {
  const timer = setInterval(() => { if (!document.hidden) fn(); }, ms);
  window.addEventListener('pagehide', () => clearInterval(timer), { once: true });
  return () => clearInterval(timer);
}
