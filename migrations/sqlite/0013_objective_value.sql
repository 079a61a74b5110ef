-- The value of a finished job's objective in its unit, for the listing:
-- an entry_3dof job's `objective_value` (its objective is named in the
-- result). NULL for planar jobs (their objective is `mass_kg`) and for jobs
-- without a result.
ALTER TABLE jobs ADD COLUMN objective_value REAL;
