//! Test-stand comparison: a rotor (single or coaxial) on a whirl tower, in a hover chamber or a
//! tunnel, predicted at the controls it was measured at.
//!
//! * Thrust and torque (or power, or their coefficients) at the measured collective and rotor
//!   speed: the inflow is solved at that collective, nothing is trimmed.
//! * Torque or power at the measured thrust: the rotor is trimmed to that thrust, the usual way a
//!   figure of merit is read (and the only comparison a set without collectives allows).
//!
//! Coefficients follow the rotor convention of the data: one disc πR² and the tip speed ΩR of the
//! first rotor, totals of every rotor of the stand (C_T = T/(ρπR²(ΩR)²), C_Q = Q/(ρπR³(ΩR)²),
//! C_P = P/(ρπR²(ΩR)³)).

use crate::model::{AircraftLoads, Controls, FlightCondition, Rotorcraft};
use crate::trim::{self, TrimProblem, newton};
use crate::workbench::compare::{
    DerivedConditions, FailedPoint, ResidualTrend, air_state, conditions_of, error_trends,
    locate_failure,
};
use crate::workbench::measurements::{MeasurementSet, TestPoint};
use crate::workbench::partition::Region;
use crate::workbench::stats::{PredictionErrors, prediction_errors};
use serde::Serialize;
use serde::ser::SerializeMap;
use std::collections::BTreeMap;

// ---------------------------------------------------------------------------------------------
// What a stand measures
// ---------------------------------------------------------------------------------------------

/// Where the model is set to predict a measured quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Setting {
    /// At the measured collective and rotor speed, inflow solved.
    Collective,
    /// Trimmed to the measured thrust at the measured rotor speed.
    Thrust,
}

/// One measured quantity of a stand: its key in the report, where it is predicted, how it is read
/// from a point and from the model's loads.
#[derive(Clone, Copy)]
pub struct StandQuantity {
    /// `thrust_coefficient`, `power_coefficient_at_thrust`, …: the JSON key.
    pub key: &'static str,
    /// SI unit, `-` for coefficients.
    pub unit: &'static str,
    pub setting: Setting,
    measured: fn(&TestPoint) -> Option<f64>,
    predicted: fn(&RotorTotals) -> f64,
}

/// Every quantity `compare` predicts on stand data, in report order.
pub const STAND_QUANTITIES: [StandQuantity; 12] = [
    StandQuantity {
        key: "thrust",
        unit: "N",
        setting: Setting::Collective,
        measured: |p| p.stand.thrust,
        predicted: |t| t.thrust,
    },
    StandQuantity {
        key: "thrust_coefficient",
        unit: "-",
        setting: Setting::Collective,
        measured: |p| p.stand.thrust_coefficient,
        predicted: |t| t.thrust_coefficient,
    },
    StandQuantity {
        key: "torque",
        unit: "N m",
        setting: Setting::Collective,
        measured: |p| p.stand.torque,
        predicted: |t| t.torque,
    },
    StandQuantity {
        key: "torque_coefficient",
        unit: "-",
        setting: Setting::Collective,
        measured: |p| p.stand.torque_coefficient,
        predicted: |t| t.torque_coefficient,
    },
    StandQuantity {
        key: "power",
        unit: "W",
        setting: Setting::Collective,
        measured: |p| p.power,
        predicted: |t| t.power,
    },
    StandQuantity {
        key: "power_coefficient",
        unit: "-",
        setting: Setting::Collective,
        measured: |p| p.stand.power_coefficient,
        predicted: |t| t.power_coefficient,
    },
    StandQuantity {
        key: "figure_of_merit",
        unit: "-",
        setting: Setting::Collective,
        measured: |p| p.stand.figure_of_merit,
        predicted: RotorTotals::figure_of_merit,
    },
    StandQuantity {
        key: "torque_at_thrust",
        unit: "N m",
        setting: Setting::Thrust,
        measured: |p| p.stand.torque,
        predicted: |t| t.torque,
    },
    StandQuantity {
        key: "torque_coefficient_at_thrust",
        unit: "-",
        setting: Setting::Thrust,
        measured: |p| p.stand.torque_coefficient,
        predicted: |t| t.torque_coefficient,
    },
    StandQuantity {
        key: "power_at_thrust",
        unit: "W",
        setting: Setting::Thrust,
        measured: |p| p.power,
        predicted: |t| t.power,
    },
    StandQuantity {
        key: "power_coefficient_at_thrust",
        unit: "-",
        setting: Setting::Thrust,
        measured: |p| p.stand.power_coefficient,
        predicted: |t| t.power_coefficient,
    },
    StandQuantity {
        key: "figure_of_merit_at_thrust",
        unit: "-",
        setting: Setting::Thrust,
        measured: |p| p.stand.figure_of_merit,
        predicted: RotorTotals::figure_of_merit,
    },
];

