//! Command-line front end. All terminal and file I/O of the tool lives here.

// The doc comments of the argument structs are clap's `--help` text, where brackets are literal
// (`[model] inflow`, `[deg]`): they are not links.
#![allow(rustdoc::broken_intra_doc_links)]

/// `println!` that never panics: a closed reader ends the program quietly (see [`output`]).
macro_rules! outln {
    () => { $crate::cli::output::out(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::cli::output::out(format_args!("{}\n", format_args!($($arg)*))) };
}

/// `print!` that never panics.
macro_rules! out {
    ($($arg:tt)*) => { $crate::cli::output::out(format_args!($($arg)*)) };
}

/// `eprintln!` that never panics (a failing standard error is ignored).
macro_rules! errln {
    () => { $crate::cli::output::err(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::cli::output::err(format_args!("{}\n", format_args!($($arg)*))) };
}

/// `eprint!` that never panics.
macro_rules! err {
    ($($arg:tt)*) => { $crate::cli::output::err(format_args!($($arg)*)) };
}

mod apply;
mod compare;
mod demo;
mod diagnose;
mod fmu;
pub mod output;
mod report;
mod ssp;
mod sweep;
mod synth;
mod trim;

use clap::{Args, Parser, Subcommand};
use rotorfmu::aircraft::{Aircraft, AircraftError};
use rotorfmu::effects::{Effect, EffectSet, catalog};
use rotorfmu::inflow::InflowChoice;
use rotorfmu::model::Rotorcraft;
use std::ffi::OsString;
use std::path::Path;
use std::process::ExitCode;

/// Helicopter rotor + inflow model: trim, validation against flight data, FMU export.
#[derive(Debug, Parser)]
#[command(name = "rotorfmu", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Trim hover, steady climb, or level and climbing flight (--airspeed-kt) at one condition.
    Trim(trim::TrimArgs),
    /// Level-flight power curve: power against airspeed, minimum-power and maximum-range speeds.
    Sweep(sweep::SweepArgs),
    /// Dragon 50 hover flight test: isolated rotors against the Padthe coupling, then the workbench story.
    Demo(demo::DemoArgs),
    /// List the effects catalog with parameters, bounds and references.
    Effects,
    /// Package a co-simulation FMU: the rotor for an aircraft (FMI 2.0, or 3.0 with --fmi 3), or
    /// the example engine.
    Fmu(fmu::FmuArgs),
    /// Write the rotor + turboshaft/governor system as an SSP 1.0 archive (.ssp).
    Ssp(ssp::SspArgs),
    /// Predicted against measured power and collective at every test point; on test-stand data,
    /// every measured thrust, torque and power at the measured controls (WORKBENCH.md).
    Compare(compare::CompareArgs),
    /// Measurement-like data with hidden effects and seeded noise (WORKBENCH.md).
    Synth(synth::SynthArgs),
    /// Which catalog effect is missing: fit, test and rank every candidate (WORKBENCH.md).
    Diagnose(diagnose::DiagnoseArgs),
}

/// A CLI failure: printed as `error: …`, exit code 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl<E: std::error::Error> From<E> for CliError {
    fn from(e: E) -> Self {
        CliError(e.to_string())
    }
}

/// The `rotorfmu` program on these arguments (the first is the program name), with
/// `extra_effects` added to the effects catalog: a user's binary that calls it is the whole CLI
/// with their effects, which aircraft files, `--effects`, `synth`, `diagnose` and `--apply` then
/// know by name (`examples/custom_section_drag.rs`). Exit code 0, or 2 after `error: …`.
pub fn run_with_effects<I, T>(args: I, extra_effects: &[&'static dyn Effect]) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let registered = extra_effects
        .iter()
        .try_for_each(|e| rotorfmu::effects::register(*e).map_err(CliError::from));
    let result = registered.and_then(|()| run(Cli::parse_from(args)));
    output::flush();
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            errln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// Run one parsed command.
pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Trim(args) => trim::run(&args, &args.model),
        Command::Sweep(args) => sweep::run(&args, &args.model),
        Command::Demo(args) => demo::run(&args, &args.model),
        Command::Fmu(args) => fmu::run(&args),
        Command::Ssp(args) => ssp::run(&args),
        Command::Effects => {
            print_catalog();
            Ok(())
        }
        Command::Compare(args) => compare::run(&args, &args.model),
        Command::Synth(args) => synth::run(&args, &args.model),
        Command::Diagnose(args) => diagnose::run(&args, &args.model),
    }
}

