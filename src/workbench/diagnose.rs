//! Which effect is missing? Every catalog effect not yet in the model is a candidate: switch it
//! on, fit its parameter to the measurements, and see how much of the residual it explains and
//! whether that is more than noise could.
//!
//! Read top-down:
//! 1. [`WeightedData`] — the residual vector: power errors over σ_P·P_measured, collective errors
//!    over σ_θ, one row per measured number of every point the base model trims.
//! 2. [`ModelFit`] — a [`FitProblem`] over chosen (effect, parameter) pairs of a model.
//! 3. [`diagnose`] — base model (optionally refitting the parameters of the effects already on),
//!    then per candidate: applicability, switch-on signature, score test, LM fit, F-test / LR,
//!    AICc, grouped cross-validation, detection limit; Holm across candidates; identifiability of
//!    near-collinear pairs; ranking and verdict.
//!
//! The fitted parameter of each catalog effect is its strength-like one ([`fitted_parameters`]);
//! the others stay at their defaults (fitting, say, a drag-divergence Mach and a coefficient
//! together from hover data would not be identifiable). An effect with several forms (κ on the
//! induced velocity, on the power, on the inflow load; two ground-effect correlations; …) is one
//! candidate per form ([`crate::effects::Effect::diagnosed_variants`]).
//!
//! Nothing about one candidate stops the diagnosis: a form that cannot act on this base model
//! (it does not build, trim, or change anything) is listed under "not applicable" with its reason.
//! An effect is named missing only when it is significant *and* its fitted contribution changes
//! a prediction by more than the model-form [`Tolerance`] somewhere in the data; otherwise the
//! verdict is "consistent within tolerance", with an equivalence test (TOST) of the residual bias.

use crate::aircraft::{Aircraft, Configuration, EffectSpec};
use crate::effects::{Effect, EffectSet, catalog};
use crate::inflow::InflowChoice;
use crate::model::Rotorcraft;
use crate::workbench::compare::{PointPrediction, predict};
use crate::workbench::crossval::make_folds;
use crate::workbench::custom::OutputEffect;
use crate::workbench::fit::{FitError, FitProblem, FitReport, LevenbergMarquardt, ParameterBounds};
use crate::workbench::measurements::{MeasurementSet, TestPoint};
use crate::workbench::stats::{
    BaseSpan, Equivalence, NoiseScale, aicc, equivalence_test, holm_adjust, nested_f_test,
};
pub use crate::workbench::tolerance::{PowerTolerance, Tolerance};
use nalgebra::DMatrix;
use serde::Serialize;

// ---------------------------------------------------------------------------------------------
// Which parameter of an effect is fitted, and which value means "no effect"
// ---------------------------------------------------------------------------------------------

/// The parameters diagnose fits for one form of a catalog effect (none: the form has no
/// parameter that scales it, e.g. CMTSVT, whose geometry sets the coupling).
pub fn fitted_parameters_of_form(effect: &dyn Effect, variant: &str) -> Vec<&'static str> {
    match (effect.name(), variant) {
        ("rotor_interference", "cmtsvt") => Vec::new(),
        _ => fitted_parameters(effect),
    }
}

/// The parameters diagnose fits for a catalog effect; an effect not listed here (a user's own)
/// has all its parameters fitted.
pub fn fitted_parameters(effect: &dyn Effect) -> Vec<&'static str> {
    let named: &[&'static str] = match effect.name() {
        "induced_power_factor" => &["kappa"],
        "tip_loss" => &["strength"],
        "ground_effect" => &["strength"],
        "rotor_interference" => &["k"],
        "compressibility" => &["coefficient"],
        "profile_drag_rise" => &["extra_d2"],
        "download" => &["fraction"],
        // Both: with η alone the candidate could not return to the base model (the auxiliary
        // power would stay), and the nested tests assume it can.
        "drivetrain_losses" => &["efficiency", "auxiliary_power"],
        "tail_rotor" => &["kappa"],
        "vortex_ring_state" => &[],
        _ => return effect.parameters().iter().map(|p| p.name).collect(),
    };
    named.to_vec()
}

/// The value of a fitted parameter at which the effect does nothing, when there is one
/// (κ = 1, a strength of 0, a lossless drivetrain without auxiliary power). Used to scale hidden
/// effects in tests.
pub fn neutral_value(effect: &str, parameter: &str) -> Option<f64> {
    match (effect, parameter) {
        ("induced_power_factor", "kappa") | ("drivetrain_losses", "efficiency") => Some(1.0),
        ("drivetrain_losses", "auxiliary_power") => Some(0.0),
        ("tip_loss", "strength")
        | ("ground_effect", "strength")
        | ("rotor_interference", "k")
        | ("compressibility", "coefficient")
        | ("profile_drag_rise", "extra_d2")
        | ("download", "fraction") => Some(0.0),
        _ => None,
    }
}

/// Parameters that move together with a fitted one: the Padthe coupling is fitted symmetric.
fn tied_parameters(effect: &str, parameter: &str) -> &'static [&'static str] {
    match (effect, parameter) {
        ("rotor_interference", "k") => &["k_21"],
        _ => &[],
    }
}

/// One fitted number: an effect's parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParameterRef {
    pub effect: String,
    pub parameter: String,
}

// ---------------------------------------------------------------------------------------------
// 1. The weighted residual vector
// ---------------------------------------------------------------------------------------------

/// Noise of the measurements, one standard deviation; it weights power against collective.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasurementNoise {
    /// Fraction of the measured power (0.01 = 1 %).
    pub power_fraction: f64,
    /// Collective \[rad\].
    pub collective: f64,
}

impl Default for MeasurementNoise {
    fn default() -> Self {
        Self {
            power_fraction: 0.01,
            collective: 0.1f64.to_radians(),
        }
    }
}

/// The measured numbers of the usable points, with their noise.
#[derive(Debug, Clone)]
pub struct WeightedData {
    pub points: Vec<TestPoint>,
    /// Index in the measurement set of each usable point.
    pub set_index: Vec<usize>,
    pub noise: MeasurementNoise,
    /// Whether collective rows are in the residual vector.
    pub use_collective: bool,
}

impl WeightedData {
    /// Rows: one power row per point, then one collective row per point when collective is used.
    pub fn rows(&self) -> usize {
        self.points.len() * if self.use_collective { 2 } else { 1 }
    }

    /// Residual rows of the points a fold holds (power row, and its collective row).
    fn rows_of_points(&self, points: &[usize]) -> Vec<usize> {
        let n = self.points.len();
        let mut rows: Vec<usize> = points.to_vec();
        if self.use_collective {
            rows.extend(points.iter().map(|i| i + n));
        }
        rows
    }

    /// Weighted residuals of predictions; a failed trim gives NaN rows.
    fn residuals(&self, predictions: &[Result<PointPrediction, String>], out: &mut [f64]) {
        let n = self.points.len();
        for (i, (point, prediction)) in self.points.iter().zip(predictions).enumerate() {
            let (power, collective) = match prediction {
                Ok(p) => (p.power, p.collective),
                Err(_) => (f64::NAN, f64::NAN),
            };
            let measured = point.power.unwrap_or(f64::NAN);
            out[i] = (power - measured) / (self.noise.power_fraction * measured);
            if self.use_collective {
                out[n + i] =
                    (collective - point.collective.unwrap_or(f64::NAN)) / self.noise.collective;
            }
        }
    }

    /// Model collective changes as rows too, even when not measured: to ask whether a collective
    /// measurement would separate two candidates.
    fn signature_with_collective(
        &self,
        base: &[Result<PointPrediction, String>],
        on: &[Result<PointPrediction, String>],
    ) -> Vec<f64> {
        let n = self.points.len();
        let mut out = vec![0.0; 2 * n];
        for (i, (point, (b, o))) in self.points.iter().zip(base.iter().zip(on)).enumerate() {
            if let (Ok(b), Ok(o)) = (b, o) {
                let measured = point.power.unwrap_or(b.power);
                out[i] = (o.power - b.power) / (self.noise.power_fraction * measured);
                out[n + i] = (o.collective - b.collective) / self.noise.collective;
            }
        }
        out
    }
}

fn power_percent_rms(data: &WeightedData, residuals: &[f64]) -> f64 {
    let n = data.points.len();
    let scale = 100.0 * data.noise.power_fraction;
    (residuals[..n]
        .iter()
        .map(|r| (r * scale).powi(2))
        .sum::<f64>()
        / n as f64)
        .sqrt()
}

fn power_percent_mean(data: &WeightedData, residuals: &[f64]) -> f64 {
    let n = data.points.len();
    residuals[..n].iter().sum::<f64>() * 100.0 * data.noise.power_fraction / n as f64
}

fn collective_rms_deg(data: &WeightedData, residuals: &[f64]) -> Option<f64> {
    if !data.use_collective {
        return None;
    }
    let n = data.points.len();
    let scale = data.noise.collective.to_degrees();
    Some(
        (residuals[n..]
            .iter()
            .map(|r| (r * scale).powi(2))
            .sum::<f64>()
            / n as f64)
            .sqrt(),
    )
}

// ---------------------------------------------------------------------------------------------
// 2. A model with some effect parameters free
// ---------------------------------------------------------------------------------------------

/// The model family the fits explore: an aircraft, the effects set, the inflow model.
#[derive(Debug, Clone)]
pub struct ModelBase {
    pub aircraft: Aircraft,
    pub effects: EffectSet,
    pub inflow: InflowChoice,
}

impl ModelBase {
    pub fn of(model: &Rotorcraft) -> Self {
        Self {
            aircraft: model.aircraft().clone(),
            effects: model.effects().clone(),
            inflow: model.inflow_choice(),
        }
    }

    /// These effects with the given parameters set (and switched on); errors are bound violations.
    pub(crate) fn with_values(
        &self,
        free: &[ParameterRef],
        values: &[f64],
    ) -> Result<EffectSet, crate::effects::EffectError> {
        let mut effects = self.effects.clone();
        for (p, &v) in free.iter().zip(values) {
            effects.set_enabled(&p.effect, true)?;
            effects.set_parameter(&p.effect, &p.parameter, v)?;
            for tied in tied_parameters(&p.effect, &p.parameter) {
                effects.set_parameter(&p.effect, tied, v)?;
            }
        }
        Ok(effects)
    }

