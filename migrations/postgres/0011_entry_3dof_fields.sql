-- As SQLite's 0014_entry_3dof_fields.sql: an entry_3dof iteration's round,
-- objective value, largest terminal miss in tolerances, step norm (rad) and
-- path-bound excess; NULL for planar rows.
ALTER TABLE iterations ADD COLUMN entry_round                       BIGINT;
ALTER TABLE iterations ADD COLUMN entry_objective_value             DOUBLE PRECISION;
ALTER TABLE iterations ADD COLUMN entry_max_violation_in_tolerances DOUBLE PRECISION;
ALTER TABLE iterations ADD COLUMN entry_step_norm_rad               DOUBLE PRECISION;
ALTER TABLE iterations ADD COLUMN entry_bound_excess                DOUBLE PRECISION;

-- A study point's objective value (NULL for planar points).
ALTER TABLE study_points ADD COLUMN objective_value DOUBLE PRECISION;
