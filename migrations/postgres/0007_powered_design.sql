-- The powered terminal phase's design in every stored iteration: as SQLite's 0010.
ALTER TABLE iterations ADD COLUMN ignition_time_s DOUBLE PRECISION;
ALTER TABLE iterations ADD COLUMN max_thrust_n DOUBLE PRECISION;
ALTER TABLE iterations ADD COLUMN propellant_mass_kg DOUBLE PRECISION;
