-- A chained grid point's retry from the case's own guess: as SQLite's 0009.
ALTER TABLE study_points ADD COLUMN retry_job_id TEXT;
CREATE UNIQUE INDEX study_points_retry_job ON study_points (retry_job_id);
