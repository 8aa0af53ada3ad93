//! Model against measurements: trim every test point at its own conditions, set the predicted
//! power (and collective) beside the measured ones, summarise the errors, show how they trend with
//! each condition and say where they concentrate.
//!
//! This is the first physics-facing layer of the workbench: [`predict`] is what `diagnose` and
//! `synth` build on, [`compare`] is the `rotorfmu compare` command without its printing.

use crate::atmosphere::{AirState, STANDARD_GRAVITY};
use crate::inflow::InflowChoice;
use crate::model::{FlightCondition, Rotorcraft};
use crate::trim::level_flight::trim_level_flight_near;
use crate::trim::{trim, trim_at};
use crate::workbench::measurements::{MeasurementSet, PowerBasis, TestPoint};
use crate::workbench::partition::{
    Condition, ConditionData, DisplayUnit, PartitionOptions, Region, ResidualMeaning,
    find_failure_region,
};
use crate::workbench::stats::{ErrorStatistics, PredictionErrors, prediction_errors};
use serde::Serialize;

// ---------------------------------------------------------------------------------------------
// One point: conditions in, prediction out
// ---------------------------------------------------------------------------------------------

/// The flight condition a test point describes. Fails (with a sentence) when the point has no mass
/// or its air state is outside the atmosphere model.
pub fn flight_condition(point: &TestPoint) -> Result<FlightCondition, String> {
    let mass = point
        .mass
        .ok_or_else(|| "no mass or weight for this point".to_string())?;
    let air = air_state(point)?;
    Ok(FlightCondition {
        air,
        weight: mass * STANDARD_GRAVITY,
        rotor_speed: point.rotor_speed,
        wheel_height: point
            .height_above_ground
            .is_finite()
            .then_some(point.height_above_ground),
        climb_rate: point.climb_rate,
        airspeed: point.airspeed,
    })
}

/// The air a test point was measured in (its pressure altitude, temperature and density).
pub fn air_state(point: &TestPoint) -> Result<AirState, String> {
    AirState::isa(point.pressure_altitude, Some(point.temperature))
        .and_then(|a| a.with_density(point.density))
        .map_err(|e| e.to_string())
}

/// What the model says at one test point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointPrediction {
    /// Engine-side power \[W\].
    pub power: f64,
    /// Collective at 0.75 R \[rad\].
    pub collective: f64,
    /// Nondimensional conditions of the trimmed point.
    pub derived: DerivedConditions,
    /// The trimmed inflow states (in forward flight the level-flight trim's unknowns), to
    /// warm-start nearby trims.
    #[serde(skip)]
    pub states: Vec<f64>,
}

/// Nondimensional groups of a trimmed point (first rotor; all rotors of one aircraft share them).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DerivedConditions {
    /// Hub height above ground over rotor radius; +∞ out of ground effect.
    pub z_over_r: f64,
    /// Thrust coefficient over solidity, per rotor.
    pub ct_over_sigma: f64,
    /// Hover tip Mach number ΩR/a.
    pub tip_mach: f64,
    /// ρ/ρ₀.
    pub density_ratio: f64,
}

fn derived_conditions(
    model: &Rotorcraft,
    condition: &FlightCondition,
    thrust: f64,
) -> DerivedConditions {
    let rotor = &model.aircraft().rotors[0];
    let omega = condition
        .rotor_speed
        .unwrap_or_else(|| rotor.nominal_rotor_speed());
    let tip_speed = omega * rotor.radius;
    let rotors = model.rotor_count().max(1) as f64;
    let thrust_unit = condition.air.density * model.disc_area(0) * tip_speed * tip_speed;
    DerivedConditions {
        z_over_r: condition.wheel_height.map_or(f64::INFINITY, |h| {
            (h + rotor.hub_position[2]) / rotor.radius
        }),
        ct_over_sigma: thrust / rotors / thrust_unit / model.solidity(0),
        tip_mach: tip_speed / condition.air.speed_of_sound,
        density_ratio: condition.air.density_ratio(),
    }
}

