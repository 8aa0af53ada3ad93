//! Which extra test points would tell two rival explanations apart: the design advice `diagnose`
//! gives when the data cannot separate its winner from another candidate.
//!
//! Each rival is the model with its effect at the fitted values. At a candidate test condition c
//! (gross mass × pressure altitude × wheel height × rotor speed, from the data's own range and a
//! few standard altitudes) both change the prediction by s_A(c), s_B(c) (power over σ_P·P, and
//! collective over σ_θ when it is measured). After m points at c the rivals differ, in noise
//! standard deviations, by
//!
//! D(m)² = min over β of ‖y_A − β y_B‖² = ‖y_A‖² − (y_A·y_B)²/‖y_B‖², y = [existing rows; √m s(c)],
//!
//! (the rival refitted to mimic the other, linearised), taken the smaller of both directions.
//! Conditions are ranked by the fewest points that reach the target (3σ by default): the
//! expected likelihood-ratio statistic between the two is D², so at D = 3 the wrong one is
//! rejected with ≈ 85 % power at α = 5 % (non-central χ²(1), non-centrality 9).

use crate::atmosphere::AirState;
use crate::model::Rotorcraft;
use crate::workbench::compare::{PointPrediction, predict};
use crate::workbench::measurements::TestPoint;
use serde::Serialize;

/// A rival explanation at its fitted values.
pub struct Rival<'a> {
    pub label: &'a str,
    pub model: &'a Rotorcraft,
    /// Its fitted contribution on the existing rows: r(fitted) − r(base), in noise units
    /// (power rows, then collective rows when collective is measured).
    pub existing: &'a [f64],
}

/// How the measurement noise weights the rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowNoise {
    /// Fraction of the measured power, one σ.
    pub power_fraction: f64,
    /// \[rad\], one σ.
    pub collective: f64,
    /// Collective rows are part of the evidence.
    pub use_collective: bool,
    /// The noise scale the fits estimated (1 when the noise is known).
    pub scale: f64,
}

/// One condition where extra points would help.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignPoint {
    pub mass_kg: f64,
    pub pressure_altitude_m: f64,
    /// Wheel height \[m\]; None = out of ground effect.
    pub wheel_height_m: Option<f64>,
    /// Rotor speed over its nominal.
    pub rotor_speed_ratio: f64,
    pub airspeed_m_s: f64,
    /// Points at this condition that bring the separation to the target; None beyond the
    /// largest number considered.
    pub points_needed: Option<usize>,
    /// Separation \[σ\] with that many points (or with the largest number considered).
    pub separation_sigma: f64,
    /// How much the rivals' predictions differ there: power [% of the base prediction] and
    /// collective \[deg\].
    pub difference_pct: f64,
    pub difference_collective_deg: f64,
    /// The difference exceeds the model-form tolerance: a base model off by up to the tolerance
    /// could not make one rival look like the other there.
    pub beyond_tolerance: bool,
}

/// Advice for one pair of rivals.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignAdvice {
    pub effects: [String; 2],
    /// How far apart they are on the existing data \[σ\].
    pub current_separation_sigma: f64,
    pub target_sigma: f64,
    /// Best conditions first.
    pub recommendations: Vec<DesignPoint>,
    pub sentence: String,
}

/// The most points advised at one condition.
pub const MAX_POINTS: usize = 200;

/// Which test conditions the advice may propose beyond the data's own masses and altitudes.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignSpace {
    /// Pressure altitudes \[m\] besides the data's.
    pub altitudes_m: Vec<f64>,
    /// Rotor speeds over nominal (1 = nominal).
    pub rotor_speed_ratios: Vec<f64>,
    /// Airspeeds [m/s] to try when no hover condition separates a pair (empty: hover only).
    pub forward_airspeeds: Vec<f64>,
}

impl Default for DesignSpace {
    fn default() -> Self {
        Self {
            altitudes_m: vec![0.0, 1500.0, 3000.0],
            rotor_speed_ratios: vec![1.0, 0.97, 1.03],
            forward_airspeeds: vec![10.0, 20.0],
        }
    }
}