impl StandQuantity {
    /// The measured value of this quantity at a point, if the point measures it.
    pub fn measured_at(&self, point: &TestPoint) -> Option<f64> {
        (self.measured)(point)
    }

    /// The model's value of this quantity from the totals of its setting.
    pub fn predicted_from(&self, totals: &RotorTotals) -> f64 {
        (self.predicted)(totals)
    }

    /// The totals of a prediction this quantity reads (at the collective or at the thrust).
    pub fn totals_of<'a>(&self, prediction: &'a StandPrediction) -> Option<&'a RotorTotals> {
        match self.setting {
            Setting::Collective => prediction.at_collective.as_ref(),
            Setting::Thrust => prediction.at_thrust.as_ref(),
        }
    }

    /// A figure of merit is computed from C_T and C_P, not measured on its own: it is reported,
    /// but not fitted beside them (it would count the same measurements twice).
    pub fn is_derived(&self) -> bool {
        self.key.starts_with("figure_of_merit")
    }

    /// "C_T at the measured collective and rotor speed", for people.
    pub fn description(&self) -> String {
        let what = match self.key.trim_end_matches("_at_thrust") {
            "thrust" => "thrust",
            "thrust_coefficient" => "C_T",
            "torque" => "torque",
            "torque_coefficient" => "C_Q",
            "power" => "power",
            "figure_of_merit" => "figure of merit",
            _ => "C_P",
        };
        match self.setting {
            Setting::Collective => format!("{what} at the measured collective and rotor speed"),
            Setting::Thrust => format!("{what} at the measured thrust and rotor speed"),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// One point
// ---------------------------------------------------------------------------------------------

/// Totals over the rotors of the stand, in SI and as coefficients of one disc.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RotorTotals {
    /// Collective at 0.75 R \[rad\] (the measured one, or the trimmed one at a thrust).
    pub collective: f64,
    /// \[N\]
    pub thrust: f64,
    /// Σ |Q| \[N m\]
    pub torque: f64,
    /// Σ rotor shaft power \[W\] (no drivetrain: a stand measures the shaft).
    pub power: f64,
    pub thrust_coefficient: f64,
    pub torque_coefficient: f64,
    pub power_coefficient: f64,
}

impl RotorTotals {
    /// Ideal (momentum-theory) over actual power, C_T^1.5/(√2 C_P), both over one disc as the
    /// data define it (Leishman, "Principles of Helicopter Aerodynamics", 2006, ch. 2).
    pub fn figure_of_merit(&self) -> f64 {
        self.thrust_coefficient.max(0.0).powf(1.5) / (2f64.sqrt() * self.power_coefficient)
    }
}

/// The model at one stand point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StandPrediction {
    /// Rotor speed used \[rad/s\].
    pub rotor_speed: f64,
    /// At the measured collective (when the point has one).
    pub at_collective: Option<RotorTotals>,
    /// Trimmed to the measured thrust (when the point has a positive thrust and a torque or
    /// power to compare).
    pub at_thrust: Option<RotorTotals>,
    pub derived: DerivedConditions,
}

/// Rotor speed of a stand point \[rad/s\]: its rotor speed, else its tip speed or tip Mach number
/// over the first rotor's radius, else the aircraft's nominal speed.
pub fn stand_rotor_speed(model: &Rotorcraft, point: &TestPoint) -> Result<f64, String> {
    let radius = model.radius(0);
    if let Some(omega) = point.rotor_speed {
        return Ok(omega);
    }
    if let Some(tip_speed) = point.stand.tip_speed {
        return Ok(tip_speed / radius);
    }
    if let Some(mach) = point.stand.tip_mach {
        return Ok(mach * air_state(point)?.speed_of_sound / radius);
    }
    Ok(model.aircraft().rotors[0].nominal_rotor_speed())
}

