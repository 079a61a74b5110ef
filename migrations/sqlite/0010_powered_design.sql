-- The powered terminal phase's design in every stored iteration
-- (docs/model.md §12): ignition time t_s2, full thrust, loaded propellant.
-- NULL for the other problems and for iterations stored before.
ALTER TABLE iterations ADD COLUMN ignition_time_s REAL;
ALTER TABLE iterations ADD COLUMN max_thrust_n REAL;
ALTER TABLE iterations ADD COLUMN propellant_mass_kg REAL;
