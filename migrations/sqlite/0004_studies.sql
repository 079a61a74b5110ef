-- Studies (issue 14, STUDIES.md): a base case, what varies, and the child
-- jobs it runs. A study's points are rows of `study_points`; a point gets its
-- job id *before* the job is inserted, so a restart finds either both or a
-- point whose job it must (re)create: no point ever runs twice.

CREATE TABLE studies (
    seq            INTEGER PRIMARY KEY AUTOINCREMENT,
    id             TEXT    NOT NULL UNIQUE,
    name           TEXT    NOT NULL,
    -- Team hook (issue 13): owners arrive with tokens; until then every study is `local`.
    owner          TEXT    NOT NULL DEFAULT 'local',
    kind           TEXT    NOT NULL,
    status         TEXT    NOT NULL,
    -- The validated study (StudySpec: name, base_case, sweep) as JSON.
    spec_json      TEXT    NOT NULL,
    created_at     TEXT    NOT NULL,
    finished_at    TEXT,
    -- Threshold studies: the outcome so far (final once the study is finished).
    threshold_json TEXT
);

CREATE INDEX studies_status ON studies (status, seq);

CREATE TABLE study_points (
    study_id             TEXT    NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
    idx                  INTEGER NOT NULL,
    -- {"path": value, ...} in the sweep's order.
    values_json          TEXT    NOT NULL,
    -- Assigned when the point is scheduled (NULL: a chained point not yet due).
    job_id               TEXT    UNIQUE,
    -- The job this point warm-starts from, if any.
    warm_start_job_id    TEXT,
    -- Threshold attempts: `guess` or `warm`.
    start                TEXT,
    -- Set once the point's job has finished and the study has taken it in.
    status               TEXT,
    iterations           INTEGER,
    mass_kg              REAL,
    max_q_pa             REAL,
    cone_half_angle_deg  REAL,
    parachute_diameter_m REAL,
    switch_time_s        REAL,
    wall_s               REAL,
    PRIMARY KEY (study_id, idx)
) WITHOUT ROWID;

-- The study's SSE events (`point`, `status`, `done`), numbered per study from 1.
CREATE TABLE study_events (
    study_id TEXT    NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
    event_id INTEGER NOT NULL,
    event    TEXT    NOT NULL,
    data     TEXT    NOT NULL,
    PRIMARY KEY (study_id, event_id)
) WITHOUT ROWID;

-- Child jobs are ordinary jobs that know their study.
ALTER TABLE jobs ADD COLUMN study_id TEXT;
ALTER TABLE jobs ADD COLUMN study_index INTEGER;
CREATE INDEX jobs_study ON jobs (study_id, study_index);
