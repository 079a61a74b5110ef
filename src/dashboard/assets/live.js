// edlopt dashboard: live updates. One EventSource per page. Whenever the
// stream is down the page polls (`onPoll`), and a stream the browser gave up
// on is opened again after `retryMs`; once it is back, polling stops. The
// top bar says which it is doing.
import { setLive } from './dom.js';

/**
 * Follow the SSE stream at `url`. `on` maps event names to handlers of the
 * parsed data; `onOpen` runs at each (re)connection (to catch up on what a
 * gap missed); `onPoll()` starts polling and returns its stop function;
 * `done()` says the page no longer needs the stream (an error is then no
 * reason to poll or reconnect). Returns {close}.
 */
export function follow(url, { on = {}, onOpen = null, onPoll, done = () => false, retryMs = 10000 }) {
  let stopPolling = null;
  const poll = () => {
    if (stopPolling) return;
    setLive('poll', 'polling');
    stopPolling = onPoll() || (() => {});
  };
  const unpoll = () => {
    if (stopPolling) stopPolling();
    stopPolling = null;
  };
  if (!('EventSource' in window)) {
    poll();
    return { close: unpoll };
  }
  let es = null;
  let retry = null;
  let closed = false;
  const connect = () => {
    retry = null;
    if (closed || done()) return;
    es = new EventSource(url);
    es.onopen = () => {
      unpoll();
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
      if (closed || done()) { es.close(); return; }
      // The browser retries a dropped stream itself (CONNECTING); a refused
      // one (CLOSED: an HTTP error, a wrong type) it gives up on. Either way
      // the page polls meanwhile.
      poll();
      if (es.readyState === EventSource.CLOSED) {
        es.close();
        if (!retry) retry = setTimeout(connect, retryMs);
      }
    };
  };
  const close = () => {
    closed = true;
    if (retry) clearTimeout(retry);
    retry = null;
    if (es) es.close();
    unpoll();
  };
  window.addEventListener('pagehide', close, { once: true });
  connect();
  return { close };
}

/** Call `fn` every `ms` while the page is visible; returns a stop function. */
export function every(ms, fn) {
  const timer = setInterval(() => { if (!document.hidden) fn(); }, ms);
  window.addEventListener('pagehide', () => clearInterval(timer), { once: true });
  return () => clearInterval(timer);
}