    pub(crate) fn build(&self, effects: EffectSet) -> Result<Rotorcraft, String> {
        Rotorcraft::with_effects(self.aircraft.clone(), effects, self.inflow)
            .map_err(|e| e.to_string())
    }
}

/// Weighted least squares over some effect parameters of a model.
pub struct ModelFit<'a> {
    pub base: &'a ModelBase,
    /// The effects to switch on (at the given parameters) on top of the base.
    pub free: Vec<ParameterRef>,
    /// A user's effect on the outputs; its parameters come after `free`.
    pub custom: Option<&'a dyn OutputEffect>,
    pub data: &'a WeightedData,
    /// Warm starts for the trims (the base model's solutions).
    pub warm: &'a [Result<PointPrediction, String>],
}

impl ModelFit<'_> {
    fn predictions(
        &self,
        values: &[f64],
    ) -> Result<Vec<Result<PointPrediction, String>>, FitError> {
        let (catalog_values, custom_values) = values.split_at(self.free.len());
        let effects = self
            .base
            .with_values(&self.free, catalog_values)
            .map_err(|e| FitError::Evaluation(e.to_string()))?;
        let model = self.base.build(effects).map_err(FitError::Evaluation)?;
        let mut predictions = predict(&model, &self.data.points, Some(self.warm));
        if let Some(custom) = self.custom {
            adjust_all(custom, custom_values, &self.data.points, &mut predictions);
        }
        Ok(predictions)
    }

    fn specs(&self) -> Vec<crate::effects::ParameterSpec> {
        let mut specs: Vec<_> = self
            .free
            .iter()
            .map(|p| {
                *crate::effects::find(&p.effect)
                    .and_then(|e| e.parameters().iter().find(|s| s.name == p.parameter))
                    .expect("fitted parameters come from the catalog")
            })
            .collect();
        if let Some(custom) = self.custom {
            specs.extend(custom.parameters().iter().copied());
        }
        specs
    }

    /// Every fitted number, catalog ones first.
    fn refs(&self) -> Vec<ParameterRef> {
        let mut refs = self.free.clone();
        if let Some(custom) = self.custom {
            refs.extend(custom.parameters().iter().map(|p| ParameterRef {
                effect: custom.name().into(),
                parameter: p.name.into(),
            }));
        }
        refs
    }
}

fn adjust_all(
    custom: &dyn OutputEffect,
    values: &[f64],
    points: &[TestPoint],
    predictions: &mut [Result<PointPrediction, String>],
) {
    for (point, prediction) in points.iter().zip(predictions) {
        if let Ok(p) = prediction {
            custom.adjust(values, point, p);
        }
    }
}

impl FitProblem for ModelFit<'_> {
    fn parameter_count(&self) -> usize {
        self.free.len() + self.custom.map_or(0, |c| c.parameters().len())
    }
    fn residual_count(&self) -> usize {
        self.data.rows()
    }
    fn residuals(&self, parameters: &[f64], out: &mut [f64]) -> Result<(), FitError> {
        let predictions = self.predictions(parameters)?;
        self.data.residuals(&predictions, out);
        Ok(())
    }
    fn bounds(&self) -> Vec<ParameterBounds> {
        spec_bounds(&self.specs())
    }
    fn parameter_scales(&self) -> Vec<f64> {
        spec_scales(&self.specs())
    }
}

/// The fit's box: each catalog parameter's physical bounds.
pub(crate) fn spec_bounds(specs: &[crate::effects::ParameterSpec]) -> Vec<ParameterBounds> {
    specs
        .iter()
        .map(|s| ParameterBounds::new(s.min, s.max))
        .collect()
}

/// Finite-difference scales: a tenth of the bounds' width (or of the default, if larger).
pub(crate) fn spec_scales(specs: &[crate::effects::ParameterSpec]) -> Vec<f64> {
    specs
        .iter()
        .map(|s| (s.max - s.min).abs().max(s.default.abs()) * 0.1)
        .collect()
}

/// LM settings for residuals that come from trim (see the workbench notes): central differences
/// with a step well above the trim tolerance.
pub fn trim_fitter(noise: NoiseScale) -> LevenbergMarquardt {
    LevenbergMarquardt {
        max_iterations: 30,
        cost_tolerance: 1e-8,
        step_tolerance: 1e-7,
        relative_step: 1e-5,
        central_differences: true,
        noise,
        ..LevenbergMarquardt::default()
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Diagnose
// ---------------------------------------------------------------------------------------------

/// How to run a diagnosis.
#[derive(Debug, Clone)]
pub struct DiagnoseOptions {
    pub noise: MeasurementNoise,
    /// Known: the noise above is the truth (likelihood-ratio test on χ²). Estimated: the noise
    /// above only weights power against collective; its scale comes from the residuals (F-test).
    pub noise_scale: NoiseScale,
    /// Family-wise significance level (Holm), also the equivalence test's level.
    pub alpha: f64,
    /// Refit the fitted parameters of the effects already on, in the base and with each candidate.
    pub refit_base: bool,
    /// Grouping column for held-out-group cross-validation (the first grouping when None).
    pub grouping: Option<String>,
    /// |cos| of two projected signatures above which they count as not separable.
    pub collinearity_threshold: f64,
    /// Fits whose AICc lie within this of the best one's are not told apart by the data
    /// (Burnham & Anderson, *Model Selection and Multimodel Inference*, 2002, §2.6: Δ ≤ 2 has
    /// substantial support).
    pub aicc_margin: f64,
    /// Only these candidates (effect names, or `effect:form`; all not-yet-on catalog effects in
    /// every form when empty).
    pub only: Vec<String>,
    /// The user's own effects, candidates next to the catalog's ([`OutputEffect`]).
    pub custom: Vec<std::sync::Arc<dyn OutputEffect>>,
    /// Model-form tolerance: what a named effect must change somewhere in the data.
    pub tolerance: Tolerance,
    /// Whether `tolerance` is the default one (said in the report).
    pub tolerance_is_default: bool,
    /// Separation \[σ\] the design advice aims for.
    pub design_target_sigma: f64,
    /// The test conditions the design advice may propose.
    pub design_space: crate::workbench::design::DesignSpace,
}

impl Default for DiagnoseOptions {
    fn default() -> Self {
        Self {
            noise: MeasurementNoise::default(),
            noise_scale: NoiseScale::Estimated,
            alpha: 0.05,
            refit_base: false,
            grouping: None,
            collinearity_threshold: 0.95,
            aicc_margin: 2.0,
            only: Vec::new(),
            custom: Vec::new(),
            tolerance: Tolerance::default(),
            tolerance_is_default: true,
            design_target_sigma: 3.0,
            design_space: crate::workbench::design::DesignSpace::default(),
        }
    }
}

/// A fitted parameter with its interval.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FittedParameter {
    pub effect: String,
    pub name: String,
    pub unit: String,
    pub value: f64,
    pub standard_error: Option<f64>,
    /// 95 % interval: the statistical one widened on both sides by `model_form_half_width`.
    pub interval: Option<[f64; 2]>,
    /// 95 % interval (t) from the noise alone, None when the fit could not determine it.
    pub statistical_interval: Option<[f64; 2]>,
    /// How far the parameter can move before its prediction changes by the model-form tolerance
    /// at some point: a base model that differs from the aircraft by up to the tolerance can
    /// shift the fit this much without a sign in the residuals.
    pub model_form_half_width: Option<f64>,
    pub at_bound: bool,
    /// The range published values fall in (catalog effects).
    pub typical: Option<[f64; 2]>,
    /// Outside the typical range: an implausible value, flagged in the verdict.
    pub implausible: bool,
}

/// Grouped cross-validation of a candidate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrossValidationSummary {
    pub grouping: String,
    pub folds: usize,
    /// Held-out power RMS [%] of the base model and with the candidate refitted without the fold.
    pub rms_before_pct: f64,
    pub rms_after_pct: f64,
    /// Held-out sum of squared weighted residuals (power and, when measured, collective rows, in
    /// noise standard deviations) of the base model and of the candidate: the fit's objective
    /// out of sample.
    pub weighted_ss_before: f64,
    pub weighted_ss_after: f64,
    /// The held-out weighted sum of squares falls (the criterion a verdict needs).
    pub improves: bool,
}

/// One candidate's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateResult {
    pub effect: String,
    /// The effect's form (variant), when it has several.
    pub variant: Option<String>,
    /// `effect` for the effect's default form, `effect:form` otherwise.
    pub label: String,
    /// The form's reference (paper, equation).
    pub reference: String,
    /// Holm p ≤ α and the held-out misfit falls.
    pub significant: bool,
    /// Its fitted contribution exceeds the tolerance somewhere in the data.
    pub beyond_tolerance: bool,
    /// Significant and beyond tolerance: the verdict may name it.
    pub named: bool,
    /// Largest change of the predicted power by the fitted candidate, % of the measured power.
    pub max_effect_pct: Option<f64>,
    /// Largest change of the predicted collective \[deg\].
    pub max_effect_collective_deg: Option<f64>,
    pub rms_before_pct: f64,
    pub rms_after_pct: f64,
    pub mean_before_pct: f64,
    pub mean_after_pct: f64,
    pub collective_rms_before_deg: Option<f64>,
    pub collective_rms_after_deg: Option<f64>,
    /// The candidate's own parameters (base parameters refitted with it are in `base_parameters`).
    pub parameters: Vec<FittedParameter>,
    pub base_parameters: Vec<FittedParameter>,
    /// Score test of the switch-on signature, projected off the base span.
    pub score_p_value: Option<f64>,
    /// Share of the base residual the projected signature explains.
    pub explained_fraction: Option<f64>,
    /// F-test (estimated noise) or likelihood ratio (known noise) of the nested refit.
    pub test: String,
    pub p_value: f64,
    pub holm_p_value: f64,
    pub aicc_before: Option<f64>,
    pub aicc_after: Option<f64>,
    pub cross_validation: Option<CrossValidationSummary>,
    /// Smallest effect detected (80 % power at the Bonferroni level α/candidates, the threshold
    /// the first Holm step applies) as a multiple of the effect at its defaults.
    pub detection_limit: Option<f64>,
    /// The multiple of the effect at its defaults whose largest change reaches the tolerance.
    pub tolerance_limit: Option<f64>,
    /// The larger of the two: the smallest effect a verdict can name.
    pub practical_limit: Option<f64>,
    /// The same once the most collinear other candidate is also allowed to absorb it: the size at
    /// which this effect can be told apart from that one (`twin`).
    pub identification_limit: Option<f64>,
    pub twin: Option<String>,
    /// Named candidates the data cannot tell from this one (AICc within the margin, or
    /// near-parallel signatures).
    pub not_separable_from: Vec<String>,
    pub notes: Vec<String>,
}