/// Trim one point, warm-started from an earlier trim of the same point when given. A point with
/// airspeed is trimmed in level (or climbing) flight — the aircraft's force balance with fuselage
/// drag, cyclic and attitude ([`crate::trim::level_flight`]) — except with BEMT inflow, an
/// axial-flow model, whose rotor is trimmed at a level attitude as in hover.
pub fn predict_point(
    model: &Rotorcraft,
    point: &TestPoint,
    warm: Option<&PointPrediction>,
) -> Result<PointPrediction, String> {
    let condition = flight_condition(point)?;
    let main_rotor_only = point.power_basis == PowerBasis::MainRotor;
    if condition.airspeed > 0.0 && model.inflow_choice() != InflowChoice::Bemt {
        return predict_level_flight(model, &condition, warm, main_rotor_only);
    }
    let result = match warm {
        Some(w) => {
            let op = model
                .operating_point(&condition)
                .map_err(|e| e.to_string())?;
            trim_at(model, &op, Some((w.collective, &w.states)))
        }
        None => trim(model, &condition),
    }
    .map_err(|e| e.to_string())?;
    // A trim that returns non-finite numbers has failed, whatever it says.
    if !(result.power().is_finite() && result.collective.is_finite()) {
        return Err(format!(
            "the trim gave a non-finite power ({}) or collective ({})",
            result.power(),
            result.collective
        ));
    }
    Ok(PointPrediction {
        power: if main_rotor_only {
            result.loads.rotor_power
        } else {
            result.power()
        },
        collective: result.collective,
        derived: derived_conditions(model, &condition, result.thrust()),
        states: result.states,
    })
}

fn predict_level_flight(
    model: &Rotorcraft,
    condition: &FlightCondition,
    warm: Option<&PointPrediction>,
    main_rotor_only: bool,
) -> Result<PointPrediction, String> {
    let start = warm.map(|w| w.states.as_slice());
    let t = trim_level_flight_near(model, condition, start).map_err(|e| e.to_string())?;
    if !(t.power().is_finite() && t.controls.collective.is_finite()) {
        return Err(format!(
            "the level-flight trim gave a non-finite power ({}) or collective ({})",
            t.power(),
            t.controls.collective
        ));
    }
    Ok(PointPrediction {
        // A measured main-rotor power is compared with the main rotor's shaft power alone.
        power: if main_rotor_only {
            t.power.main_rotor
        } else {
            t.power()
        },
        collective: t.controls.collective,
        derived: derived_conditions(model, condition, t.thrust()),
        states: t.unknowns().as_slice().to_vec(),
    })
}

/// Trim every point (on up to two threads: the machine this runs on is small and shared). A point
/// whose trim fails keeps its reason; nothing is dropped.
pub fn predict(
    model: &Rotorcraft,
    points: &[TestPoint],
    warm: Option<&[Result<PointPrediction, String>]>,
) -> Vec<Result<PointPrediction, String>> {
    let one = |i: usize| {
        let start = warm.and_then(|w| w.get(i)).and_then(|r| r.as_ref().ok());
        predict_point(model, &points[i], start)
    };
    let threads = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
        .min(2);
    if threads < 2 || points.len() < 8 {
        return (0..points.len()).map(one).collect();
    }
    let half = points.len() / 2;
    std::thread::scope(|scope| {
        let second = scope.spawn(|| (half..points.len()).map(one).collect::<Vec<_>>());
        let mut out: Vec<_> = (0..half).map(one).collect();
        out.extend(second.join().expect("a trim thread panicked"));
        out
    })
}

// ---------------------------------------------------------------------------------------------
// The comparison
// ---------------------------------------------------------------------------------------------

/// One trimmed point beside its measurement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparedPoint {
    /// Line in the measurement file.
    pub line: usize,
    pub measured_power: Option<f64>,
    pub predicted_power: f64,
    /// 100 (predicted − measured)/measured.
    pub power_error_pct: Option<f64>,
    pub measured_collective: Option<f64>,
    pub predicted_collective: f64,
    /// Predicted − measured \[deg\].
    pub collective_error_deg: Option<f64>,
    pub derived: DerivedConditions,
}

