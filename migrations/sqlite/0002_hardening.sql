-- Issue 12 (hardening).
--
-- Results: stored compressed (`encoding` 'deflate': raw DEFLATE of the JSON),
-- with the summary (the result without its trajectory) in its own column so
-- that job reads, lists and the SSE `done` event never touch the large part.
-- Rows written before this migration keep their JSON as it was
-- (`encoding` 'json'); the summary is computed here, in place, and the server
-- recompresses such rows at start-up.
CREATE TABLE results_v2 (
    job_id       TEXT NOT NULL PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    encoding     TEXT NOT NULL CHECK (encoding IN ('json', 'deflate')),
    data         BLOB NOT NULL,
    summary_json TEXT NOT NULL
) WITHOUT ROWID;

INSERT INTO results_v2 (job_id, encoding, data, summary_json)
SELECT job_id, 'json', CAST(json AS BLOB), json_remove(json, '$.trajectory') FROM results;

DROP TABLE results;
ALTER TABLE results_v2 RENAME TO results;

-- Idempotent submission: the client's `Idempotency-Key`, unique when given.
ALTER TABLE jobs ADD COLUMN idempotency_key TEXT;
CREATE UNIQUE INDEX jobs_idempotency_key ON jobs (idempotency_key)
    WHERE idempotency_key IS NOT NULL;

-- A one-row table `/healthz` writes to, to learn whether writes succeed.
CREATE TABLE health (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    at TEXT NOT NULL
);