/// A catalog effect (or one of its forms) that cannot act on this data, and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NotApplicable {
    pub effect: String,
    /// The form, when only this form is not applicable.
    pub variant: Option<String>,
    pub reason: String,
}

/// Two candidates the data cannot tell apart.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identifiability {
    pub effects: [String; 2],
    /// Cosine of their signatures, projected off the base span, on the measured rows.
    pub cosine: f64,
    /// Cosine when a collective measurement is added (None when collective is already measured).
    pub cosine_with_collective: Option<f64>,
    pub advice: String,
}

/// A point the base model could not use.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExcludedPoint {
    pub line: usize,
    pub reason: String,
}

/// One form of an effect in the comparison of its forms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FormFit {
    pub variant: String,
    pub reference: String,
    pub aicc_after: Option<f64>,
    /// AICc above the best form's.
    pub delta_aicc: Option<f64>,
    pub significant: bool,
    pub parameters: Vec<FittedParameter>,
}

/// Which form of an effect fits, and which the data cannot tell from it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FormComparison {
    pub effect: String,
    pub best: String,
    pub forms: Vec<FormFit>,
    /// Forms within the AICc margin of the best one.
    pub indistinguishable: Vec<String>,
    pub sentence: String,
}

/// The residual bias against the tolerance (two one-sided tests).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceCheck {
    /// Power errors in % of the measured power (fractional tolerance) or W (absolute).
    pub power: Option<Equivalence>,
    pub power_unit: String,
    /// Collective errors \[deg\] (when measured).
    pub collective_deg: Option<Equivalence>,
    /// Both biases shown within the tolerance at level α.
    pub equivalent: bool,
}

/// The tolerance as reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceReport {
    /// As `--tolerance` takes it.
    pub text: String,
    pub power_pct: Option<f64>,
    pub power_kw: Option<f64>,
    pub collective_deg: f64,
    pub default: bool,
}

/// Everything `rotorfmu diagnose` reports.
#[derive(Debug, Clone, Serialize)]
pub struct Diagnosis {
    /// Best first: named ones, then significant ones, each by AICc after, then the rest.
    pub ranking: Vec<CandidateResult>,
    /// The named candidate's effect, or None: no missing effect beyond the tolerance.
    pub verdict: Option<String>,
    /// The named candidate's form, when its effect has several.
    pub verdict_variant: Option<String>,
    /// The named candidate's label (`effect` or `effect:form`).
    pub verdict_label: Option<String>,
    pub verdict_sentence: String,
    pub tolerance: ToleranceReport,
    /// No effect is named and the residual bias is shown within the tolerance.
    pub within_tolerance: bool,
    pub tolerance_check: ToleranceCheck,
    pub not_applicable: Vec<NotApplicable>,
    pub identifiability: Vec<Identifiability>,
    /// Per effect with several forms: which fits, which cannot be told apart.
    pub forms: Vec<FormComparison>,
    /// Extra test points that would separate the named effect from its rivals.
    pub design_advice: Vec<crate::workbench::design::DesignAdvice>,
    pub excluded_points: Vec<ExcludedPoint>,
    pub base_effects: Vec<String>,
    pub base_parameters: Vec<FittedParameter>,
    pub points: usize,
    pub uses_collective: bool,
    pub noise: MeasurementNoise,
    pub noise_scale: NoiseScale,
    pub rms_before_pct: f64,
    pub mean_before_pct: f64,
}

impl Diagnosis {
    /// The winning candidate's result.
    pub fn winner(&self) -> Option<&CandidateResult> {
        let label = self.verdict_label.as_ref()?;
        self.ranking.iter().find(|c| &c.label == label)
    }
}

/// Why a diagnosis could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DiagnoseError {
    #[error("no point has a measured power and trims with the base model")]
    NoUsablePoints,
    #[error("{0}")]
    Model(String),
    #[error("base refit failed: {0}")]
    BaseFit(String),
}

/// Parameters of a fit with the typical-range check, and intervals that include the model-form
/// tolerance: parameter k may move by min over the measured rows of tolerance/|∂prediction/∂p_k|
/// before any prediction changes by the tolerance, and within that the data cannot tell it from
/// a base model that is off by as much (the parameter is "practically equivalent" there).
fn fitted_with_tolerance(
    problem: &ModelFit,
    report: &FitReport,
    tolerance: &Tolerance,
) -> Vec<FittedParameter> {
    let data = problem.data;
    let n = data.points.len();
    let mut out = fitted(problem, report);
    for (k, p) in out.iter_mut().enumerate() {
        let column = report.jacobian.column(k);
        let mut half = f64::INFINITY;
        for (i, point) in data.points.iter().enumerate() {
            let measured = point.power.unwrap_or(f64::NAN);
            let per_unit = (column[i] * data.noise.power_fraction * measured).abs();
            if per_unit > 0.0 {
                half = half.min(tolerance.power_margin(measured) / per_unit);
            }
            if data.use_collective {
                let per_unit = (column[n + i] * data.noise.collective).abs();
                if per_unit > 0.0 {
                    half = half.min(tolerance.collective / per_unit);
                }
            }
        }
        if half.is_finite() {
            p.model_form_half_width = Some(half);
            p.interval = p
                .statistical_interval
                .map(|[lo, hi]| [lo - half, hi + half]);
        }
    }
    out
}

/// Parameters of a fit, with intervals and the typical-range check.
fn fitted(problem: &ModelFit, report: &FitReport) -> Vec<FittedParameter> {
    let specs = problem.specs();
    let catalog_count = problem.free.len();
    problem
        .refs()
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let spec = &specs[i];
            let value = report.parameters[i];
            let typical = (i < catalog_count).then_some(spec.typical);
            FittedParameter {
                effect: p.effect.clone(),
                name: p.parameter.clone(),
                unit: spec.unit.to_string(),
                value,
                standard_error: report.standard_errors.as_ref().map(|s| s[i]),
                interval: report.intervals.as_ref().map(|v| [v[i].lower, v[i].upper]),
                statistical_interval: report.intervals.as_ref().map(|v| [v[i].lower, v[i].upper]),
                model_form_half_width: None,
                at_bound: report.at_bound[i],
                typical,
                // The ranges encode plausibility: those of magnitudes that may be small (download,
                // κ, drivetrain losses, drag rise) reach down to "no effect"; those of
                // correlations meant to hold at strength 1 (ground effect, tip loss) or of
                // couplings that are never weak (k) do not.
                implausible: typical.is_some() && spec.outside_typical(value) > 0.0,
            }
        })
        .collect()
}

/// Why an effect cannot act on this aircraft and data, before any trim.
pub(crate) fn structural_reason(
    effect: &str,
    aircraft: &Aircraft,
    points: &[TestPoint],
) -> Option<String> {
    match effect {
        "rotor_interference" if aircraft.rotors.len() < 2 => {
            Some("one lifting rotor: there is no second rotor to interfere with".into())
        }
        "tail_rotor"
            if aircraft.tail_rotor.is_none()
                || aircraft.configuration != Configuration::SingleMainRotor =>
        {
            Some("the aircraft has no tail rotor".into())
        }
        "vortex_ring_state" if points.iter().all(|p| p.climb_rate >= 0.0) => Some(
            "no point descends: the vortex-ring curve acts only in descent (climb_rate < 0)".into(),
        ),
        "ground_effect" if points.iter().all(|p| !p.height_above_ground.is_finite()) => {
            Some("every point is out of ground effect (no wheel_height in the data)".into())
        }
        "parasite_drag" | "induced_power_advance" | "radial_flow_drag"
            if points.iter().all(|p| p.airspeed == 0.0) =>
        {
            Some("every point is a hover: it acts only in forward flight (airspeed > 0)".into())
        }
        _ => None,
    }
}

/// A signature this small (in noise standard deviations, largest row) means the effect does
/// nothing measurable on these conditions at its defaults.
const INERT_SIGNATURE: f64 = 1e-3;

/// Two forms whose switch-on signatures agree this closely (relative) are the same model here.
const SAME_SIGNATURE: f64 = 1e-6;

struct Prepared {
    /// Effect name (custom: its own name).
    name: String,
    variant: Option<String>,
    label: String,
    reference: String,
    /// The base with this form selected (still off).
    base: ModelBase,
    /// Catalog parameters fitted (none for a custom effect, whose parameters are all fitted).
    free: Vec<ParameterRef>,
    custom: Option<std::sync::Arc<dyn OutputEffect>>,
    initial: Vec<f64>,
    /// r(switched on at defaults) − r(base), measured rows.
    signature: Vec<f64>,
    /// The same with model collective rows, for identifiability advice.
    signature_with_collective: Vec<f64>,
}

/// The label of an effect's form: the name for its default form (or when it has one form),
/// `effect:form` otherwise.
pub fn form_label(effect: &dyn Effect, variant: &str) -> String {
    if effect.variants().first().is_none_or(|d| *d == variant) {
        effect.name().to_string()
    } else {
        format!("{}:{variant}", effect.name())
    }
}

/// The forms of an effect diagnose tries: (variant, label), one `("", name)` for a single form.
pub(crate) fn candidate_forms(effect: &dyn Effect) -> Vec<(String, String)> {
    let forms = effect.diagnosed_variants();
    if forms.is_empty() {
        return vec![(String::new(), effect.name().to_string())];
    }
    forms
        .iter()
        .map(|v| (v.to_string(), form_label(effect, v)))
        .collect()
}

/// Diagnose a model against measurements.
pub fn diagnose(
    model: &Rotorcraft,
    set: &MeasurementSet,
    options: &DiagnoseOptions,
) -> Result<Diagnosis, DiagnoseError> {
    diagnose_with(model, set, options, &mut |_, _| {})
}