/// A point the model could not trim.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailedPoint {
    pub line: usize,
    pub reason: String,
}

/// How the power error moves with one condition: least-squares slope and correlation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResidualTrend {
    pub condition: String,
    /// Display unit of the condition (the file's own, or "-" for nondimensional ones).
    pub unit: String,
    /// Condition values (display unit), aligned with the compared points.
    pub values: Vec<f64>,
    /// Pearson correlation of the power error [%] with the condition; None when it is constant.
    pub correlation: Option<f64>,
    /// Change of the power error [%] per display unit of the condition.
    pub slope_pct_per_unit: Option<f64>,
}

/// Everything `rotorfmu compare` reports.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub points: Vec<ComparedPoint>,
    pub failed: Vec<FailedPoint>,
    /// Power errors over the points with a measured power (W and %).
    pub power: Option<PredictionErrors>,
    /// Collective errors \[deg\] over the points with a measured collective.
    pub collective_deg: Option<ErrorStatistics>,
    pub trends: Vec<ResidualTrend>,
    /// "power is over-predicted by 7.9 % where …", or why no region was searched.
    pub where_it_fails: String,
    pub failure_region: Option<Region>,
}

/// Compare a model with a measurement set.
pub fn compare(model: &Rotorcraft, set: &MeasurementSet) -> Comparison {
    let predictions = predict(model, &set.points, None);
    compare_predictions(set, &predictions)
}

/// The comparison for predictions already made (one per point of `set`, in order).
pub fn compare_predictions(
    set: &MeasurementSet,
    predictions: &[Result<PointPrediction, String>],
) -> Comparison {
    let mut points = Vec::new();
    let mut failed = Vec::new();
    let mut kept = Vec::new();
    for (index, (point, prediction)) in set.points.iter().zip(predictions).enumerate() {
        match prediction {
            Ok(p) => {
                kept.push(index);
                points.push(ComparedPoint {
                    line: point.line,
                    measured_power: point.power,
                    predicted_power: p.power,
                    power_error_pct: point.power.map(|m| 100.0 * (p.power - m) / m),
                    measured_collective: point.collective,
                    predicted_collective: p.collective,
                    collective_error_deg: point.collective.map(|m| (p.collective - m).to_degrees()),
                    derived: p.derived,
                })
            }
            Err(reason) => failed.push(FailedPoint {
                line: point.line,
                reason: reason.clone(),
            }),
        }
    }
    let with_power: Vec<&ComparedPoint> = points
        .iter()
        .filter(|p| p.measured_power.is_some())
        .collect();
    let power = (!with_power.is_empty())
        .then(|| {
            let predicted: Vec<f64> = with_power.iter().map(|p| p.predicted_power).collect();
            let measured: Vec<f64> = with_power.iter().filter_map(|p| p.measured_power).collect();
            prediction_errors(&predicted, &measured).ok()
        })
        .flatten();
    let collective_errors: Vec<f64> = points
        .iter()
        .filter_map(|p| p.collective_error_deg)
        .collect();
    let collective_deg = ErrorStatistics::of(&collective_errors).ok();

    let derived: Vec<DerivedConditions> = points.iter().map(|p| p.derived).collect();
    let conditions = conditions_of(set, &kept, &derived);
    let power_errors: Vec<Option<f64>> = points.iter().map(|p| p.power_error_pct).collect();
    let trends = error_trends(&power_errors, &conditions);
    let (where_it_fails, failure_region) = locate_failure(&power_errors, &conditions, "power");
    Comparison {
        points,
        failed,
        power,
        collective_deg,
        trends,
        where_it_fails,
        failure_region,
    }
}

