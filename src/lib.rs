//! railbridge: an FMI 2.0 Co-Simulation master that loads, steps and sweeps any FMU.