/// Everything a catalog form needs before its fit, or why it cannot act (not applicable).
#[allow(clippy::too_many_arguments)]
fn prepare_form(
    effect: &dyn Effect,
    variant: &str,
    label: &str,
    base_model: &ModelBase,
    data: &WeightedData,
    warm: &[Result<PointPrediction, String>],
    base_predictions: &[Result<PointPrediction, String>],
    r_base: &[f64],
) -> Result<Prepared, String> {
    let name = effect.name();
    let mut form_base = base_model.clone();
    if !variant.is_empty() {
        form_base
            .effects
            .set_variant(name, variant)
            .map_err(|e| e.to_string())?;
    }
    let free: Vec<ParameterRef> = fitted_parameters_of_form(effect, variant)
        .into_iter()
        .map(|p| ParameterRef {
            effect: name.into(),
            parameter: p.into(),
        })
        .collect();
    if free.is_empty() {
        return Err(match variant {
            "cmtsvt" => "it has no parameter to fit: the vortex model's rotor geometry sets the coupling (compare it with --interference cmtsvt)".into(),
            _ => "it has no parameter to fit".into(),
        });
    }
    let mut switched = form_base.effects.clone();
    switched
        .set_enabled(name, true)
        .map_err(|e| e.to_string())?;
    let initial: Vec<f64> = free
        .iter()
        .map(|p| {
            switched
                .get(name)
                .and_then(|s| s.value(&p.parameter))
                .unwrap_or(0.0)
        })
        .collect();
    let on_model = form_base
        .build(switched)
        .map_err(|e| format!("this base model cannot carry it: {e}"))?;
    let on_predictions = predict(&on_model, &data.points, Some(warm));
    if let Some(Err(e)) = on_predictions.iter().find(|p| p.is_err()) {
        let failed = on_predictions.iter().filter(|p| p.is_err()).count();
        return Err(format!(
            "switched on at its defaults, the model no longer trims {failed} point(s): {e}"
        ));
    }
    let mut r_on = vec![0.0; data.rows()];
    data.residuals(&on_predictions, &mut r_on);
    let signature: Vec<f64> = r_on.iter().zip(r_base).map(|(a, b)| a - b).collect();
    let largest = signature.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !largest.is_finite() {
        return Err("switched on at its defaults, its predictions are not finite".into());
    }
    if largest < INERT_SIGNATURE {
        return Err(inert_reason(effect, base_model, &on_predictions, largest));
    }
    let signature_with_collective =
        data.signature_with_collective(base_predictions, &on_predictions);
    Ok(Prepared {
        name: name.into(),
        variant: (!variant.is_empty()).then(|| variant.to_string()),
        label: label.to_string(),
        reference: if variant.is_empty() {
            effect.reference().to_string()
        } else {
            effect.variant_reference(variant).to_string()
        },
        base: form_base,
        free,
        custom: None,
        initial,
        signature,
        signature_with_collective,
    })
}

