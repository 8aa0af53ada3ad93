//! `rotorfmu` command line: trim, demo, effects, compare, synth, diagnose and fmu.

use std::process::ExitCode;

fn main() -> ExitCode {
    rotorfmu::cli::run_with_effects(std::env::args_os(), &[])
}
