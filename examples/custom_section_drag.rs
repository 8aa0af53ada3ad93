//! A user-written effect that acts inside the blade-element sweep: the whole `rotorfmu` CLI plus
//! one effect the catalog does not have.
//!
//! The effect: leading-edge erosion. Sand and rain wear the leading edge fastest where the blade
//! meets them fastest, near the tip; the roughened section loses its laminar run and its drag
//! rises. Modelled as a drag increment growing with the square of the radius,
//! Δc_d(r) = Δc_d,tip · (r/R)², on every forward-flowing element (measured increments of eroded
//! aerofoils, 0.002–0.01 and more: Sareen, Sapre and Selig, "Effects of leading edge erosion on
//! wind turbine blade performance", Wind Energy 17, 2014).
//!
//! Because the program is the CLI with this effect registered, every command knows it by name:
//!
//! ```text
//! cargo build --release --example custom_section_drag
//! B=target/release/examples/custom_section_drag
//! $B effects                                   # listed after the catalog
//! $B synth --aircraft A.toml --conditions C.csv --effects +leading_edge_erosion -o data.csv
//! $B diagnose --aircraft A.toml --data data.csv --apply fixed.toml
//! ```
//!
//! and an aircraft file can switch it on with `[effects.leading_edge_erosion]`.

use rotorfmu::effects::{
    Effect, ParameterSpec, Physics, SectionCoefficients, SectionHook, SectionState,
};
use std::process::ExitCode;
use std::sync::Arc;

/// The effect as the catalog sees it: name, parameters, reference; switching it on pushes the
/// section hook.
#[derive(Debug)]
struct LeadingEdgeErosion;

const PARAMETERS: &[ParameterSpec] = &[ParameterSpec {
    name: "tip_drag_increment",
    unit: "-",
    default: 0.004,
    min: 0.0,
    max: 0.05,
    typical: [0.0, 0.012],
    description: "drag coefficient increment at the tip (eroded leading edge)",
}];

impl Effect for LeadingEdgeErosion {
    fn name(&self) -> &'static str {
        "leading_edge_erosion"
    }
    fn reference(&self) -> &'static str {
        "eroded-aerofoil drag increments (Sareen, Sapre and Selig, Wind Energy 17, 2014)"
    }
    fn description(&self) -> &'static str {
        "section drag rises toward the tip where the leading edge wears: Δc_d = Δc_d,tip (r/R)²"
    }
    fn parameters(&self) -> &'static [ParameterSpec] {
        PARAMETERS
    }
    fn apply(&self, values: &[f64], _variant: &str, physics: &mut Physics) {
        physics.hooks.section.push(Arc::new(ErodedSection {
            tip_drag_increment: values[0],
        }));
    }
}

/// The section hook: runs at every blade element inside the sweep.
#[derive(Debug)]
struct ErodedSection {
    tip_drag_increment: f64,
}

impl SectionHook for ErodedSection {
    fn adjust(&self, state: &SectionState, coefficients: &mut SectionCoefficients) {
        coefficients.drag += self.tip_drag_increment * state.radius * state.radius;
    }
}

fn main() -> ExitCode {
    rotorfmu::cli::run_with_effects(std::env::args_os(), &[&LeadingEdgeErosion])
}