/// [`diagnose`] with a progress callback `(done, total)` over the candidates.
pub fn diagnose_with(
    model: &Rotorcraft,
    set: &MeasurementSet,
    options: &DiagnoseOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Diagnosis, DiagnoseError> {
    let base = ModelBase::of(model);
    let initial_predictions = predict(model, &set.points, None);
    let mut excluded = Vec::new();
    let mut points = Vec::new();
    let mut set_index = Vec::new();
    let mut warm = Vec::new();
    let use_collective = set
        .points
        .iter()
        .all(|p| p.collective.is_some() || p.power.is_none());
    for (i, (point, prediction)) in set.points.iter().zip(initial_predictions).enumerate() {
        let reason = match (&prediction, point.power) {
            (Err(e), _) => Some(format!("base model does not trim: {e}")),
            (_, None) => Some("no measured power".to_string()),
            _ => None,
        };
        match reason {
            Some(reason) => excluded.push(ExcludedPoint {
                line: point.line,
                reason,
            }),
            None => {
                points.push(point.clone());
                set_index.push(i);
                warm.push(prediction);
            }
        }
    }
    if points.is_empty() {
        return Err(DiagnoseError::NoUsablePoints);
    }
    let data = WeightedData {
        points,
        set_index,
        noise: options.noise,
        use_collective,
    };
    let rows = data.rows();
    let fitter = trim_fitter(options.noise_scale);

    // The base: its residuals, and the span of its refitted parameters (if refitted).
    let base_free: Vec<ParameterRef> = if options.refit_base {
        base.effects
            .effects
            .iter()
            .filter(|s| s.enabled)
            .filter_map(|s| crate::effects::find(s.name).map(|e| (e, s.variant.clone())))
            .flat_map(|(e, variant)| {
                fitted_parameters_of_form(e, &variant)
                    .into_iter()
                    .map(move |p| ParameterRef {
                        effect: e.name().into(),
                        parameter: p.into(),
                    })
            })
            .collect()
    } else {
        Vec::new()
    };
    let base_values: Vec<f64> = base_free
        .iter()
        .map(|p| {
            base.effects
                .get(&p.effect)
                .and_then(|s| s.value(&p.parameter))
                .unwrap_or(f64::NAN)
        })
        .collect();
    let (base_residuals, base_jacobian, base_parameters, base_model) = if base_free.is_empty() {
        let mut r = vec![0.0; rows];
        data.residuals(&warm, &mut r);
        (r, DMatrix::zeros(rows, 0), Vec::new(), base.clone())
    } else {
        let problem = ModelFit {
            base: &base,
            free: base_free.clone(),
            custom: None,
            data: &data,
            warm: &warm,
        };
        let report = fitter
            .fit(&problem, &base_values)
            .map_err(|e| DiagnoseError::BaseFit(e.to_string()))?;
        let effects = base
            .with_values(&base_free, &report.parameters)
            .map_err(|e| DiagnoseError::Model(e.to_string()))?;
        let refitted = ModelBase {
            effects,
            ..base.clone()
        };
        (
            report.residuals.clone(),
            report.jacobian.clone(),
            fitted_with_tolerance(&problem, &report, &options.tolerance),
            refitted,
        )
    };
    let base_rss: f64 = base_residuals.iter().map(|r| r * r).sum();
    let span = BaseSpan::new(&base_jacobian).map_err(|e| DiagnoseError::Model(e.to_string()))?;
    let base_rotorcraft = base_model
        .build(base_model.effects.clone())
        .map_err(DiagnoseError::Model)?;
    let base_predictions = predict(&base_rotorcraft, &data.points, Some(&warm));
    let mut r_base = vec![0.0; rows];
    data.residuals(&base_predictions, &mut r_base);

    // Candidates, one per form: applicability and switch-on signatures.
    let wanted = |effect: &str, label: &str| {
        options.only.is_empty() || options.only.iter().any(|o| o == effect || o == label)
    };
    let mut not_applicable = Vec::new();
    let mut prepared: Vec<Prepared> = Vec::new();
    for effect in catalog() {
        let name = effect.name();
        let on = base_model.effects.get(name).is_some_and(|s| s.enabled);
        let forms: Vec<(String, String)> = candidate_forms(effect)
            .into_iter()
            .filter(|(_, label)| wanted(name, label))
            .collect();
        if on || forms.is_empty() {
            continue;
        }
        if let Some(reason) = structural_reason(name, &base_model.aircraft, &data.points) {
            not_applicable.push(NotApplicable {
                effect: name.into(),
                variant: None,
                reason,
            });
            continue;
        }
        let several = forms.len() > 1;
        for (variant, label) in forms {
            let form_variant = (several && !variant.is_empty()).then(|| variant.clone());
            match prepare_form(
                effect,
                &variant,
                &label,
                &base_model,
                &data,
                &warm,
                &base_predictions,
                &r_base,
            ) {
                Ok(p) => {
                    // The same model under another name (κ's velocity and load forms on
                    // Peters–He): keep the first.
                    if let Some(twin) = prepared
                        .iter()
                        .find(|q| q.name == p.name && same_signature(&q.signature, &p.signature))
                    {
                        not_applicable.push(NotApplicable {
                            effect: name.into(),
                            variant: form_variant,
                            reason: format!(
                                "on this base model it is the same model as {} (identical predictions)",
                                twin.label
                            ),
                        });
                    } else {
                        prepared.push(p);
                    }
                }
                Err(reason) => not_applicable.push(NotApplicable {
                    effect: name.into(),
                    variant: form_variant,
                    reason,
                }),
            }
        }
    }

    for custom in &options.custom {
        let name = custom.name().to_string();
        if !wanted(&name, &name) {
            continue;
        }
        if let Some(reason) = custom.not_applicable(&data.points) {
            not_applicable.push(NotApplicable {
                effect: name,
                variant: None,
                reason,
            });
            continue;
        }
        let initial: Vec<f64> = custom.parameters().iter().map(|p| p.default).collect();
        let mut on_predictions = base_predictions.clone();
        adjust_all(custom.as_ref(), &initial, &data.points, &mut on_predictions);
        let mut r_on = vec![0.0; rows];
        data.residuals(&on_predictions, &mut r_on);
        let signature: Vec<f64> = r_on.iter().zip(&r_base).map(|(a, b)| a - b).collect();
        let largest = signature.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if largest.is_nan() || largest < INERT_SIGNATURE || initial.is_empty() {
            not_applicable.push(NotApplicable {
                effect: name,
                variant: None,
                reason: format!(
                    "at its defaults it changes no prediction by more than {largest:.1e} noise standard deviations"
                ),
            });
            continue;
        }
        let signature_with_collective =
            data.signature_with_collective(&base_predictions, &on_predictions);
        prepared.push(Prepared {
            label: name.clone(),
            reference: custom.description().to_string(),
            name,
            variant: None,
            base: base_model.clone(),
            free: Vec::new(),
            custom: Some(custom.clone()),
            initial,
            signature,
            signature_with_collective,
        });
    }

    // Fit each candidate (with the base parameters when they are refitted).
    let n_params_base = base_free.len();
    let base_values_fitted: Vec<f64> = base_parameters.iter().map(|p| p.value).collect();
    let grouping = options
        .grouping
        .clone()
        .or_else(|| set.groupings.first().map(|g| g.name.clone()));
    let groups: Option<Vec<String>> = grouping.as_ref().and_then(|g| {
        set.grouping(g).map(|col| {
            data.set_index
                .iter()
                .map(|&i| col.values[i].clone())
                .collect()
        })
    });
    let mut results = Vec::new();
    // Per candidate: its fitted contribution r(fit) − r(base) (design advice needs it).
    let mut contributions: Vec<Option<Vec<f64>>> = Vec::new();
    let total = prepared.len();
    for (done, candidate) in prepared.iter().enumerate() {
        progress(done, total);
        let mut free = base_free.clone();
        free.extend(candidate.free.iter().cloned());
        let mut initial = base_values_fitted.clone();
        initial.extend(&candidate.initial);
        let problem = ModelFit {
            base: &candidate.base,
            free: free.clone(),
            custom: candidate.custom.as_deref(),
            data: &data,
            warm: &warm,
        };
        let mut notes = Vec::new();
        let report = match fitter.fit(&problem, &initial) {
            Ok(r) => r,
            Err(e) => {
                notes.push(format!("fit failed: {e}"));
                results.push(failed_candidate(candidate, &data, &base_residuals, notes));
                contributions.push(None);
                continue;
            }
        };
        if !report.termination.converged() {
            notes.push("the fit stopped at its iteration limit".into());
        }
        if !report.identifiable() {
            notes.push(
                "its parameters are not determined by this data (rank-deficient Jacobian)".into(),
            );
        }
        let all = fitted_with_tolerance(&problem, &report, &options.tolerance);
        let (base_part, own) = all.split_at(n_params_base);
        for p in own.iter().filter(|p| p.implausible) {
            let [lo, hi] = p.typical.unwrap_or([f64::NAN; 2]);
            notes.push(format!(
                "{} = {:.4} lies outside its typical range {lo}–{hi}: an implausible value for this effect",
                p.name, p.value
            ));
        }
        let k = candidate.initial.len();
        let (test, outcome) = match options.noise_scale {
            NoiseScale::Estimated => (
                "F",
                nested_f_test(base_rss, n_params_base, report.rss, n_params_base + k, rows),
            ),
            NoiseScale::Known => ("LR", known_noise_lr(base_rss, report.rss, k)),
        };
        let p_value = outcome.map(|o| o.p_value).unwrap_or(f64::NAN);
        let sig = DMatrix::from_column_slice(rows, 1, &candidate.signature);
        let score = span
            .score_test(&base_residuals, &sig, options.noise_scale)
            .ok();
        let noise_factor = match options.noise_scale {
            NoiseScale::Known => 1.0,
            NoiseScale::Estimated => (report.rss / report.dof.max(1) as f64).sqrt(),
        };
        let level = options.alpha / total.max(1) as f64;
        let detection_limit = span
            .detection_limit(&candidate.signature, level, 0.8)
            .ok()
            .map(|limit| limit * noise_factor);
        let tolerance_limit = tolerance_limit(&data, &candidate.signature, &options.tolerance);
        let practical_limit = match (detection_limit, tolerance_limit) {
            (Some(d), Some(t)) => Some(d.max(t)),
            (d, t) => d.or(t),
        };
        let twin = most_collinear_other(&prepared, done, &span);
        let identification_limit = twin.and_then(|t| {
            let mut augmented = base_jacobian
                .clone()
                .insert_column(base_jacobian.ncols(), 0.0);
            augmented
                .column_mut(base_jacobian.ncols())
                .copy_from_slice(&prepared[t].signature);
            BaseSpan::new(&augmented)
                .ok()?
                .detection_limit(&candidate.signature, level, 0.8)
                .ok()
                .map(|limit| limit * noise_factor)
        });
        let cross_validation = groups.as_ref().and_then(|g| {
            cross_validate_linearised(
                &data,
                g,
                &report,
                &problem.bounds(),
                &base_residuals,
                grouping.as_deref()?,
            )
        });
        let contribution: Vec<f64> = report
            .residuals
            .iter()
            .zip(&base_residuals)
            .map(|(a, b)| a - b)
            .collect();
        let (max_power, max_collective) = largest_change(&data, &contribution);
        let beyond_tolerance = exceeds_tolerance(&data, &contribution, &options.tolerance);
        results.push(CandidateResult {
            effect: candidate.name.clone(),
            variant: candidate.variant.clone(),
            label: candidate.label.clone(),
            reference: candidate.reference.clone(),
            significant: false,
            beyond_tolerance,
            named: false,
            max_effect_pct: Some(max_power),
            max_effect_collective_deg: max_collective,
            rms_before_pct: power_percent_rms(&data, &base_residuals),
            rms_after_pct: power_percent_rms(&data, &report.residuals),
            mean_before_pct: power_percent_mean(&data, &base_residuals),
            mean_after_pct: power_percent_mean(&data, &report.residuals),
            collective_rms_before_deg: collective_rms_deg(&data, &base_residuals),
            collective_rms_after_deg: collective_rms_deg(&data, &report.residuals),
            parameters: own.to_vec(),
            base_parameters: base_part.to_vec(),
            score_p_value: score.as_ref().map(|s| s.p_value),
            explained_fraction: score.as_ref().map(|s| s.explained_fraction),
            test: test.into(),
            p_value,
            holm_p_value: f64::NAN,
            aicc_before: aicc(base_rss, rows, n_params_base).ok(),
            aicc_after: aicc(report.rss, rows, n_params_base + k).ok(),
            cross_validation,
            detection_limit,
            tolerance_limit,
            practical_limit,
            identification_limit,
            twin: twin.map(|t| prepared[t].label.clone()),
            not_separable_from: Vec::new(),
            notes,
        });
        contributions.push(Some(contribution));
    }
    progress(total, total);

    // Holm across candidates; named = significant and beyond the tolerance; ranking.
    let p: Vec<f64> = results.iter().map(|r| r.p_value).collect();
    for (r, adjusted) in results.iter_mut().zip(holm_adjust(&p)) {
        r.holm_p_value = adjusted;
        let cv_ok = r.cross_validation.as_ref().is_none_or(|cv| cv.improves);
        r.significant = adjusted <= options.alpha && cv_ok;
        r.named = r.significant && r.beyond_tolerance;
    }
    let mut order: Vec<usize> = (0..results.len()).collect();
    order.sort_by(|&a, &b| {
        let (a, b) = (&results[a], &results[b]);
        b.named
            .cmp(&a.named)
            .then(b.significant.cmp(&a.significant))
            .then(tied_fit_key(a).total_cmp(&tied_fit_key(b)))
            .then(prior_distance(a).total_cmp(&prior_distance(b)))
    });
    let mut results: Vec<CandidateResult> = order.iter().map(|&i| results[i].clone()).collect();
    let contributions: Vec<Option<Vec<f64>>> =
        order.iter().map(|&i| contributions[i].clone()).collect();
    let prepared_of = |label: &str| prepared.iter().find(|p| p.label == label);

    // The best fit's non-separable group: named rivals the data cannot tell from it — their
    // fitted predictions agree within the model-form tolerance at every point, or their AICc
    // lies within the margin. Near-parallel signatures alone do not make a rival: with enough
    // points the data tells even those apart. Within the group the most plausible explanation
    // (parameters inside their typical ranges) is named, then the better fit.
    let mut contributions = contributions;
    if results.first().is_some_and(|r| r.named) {
        let top = 0;
        let mut group: Vec<usize> = (1..results.len())
            .filter(|&j| results[j].named)
            .filter(|&j| {
                let close = match (results[j].aicc_after, results[top].aicc_after) {
                    (Some(a), Some(b)) => a - b <= options.aicc_margin,
                    _ => false,
                };
                let alike = match (&contributions[top], &contributions[j]) {
                    (Some(a), Some(b)) => within_tolerance_of(&data, a, b, &options.tolerance),
                    _ => false,
                };
                close || alike
            })
            .collect();
        group.insert(0, top);
        // Among plausible fits, those within the AICc margin of the best count as equally good;
        // of those the effect's default form is named (e.g. κ on the velocity rather than on
        // the load, which hover data cannot tell apart), then the better fit.
        let best_aicc = group
            .iter()
            .filter_map(|&j| results[j].aicc_after)
            .fold(f64::INFINITY, f64::min);
        let near_best = |j: usize| {
            results[j]
                .aicc_after
                .is_some_and(|a| a - best_aicc <= options.aicc_margin)
        };
        let alternative_form = |j: usize| {
            results[j].variant.as_ref().is_some_and(|v| {
                crate::effects::find(&results[j].effect)
                    .and_then(|e| e.variants().first().copied())
                    .is_some_and(|default| default != v)
            })
        };
        let chosen = *group
            .iter()
            .min_by(|&&a, &&b| {
                implausibility(&results[a])
                    .total_cmp(&implausibility(&results[b]))
                    .then(near_best(b).cmp(&near_best(a)))
                    .then(if results[a].effect == results[b].effect {
                        alternative_form(a).cmp(&alternative_form(b))
                    } else {
                        std::cmp::Ordering::Equal
                    })
                    .then(tied_fit_key(&results[a]).total_cmp(&tied_fit_key(&results[b])))
                    .then(prior_distance(&results[a]).total_cmp(&prior_distance(&results[b])))
            })
            .expect("the group holds the best fit");
        let labels: Vec<String> = group
            .iter()
            .filter(|&&j| j != chosen)
            .map(|&j| results[j].label.clone())
            .collect();
        if chosen != top {
            let winner = results.remove(chosen);
            results.insert(0, winner);
            let rows = contributions.remove(chosen);
            contributions.insert(0, rows);
        }
        results[0].not_separable_from = labels;
    }
    let identifiability = identifiability(&prepared, &results, &span, &data, options);
    let alike = |a: usize, b: usize| match (&contributions[a], &contributions[b]) {
        (Some(x), Some(y)) => within_tolerance_of(&data, x, y, &options.tolerance),
        _ => false,
    };
    let forms = compare_forms(&results, options.aicc_margin, &alike);

    // Design advice for the named candidate against each rival it cannot be told from.
    let mut design_advice = Vec::new();
    if let Some(best) = results.first().filter(|r| r.named) {
        let rivals = best.not_separable_from.clone();
        let best_model = fitted_rotorcraft(prepared_of(&best.label), best);
        let space = &options.design_space;
        let hover = crate::workbench::design::candidate_conditions(
            &data.points,
            &base_rotorcraft,
            space,
            &[0.0],
        );
        // Forms that act alike in hover (κ on the velocity and on the load; the Padthe coupling
        // and κ) differ in forward flight: tried when no hover condition separates them.
        let forward = crate::workbench::design::candidate_conditions(
            &data.points,
            &base_rotorcraft,
            space,
            &space.forward_airspeeds,
        );
        for rival in &rivals {
            let Some(r) = results.iter().position(|c| &c.label == rival) else {
                continue;
            };
            let rival_model = fitted_rotorcraft(prepared_of(rival), &results[r]);
            let (Some(a_model), Some(b_model), Some(Some(a_rows)), Some(Some(b_rows))) = (
                best_model.as_ref(),
                rival_model.as_ref(),
                contributions.first(),
                contributions.get(r),
            ) else {
                continue;
            };
            let noise = crate::workbench::design::RowNoise {
                power_fraction: options.noise.power_fraction,
                collective: options.noise.collective,
                use_collective,
                scale: estimated_noise_scale(options.noise_scale, &base_residuals, a_rows),
            };
            let advise = |conditions: &[TestPoint]| {
                crate::workbench::design::advise(
                    &base_rotorcraft,
                    [
                        crate::workbench::design::Rival {
                            label: &best.label,
                            model: a_model,
                            existing: a_rows,
                        },
                        crate::workbench::design::Rival {
                            label: rival,
                            model: b_model,
                            existing: b_rows,
                        },
                    ],
                    conditions,
                    noise,
                    &options.tolerance,
                    options.design_target_sigma,
                )
            };
            let mut advice = advise(&hover);
            let unreached = advice
                .recommendations
                .first()
                .is_none_or(|r| r.points_needed.is_none());
            if unreached
                && advice.current_separation_sigma < options.design_target_sigma
                && !forward.is_empty()
            {
                let in_forward_flight = advise(&forward);
                if in_forward_flight
                    .recommendations
                    .first()
                    .is_some_and(|r| r.points_needed.is_some())
                {
                    advice = in_forward_flight;
                }
            }
            design_advice.push(advice);
        }
    }

    // The residual bias against the tolerance, and the verdict.
    let tolerance_check =
        check_tolerance(&data, &base_residuals, &options.tolerance, options.alpha);
    let winner = results.first().filter(|r| r.named);
    let verdict = winner.map(|r| r.effect.clone());
    let verdict_variant = winner.and_then(|r| r.variant.clone());
    let verdict_label = winner.map(|r| r.label.clone());
    let within_tolerance = winner.is_none() && tolerance_check.equivalent;
    let verdict_sentence = match winner {
        Some(best) => named_sentence(best, &forms, &design_advice, &options.tolerance),
        None => within_tolerance_sentence(&results, &tolerance_check, &options.tolerance),
    };
    let tolerance = ToleranceReport {
        text: options.tolerance.describe(),
        power_pct: match options.tolerance.power {
            PowerTolerance::Fraction(f) => Some(100.0 * f),
            PowerTolerance::Absolute(_) => None,
        },
        power_kw: match options.tolerance.power {
            PowerTolerance::Absolute(w) => Some(w / 1e3),
            PowerTolerance::Fraction(_) => None,
        },
        collective_deg: options.tolerance.collective.to_degrees(),
        default: options.tolerance_is_default,
    };
    Ok(Diagnosis {
        ranking: results,
        verdict,
        verdict_variant,
        verdict_label,
        verdict_sentence,
        tolerance,
        within_tolerance,
        tolerance_check,
        not_applicable,
        identifiability,
        forms,
        design_advice,
        excluded_points: excluded,
        base_effects: base_model
            .effects
            .enabled_names()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        base_parameters,
        points: data.points.len(),
        uses_collective: use_collective,
        noise: options.noise,
        noise_scale: options.noise_scale,
        rms_before_pct: power_percent_rms(&data, &base_residuals),
        mean_before_pct: power_percent_mean(&data, &base_residuals),
    })
}

/// Whether two fitted contributions predict every measured number within the tolerance of
/// each other.
fn within_tolerance_of(data: &WeightedData, a: &[f64], b: &[f64], tolerance: &Tolerance) -> bool {
    let difference: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    !exceeds_tolerance(data, &difference, tolerance)
}

/// How far outside their typical ranges a candidate's parameters lie (widths; 0 inside).
fn implausibility(r: &CandidateResult) -> f64 {
    let Some(effect) = crate::effects::find(&r.effect) else {
        return 0.0;
    };
    r.parameters
        .iter()
        .filter_map(|p| {
            let spec = effect.parameters().iter().find(|s| s.name == p.name)?;
            Some(spec.outside_typical(p.value))
        })
        .sum()
}

/// Whether two signatures are the same up to round-off.
fn same_signature(a: &[f64], b: &[f64]) -> bool {
    let scale = a.iter().chain(b).fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= SAME_SIGNATURE * scale)
}

