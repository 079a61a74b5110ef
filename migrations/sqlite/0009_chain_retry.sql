-- A chained grid point that does not end `converged` from its predecessor's
-- answer is solved once more from the case's own guess (docs/studies.md,
-- "Grid"): `retry_job_id` is that second job's id, stored before the job is
-- inserted (as `job_id` is), so a restart neither loses nor repeats it. The
-- point's row reports the better of the two attempts, `start` saying which.
ALTER TABLE study_points ADD COLUMN retry_job_id TEXT;
CREATE UNIQUE INDEX study_points_retry_job ON study_points (retry_job_id);
