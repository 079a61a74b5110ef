-- Pre-solve iterations are stored too: each row names the stage it belongs
-- to (`presolve`, `presolve_bounded`, `main`), its number within that stage
-- and the stage's integration step. `iteration` stays the job-wide row
-- number, monotone over the stages. Rows stored before this are main
-- iterations: NULL here reads as `main`, numbered by `iteration`.
ALTER TABLE iterations ADD COLUMN stage            TEXT;
ALTER TABLE iterations ADD COLUMN stage_iteration  INTEGER;
ALTER TABLE iterations ADD COLUMN stage_step_s     REAL;