/// Predict every quantity a stand point measures.
pub fn predict_stand_point(
    model: &Rotorcraft,
    point: &TestPoint,
) -> Result<StandPrediction, String> {
    let air = air_state(point)?;
    let rotor_speed = stand_rotor_speed(model, point)?;
    let radius = model.radius(0);
    let tip_speed = rotor_speed * radius;
    // ρπR²(ΩR)² of one disc: the unit the data's coefficients use.
    let thrust_unit = air.density * model.disc_area(0) * tip_speed * tip_speed;
    let measured_thrust = point
        .stand
        .thrust
        .or(point.stand.thrust_coefficient.map(|ct| ct * thrust_unit));
    let condition = |weight: f64| FlightCondition {
        air,
        weight,
        rotor_speed: Some(rotor_speed),
        wheel_height: point
            .height_above_ground
            .is_finite()
            .then_some(point.height_above_ground),
        climb_rate: point.climb_rate,
        airspeed: point.airspeed,
    };
    let totals = |collective: f64, loads: &AircraftLoads| {
        let thrust: f64 = loads.rotors.iter().map(|r| r.thrust).sum();
        let torque: f64 = loads.rotors.iter().map(|r| r.torque.abs()).sum();
        let power: f64 = loads.rotors.iter().map(|r| r.power).sum();
        RotorTotals {
            collective,
            thrust,
            torque,
            power,
            thrust_coefficient: thrust / thrust_unit,
            torque_coefficient: torque / (thrust_unit * radius),
            power_coefficient: power / (thrust_unit * tip_speed),
        }
    };

    let at_collective = match point.collective {
        Some(collective) => {
            // The weight only seeds the momentum inflow guess (and the ground-effect speed ratio,
            // which is 1 in hover): the measured thrust when there is one, else C_T = 0.004.
            let seed = measured_thrust
                .filter(|t| *t > 0.0)
                .unwrap_or(0.004 * thrust_unit);
            let op = model
                .operating_point(&condition(seed))
                .map_err(|e| e.to_string())?;
            let problem = TrimProblem::new(model, &op);
            let mut states = model.momentum_states(&op);
            newton::solve_inflow(&problem, collective, &mut states).map_err(|_| {
                format!(
                    "the inflow did not converge at collective {:.2}°",
                    collective.to_degrees()
                )
            })?;
            let controls = Controls {
                collective,
                ..Default::default()
            };
            let loads = model.aircraft_loads(&op, &controls, &states);
            Some(totals(collective, &loads))
        }
        None => None,
    };
    let measures_torque = point.power.is_some()
        || point.stand.figure_of_merit.is_some()
        || point.stand.torque.is_some()
        || point.stand.torque_coefficient.is_some()
        || point.stand.power_coefficient.is_some();
    let at_thrust = match measured_thrust {
        Some(thrust) if thrust > 0.0 && measures_torque => {
            let result = trim::trim(model, &condition(thrust)).map_err(|e| {
                format!(
                    "trim to the measured thrust ({thrust:.4e} N, C_T {:.5}) failed: {e}",
                    thrust / thrust_unit
                )
            })?;
            Some(totals(result.collective, &result.loads))
        }
        _ => None,
    };
    for t in at_collective.iter().chain(&at_thrust) {
        if ![t.thrust, t.torque, t.power].iter().all(|v| v.is_finite()) {
            return Err("the model gave a non-finite thrust, torque or power".into());
        }
    }
    let ct_per_rotor = measured_thrust
        .or(at_collective.map(|t| t.thrust))
        .unwrap_or(f64::NAN)
        / model.rotor_count().max(1) as f64
        / thrust_unit;
    let rotor = &model.aircraft().rotors[0];
    let derived = DerivedConditions {
        z_over_r: if point.height_above_ground.is_finite() {
            (point.height_above_ground + rotor.hub_position[2]) / radius
        } else {
            f64::INFINITY
        },
        ct_over_sigma: ct_per_rotor / model.solidity(0),
        tip_mach: tip_speed / air.speed_of_sound,
        density_ratio: air.density_ratio(),
    };
    Ok(StandPrediction {
        rotor_speed,
        at_collective,
        at_thrust,
        derived,
    })
}