/// Candidate conditions spanning the data: its mass range (four levels), its altitudes and the
/// space's, out of ground effect and at the data's lowest wheel height, at the space's rotor
/// speeds and these airspeeds.
pub fn candidate_conditions(
    points: &[TestPoint],
    model: &Rotorcraft,
    space: &DesignSpace,
    airspeeds: &[f64],
) -> Vec<TestPoint> {
    let masses: Vec<f64> = points.iter().filter_map(|p| p.mass).collect();
    if masses.is_empty() {
        return Vec::new();
    }
    let (lo, hi) = masses
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
            (a.min(m), b.max(m))
        });
    let mass_levels: Vec<f64> = if hi > lo * 1.001 {
        (0..4).map(|i| lo + (hi - lo) * i as f64 / 3.0).collect()
    } else {
        vec![lo]
    };
    let mut altitudes: Vec<f64> = points.iter().map(|p| p.pressure_altitude).collect();
    altitudes.extend(&space.altitudes_m);
    let altitudes = distinct(altitudes, 50.0);
    let mut heights: Vec<Option<f64>> = vec![None];
    if let Some(low) = points
        .iter()
        .map(|p| p.height_above_ground)
        .filter(|h| h.is_finite())
        .min_by(f64::total_cmp)
    {
        heights.push(Some(low));
    }
    let rotor = &model.aircraft().rotors[0];
    let nominal = rotor.nominal_rotor_speed();
    let mut out = Vec::new();
    for &mass in &mass_levels {
        for &altitude in &altitudes {
            let Ok(air) = AirState::isa(altitude, None) else {
                continue;
            };
            for &height in &heights {
                for &ratio in &space.rotor_speed_ratios {
                    for &airspeed in airspeeds {
                        out.push(TestPoint {
                            line: 0,
                            mass: Some(mass),
                            pressure_altitude: altitude,
                            temperature: air.temperature,
                            density: air.density,
                            height_above_ground: height.unwrap_or(f64::INFINITY),
                            rotor_speed: (ratio != 1.0).then_some(ratio * nominal),
                            airspeed,
                            climb_rate: 0.0,
                            power: None,
                            power_basis: Default::default(),
                            collective: None,
                            stand: Default::default(),
                        });
                    }
                }
            }
        }
    }
    out
}

/// Sorted values, merging those closer than `within`.
fn distinct(mut values: Vec<f64>, within: f64) -> Vec<f64> {
    values.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::new();
    for v in values {
        if out.last().is_none_or(|last| v - last > within) {
            out.push(v);
        }
    }
    out
}

/// How far apart two rivals are, in σ, from their Gram entries ‖y_A‖², ‖y_B‖², y_A·y_B: each
/// refitted (scaled) to mimic the other, the smaller remaining distance.
pub fn separation(aa: f64, bb: f64, ab: f64) -> f64 {
    if aa <= 0.0 || bb <= 0.0 {
        return aa.max(bb).max(0.0).sqrt();
    }
    let ab2 = ab * ab;
    (aa - ab2 / bb).min(bb - ab2 / aa).max(0.0).sqrt()
}