/// The file's conditions restricted to the points `kept` (indices into `set.points`), plus the
/// derived nondimensional ones (`derived` aligned with `kept`).
pub(crate) fn conditions_of(
    set: &MeasurementSet,
    kept: &[usize],
    derived: &[DerivedConditions],
) -> Vec<Condition> {
    let points = derived;
    let (file_conditions, _) = set.partition_conditions();
    let mut conditions: Vec<Condition> = file_conditions
        .into_iter()
        .map(|c| Condition {
            data: match c.data {
                ConditionData::Numeric(v) => {
                    ConditionData::Numeric(kept.iter().map(|&i| v[i]).collect())
                }
                ConditionData::Grouping(g) => {
                    ConditionData::Grouping(kept.iter().map(|&i| g[i].clone()).collect())
                }
            },
            ..c
        })
        .collect();
    let derived = |name: &str, f: fn(&DerivedConditions) -> f64| {
        Condition::numeric(name, points.iter().map(f).collect(), DisplayUnit::si(""))
    };
    let mut add = |condition: Condition| {
        // A file column of the same name (a stand's measured tip_mach) is the one to keep.
        if !conditions.iter().any(|c| c.name == condition.name) {
            conditions.push(condition);
        }
    };
    if points.iter().any(|p| p.z_over_r.is_finite()) {
        add(derived("z/R", |d| d.z_over_r));
    }
    add(derived("C_T/sigma", |d| d.ct_over_sigma));
    add(derived("tip_mach", |d| d.tip_mach));
    add(derived("density_ratio", |d| d.density_ratio));
    conditions
}

/// How a percent error (aligned with the conditions; `None` where not measured) trends with each
/// numeric condition.
pub(crate) fn error_trends(errors: &[Option<f64>], conditions: &[Condition]) -> Vec<ResidualTrend> {
    conditions
        .iter()
        .filter_map(|c| {
            let ConditionData::Numeric(values) = &c.data else {
                return None;
            };
            let shown: Vec<f64> = values
                .iter()
                .map(|&v| v * c.display.scale + c.display.offset)
                .collect();
            let pairs: Vec<(f64, f64)> = shown
                .iter()
                .zip(errors)
                .filter_map(|(&x, e)| Some((x, (*e)?)))
                .filter(|(x, _)| x.is_finite())
                .collect();
            let (correlation, slope) = correlation_and_slope(&pairs);
            Some(ResidualTrend {
                condition: c.name.clone(),
                unit: if c.display.label.is_empty() {
                    "-".into()
                } else {
                    c.display.label.clone()
                },
                values: shown,
                correlation,
                slope_pct_per_unit: slope,
            })
        })
        .collect()
}

fn correlation_and_slope(pairs: &[(f64, f64)]) -> (Option<f64>, Option<f64>) {
    let n = pairs.len() as f64;
    if pairs.len() < 3 {
        return (None, None);
    }
    let mean_x = pairs.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_y = pairs.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pairs.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    let syy: f64 = pairs.iter().map(|p| (p.1 - mean_y).powi(2)).sum();
    let sxy: f64 = pairs.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    if sxx <= 1e-12 * (mean_x * mean_x * n).max(1e-300) {
        return (None, None);
    }
    let correlation = (syy > 0.0).then(|| sxy / (sxx * syy).sqrt());
    // Values too large to square (a typing error in an extra column) give no trend, not NaN.
    let slope = Some(sxy / sxx).filter(|s| s.is_finite());
    match slope {
        Some(_) => (correlation.filter(|r| r.is_finite()), slope),
        None => (None, None),
    }
}

/// Where the percent error of `quantity` concentrates (it must be measured on every point).
pub(crate) fn locate_failure(
    errors: &[Option<f64>],
    conditions: &[Condition],
    quantity: &str,
) -> (String, Option<Region>) {
    let Some(errors) = errors.iter().copied().collect::<Option<Vec<f64>>>() else {
        return (
            format!("no measured {quantity} on every point: no region searched"),
            None,
        );
    };
    let options = PartitionOptions {
        min_leaf: (errors.len() / 10).clamp(3, 20),
        ..PartitionOptions::default()
    };
    if errors.len() < 2 * options.min_leaf {
        return (
            format!("{} points: too few to search for a region", errors.len()),
            None,
        );
    }
    let meaning = ResidualMeaning {
        quantity: quantity.into(),
        unit: "%".into(),
    };
    match find_failure_region(&errors, conditions, &options, &meaning) {
        Ok(result) => (result.sentence, result.region),
        Err(e) => (format!("no region searched: {e}"), None),
    }
}
