//! `profile_drag_rise`: extra profile drag with angle of attack — an added quadratic polar term and
//! a stall drag rise Δc_d = k(|α| − α_s)² beyond the onset angle (Leishman, *Principles*, §7.6).

use super::{Effect, ParameterSpec, Physics, SectionCoefficients, SectionHook, SectionState};
use std::sync::Arc;

#[derive(Debug)]
pub struct ProfileDragRise;

const PARAMETERS: &[ParameterSpec] = &[
    ParameterSpec {
        name: "extra_d2",
        unit: "1/rad^2",
        default: 0.3,
        min: 0.0,
        max: 5.0,
        typical: [0.0, 0.5],
        description: "added quadratic polar term d2",
    },
    ParameterSpec {
        name: "stall_onset_deg",
        unit: "deg",
        default: 12.0,
        min: 4.0,
        max: 20.0,
        typical: [10.0, 16.0],
        description: "angle of attack where stall drag rise starts",
    },
    ParameterSpec {
        name: "stall_coefficient",
        unit: "1/rad^2",
        default: 30.0,
        min: 0.0,
        max: 500.0,
        typical: [10.0, 100.0],
        description: "stall drag rise coefficient",
    },
];

impl Effect for ProfileDragRise {
    fn name(&self) -> &'static str {
        "profile_drag_rise"
    }
    fn reference(&self) -> &'static str {
        "drag polar terms and stall drag rise (Leishman, Principles of Helicopter Aerodynamics, §7.6)"
    }
    fn description(&self) -> &'static str {
        "profile drag grows with blade loading: d2·α² plus a rise past stall onset"
    }
    fn parameters(&self) -> &'static [ParameterSpec] {
        PARAMETERS
    }
    fn apply(&self, values: &[f64], _variant: &str, physics: &mut Physics) {
        physics.hooks.section.push(Arc::new(DragRise {
            extra_quadratic: values[0],
            onset: values[1].to_radians(),
            coefficient: values[2],
        }));
    }
}

/// The section hook: Δc_d = d2 α² + k (|α| − α_s)² beyond the onset angle α_s \[rad\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragRise {
    pub extra_quadratic: f64,
    pub onset: f64,
    pub coefficient: f64,
}

impl SectionHook for DragRise {
    #[inline]
    fn adjust(&self, state: &SectionState, coefficients: &mut SectionCoefficients) {
        let alpha = state.alpha;
        coefficients.drag += self.extra_quadratic * alpha * alpha;
        let beyond = alpha.abs() - self.onset;
        if beyond > 0.0 {
            coefficients.drag += self.coefficient * beyond * beyond;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::DragPolar;
    use crate::rotor::SectionModel;

    #[test]
    fn the_hook_adds_the_kernel_formula_bit_for_bit() {
        let hook = DragRise {
            extra_quadratic: 0.3,
            onset: 12f64.to_radians(),
            coefficient: 30.0,
        };
        let section = SectionModel {
            lift_curve_slope: 5.73,
            cl_max: 1.4,
            polar: DragPolar {
                d0: 0.01,
                d1: 0.002,
                d2: 0.2,
            },
            tip_mach: 0.5,
            compressibility: None,
            stall_drag: Some((0.3, 12f64.to_radians(), 30.0)),
            radial_flow_drag: false,
        };
        for alpha in [0.1, 0.3, -0.3, 0.0] {
            let mut c = SectionCoefficients {
                lift: 0.0,
                drag: section.polar.cd(alpha),
            };
            let state = SectionState {
                radius: 0.8,
                alpha,
                mach: 0.4,
                reynolds: 1e6,
            };
            hook.adjust(&state, &mut c);
            assert_eq!(c.drag, section.drag(alpha, 1.0));
        }
    }

    #[test]
    fn drag_rise_is_quadratic_then_stall() {
        let section = SectionModel {
            lift_curve_slope: 5.73,
            cl_max: 1.4,
            polar: DragPolar {
                d0: 0.01,
                d1: 0.0,
                d2: 0.0,
            },
            tip_mach: 0.5,
            compressibility: None,
            stall_drag: Some((0.3, 12f64.to_radians(), 30.0)),
            radial_flow_drag: false,
        };
        let a = 0.1;
        assert!((section.drag(a, 1.0) - (0.01 + 0.3 * a * a)).abs() < 1e-15);
        let a = 15f64.to_radians();
        let expected = 0.01 + 0.3 * a * a + 30.0 * (3f64.to_radians()).powi(2);
        assert!((section.drag(a, 1.0) - expected).abs() < 1e-12);
        assert!((section.drag(-a, 1.0) - expected).abs() < 1e-12);
    }
}