/// Predict every point (on up to two threads, as [`crate::workbench::compare::predict`] does).
pub fn predict_stand(
    model: &Rotorcraft,
    points: &[TestPoint],
) -> Vec<Result<StandPrediction, String>> {
    let one = |i: usize| predict_stand_point(model, &points[i]);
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
        out.extend(second.join().expect("a stand prediction thread panicked"));
        out
    })
}

// ---------------------------------------------------------------------------------------------
// The comparison
// ---------------------------------------------------------------------------------------------

/// One measured value beside its prediction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComparedValue {
    pub measured: f64,
    pub predicted: f64,
    /// 100 (predicted − measured)/measured; `None` when the measurement is not positive.
    pub error_pct: Option<f64>,
}

/// One stand point beside its measurements.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StandComparedPoint {
    pub line: usize,
    /// Measured collective \[rad\].
    pub collective: Option<f64>,
    /// Rotor speed used \[rad/s\].
    pub rotor_speed: f64,
    /// Collective the trim to the measured thrust needed \[rad\].
    pub collective_at_thrust: Option<f64>,
    /// By quantity key (`thrust_coefficient`, `power_coefficient_at_thrust`, …).
    pub values: BTreeMap<&'static str, ComparedValue>,
    pub derived: DerivedConditions,
}

/// The errors of one quantity over the points that measure it.
#[derive(Debug, Clone, Serialize)]
pub struct QuantityComparison {
    pub description: String,
    pub setting: Setting,
    /// SI unit of `absolute` (`-` for coefficients).
    pub unit: String,
    /// Lines of the points in the statistics.
    pub lines: Vec<usize>,
    /// Absolute (SI) and percent errors, positive = over-prediction.
    #[serde(flatten)]
    pub errors: PredictionErrors,
    /// Points measured but left out of the statistics (measurement not positive: no percent).
    pub not_positive: usize,
    /// How the percent error moves with each condition.
    pub trends: Vec<ResidualTrend>,
    /// "… is over-predicted by 9 % where …", or why no region was searched.
    pub where_it_fails: String,
    pub failure_region: Option<Region>,
}

/// Everything `rotorfmu compare` reports on stand data. Serialised with one key per measured
/// quantity beside `points`, `failed`, `quantities` (the keys, in report order) and `notes`.
#[derive(Debug, Clone)]
pub struct StandComparison {
    pub points: Vec<StandComparedPoint>,
    pub failed: Vec<FailedPoint>,
    /// In report order ([`STAND_QUANTITIES`]), only those the file measures.
    pub quantities: Vec<(&'static str, QuantityComparison)>,
    /// Things the user should know about the model on a stand (effects a stand does not have).
    pub notes: Vec<String>,
}

impl StandComparison {
    pub fn quantity(&self, key: &str) -> Option<&QuantityComparison> {
        self.quantities
            .iter()
            .find(|(k, _)| *k == key)
            .map(|q| &q.1)
    }
}

impl Serialize for StandComparison {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(4 + self.quantities.len()))?;
        map.serialize_entry("points", &self.points)?;
        map.serialize_entry("failed", &self.failed)?;
        let keys: Vec<&str> = self.quantities.iter().map(|q| q.0).collect();
        map.serialize_entry("quantities", &keys)?;
        for (key, quantity) in &self.quantities {
            map.serialize_entry(key, quantity)?;
        }
        map.serialize_entry("notes", &self.notes)?;
        map.end()
    }
}

