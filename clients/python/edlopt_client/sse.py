"""Server-sent events over httpx: the lines of `text/event-stream` as
`Event`s, resuming with `Last-Event-ID` when the connection drops."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import httpx


@dataclass
class Event:
    """One event: its id (the stream's resume point), name and JSON data."""

    id: int | None
    event: str
    data: Any


def parse(lines: Iterator[str]) -> Iterator[Event]:
    """Events of an event-stream's lines (comments and keep-alives skipped)."""
    ev_id: int | None = None
    name = "message"
    data: list[str] = []
    for line in lines:
        if line == "":
            if data:
                text = "\n".join(data)
                try:
                    value = json.loads(text)
                except ValueError:
                    value = text
                yield Event(ev_id, name, value)
            ev_id, name, data = None, "message", []
            continue
        if line.startswith(":"):
            continue
        field, _, value = line.partition(":")
        value = value[1:] if value.startswith(" ") else value
        if field == "id":
            ev_id = int(value) if value.isdigit() else None
        elif field == "event":
            name = value
        elif field == "data":
            data.append(value)


def follow(
    http: httpx.Client,
    path: str,
    *,
    last_event_id: int | None = None,
    retries: int = 5,
    retry_wait_s: float = 1.0,
) -> Iterator[Event]:
    """Every event of the stream at `path` until the server ends it. A
    dropped connection is resumed after the last event seen, up to
    `retries` times in a row."""
    failures = 0
    while True:
        headers = {"Accept": "text/event-stream"}
        if last_event_id is not None:
            headers["Last-Event-ID"] = str(last_event_id)
        try:
            with http.stream("GET", path, headers=headers, timeout=httpx.Timeout(30.0, read=None)) as r:
                if r.status_code != 200:
                    r.read()
                    raise httpx.HTTPStatusError(
                        f"GET {path}: {r.status_code} {r.text}", request=r.request, response=r
                    )
                for ev in parse(r.iter_lines()):
                    failures = 0
                    if ev.id is not None:
                        last_event_id = ev.id
                    yield ev
            return
        except (httpx.TransportError, httpx.RemoteProtocolError):
            failures += 1
            if failures > retries:
                raise
            time.sleep(retry_wait_s)
