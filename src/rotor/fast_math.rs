//! A fast arctangent for the blade-element inner loop (std's atan2 dominated its cost).
//!
//! Branch-free (selects only) so the element loop can vectorise, and one division: the octant
//! reduction t = min(|y|, |x|) / max(|y|, |x|) (atan x = π/2 − atan(1/x) beyond 1) and, above
//! tan(π/12), atan t = π/6 + atan((√3t − 1)/(t + √3)) share one quotient. On the reduced interval
//! |t| ≤ tan(π/12) an odd polynomial of degree 13, a near-minimax fit of the absolute error
//! (Lawson's iteration; 1.1e-14 max), replaces the degree-15 Taylor series (1.1e-11 at the edge).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_6};

const SQRT_3: f64 = 1.732_050_807_568_877_2;
const TAN_PI_12: f64 = 0.267_949_192_431_122_7;

/// atan t ≈ t − t³ (C0 + C1 t² + … + C5 t¹⁰) on |t| ≤ tan(π/12).
const C: [f64; 6] = [
    0.333_333_333_219_657_4,
    -0.199_999_974_956_215_88,
    0.142_855_163_453_890_93,
    -0.111_035_926_358_771_44,
    0.089_415_531_802_670_03,
    -0.061_739_267_574_061_48,
];

/// atan(y/x) for x > 0 (the only case the blade-element loop needs), |error| < 2e-11 rad.
/// Other x give some finite value (or NaN for 0/0) that callers discard.
#[inline]
pub fn atan_ratio(y: f64, x: f64) -> f64 {
    let (ay, ax) = (y.abs(), x.abs());
    let flip = ay > ax;
    let (n, d) = if flip { (ax, ay) } else { (ay, ax) };
    let shift = n > TAN_PI_12 * d;
    // One quotient for both branches: (p n − q d)/(q n + p d) with (p, q) = (√3, 1) shifted and
    // (1, 0) not (exactly n/d then). Selecting the operands instead lets LLVM turn the select into
    // two divisions and two polynomials once vectorised.
    let (p, q) = if shift { (SQRT_3, 1.0) } else { (1.0, 0.0) };
    let (num, den) = (p * n - q * d, q * n + p * d);
    let t = num / den;
    let t2 = t * t;
    let poly =
        t - t * t2 * (C[0] + t2 * (C[1] + t2 * (C[2] + t2 * (C[3] + t2 * (C[4] + t2 * C[5])))));
    let angle = if shift { FRAC_PI_6 + poly } else { poly };
    let angle = if flip { FRAC_PI_2 - angle } else { angle };
    angle.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_std_atan2_everywhere_it_is_used() {
        let mut worst: f64 = 0.0;
        for i in -20_000..=20_000 {
            let y = i as f64 * 1e-3; // ratios from −20 to 20 with x = 1, then scaled x
            for x in [1.0, 0.05, 3.0] {
                let e = (atan_ratio(y, x) - y.atan2(x)).abs();
                worst = worst.max(e);
            }
        }
        assert!(worst < 2e-11, "max error {worst:e}");
        assert_eq!(atan_ratio(0.0, 1.0), 0.0);
        assert!((atan_ratio(1e12, 1.0) - FRAC_PI_2).abs() < 1e-11);
    }
}