/// The points of a set whose text column `column` reads `value` (one rotor of a file that holds
/// several), conditions and groupings kept aligned.
pub fn select_rows(
    set: &MeasurementSet,
    column: &str,
    value: &str,
) -> Result<MeasurementSet, String> {
    let grouping = set
        .groupings
        .iter()
        .find(|g| g.name.eq_ignore_ascii_case(column))
        .ok_or_else(|| {
            let known: Vec<&str> = set.groupings.iter().map(|g| g.name.as_str()).collect();
            format!(
                "{}: no text column '{column}' to select rows by (text columns: {})",
                set.file,
                known.join(", ")
            )
        })?;
    let keep: Vec<bool> = grouping.values.iter().map(|v| v == value).collect();
    if !keep.iter().any(|k| *k) {
        let mut seen: Vec<&str> = Vec::new();
        for v in &grouping.values {
            if !seen.contains(&v.as_str()) {
                seen.push(v);
            }
        }
        return Err(format!(
            "{}: no row has {column} = {value} (values: {})",
            set.file,
            seen.join(", ")
        ));
    }
    let pick = |n: usize| (0..n).filter(|&i| keep[i]);
    let mut out = set.clone();
    out.points = pick(set.points.len())
        .map(|i| set.points[i].clone())
        .collect();
    for c in &mut out.conditions {
        c.values = pick(c.values.len()).map(|i| c.values[i]).collect();
    }
    for g in &mut out.groupings {
        g.values = pick(g.values.len()).map(|i| g.values[i].clone()).collect();
    }
    out.notes.push(format!(
        "rows with {column} = {value} only ({} points)",
        out.points.len()
    ));
    Ok(out)
}

/// Effects of an aircraft in flight that a rotor on a stand does not have.
pub(crate) const NOT_ON_A_STAND: [(&str, &str); 3] = [
    ("tail_rotor", "a stand has no tail rotor"),
    ("download", "a stand has no fuselage under the rotor"),
    (
        "drivetrain_losses",
        "a stand measures shaft torque, not engine power",
    ),
];

