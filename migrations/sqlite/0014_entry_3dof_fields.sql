-- An entry_3dof iteration's own fields (docs/service.md "3-DOF entry
-- jobs"): its augmented-Lagrangian round, the objective's value in the
-- result's unit, the largest terminal miss in tolerances, the QP step's
-- largest component (rad) and the largest path-bound excess (a share of the
-- bound). NULL for planar rows: `entry_round` NULL reads as no entry fields.
ALTER TABLE iterations ADD COLUMN entry_round                       INTEGER;
ALTER TABLE iterations ADD COLUMN entry_objective_value             REAL;
ALTER TABLE iterations ADD COLUMN entry_max_violation_in_tolerances REAL;
ALTER TABLE iterations ADD COLUMN entry_step_norm_rad               REAL;
ALTER TABLE iterations ADD COLUMN entry_bound_excess                REAL;

-- A study point's objective value, as its job's (jobs.objective_value):
-- NULL for planar points, whose objective is mass_kg.
ALTER TABLE study_points ADD COLUMN objective_value REAL;
