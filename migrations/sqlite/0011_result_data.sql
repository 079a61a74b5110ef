-- Hot columns never touch the result blob. SQLite stores a row's columns in
-- order, and a value past a large one is reached only by walking the large
-- one's overflow pages: the summary, stored after the compressed result,
-- cost a walk through megabytes on every read. The blob now has its own
-- table (`result_data`, a rowid table: large rows are what it is for), and
-- `results` keeps the summary alone. Every existing row moves, unchanged.
CREATE TABLE result_data (
    job_id   TEXT NOT NULL PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    encoding TEXT NOT NULL CHECK (encoding IN ('json', 'deflate')),
    data     BLOB NOT NULL
);

INSERT INTO result_data (job_id, encoding, data)
SELECT job_id, encoding, data FROM results;

CREATE TABLE results_v3 (
    job_id       TEXT NOT NULL PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    summary_json TEXT NOT NULL
) WITHOUT ROWID;

INSERT INTO results_v3 (job_id, summary_json)
SELECT job_id, summary_json FROM results;

DROP TABLE results;
ALTER TABLE results_v3 RENAME TO results;