/// The physics switches of every command that builds a model: they override the aircraft file,
/// so physics can be switched without editing it.
#[derive(Debug, Clone, Default, Args)]
pub struct Overrides {
    /// Self-induced inflow model: uniform (momentum theory), bemt (blade-element momentum),
    /// pitt_peters (Pitt–Peters dynamic inflow, 3 states) or peters_he (Peters–He finite-state,
    /// 10 states; peters_he:SET picks the set: 1, 3, 6, 10, 15 states or MxQ, highest harmonic ×
    /// highest radial power, e.g. peters_he:4x4). Default: the aircraft file's [model] inflow.
    #[arg(long, value_name = "MODEL")]
    pub inflow: Option<String>,
    /// Effects to switch on (+name) or off (-name), comma separated, e.g. +ground_effect,-tip_loss
    /// (`rotorfmu effects` lists them).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub effects: Option<String>,
    /// Start from the aircraft with every effect off (geometry, drag polar and rotor speed only);
    /// `--effects` then switches effects back on.
    #[arg(long)]
    pub bare: bool,
    /// Model of the rotor_interference effect between twin rotors: padthe (Padthe's uniform
    /// coupling of the mean inflow) or cmtsvt (Guner's Combined Momentum Theory and Simple Vortex
    /// Theory, which also couples the inflow gradients).
    #[arg(long, value_name = "MODEL")]
    pub interference: Option<String>,
}

impl Overrides {
    /// Build the model from an aircraft with these overrides applied.
    pub fn model(&self, aircraft: Aircraft) -> Result<Rotorcraft, CliError> {
        let mut effects = EffectSet::from_aircraft(&aircraft)?;
        if self.bare {
            for name in effects.enabled_names() {
                effects.set_enabled(name, false)?;
            }
        }
        if let Some(list) = &self.effects {
            effects.apply_overrides(list)?;
        }
        if let Some(variant) = &self.interference {
            effects.set_variant("rotor_interference", variant)?;
        }
        let inflow = match &self.inflow {
            Some(name) => InflowChoice::parse(name).map_err(CliError)?,
            None => InflowChoice::parse(&aircraft.model.inflow).map_err(CliError)?,
        };
        Ok(Rotorcraft::with_effects(aircraft, effects, inflow)?)
    }
}

/// Read, parse and check an aircraft file; errors name the file, line and column.
pub fn load_aircraft(path: &Path) -> Result<Aircraft, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError(format!("{}: cannot read: {e}", path.display())))?;
    Aircraft::from_toml_str(&text).map_err(|e| aircraft_error(path, &e))
}

/// `FILE: line L, column C: message` (TOML's own parse errors carry their position already).
fn aircraft_error(path: &Path, e: &AircraftError) -> CliError {
    CliError(format!("{}: {e}", path.display()))
}

fn print_catalog() {
    for effect in catalog() {
        outln!("{}  — {}", effect.name(), effect.description());
        outln!("    reference: {}", effect.reference());
        if !effect.variants().is_empty() {
            outln!("    model: {}", effect.variants().join(" | "));
        }
        for p in effect.parameters() {
            outln!(
                "    {:<18} default {:>10}  [{} … {}] {}  {}",
                p.name,
                p.default,
                p.min,
                p.max,
                p.unit,
                p.description
            );
        }
    }
}
