-- As SQLite's 0012_iteration_stage.sql: each iteration row names its stage
-- (`presolve`, `presolve_bounded`, `main`), its number within that stage and
-- the stage's integration step; `iteration` stays the job-wide row number.
-- Rows stored before this are main iterations: NULL reads as `main`.

ALTER TABLE iterations ADD COLUMN stage            TEXT;
ALTER TABLE iterations ADD COLUMN stage_iteration  BIGINT;
ALTER TABLE iterations ADD COLUMN stage_step_s     DOUBLE PRECISION;
