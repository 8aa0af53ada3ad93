//! Validation workbench: the physics-independent layers.
//!
//! Everything here is pure computation on plain numbers: no printing, no files written, no
//! dependency on the rotor model. The physics-facing commands (`compare`, `diagnose`, `synth`,
//! `demo`) are built on top of these pieces.
//!
//! # Modules, in the order a validation run uses them
//!
//! * [`measurements`] — read a test-point CSV (`name [unit]` headers) into SI:
//!   [`measurements::load_measurements`]`(path, &LoadOptions { required, grouping_columns })`
//!   → [`measurements::MeasurementSet`] with `points` ([`measurements::TestPoint`]: mass, ISA
//!   state, wheel height, rotor speed, speeds, measured power/collective), extra numeric
//!   `conditions`, text `groupings`, `defaults_applied` (say each once via
//!   [`measurements::DefaultApplied::sentence`]), `rejected_rows` and `notes`. Malformed files
//!   give a [`measurements::MeasurementError`] naming file, line and column.
//!   [`measurements::MeasurementSet::partition_conditions`] hands the conditions to `partition`
//!   displayed in the file's own units.
//! * [`stand`] — test-stand data ([`measurements::MeasurementKind::Stand`]):
//!   [`stand::compare_stand`] predicts each measured thrust, torque, power or coefficient at the
//!   measured collective and rotor speed, and torque/power/figure of merit at the measured thrust.
//! * [`stats`] — [`stats::prediction_errors`] (mean, RMS, max |e|; absolute and %, positive =
//!   over-prediction), [`stats::nested_f_test`], [`stats::likelihood_ratio_test`],
//!   [`stats::aicc`], [`stats::holm_adjust`], and for candidate effects a
//!   [`stats::BaseSpan`] built once from the base fit's Jacobian, giving
//!   [`stats::BaseSpan::score_test`] (signature projected off the base span, χ² p-value, fraction
//!   of residual explained) and [`stats::BaseSpan::collinearity`] (cosine and variance inflation
//!   between two projected signatures) and [`stats::BaseSpan::detection_limit`] (smallest effect
//!   detected with a given power, for `synth`). Normal, t, χ² and F CDFs/quantiles are here too.
//! * [`fit`] — implement [`fit::FitProblem`] (residuals already divided by their noise, bounds,
//!   parameter scales) and call [`fit::LevenbergMarquardt::fit`]`(&problem, &initial)` →
//!   [`fit::FitReport`]: parameters, covariance σ²(JᵀJ)⁻¹, standard errors, t intervals, RSS, dof,
//!   Jacobian at the solution (feed it to `BaseSpan`), rank/condition number, parameters at a bound.
//!   A singular JᵀJ yields a report without covariance, not an error.
//! * [`partition`] — [`partition::find_failure_region`]`(residuals, conditions, options, meaning)`
//!   → [`partition::PartitionResult`] with the depth ≤ 2 tree, the [`partition::Region`] where the
//!   error concentrates (conditions, n, mean inside/outside, permutation p-value) and the sentence
//!   ("power is over-predicted by 7.9 % where wheel_height < 18 ft (42 points); elsewhere −0.3 %",
//!   or "no region where the error concentrates").
//! * [`crossval`] — [`crossval::make_folds`]`(n, k, groups, seed)` holds out whole groups when
//!   given labels; [`crossval::cross_validate`]`(folds, fit, residuals)` runs any fit/predict pair.
//! * [`rng`] — [`rng::SeededRng`]: xoshiro256** seeded by SplitMix64, uniform, Box–Muller normal,
//!   shuffle; deterministic for tests and synthetic data.
//!
//! # Conventions
//!
//! * SI inside (kg, N, m, K, kg/m³, rad/s, m/s, W, rad); display units only in sentences.
//! * Residual sign: predicted − measured, so positive means the model over-predicts.
//! * Fits minimise ½‖r‖² of noise-weighted residuals; with [`stats::NoiseScale::Estimated`] the
//!   noise scale is re-estimated as RSS/dof, with [`stats::NoiseScale::Known`] it is taken as 1.

pub mod compare;
pub mod crossval;
pub mod custom;
pub mod design;
pub mod diagnose;
pub mod fit;
pub mod measurements;
pub mod partition;
pub mod report;
pub mod rng;
pub mod spanwise;
pub mod stand;
pub mod stand_diagnose;
pub mod stats;
pub mod synth;
pub mod tolerance;

#[cfg(test)]
mod workflow_tests;
