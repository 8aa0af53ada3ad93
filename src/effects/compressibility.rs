//! `compressibility`: profile-drag rise above the drag-divergence Mach number,
//! Δc_d = k (M − M_dd)^n (Prouty, *Helicopter Performance, Stability and Control*, §1: k = 12.5, n = 3;
//! Lock's form has 20(M − M_crit)⁴); M is the local section Mach number.

use super::{Effect, ParameterSpec, Physics, SectionCoefficients, SectionHook, SectionState};
use std::sync::Arc;

#[derive(Debug)]
pub struct Compressibility;

const PARAMETERS: &[ParameterSpec] = &[
    ParameterSpec {
        name: "mach_dd",
        unit: "-",
        default: 0.75,
        min: 0.4,
        max: 0.95,
        typical: [0.70, 0.85],
        description: "drag-divergence Mach number",
    },
    ParameterSpec {
        name: "coefficient",
        unit: "-",
        default: 12.5,
        min: 0.0,
        max: 200.0,
        typical: [5.0, 25.0],
        description: "drag-rise coefficient k",
    },
    ParameterSpec {
        name: "exponent",
        unit: "-",
        default: 3.0,
        min: 2.0,
        max: 4.0,
        typical: [3.0, 4.0],
        description: "drag-rise exponent n",
    },
];

impl Effect for Compressibility {
    fn name(&self) -> &'static str {
        "compressibility"
    }
    fn reference(&self) -> &'static str {
        "drag divergence Δc_d = k(M − M_dd)^n (Prouty §1, k = 12.5, n = 3; Lock: 20(M − M_cr)^4)"
    }
    fn description(&self) -> &'static str {
        "profile drag rises where the section Mach number exceeds M_dd (advancing tip, hot/high tips)"
    }
    fn parameters(&self) -> &'static [ParameterSpec] {
        PARAMETERS
    }
    fn apply(&self, values: &[f64], _variant: &str, physics: &mut Physics) {
        physics.hooks.section.push(Arc::new(DragDivergence {
            mach_dd: values[0],
            coefficient: values[1],
            exponent: values[2],
        }));
    }
}

/// The section hook: Δc_d = k (M − M_dd)^n where the section Mach number M exceeds M_dd.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragDivergence {
    pub mach_dd: f64,
    pub coefficient: f64,
    pub exponent: f64,
}

impl SectionHook for DragDivergence {
    #[inline]
    fn adjust(&self, state: &SectionState, coefficients: &mut SectionCoefficients) {
        let excess = state.mach - self.mach_dd;
        if excess > 0.0 {
            coefficients.drag += self.coefficient * excess.powf(self.exponent);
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
        let hook = DragDivergence {
            mach_dd: 0.75,
            coefficient: 12.5,
            exponent: 3.0,
        };
        let section = SectionModel {
            lift_curve_slope: 5.73,
            cl_max: 1.4,
            polar: DragPolar {
                d0: 0.01,
                d1: 0.0,
                d2: 0.3,
            },
            tip_mach: 0.85,
            compressibility: Some((0.75, 12.5, 3.0)),
            stall_drag: None,
            radial_flow_drag: false,
        };
        for (alpha, u) in [(0.05, 1.0), (0.1, 0.95), (-0.02, 0.5), (0.0, 1.1)] {
            let mut c = SectionCoefficients {
                lift: 0.0,
                drag: section.polar.cd(alpha),
            };
            let state = SectionState {
                radius: u,
                alpha,
                mach: section.tip_mach * u,
                reynolds: 1e6,
            };
            hook.adjust(&state, &mut c);
            assert_eq!(c.drag, section.drag(alpha, u));
        }
    }

    #[test]
    fn drag_rise_matches_formula_and_integrates_to_the_hover_profile_power() {
        let section = SectionModel {
            lift_curve_slope: 5.73,
            cl_max: 1.4,
            polar: DragPolar {
                d0: 0.0,
                d1: 0.0,
                d2: 0.0,
            },
            tip_mach: 0.85,
            compressibility: Some((0.75, 12.5, 3.0)),
            stall_drag: None,
            radial_flow_drag: false,
        };
        assert_eq!(section.drag(0.0, 0.8), 0.0); // M = 0.68 < M_dd
        assert!((section.drag(0.0, 1.0) - 12.5 * 0.1f64.powi(3)).abs() < 1e-15);
        // ΔC_P0 = ½σ ∫ Δc_d(M_tip r) r³ dr in hover; closed form of ∫_{r_dd}^1 k(Mr − M_dd)^3 r³ dr.
        let (m, mdd, k) = (0.85f64, 0.75f64, 12.5f64);
        let r_dd = mdd / m;
        let n = 200_000;
        let mut numeric = 0.0;
        for i in 0..n {
            let r = (i as f64 + 0.5) / n as f64;
            numeric += section.drag(0.0, r) * r.powi(3) / n as f64;
        }
        // Expand (Mr − M_dd)^3 r^3 and integrate term by term.
        let antiderivative = |r: f64| {
            k * (m.powi(3) * r.powi(7) / 7.0 - 3.0 * m * m * mdd * r.powi(6) / 6.0
                + 3.0 * m * mdd * mdd * r.powi(5) / 5.0
                - mdd.powi(3) * r.powi(4) / 4.0)
        };
        let exact = antiderivative(1.0) - antiderivative(r_dd);
        assert!((numeric / exact - 1.0).abs() < 1e-6, "{numeric} vs {exact}");
    }
}
