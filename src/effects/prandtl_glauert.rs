//! `prandtl_glauert`: compressibility of the section lift below the critical Mach number,
//! c_l = c_l,0 / √(1 − M²) at the local section Mach number M (Glauert, 1928, "The effect of
//! compressibility on the lift of an aerofoil", Proc. R. Soc. Lond. A 118, the final result
//! C_L = C_L,0 (1 − M²)^(−½); Leishman, *Principles of Helicopter Aerodynamics*, 2006, §7.4).
//! The exponent's share `strength` n gives c_l,0 (1 − M²)^(−n/2): n = 1 is the rule, n = 0 off.

use super::{Effect, ParameterSpec, Physics, SectionCoefficients, SectionHook, SectionState};
use std::sync::Arc;

#[derive(Debug)]
pub struct PrandtlGlauert;

/// The rule diverges at M = 1; above this Mach number the factor is held (the linear theory
/// holds only to the critical Mach number, about 0.7–0.8 for rotor sections).
pub const MACH_LIMIT: f64 = 0.95;

const PARAMETERS: &[ParameterSpec] = &[ParameterSpec {
    name: "strength",
    unit: "-",
    default: 1.0,
    min: 0.0,
    max: 2.0,
    typical: [0.7, 1.3],
    description: "share n of the Prandtl–Glauert exponent: c_l = c_l,0 (1 − M²)^(−n/2)",
}];

impl Effect for PrandtlGlauert {
    fn name(&self) -> &'static str {
        "prandtl_glauert"
    }
    fn reference(&self) -> &'static str {
        "lift slope a/√(1 − M²) at the section Mach number (Glauert 1928, Proc. R. Soc. A 118)"
    }
    fn description(&self) -> &'static str {
        "section lift rises with the local Mach number (fast tips, high rotor speed)"
    }
    fn parameters(&self) -> &'static [ParameterSpec] {
        PARAMETERS
    }
    fn apply(&self, values: &[f64], _variant: &str, physics: &mut Physics) {
        physics.hooks.section.push(Arc::new(LiftCompressibility {
            strength: values[0],
        }));
    }
}

/// The section hook: c_l × (1 − M²)^(−n/2), M held at [`MACH_LIMIT`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftCompressibility {
    pub strength: f64,
}

impl LiftCompressibility {
    /// The factor on c_l at section Mach number M.
    #[inline]
    pub fn factor(&self, mach: f64) -> f64 {
        let m = mach.abs().min(MACH_LIMIT);
        (1.0 - m * m).powf(-0.5 * self.strength)
    }
}

impl SectionHook for LiftCompressibility {
    #[inline]
    fn adjust(&self, state: &SectionState, coefficients: &mut SectionCoefficients) {
        coefficients.lift *= self.factor(state.mach);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factor_is_glauerts_rule_and_off_at_zero_strength() {
        // Known answers: M = 0.6 gives 1/√0.64 = 1.25 exactly; M = 0.8 gives 1/0.6.
        let rule = LiftCompressibility { strength: 1.0 };
        assert!((rule.factor(0.6) - 1.25).abs() < 1e-15);
        assert!((rule.factor(0.8) - 1.0 / 0.6).abs() < 1e-14);
        assert_eq!(rule.factor(0.0), 1.0);
        // Held above the limit, finite at and beyond M = 1.
        assert_eq!(rule.factor(1.2), rule.factor(MACH_LIMIT));
        assert_eq!(LiftCompressibility { strength: 0.0 }.factor(0.9), 1.0);
        // Half strength is the square root of the rule.
        let half = LiftCompressibility { strength: 0.5 }.factor(0.6);
        assert!((half - 1.25f64.sqrt()).abs() < 1e-15);
        let mut c = SectionCoefficients {
            lift: 0.4,
            drag: 0.01,
        };
        rule.adjust(
            &SectionState {
                radius: 0.8,
                alpha: 0.07,
                mach: 0.6,
                reynolds: 1e6,
            },
            &mut c,
        );
        assert!((c.lift - 0.5).abs() < 1e-15);
        assert_eq!(c.drag, 0.01);
    }
}