/// The noise scale (σ multiple) the design advice divides by: 1 with the noise known, else the
/// named candidate's residual scale RSS/dof.
fn estimated_noise_scale(noise: NoiseScale, base_residuals: &[f64], contribution: &[f64]) -> f64 {
    match noise {
        NoiseScale::Known => 1.0,
        NoiseScale::Estimated => {
            let rss: f64 = base_residuals
                .iter()
                .zip(contribution)
                .map(|(b, c)| (b + c).powi(2))
                .sum();
            let dof = base_residuals.len().saturating_sub(1).max(1);
            (rss / dof as f64).sqrt().max(1e-12)
        }
    }
}

/// The model with a catalog candidate on at its fitted values (None for a custom effect).
fn fitted_rotorcraft(prepared: Option<&Prepared>, result: &CandidateResult) -> Option<Rotorcraft> {
    let prepared = prepared.filter(|p| p.custom.is_none())?;
    let mut free: Vec<ParameterRef> = result
        .base_parameters
        .iter()
        .map(|p| ParameterRef {
            effect: p.effect.clone(),
            parameter: p.name.clone(),
        })
        .collect();
    free.extend(prepared.free.iter().cloned());
    let values: Vec<f64> = result
        .base_parameters
        .iter()
        .chain(&result.parameters)
        .map(|p| p.value)
        .collect();
    let effects = prepared.base.with_values(&free, &values).ok()?;
    prepared.base.build(effects).ok()
}

/// The largest change of the predicted power [% of measured] and collective [deg] in a
/// contribution r(fit) − r(base).
fn largest_change(data: &WeightedData, contribution: &[f64]) -> (f64, Option<f64>) {
    let n = data.points.len();
    let power = contribution[..n].iter().fold(0.0f64, |m, r| m.max(r.abs()))
        * 100.0
        * data.noise.power_fraction;
    let collective = data.use_collective.then(|| {
        contribution[n..].iter().fold(0.0f64, |m, r| m.max(r.abs()))
            * data.noise.collective.to_degrees()
    });
    (power, collective)
}

/// Whether a contribution changes some measured prediction by more than the tolerance.
fn exceeds_tolerance(data: &WeightedData, contribution: &[f64], tolerance: &Tolerance) -> bool {
    let n = data.points.len();
    let power = data.points.iter().zip(&contribution[..n]).any(|(p, r)| {
        let measured = p.power.unwrap_or(f64::NAN);
        (r * data.noise.power_fraction * measured).abs() > tolerance.power_margin(measured)
    });
    let collective = data.use_collective
        && contribution[n..]
            .iter()
            .any(|r| (r * data.noise.collective).abs() > tolerance.collective);
    power || collective
}

/// The multiple of the switch-on signature whose largest change reaches the tolerance (the
/// signature is the change at the defaults; linear scaling).
fn tolerance_limit(data: &WeightedData, signature: &[f64], tolerance: &Tolerance) -> Option<f64> {
    let n = data.points.len();
    let power = data
        .points
        .iter()
        .zip(&signature[..n])
        .map(|(p, s)| {
            let measured = p.power.unwrap_or(f64::NAN);
            (s * data.noise.power_fraction * measured).abs() / tolerance.power_margin(measured)
        })
        .fold(0.0f64, f64::max);
    let collective = if data.use_collective {
        signature[n..]
            .iter()
            .map(|s| (s * data.noise.collective).abs() / tolerance.collective)
            .fold(0.0f64, f64::max)
    } else {
        0.0
    };
    let largest = power.max(collective);
    (largest.is_finite() && largest > 0.0).then(|| 1.0 / largest)
}

/// TOST of the base model's residual bias against the tolerance.
fn check_tolerance(
    data: &WeightedData,
    residuals: &[f64],
    tolerance: &Tolerance,
    alpha: f64,
) -> ToleranceCheck {
    let n = data.points.len();
    let (errors, margin, unit): (Vec<f64>, f64, &str) = match tolerance.power {
        PowerTolerance::Fraction(f) => (
            residuals[..n]
                .iter()
                .map(|r| r * 100.0 * data.noise.power_fraction)
                .collect(),
            100.0 * f,
            "%",
        ),
        PowerTolerance::Absolute(w) => (
            data.points
                .iter()
                .zip(&residuals[..n])
                .map(|(p, r)| r * data.noise.power_fraction * p.power.unwrap_or(f64::NAN))
                .collect(),
            w,
            "W",
        ),
    };
    let power = equivalence_test(&errors, margin).ok();
    let collective_deg = data.use_collective.then(|| {
        let errors: Vec<f64> = residuals[n..]
            .iter()
            .map(|r| r * data.noise.collective.to_degrees())
            .collect();
        equivalence_test(&errors, tolerance.collective.to_degrees()).ok()
    });
    let collective_deg = collective_deg.flatten();
    let equivalent = power.is_some_and(|e| e.p_value <= alpha)
        && (!data.use_collective || collective_deg.is_some_and(|e| e.p_value <= alpha));
    ToleranceCheck {
        power,
        power_unit: unit.into(),
        collective_deg,
        equivalent,
    }
}

