// Unit tests of the live updates (live.js) against a fake EventSource and
// fake timers: `node --test tests/js/`.
import assert from 'node:assert/strict';
import { mock, test } from 'node:test';

// The page globals live.js and dom.js read at load.
const live = { state: null, text: null };
const liveEl = { classList: { remove() {}, toggle(c, on) { if (on) live.state = c; } } };
globalThis.document = {
  hidden: false,
  querySelector: (sel) => {
    if (sel === '#live') return liveEl;
    if (sel === '#live-text') return { set textContent(t) { live.text = t; } };
    return null;
  },
};
globalThis.window = { addEventListener() {} };

class FakeEventSource {
  static CONNECTING = 0;
  static OPEN = 1;
  static CLOSED = 2;
  static all = [];
  constructor(url) {
    this.url = url;
    this.readyState = FakeEventSource.CONNECTING;
    this.listeners = {};
    FakeEventSource.all.push(this);
  }
  addEventListener(name, fn) { (this.listeners[name] ||= []).push(fn); }
  close() { this.readyState = FakeEventSource.CLOSED; }
  open() { this.readyState = FakeEventSource.OPEN; this.onopen(); }
  emit(name, data) { for (const fn of this.listeners[name] || []) fn({ data: JSON.stringify(data) }); }
  // A drop the browser retries (CONNECTING) or a refusal it gives up on (CLOSED).
  fail(readyState) { this.readyState = readyState; this.onerror(); }
}
globalThis.EventSource = FakeEventSource;
window.EventSource = FakeEventSource;

const { follow } = await import('../../src/dashboard/assets/live.js');

function harness(opts = {}) {
  FakeEventSource.all = [];
  const seen = { polls: 0, stops: 0, opens: 0, points: [] };
  const stream = follow('/v1/studies/s/events', {
    retryMs: 1000,
    onOpen: () => { seen.opens += 1; },
    onPoll: () => { seen.polls += 1; return () => { seen.stops += 1; }; },
    on: { point: (d) => seen.points.push(d) },
    ...opts,
  });
  return { stream, seen, es: () => FakeEventSource.all.at(-1) };
}

test('events reach their handlers and the top bar says live', () => {
  const { seen, es } = harness();
  es().open();
  es().emit('point', { index: 3 });
  assert.deepEqual(seen.points, [{ index: 3 }]);
  assert.equal(seen.opens, 1);
  assert.equal(seen.polls, 0);
  assert.deepEqual([live.state, live.text], ['on', 'live']);
});

test('a dropped stream polls at once and stops polling when the browser reconnects', () => {
  const { seen, es } = harness();
  es().open();
  es().fail(FakeEventSource.CONNECTING);
  assert.equal(seen.polls, 1);
  assert.deepEqual([live.state, live.text], ['poll', 'polling']);
  // A second error of the same outage does not start a second poller.
  es().fail(FakeEventSource.CONNECTING);
  assert.equal(seen.polls, 1);
  es().open();
  assert.equal(seen.stops, 1);
  assert.equal(seen.opens, 2, 'a reconnection catches up');
  assert.equal(FakeEventSource.all.length, 1, 'the browser reconnected the same stream');
});

test('a refused stream polls, and is opened again after retryMs until it is back', () => {
  mock.timers.enable({ apis: ['setTimeout'] });
  try {
    const { seen, es } = harness();
    es().fail(FakeEventSource.CLOSED);
    assert.equal(seen.polls, 1);
    assert.equal(FakeEventSource.all.length, 1);
    mock.timers.tick(999);
    assert.equal(FakeEventSource.all.length, 1);
    mock.timers.tick(1);
    assert.equal(FakeEventSource.all.length, 2, 'opened again');
    es().fail(FakeEventSource.CLOSED);
    mock.timers.tick(1000);
    assert.equal(FakeEventSource.all.length, 3, 'and again');
    assert.equal(seen.polls, 1, 'one poller all along');
    es().open();
    assert.equal(seen.stops, 1);
    assert.deepEqual([live.state, live.text], ['on', 'live']);
  } finally {
    mock.timers.reset();
  }
});

test('once done, an error neither polls nor reconnects', () => {
  mock.timers.enable({ apis: ['setTimeout'] });
  try {
    let over = false;
    const { seen, es } = harness({ done: () => over });
    es().open();
    over = true;
    es().fail(FakeEventSource.CLOSED);
    mock.timers.tick(5000);
    assert.equal(seen.polls, 0);
    assert.equal(FakeEventSource.all.length, 1);
  } finally {
    mock.timers.reset();
  }
});

test('close ends the stream, a pending reconnection and the polling', () => {
  mock.timers.enable({ apis: ['setTimeout'] });
  try {
    const { stream, seen, es } = harness();
    es().fail(FakeEventSource.CLOSED);
    stream.close();
    assert.equal(seen.stops, 1);
    mock.timers.tick(5000);
    assert.equal(FakeEventSource.all.length, 1);
  } finally {
    mock.timers.reset();
  }
});
