"""edlopt-client: the edlopt job service from Python.

`edlopt_client_api` is generated from the service's `openapi.yaml` (every
route, typed models); this package is the small layer an engineer's
script wants on top::

    from edlopt_client import Edlopt
    ed = Edlopt("http://127.0.0.1:8080", token="...")
    result = ed.submit_and_wait(case)              # follows the job's SSE
    points = ed.study_and_wait(study)["points"]  # a study's results table
    df = ed.trajectory_frame(result)               # pandas (extra `pandas`)
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

import httpx

from edlopt_client_api import AuthenticatedClient, Client

from .sse import Event, follow

__all__ = ["Edlopt", "EdloptError", "Event", "JobFailed", "from_env"]

# The job statuses after which nothing changes (`JobStatus` in openapi.yaml).
JOB_TERMINAL = {"converged", "stalled", "infeasible", "diverged", "out_of_model", "cancelled", "failed"}
# The study statuses after which nothing changes (`StudyStatus`).
STUDY_TERMINAL = {"finished", "cancelled"}


class EdloptError(Exception):
    """A request the service refused: its status and its JSON error body."""

    def __init__(self, status: int, body: Any):
        self.status = status
        self.body = body
        field = body.get("field") if isinstance(body, dict) else None
        message = body.get("message") if isinstance(body, dict) else body
        super().__init__(f"{status}: {message}" + (f" (field {field})" if field else ""))


class JobFailed(Exception):
    """A job that ended without a result."""

    def __init__(self, job_id: str, status: str):
        self.job_id = job_id
        self.status = status
        super().__init__(f"job {job_id} ended {status} without a result")


def _json(r: httpx.Response) -> Any:
    try:
        body = r.json()
    except ValueError:
        body = r.text
    if r.status_code >= 400:
        raise EdloptError(r.status_code, body)
    return body


class Edlopt:
    """A connection to one edlopt server. `token` is a bearer token
    (`edlopt token create`); leave it out for a server run with `--auth off`."""

    def __init__(self, url: str, token: str | None = None, *, timeout_s: float = 60.0):
        timeout = httpx.Timeout(timeout_s)
        if token:
            self.api: Client | AuthenticatedClient = AuthenticatedClient(
                base_url=url.rstrip("/"), token=token, timeout=timeout
            )
        else:
            self.api = Client(base_url=url.rstrip("/"), timeout=timeout)
        self.http = self.api.get_httpx_client()

    # -- jobs -----------------------------------------------------------
    def submit(self, case: dict, *, idempotency_key: str | None = None) -> dict:
        """Queue a case (docs/cases.md); its `{id, status, links}`."""
        headers = {"Idempotency-Key": idempotency_key} if idempotency_key else {}
        return _json(self.http.post("/v1/jobs", json=case, headers=headers))

    def job(self, job_id: str) -> dict:
        return _json(self.http.get(f"/v1/jobs/{job_id}"))

    def result(self, job_id: str) -> dict:
        """A finished job's whole result (design, masses, trajectory, ...)."""
        return _json(self.http.get(f"/v1/jobs/{job_id}/result"))

    def wait(self, job_id: str, on_event: Callable[[Event], None] | None = None) -> dict:
        """Follow a job's events until `done`; the `done` event's data
        (`{status, result_summary}`)."""
        for ev in follow(self.http, f"/v1/jobs/{job_id}/events"):
            if on_event:
                on_event(ev)
            if ev.event == "done":
                return ev.data
        # A stream that ends without `done` (the server stopping): ask.
        return {"status": self.job(job_id)["status"]}

    def submit_and_wait(
        self,
        case: dict,
        *,
        on_progress: Callable[[dict], None] | None = None,
        idempotency_key: str | None = None,
    ) -> dict:
        """Submit a case, follow its progress over SSE (`on_progress` gets
        each `progress` event's data: iteration, cost, |psi|, design, ...),
        and return its result. Raises `JobFailed` if it ends without one."""
        job_id = self.submit(case, idempotency_key=idempotency_key)["id"]

        def seen(ev: Event) -> None:
            if on_progress and ev.event == "progress":
                on_progress(ev.data)

        done = self.wait(job_id, seen)
        try:
            return self.result(job_id)
        except EdloptError as e:
            if e.status == 409:
                raise JobFailed(job_id, done.get("status", "unknown")) from e
            raise

    # -- studies --------------------------------------------------------
    def submit_study(self, study: dict) -> dict:
        """Create a study (docs/studies.md): its `{id, status, ...}`."""
        return _json(self.http.post("/v1/studies", json=study))

    def study(self, study_id: str) -> dict:
        return _json(self.http.get(f"/v1/studies/{study_id}"))

    def study_results(self, study_id: str) -> dict:
        """The results table: `{"id", "status", "paths", "points": [...], "threshold"}`."""
        return _json(self.http.get(f"/v1/studies/{study_id}/results"))

    def study_and_wait(
        self, study: dict, *, on_point: Callable[[dict], None] | None = None
    ) -> dict:
        """Create a study, follow its events until it ends (`on_point` gets
        each finished point's results row), and return its results table."""
        study_id = self.submit_study(study)["id"]
        for ev in follow(self.http, f"/v1/studies/{study_id}/events"):
            if on_point and ev.event == "point":
                on_point(ev.data)
            if ev.event == "done":
                break
        return self.study_results(study_id)

    # -- tables ---------------------------------------------------------
    @staticmethod
    def trajectory_frame(result: dict):
        """A result's trajectory as a pandas DataFrame, one row per sample
        (needs the `pandas` extra: `pip install 'edlopt-client[pandas]'`)."""
        try:
            import pandas as pd
        except ImportError as e:  # the optional extra
            raise ImportError("trajectory_frame needs pandas: pip install 'edlopt-client[pandas]'") from e
        traj = result["trajectory"]
        columns = {k: v for k, v in traj.items() if isinstance(v, list)}
        return pd.DataFrame(columns)


def from_env() -> Edlopt:
    """The server named by `EDLOPT_URL` (default http://127.0.0.1:8080),
    with the token in `EDLOPT_TOKEN` if set."""
    return Edlopt(os.environ.get("EDLOPT_URL", "http://127.0.0.1:8080"), os.environ.get("EDLOPT_TOKEN"))
