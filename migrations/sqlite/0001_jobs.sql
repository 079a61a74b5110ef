-- Jobs, their iteration history, their status transitions and their results.
-- The queue is the `jobs` table itself: FIFO by `seq`.

CREATE TABLE jobs (
    seq                INTEGER PRIMARY KEY AUTOINCREMENT,
    id                 TEXT    NOT NULL UNIQUE,
    name               TEXT    NOT NULL,
    problem            TEXT    NOT NULL,
    status             TEXT    NOT NULL,
    case_json          TEXT    NOT NULL,
    warm_start_job_id  TEXT    REFERENCES jobs (id),
    created_at         TEXT    NOT NULL,
    started_at         TEXT,
    finished_at        TEXT,
    attempts           INTEGER NOT NULL DEFAULT 0,
    progress_iteration INTEGER,
    progress_cost      REAL,
    progress_psi_norm  REAL,
    progress_gamma     REAL,
    mass_kg            REAL,
    max_q_pa           REAL,
    error              TEXT
);

CREATE INDEX jobs_status_seq ON jobs (status, seq);
CREATE INDEX jobs_problem_seq ON jobs (problem, seq);

-- One row per solver iteration. `iteration` is the job's own counter; a job
-- re-run after a restart continues after its last stored iteration.
CREATE TABLE iterations (
    job_id               TEXT    NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    iteration            INTEGER NOT NULL,
    cost                 REAL,
    mass_kg              REAL,
    penalty              REAL,
    psi_norm             REAL,
    gamma                REAL,
    step_scale           REAL,
    cone_half_angle_deg  REAL,
    parachute_diameter_m REAL,
    switch_time_s        REAL,
    max_q_pa             REAL,
    phase                TEXT    NOT NULL,
    PRIMARY KEY (job_id, iteration)
) WITHOUT ROWID;

-- Every status a job went through, with the SSE event id it was sent under.
CREATE TABLE transitions (
    job_id   TEXT    NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    event_id INTEGER NOT NULL,
    status   TEXT    NOT NULL,
    at       TEXT    NOT NULL,
    PRIMARY KEY (job_id, event_id)
) WITHOUT ROWID;

-- The full SolveResult (CASES.md) as JSON.
CREATE TABLE results (
    job_id TEXT NOT NULL PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    json   TEXT NOT NULL
) WITHOUT ROWID;
