-- As SQLite's 0011_result_data.sql: the compressed result in its own table
-- (`result_data`), the summary alone in `results`, so that the hot reads
-- (a job's summary, the SSE `done` event, warm-start checks) never load the
-- blob. Every existing row moves, unchanged; the old table is dropped
-- whole, which frees its storage at once.
CREATE TABLE result_data (
    job_id   TEXT  NOT NULL PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    encoding TEXT  NOT NULL CHECK (encoding IN ('json', 'deflate')),
    data     BYTEA NOT NULL
);

INSERT INTO result_data (job_id, encoding, data)
SELECT job_id, encoding, data FROM results;

CREATE TABLE results_v3 (
    job_id       TEXT NOT NULL PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    summary_json TEXT NOT NULL
);

INSERT INTO results_v3 (job_id, summary_json)
SELECT job_id, summary_json FROM results;

DROP TABLE results;
ALTER TABLE results_v3 RENAME TO results;
ALTER INDEX results_v3_pkey RENAME TO results_pkey;
