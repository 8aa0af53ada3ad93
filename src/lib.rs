//! rotorfmu: helicopter rotor + inflow model, FMI 2.0 co-simulation FMU and validation workbench.
//!
//! Kernels work in plain nondimensional f64 (normalised by ρ, ΩR and R); SI units live at the
//! boundary (aircraft file, CLI, FMU variables, CSV headers).
// The command line lives in the library (so a program of a user's own can be the CLI plus its
// effects: `cli::run_with_effects`); its modules name the library `rotorfmu::` as the binary did.
extern crate self as rotorfmu;

pub mod aircraft;
pub mod atmosphere;
pub mod cli;
pub mod effects;
pub mod fmi2;
pub mod fmi3;
pub mod inflow;
pub mod interference;
pub mod model;
pub mod reference_data;
pub mod rotor;
pub mod rotor_fmu;
pub mod simulation;
pub mod ssp;
pub mod trim;
pub mod workbench;