/// Which form of each several-form effect ranks first, and which the data cannot tell from it:
/// AICc within the margin, or fitted predictions within the tolerance of the best form's at
/// every point (`alike`, by ranking index: then the difference may be model-form error).
fn compare_forms(
    results: &[CandidateResult],
    margin: f64,
    alike: &dyn Fn(usize, usize) -> bool,
) -> Vec<FormComparison> {
    let mut effects: Vec<&str> = Vec::new();
    for r in results.iter().filter(|r| r.variant.is_some()) {
        if !effects.contains(&r.effect.as_str()) {
            effects.push(&r.effect);
        }
    }
    effects
        .into_iter()
        .filter_map(|effect| {
            let indices: Vec<usize> = (0..results.len())
                .filter(|&i| results[i].effect == effect)
                .collect();
            let forms: Vec<&CandidateResult> = indices.iter().map(|&i| &results[i]).collect();
            if forms.len() < 2 {
                return None;
            }
            // Best: named or significant ones first, then the lowest AICc (the ranking order).
            let best = forms[0];
            let best_aicc = best.aicc_after;
            let fits: Vec<FormFit> = forms
                .iter()
                .map(|r| FormFit {
                    variant: r.variant.clone().unwrap_or_default(),
                    reference: r.reference.clone(),
                    aicc_after: r.aicc_after,
                    delta_aicc: match (r.aicc_after, best_aicc) {
                        (Some(a), Some(b)) => Some(a - b),
                        _ => None,
                    },
                    significant: r.significant,
                    parameters: r.parameters.clone(),
                })
                .collect();
            let indistinguishable: Vec<String> = fits
                .iter()
                .zip(&indices)
                .skip(1)
                .filter(|(f, i)| {
                    f.delta_aicc.is_some_and(|d| d.abs() <= margin)
                        || (forms[0].significant
                            && results[**i].significant
                            && alike(indices[0], **i))
                })
                .map(|(f, _)| f.variant.clone())
                .collect();
            let best_name = best.variant.clone().unwrap_or_default();
            let others: Vec<String> = fits[1..]
                .iter()
                .map(|f| match f.delta_aicc {
                    Some(d) => format!("{} ΔAICc {d:+.1}", f.variant),
                    None => format!("{} (no fit)", f.variant),
                })
                .collect();
            let sentence = if indistinguishable.is_empty() {
                format!(
                    "{effect}: the {best_name} form ranks first; the data tells it from the others ({})",
                    others.join(", ")
                )
            } else {
                format!(
                    "{effect}: the {best_name} form ranks first, but the data cannot tell it from {} (ΔAICc ≤ {margin} or predictions within the model-form tolerance everywhere; {})",
                    indistinguishable.join(", "),
                    others.join(", ")
                )
            };
            Some(FormComparison {
                effect: effect.to_string(),
                best: best_name,
                forms: fits,
                indistinguishable,
                sentence,
            })
        })
        .collect()
}

/// "missing effect: …" for the named candidate.
fn named_sentence(
    best: &CandidateResult,
    forms: &[FormComparison],
    design_advice: &[crate::workbench::design::DesignAdvice],
    tolerance: &Tolerance,
) -> String {
    let params: Vec<String> = best
        .parameters
        .iter()
        .map(|p| {
            let value = match p.interval {
                Some([lo, hi]) => format!("{} = {:.4} [{lo:.4}, {hi:.4}]", p.name, p.value),
                None => format!("{} = {:.4}", p.name, p.value),
            };
            match (p.implausible, p.typical) {
                (true, Some([lo, hi])) => {
                    format!("{value}, IMPLAUSIBLE: outside its typical range {lo}–{hi}")
                }
                _ => value,
            }
        })
        .collect();
    // The fit weighs both rows: an effect seen mostly in the collective may barely move the
    // power RMS.
    let collective = match (
        best.collective_rms_before_deg,
        best.collective_rms_after_deg,
    ) {
        (Some(before), Some(after)) => format!(", collective RMS {before:.3}° → {after:.3}°"),
        _ => String::new(),
    };
    let form = forms
        .iter()
        .find(|f| f.effect == best.effect)
        .map(|f| {
            if f.indistinguishable.is_empty() {
                format!("; form {} (told apart from the other forms)", f.best)
            } else {
                format!(
                    "; form {}, not told apart from {}",
                    f.best,
                    f.indistinguishable.join(", ")
                )
            }
        })
        .unwrap_or_default();
    // Rivals: those the data cannot separate statistically (with the test points that would),
    // and those it separates but that predict every point within the tolerance of the winner.
    let (mut unseparated, mut equivalent) = (Vec::new(), Vec::new());
    for rival in &best.not_separable_from {
        match design_advice.iter().find(|a| &a.effects[1] == rival) {
            Some(a) if a.current_separation_sigma >= a.target_sigma => equivalent.push(format!(
                "{rival} (the data separate them at {:.1}σ)",
                a.current_separation_sigma
            )),
            Some(a) => unseparated.push(format!("{rival} — {}", a.sentence)),
            None => unseparated.push(rival.clone()),
        }
    }
    let mut twins = String::new();
    if !unseparated.is_empty() {
        twins.push_str(&format!(
            " (not separable on this data from: {})",
            unseparated.join("; ")
        ));
    }
    if !equivalent.is_empty() {
        twins.push_str(&format!(
            " (practically equivalent, every prediction within the tolerance, to: {})",
            equivalent.join("; ")
        ));
    }
    let largest = match best.max_effect_collective_deg {
        Some(c) => format!(
            "largest change {:.2} % power, {c:.2}° collective (tolerance {})",
            best.max_effect_pct.unwrap_or(f64::NAN),
            tolerance.describe()
        ),
        None => format!(
            "largest change {:.2} % power (tolerance {})",
            best.max_effect_pct.unwrap_or(f64::NAN),
            tolerance.describe()
        ),
    };
    format!(
        "missing effect: {} ({}){form}; power RMS {:.2} % → {:.2} %{collective}, {largest}, Holm p = {:.2e}{twins}",
        best.label,
        params.join(", "),
        best.rms_before_pct,
        best.rms_after_pct,
        best.holm_p_value
    )
}

/// The verdict when nothing is named.
fn within_tolerance_sentence(
    results: &[CandidateResult],
    check: &ToleranceCheck,
    tolerance: &Tolerance,
) -> String {
    let bias = |e: &Option<Equivalence>, unit: &str| match e {
        Some(e) => format!(
            "{:+.2} {unit} ± {:.2} (TOST p = {:.2e})",
            e.mean, e.standard_error, e.p_value
        ),
        None => "-".into(),
    };
    let power_unit = if check.power_unit == "%" { "%" } else { "W" };
    let mut biases = format!("power {}", bias(&check.power, power_unit));
    if let Some(c) = &check.collective_deg {
        biases.push_str(&format!(", collective {}", bias(&Some(*c), "°")));
    }
    let small: Vec<String> = results
        .iter()
        .filter(|r| r.significant && !r.beyond_tolerance)
        .map(|r| {
            format!(
                "{} (at most {:.2} %{})",
                r.label,
                r.max_effect_pct.unwrap_or(f64::NAN),
                r.max_effect_collective_deg
                    .map(|c| format!(", {c:.2}°"))
                    .unwrap_or_default()
            )
        })
        .collect();
    let below = if small.is_empty() {
        String::new()
    } else {
        format!(
            "; statistically significant but within the tolerance: {}",
            small.join(", ")
        )
    };
    if check.equivalent {
        format!(
            "consistent within tolerance ({}): residual bias {biases}{below}",
            tolerance.describe()
        )
    } else {
        format!(
            "no missing effect found beyond the tolerance ({}), but the residual bias is not shown to lie within it: {biases}{below}",
            tolerance.describe()
        )
    }
}

/// Ranking key: AICc after the fit (same rows and base for every candidate, so it orders by
/// weighted RSS and penalises extra parameters); the power RMS when AICc is undefined.
fn rss_key(r: &CandidateResult) -> f64 {
    r.aicc_after.unwrap_or(r.rms_after_pct)
}

/// [`rss_key`] rounded so that fits equal to 1e-6 in AICc (equivalent effects, e.g. κ and the
/// Padthe coupling in hover) tie, and [`prior_distance`] orders them.
fn tied_fit_key(r: &CandidateResult) -> f64 {
    (rss_key(r) * 1e6).round()
}

/// How implausible a candidate's fitted parameters are: the distance outside each one's typical
/// range in widths of that range, then (for ties inside it) the distance from the default in
/// units of the allowed range. Among equally good fits the more plausible explanation ranks
/// first (a Padthe k = 0.97 inside its typical range before κ = 1.40 above its 1.05–1.30).
/// Custom effects: 0.
fn prior_distance(r: &CandidateResult) -> f64 {
    let Some(effect) = crate::effects::find(&r.effect) else {
        return 0.0;
    };
    r.parameters
        .iter()
        .filter_map(|p| {
            let spec = effect.parameters().iter().find(|s| s.name == p.name)?;
            let range = spec.max - spec.min;
            (range.is_finite() && range > 0.0).then(|| {
                1e3 * spec.outside_typical(p.value) + (p.value - spec.default).abs() / range
            })
        })
        .sum()
}

