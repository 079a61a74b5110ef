-- As SQLite's 0006_progress_phase.sql (Dashboard II, issue 16): the latest
-- iteration's phase, mass and max Q on the job row, so the job list shows
-- them live (like cost, |psi| and Gamma).

ALTER TABLE jobs ADD COLUMN progress_phase     TEXT;
ALTER TABLE jobs ADD COLUMN progress_mass_kg   DOUBLE PRECISION;
ALTER TABLE jobs ADD COLUMN progress_max_q_pa  DOUBLE PRECISION;
