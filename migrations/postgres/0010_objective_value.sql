-- As SQLite's 0013_objective_value.sql: a finished entry_3dof job's
-- objective value, for the listing; NULL for planar jobs and jobs without
-- a result.
ALTER TABLE jobs ADD COLUMN objective_value DOUBLE PRECISION;