/// Rank `conditions` by how few points there separate the two rivals at `target` σ.
pub fn advise(
    base: &Rotorcraft,
    rivals: [Rival; 2],
    conditions: &[TestPoint],
    noise: RowNoise,
    tolerance: &crate::workbench::tolerance::Tolerance,
    target: f64,
) -> DesignAdvice {
    let [a, b] = rivals;
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let scale2 = noise.scale * noise.scale;
    let (aa, bb, ab) = (
        dot(a.existing, a.existing) / scale2,
        dot(b.existing, b.existing) / scale2,
        dot(a.existing, b.existing) / scale2,
    );
    let current = separation(aa, bb, ab);
    let base_p = predict(base, conditions, None);
    let a_p = predict(a.model, conditions, None);
    let b_p = predict(b.model, conditions, None);
    let signature = |on: &PointPrediction, off: &PointPrediction| {
        let mut s = vec![(on.power - off.power) / (noise.power_fraction * off.power.abs())];
        if noise.use_collective {
            s.push((on.collective - off.collective) / noise.collective);
        }
        s.iter_mut().for_each(|v| *v /= noise.scale);
        s
    };
    let mut ranked: Vec<DesignPoint> = Vec::new();
    for (i, point) in conditions.iter().enumerate() {
        let (Ok(p0), Ok(pa), Ok(pb)) = (&base_p[i], &a_p[i], &b_p[i]) else {
            continue;
        };
        let (sa, sb) = (signature(pa, p0), signature(pb, p0));
        let (na, nb, nab) = (dot(&sa, &sa), dot(&sb, &sb), dot(&sa, &sb));
        let at = |m: usize| {
            let m = m as f64;
            separation(aa + m * na, bb + m * nb, ab + m * nab)
        };
        let needed = (1..=MAX_POINTS).find(|&m| at(m) >= target);
        let difference = (pa.power - pb.power).abs();
        let difference_collective = (pa.collective - pb.collective).abs();
        let beyond_tolerance = difference > tolerance.power_margin(p0.power)
            || (noise.use_collective && difference_collective > tolerance.collective);
        ranked.push(DesignPoint {
            mass_kg: point.mass.unwrap_or(f64::NAN),
            pressure_altitude_m: point.pressure_altitude,
            wheel_height_m: point
                .height_above_ground
                .is_finite()
                .then_some(point.height_above_ground),
            rotor_speed_ratio: point
                .rotor_speed
                .map_or(1.0, |w| w / base.aircraft().rotors[0].nominal_rotor_speed()),
            airspeed_m_s: point.airspeed,
            points_needed: needed,
            separation_sigma: at(needed.unwrap_or(MAX_POINTS)),
            difference_pct: 100.0 * difference / p0.power.abs(),
            difference_collective_deg: difference_collective.to_degrees(),
            beyond_tolerance,
        });
    }
    // Conditions where the rivals differ by more than the model-form tolerance first (there a
    // base model that is off by the tolerance cannot mimic the separation), then the fewest
    // points.
    ranked.sort_by(|x, y| {
        let key = |d: &DesignPoint| d.points_needed.unwrap_or(usize::MAX);
        y.beyond_tolerance
            .cmp(&x.beyond_tolerance)
            .then(key(x).cmp(&key(y)))
            .then(y.separation_sigma.total_cmp(&x.separation_sigma))
    });
    ranked.truncate(3);
    let caveat = |p: &DesignPoint| {
        if p.beyond_tolerance {
            String::new()
        } else {
            format!(
                "; there they differ by only {:.2} % power, {:.2}° collective, within the model-form tolerance, so a base model off by that much could mimic either (no condition considered does better)",
                p.difference_pct, p.difference_collective_deg
            )
        }
    };
    let sentence = match ranked.first() {
        _ if current >= target => format!(
            "{} and {} are already {current:.1}σ apart on this data",
            a.label, b.label
        ),
        Some(best) if best.points_needed.is_some() => format!(
            "{} more point{} at {} separate{} {} from {} at {target:.0}σ (now {current:.1}σ){}",
            best.points_needed.unwrap_or(0),
            if best.points_needed == Some(1) {
                ""
            } else {
                "s"
            },
            describe(best),
            if best.points_needed == Some(1) {
                "s"
            } else {
                ""
            },
            a.label,
            b.label,
            caveat(best)
        ),
        Some(best) => format!(
            "no single test condition considered separates {} from {} at {target:.0}σ with {MAX_POINTS} points (best: {}, {:.1}σ; now {current:.1}σ)",
            a.label,
            b.label,
            describe(best),
            best.separation_sigma
        ),
        None => format!(
            "no candidate test condition could be trimmed to separate {} from {}",
            a.label, b.label
        ),
    };
    DesignAdvice {
        effects: [a.label.to_string(), b.label.to_string()],
        current_separation_sigma: current,
        target_sigma: target,
        recommendations: ranked,
        sentence,
    }
}

/// "1 500 m, 4 600 kg, out of ground effect, 100 % rotor speed".
pub fn describe(p: &DesignPoint) -> String {
    let height = match p.wheel_height_m {
        Some(h) => format!("wheel height {h:.1} m"),
        None => "out of ground effect".to_string(),
    };
    let speed = if p.airspeed_m_s > 0.0 {
        format!(", {:.0} m/s airspeed", p.airspeed_m_s)
    } else {
        String::new()
    };
    format!(
        "{} m, {} kg, {height}, {:.0} % rotor speed{speed}",
        group_thousands(p.pressure_altitude_m),
        group_thousands(p.mass_kg),
        100.0 * p.rotor_speed_ratio
    )
}

/// 1500 → "1 500" (thin grouping as in the docs).
fn group_thousands(v: f64) -> String {
    let rounded = v.round() as i64;
    let digits = rounded.abs().to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    if rounded < 0 { format!("-{out}") } else { out }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_grouped_by_thousands() {
        assert_eq!(group_thousands(1500.0), "1 500");
        assert_eq!(group_thousands(4600.4), "4 600");
        assert_eq!(group_thousands(950.0), "950");
        assert_eq!(group_thousands(-1200.0), "-1 200");
    }

    #[test]
    fn separation_known_answers() {
        // Parallel signatures cannot be told apart; orthogonal ones by the smaller norm; at 60°
        // (cos 0.5) a unit pair by sin 60°.
        assert_eq!(separation(4.0, 1.0, 2.0), 0.0);
        assert!((separation(4.0, 1.0, 0.0) - 1.0).abs() < 1e-15);
        assert!((separation(1.0, 1.0, 0.5) - 0.75f64.sqrt()).abs() < 1e-15);
        // m points with orthogonal per-point signatures (1, 0) and (0, 1) on parallel existing
        // data: D² = m·(1 − …) grows until 3σ at m = 9 when nothing else separates them.
        let at = |m: f64| separation(1.0 + m, 1.0 + m, 1.0);
        assert!(at(8.0) < 3.0 && at(12.0) > 3.0);
    }

    #[test]
    fn distinct_merges_close_values() {
        assert_eq!(
            distinct(vec![0.0, 10.0, 838.0, 1500.0, 1737.0], 50.0),
            vec![0.0, 838.0, 1500.0, 1737.0]
        );
    }
}