/// Compare a model with stand measurements.
pub fn compare_stand(model: &Rotorcraft, set: &MeasurementSet) -> StandComparison {
    let predictions = predict_stand(model, &set.points);
    let mut points = Vec::new();
    let mut failed = Vec::new();
    let mut kept = Vec::new();
    for (index, (point, prediction)) in set.points.iter().zip(&predictions).enumerate() {
        let p = match prediction {
            Ok(p) => p,
            Err(reason) => {
                failed.push(FailedPoint {
                    line: point.line,
                    reason: reason.clone(),
                });
                continue;
            }
        };
        let mut values = BTreeMap::new();
        for q in &STAND_QUANTITIES {
            let totals = match q.setting {
                Setting::Collective => p.at_collective,
                Setting::Thrust => p.at_thrust,
            };
            if let (Some(measured), Some(totals)) = ((q.measured)(point), totals) {
                let predicted = (q.predicted)(&totals);
                values.insert(
                    q.key,
                    ComparedValue {
                        measured,
                        predicted,
                        error_pct: (measured > 0.0)
                            .then(|| 100.0 * (predicted - measured) / measured),
                    },
                );
            }
        }
        kept.push(index);
        points.push(StandComparedPoint {
            line: point.line,
            collective: point.collective,
            rotor_speed: p.rotor_speed,
            collective_at_thrust: p.at_thrust.map(|t| t.collective),
            values,
            derived: p.derived,
        });
    }

    let mut quantities = Vec::new();
    for q in &STAND_QUANTITIES {
        // Positions (in `points`) of the points that measure q with a percent error.
        let with: Vec<usize> = (0..points.len())
            .filter(|&i| {
                points[i]
                    .values
                    .get(q.key)
                    .is_some_and(|v| v.error_pct.is_some())
            })
            .collect();
        let not_positive = points
            .iter()
            .filter(|p| p.values.get(q.key).is_some_and(|v| v.error_pct.is_none()))
            .count();
        if with.is_empty() {
            continue;
        }
        let value = |i: usize| points[i].values[q.key];
        let predicted: Vec<f64> = with.iter().map(|&i| value(i).predicted).collect();
        let measured: Vec<f64> = with.iter().map(|&i| value(i).measured).collect();
        let Ok(errors) = prediction_errors(&predicted, &measured) else {
            continue;
        };
        let set_indices: Vec<usize> = with.iter().map(|&i| kept[i]).collect();
        let derived: Vec<DerivedConditions> = with.iter().map(|&i| points[i].derived).collect();
        let conditions = conditions_of(set, &set_indices, &derived);
        let percent: Vec<Option<f64>> = with.iter().map(|&i| value(i).error_pct).collect();
        let trends = error_trends(&percent, &conditions);
        let (where_it_fails, failure_region) = locate_failure(&percent, &conditions, q.key);
        quantities.push((
            q.key,
            QuantityComparison {
                description: q.description(),
                setting: q.setting,
                unit: q.unit.to_string(),
                lines: with.iter().map(|&i| points[i].line).collect(),
                errors,
                not_positive,
                trends,
                where_it_fails,
                failure_region,
            },
        ));
    }
    let enabled = model.effects().enabled_names();
    let notes = NOT_ON_A_STAND
        .iter()
        .filter(|(name, _)| enabled.contains(name))
        .map(|(name, why)| format!("effect {name} is on, but {why}"))
        .collect();
    StandComparison {
        points,
        failed,
        quantities,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::Aircraft;
    use crate::workbench::measurements::{LoadOptions, parse_measurements};

    fn caradonna_tung() -> Rotorcraft {
        let text = include_str!("../../examples/aircraft/validation/caradonna_tung.toml");
        Rotorcraft::new(Aircraft::from_toml_str(text).unwrap()).unwrap()
    }

    fn stand(text: &str) -> MeasurementSet {
        parse_measurements(text, "t.csv", &LoadOptions::default()).unwrap()
    }

    #[test]
    fn power_at_a_thrust_inverts_thrust_at_a_collective() {
        // The model against its own output proves only that the two settings agree (the data
        // tests are in tests/workbench_stand.rs): trimmed to the C_T it gives at 8°, it needs 8°
        // and gives the same C_P.
        let model = caradonna_tung();
        let at_collective = stand("collective [deg],rpm [rpm],CT [-]\n8,1250,0.0046\n");
        let forward = predict_stand_point(&model, &at_collective.points[0]).unwrap();
        let t = forward.at_collective.unwrap();
        assert!(forward.at_thrust.is_none(), "no torque measured: no trim");
        let back = stand(&format!(
            "rpm [rpm],CT [-],CP [-]\n1250,{},{}\n",
            t.thrust_coefficient, t.power_coefficient
        ));
        let inverse = predict_stand_point(&model, &back.points[0]).unwrap();
        let trimmed = inverse.at_thrust.unwrap();
        assert!((trimmed.collective.to_degrees() - 8.0).abs() < 1e-4);
        assert!((trimmed.power_coefficient / t.power_coefficient - 1.0).abs() < 1e-6);
        // Hover: C_Q = C_P, and the dimensional loads are the coefficients times their units.
        assert!((t.torque_coefficient / t.power_coefficient - 1.0).abs() < 1e-9);
        let omega = 1250.0 * std::f64::consts::PI / 30.0;
        let unit = 1.225 * model.disc_area(0) * (omega * model.radius(0)).powi(2);
        assert!((t.thrust / (t.thrust_coefficient * unit) - 1.0).abs() < 1e-3);
        assert!((forward.rotor_speed - omega).abs() < 1e-12);
    }

    #[test]
    fn rotor_speed_from_tip_speed_or_tip_mach() {
        let model = caradonna_tung();
        let radius = model.radius(0);
        let set = stand("collective [deg],tip_speed [m/s],CT [-]\n8,150,0.0046\n");
        assert!(
            (stand_rotor_speed(&model, &set.points[0]).unwrap() - 150.0 / radius).abs() < 1e-12
        );
        // ISA sea level: a = 340.29 m/s.
        let set = stand("collective [deg],tip_mach [-],CT [-]\n8,0.5,0.0046\n");
        let omega = stand_rotor_speed(&model, &set.points[0]).unwrap();
        assert!(
            (omega * radius / 0.5 / 340.294 - 1.0).abs() < 1e-4,
            "{omega}"
        );
        // Neither: the aircraft's nominal speed.
        let set = stand("collective [deg],CT [-]\n8,0.0046\n");
        let nominal = model.aircraft().rotors[0].nominal_rotor_speed();
        assert_eq!(stand_rotor_speed(&model, &set.points[0]).unwrap(), nominal);
    }

    #[test]
    fn effects_a_stand_lacks_are_named() {
        let text = include_str!("../../examples/aircraft/t625_class.toml");
        let model = Rotorcraft::new(Aircraft::from_toml_str(text).unwrap()).unwrap();
        let set = stand("collective [deg],CT [-]\n8,0.0046\n");
        let c = compare_stand(&model, &set);
        assert!(
            c.notes.iter().any(|n| n.contains("tail_rotor")),
            "{:?}",
            c.notes
        );
        assert!(compare_stand(&caradonna_tung(), &set).notes.is_empty());
    }
}
