//! Write your own effect and have `diagnose` consider it.
//!
//! An effect that acts inside the physics (section aerodynamics, induced velocity, rotor loads)
//! is an [`crate::effects::Effect`] with a hook ([`crate::effects::hooks`]), registered with
//! [`crate::effects::register`] (the CLI: [`crate::cli::run_with_effects`]); it then behaves like a
//! catalog effect everywhere, `--apply` included (`examples/custom_section_drag.rs`). What this
//! module adds is simpler: an effect on the *outputs* of each trimmed point — a power or
//! collective correction that depends on the point's conditions, its trimmed state and a few
//! parameters: an accessory load, an installation loss, a gauge calibration, a correlation of
//! their own.
//!
//! Implement [`OutputEffect`] and pass it in [`crate::workbench::diagnose::DiagnoseOptions`]`::custom`:
//! it becomes a candidate like any catalog effect (applicability, signature at its defaults,
//! score test, Levenberg–Marquardt fit of all its parameters within their bounds, F/LR, AICc,
//! Holm, cross-validation, identifiability). `examples/custom_effect.rs` shows one.
//!
//! A custom winner is reported like any other but cannot be written into an aircraft file
//! (`--apply` only knows the catalog), so a diagnose sequence stops after it.

use crate::effects::ParameterSpec;
use crate::workbench::compare::PointPrediction;
use crate::workbench::measurements::TestPoint;

/// An effect on each trimmed point's predicted power and collective.
pub trait OutputEffect: std::fmt::Debug + Send + Sync {
    /// Name shown in the ranking (must not clash with a catalog effect).
    fn name(&self) -> &str;
    /// One line: what it changes and why.
    fn description(&self) -> &str;
    /// Its parameters; `default` is where the fit starts and the signature is taken, and every
    /// fit stays within `min`..`max`.
    fn parameters(&self) -> &[ParameterSpec];
    /// Why it cannot act on these points, if so (listed under "not applicable").
    fn not_applicable(&self, _points: &[TestPoint]) -> Option<String> {
        None
    }
    /// Change the prediction of one point for these parameter values. `prediction.power` is the
    /// engine-side power \[W\], `prediction.collective` the collective \[rad\];
    /// `prediction.derived` has z/R, C_T/σ, tip Mach and density ratio of the trimmed point.
    fn adjust(&self, values: &[f64], point: &TestPoint, prediction: &mut PointPrediction);
}