/// The candidate of another effect whose projected signature is closest in direction to
/// candidate `index`'s (the effect's other forms are compared in `forms`).
fn most_collinear_other(prepared: &[Prepared], index: usize, span: &BaseSpan) -> Option<usize> {
    prepared
        .iter()
        .enumerate()
        .filter(|(j, other)| *j != index && other.name != prepared[index].name)
        .filter_map(|(j, other)| {
            span.collinearity(&prepared[index].signature, &other.signature)
                .ok()
                .map(|c| (j, c.cosine.abs()))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(j, _)| j)
}

/// With the noise known, RSS is χ²: the drop of RSS is χ²(k) under "no effect".
fn known_noise_lr(
    rss_base: f64,
    rss_full: f64,
    k: usize,
) -> Result<crate::workbench::stats::TestOutcome, crate::workbench::stats::StatsError> {
    // (`stats::likelihood_ratio_test` is the unknown-variance form n·ln(RSS₀/RSS₁).)
    let statistic = (rss_base - rss_full).max(0.0);
    Ok(crate::workbench::stats::TestOutcome {
        statistic,
        dof: k as f64,
        denominator_dof: None,
        p_value: crate::workbench::stats::chi_squared_sf(statistic, k as f64),
    })
}

fn failed_candidate(
    candidate: &Prepared,
    data: &WeightedData,
    base_residuals: &[f64],
    notes: Vec<String>,
) -> CandidateResult {
    let rms = power_percent_rms(data, base_residuals);
    CandidateResult {
        effect: candidate.name.clone(),
        variant: candidate.variant.clone(),
        label: candidate.label.clone(),
        reference: candidate.reference.clone(),
        significant: false,
        beyond_tolerance: false,
        named: false,
        max_effect_pct: None,
        max_effect_collective_deg: None,
        rms_before_pct: rms,
        rms_after_pct: rms,
        mean_before_pct: power_percent_mean(data, base_residuals),
        mean_after_pct: power_percent_mean(data, base_residuals),
        collective_rms_before_deg: collective_rms_deg(data, base_residuals),
        collective_rms_after_deg: collective_rms_deg(data, base_residuals),
        parameters: Vec::new(),
        base_parameters: Vec::new(),
        score_p_value: None,
        explained_fraction: None,
        test: "none".into(),
        p_value: f64::NAN,
        holm_p_value: f64::NAN,
        aicc_before: None,
        aicc_after: None,
        cross_validation: None,
        detection_limit: None,
        tolerance_limit: None,
        practical_limit: None,
        identification_limit: None,
        twin: None,
        not_separable_from: Vec::new(),
        notes,
    }
}

fn inert_reason(
    effect: &dyn Effect,
    base: &ModelBase,
    on: &[Result<PointPrediction, String>],
    largest: f64,
) -> String {
    if effect.name() == "compressibility" {
        let mach_dd = base
            .effects
            .get("compressibility")
            .and_then(|s| s.value("mach_dd"))
            .unwrap_or(f64::NAN);
        let tip = on
            .iter()
            .filter_map(|p| p.as_ref().ok())
            .map(|p| p.derived.tip_mach)
            .fold(0.0f64, f64::max);
        return format!(
            "hover tip Mach ≤ {tip:.3} stays below the drag-divergence Mach {mach_dd:.2}: no drag rise on these conditions"
        );
    }
    format!(
        "switched on at its defaults it changes no prediction by more than {largest:.1e} noise standard deviations on these conditions"
    )
}

/// Held-out-group cross-validation, linearised: each fold moves the full-data fit by one
/// Gauss–Newton step computed without the fold's rows (clamped to the bounds), then predicts the
/// fold. Exact for a model linear in its parameters, and far cheaper than refitting through trim
/// per fold.
///
/// The candidate "improves" when the held-out weighted sum of squares falls: the fit's own
/// objective (power and, when measured, collective rows, each over its noise), out of sample.
/// The held-out power RMS is reported too, but it is not the criterion: an effect whose evidence
/// is mostly in the collective (tip loss: ‖collective part‖ ≈ 1.7 × ‖power part‖ of its signature
/// on the T625 hover design) can lower the held-out misfit while the power RMS alone rises.
fn cross_validate_linearised(
    data: &WeightedData,
    groups: &[String],
    report: &FitReport,
    bounds: &[ParameterBounds],
    base_residuals: &[f64],
    grouping: &str,
) -> Option<CrossValidationSummary> {
    let distinct = {
        let mut g = groups.to_vec();
        g.sort();
        g.dedup();
        g.len()
    };
    let folds = make_folds(data.points.len(), distinct.min(5), Some(groups), 17).ok()?;
    let n = data.points.len();
    let j = &report.jacobian;
    let r = DMatrix::from_column_slice(report.residuals.len(), 1, &report.residuals);
    // Every row (power and collective) of every point is held out exactly once.
    let mut held_out_after = vec![f64::NAN; report.residuals.len()];
    for fold in &folds {
        let train = data.rows_of_points(&fold.train);
        let jt = j.select_rows(train.iter());
        let rt = r.select_rows(train.iter());
        let normal = jt.transpose() * &jt;
        let mut step = normal.lu().solve(&(jt.transpose() * rt * -1.0))?;
        // The fold's parameters stay inside the physical bounds, like the fit's.
        for (k, b) in bounds.iter().enumerate() {
            let p = report.parameters[k];
            step[k] = (p + step[k]).clamp(b.lower, b.upper) - p;
        }
        for i in data.rows_of_points(&fold.test) {
            held_out_after[i] = r[(i, 0)] + (j.row(i) * &step)[(0, 0)];
        }
    }
    let scale = 100.0 * data.noise.power_fraction;
    let rms = |v: &[f64]| (v.iter().map(|x| (x * scale).powi(2)).sum::<f64>() / n as f64).sqrt();
    let sum_of_squares = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>();
    let weighted_before = sum_of_squares(base_residuals);
    let weighted_after = sum_of_squares(&held_out_after);
    Some(CrossValidationSummary {
        grouping: grouping.into(),
        folds: folds.len(),
        rms_before_pct: rms(&base_residuals[..n]),
        rms_after_pct: rms(&held_out_after[..n]),
        weighted_ss_before: weighted_before,
        weighted_ss_after: weighted_after,
        improves: weighted_after < weighted_before,
    })
}

/// Near-collinear pairs among the candidates that matter (significant ones, or the top one).
fn identifiability(
    prepared: &[Prepared],
    ranking: &[CandidateResult],
    span: &BaseSpan,
    data: &WeightedData,
    options: &DiagnoseOptions,
) -> Vec<Identifiability> {
    let mut out = Vec::new();
    let focus: Vec<&str> = ranking
        .iter()
        .enumerate()
        .filter(|(i, r)| r.significant || *i == 0)
        .map(|(_, r)| r.label.as_str())
        .collect();
    let collective_span = (!data.use_collective)
        .then(|| BaseSpan::new(&DMatrix::zeros(2 * data.points.len(), 0)).ok())
        .flatten();
    for (a_index, a) in prepared.iter().enumerate() {
        for b in &prepared[a_index + 1..] {
            let (na, nb) = (a.label.as_str(), b.label.as_str());
            if !focus.contains(&na) && !focus.contains(&nb) {
                continue;
            }
            let Ok(c) = span.collinearity(&a.signature, &b.signature) else {
                continue;
            };
            if c.cosine.abs() < options.collinearity_threshold {
                continue;
            }
            let with_collective = collective_span.as_ref().and_then(|s| {
                s.collinearity(&a.signature_with_collective, &b.signature_with_collective)
                    .ok()
                    .map(|c| c.cosine)
            });
            let interference = a.name == "rotor_interference" || b.name == "rotor_interference";
            let advice = match with_collective {
                _ if interference && data.points.iter().all(|p| p.airspeed == 0.0) => format!(
                    "not separable in hover (cos {:.3}): both scale the induced inflow; they differ in forward flight, where the coupling fades with airspeed, so measure at airspeed",
                    c.cosine
                ),
                Some(cw) if cw.abs() < options.collinearity_threshold => format!(
                    "not separable on power alone (cos {:.3}); a measured collective would separate them (cos {:.3} with 0.1° collective data)",
                    c.cosine, cw
                ),
                Some(cw) => format!(
                    "not separable on power (cos {:.3}), nor with a collective measurement (cos {:.3}); a wider range of conditions is needed",
                    c.cosine, cw
                ),
                None => format!(
                    "not separable on this data even with the collective (cos {:.3}); widen the conditions (weights, altitudes, wheel heights)",
                    c.cosine
                ),
            };
            out.push(Identifiability {
                effects: [na.into(), nb.into()],
                cosine: c.cosine,
                cosine_with_collective: with_collective,
                advice,
            });
        }
    }
    out
}

/// The aircraft with the winning effect switched on at its fitted values (and refitted base
/// parameters, if any), ready for `Aircraft::to_toml_string`.
pub fn apply_winner(model: &Rotorcraft, candidate: &CandidateResult) -> Aircraft {
    let mut aircraft = model.aircraft().clone();
    // Keep every effect as the model had it (command-line overrides included).
    for state in &model.effects().effects {
        let Some(effect) = crate::effects::find(state.name) else {
            continue;
        };
        let listed = aircraft.effects.contains_key(state.name);
        if !state.enabled && !listed {
            continue;
        }
        let mut spec = EffectSpec {
            enabled: state.enabled,
            model: (!effect.variants().is_empty()).then(|| state.variant.clone()),
            ..EffectSpec::default()
        };
        for (p, v) in effect.parameters().iter().zip(&state.values) {
            spec.parameters.insert(p.name.to_string(), *v);
        }
        aircraft.effects.insert(state.name.to_string(), spec);
    }
    for p in candidate
        .parameters
        .iter()
        .chain(&candidate.base_parameters)
    {
        let Some(effect) = crate::effects::find(&p.effect) else {
            continue;
        };
        let spec = aircraft.effects.entry(p.effect.clone()).or_default();
        spec.enabled = true;
        if p.effect == candidate.effect
            && let Some(variant) = &candidate.variant
        {
            spec.model = Some(variant.clone());
        }
        if spec.parameters.is_empty() {
            let defaults = effect.defaults_for(model.aircraft());
            for (s, v) in effect.parameters().iter().zip(defaults) {
                spec.parameters.insert(s.name.to_string(), v);
            }
        }
        spec.parameters.insert(p.name.clone(), p.value);
        for tied in tied_parameters(&p.effect, &p.name) {
            spec.parameters.insert(tied.to_string(), p.value);
        }
    }
    aircraft
}

/// One model of a diagnose → apply → diagnose sequence.
#[derive(Debug)]
pub struct SequenceStage {
    /// "baseline", then "+ effect" for each effect added.
    pub label: String,
    pub model: Rotorcraft,
    pub comparison: crate::workbench::compare::Comparison,
    /// The diagnosis of this model (None only when diagnose could not run).
    pub diagnosis: Option<Diagnosis>,
}

/// Diagnose, switch the winner on at its fitted values, and repeat, for at most `rounds` effects
/// or until nothing significant is left. The last stage is the final model.
pub fn diagnose_sequence(
    model: &Rotorcraft,
    set: &MeasurementSet,
    options: &DiagnoseOptions,
    rounds: usize,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<SequenceStage>, DiagnoseError> {
    let mut stages = Vec::new();
    let mut current = model.clone();
    let mut label = "baseline".to_string();
    for round in 0..=rounds {
        let comparison = crate::workbench::compare::compare(&current, set);
        let diagnosis = diagnose_with(&current, set, options, progress)?;
        let next = match (round < rounds, diagnosis.winner()) {
            (true, Some(winner)) if crate::effects::find(&winner.effect).is_some() => {
                let aircraft = apply_winner(&current, winner);
                let effects = EffectSet::from_aircraft(&aircraft)
                    .map_err(|e| DiagnoseError::Model(e.to_string()))?;
                let inflow = current.inflow_choice();
                let model = Rotorcraft::with_effects(aircraft, effects, inflow)
                    .map_err(|e| DiagnoseError::Model(e.to_string()))?;
                Some((format!("+ {}", winner.label), model))
            }
            _ => None,
        };
        stages.push(SequenceStage {
            label: label.clone(),
            model: current.clone(),
            comparison,
            diagnosis: Some(diagnosis),
        });
        match next {
            Some((l, m)) => {
                label = l;
                current = m;
            }
            None => break,
        }
    }
    Ok(stages)
}
