//! Peters–He skewed-wake coupling checked against the exact linearised actuator disc.
//!
//! Reference (independent of every Peters–He formula): a lightly loaded disc in a free stream V
//! inclined by the wake skew χ from the disc normal. Linearised, fluid particles move along
//! straight lines at speed V, so the normal induced velocity at a disc point is the pressure
//! gradient integrated along the particle's upstream path (Euler, V ∂u/∂ξ = −∇p/ρ), and a uniform
//! pressure jump Δp sheds a semi-infinite skewed cylinder of ring vortices parallel to the disc,
//! γ = Δp/(ρV) per unit length along the wake axis. Nondimensional (ρ, ΩR, R): Δp is a C_T
//! density (uniform Δp = C_T) and γ = C_T/V. Two numerical routes are used and must agree:
//!
//! 1. Biot–Savart: rings of unit radius centred at (s sin χ, 0, −s cos χ), s ∈ [0, ∞), with the
//!    ring's axial velocity in closed form (elliptic integrals by the AGM; checked against direct
//!    Biot–Savart quadrature round the ring) and adaptive quadrature in s. +x is ψ = 0, the rear
//!    of the disc, where the code's Peters–He convention puts the larger inflow in forward flight.
//! 2. Acceleration potential: the pressure field of the disc is a double layer; integrated along
//!    the upstream ray x + ξ(−sin χ, 0, cos χ) in closed form, the normal velocity becomes
//!    w(x) = Δp(x)/(2V cos χ) − sin χ/(4πV) ∮ g_x(θ)/(1 + sin χ cos θ) dθ, g(θ) = ∫ ∇Δp(x + ρe_θ) dρ
//!    along the chord from x to the edge in direction e_θ. For uniform Δp, g is the edge jump;
//!    for the Peters–He pressure modes Δp = ν φ_n^m(r){cos, sin}(mψ) it is a smooth chord integral.
//!    Derivation: p = −(1/4π)∫∫ Δp z/R³ dA, so ∂p/∂z = (1/4π)∫∫ ∇Δp·d/R³ dA (d the in-plane
//!    offset, by parts); along the ray ∫_0^∞ d/R³ dξ = −(e_θ + sin χ x̂)/(ρ(1 + sin χ e_θ·x̂)) for
//!    y = x + ρe_θ, so in polar coordinates about x the ρ cancels; then e_θ·g = −Δp(x) and
//!    ∮ dθ/(1 + sin χ cos θ) = 2π/cos χ. At χ = 0 this is the local w = Δp/(2V).
//!
//! Peters & He (1995) fit the inflow by ν-weighted Galerkin projection onto φ_j^r: so for a load
//! that is exactly one pressure mode (τ = unit vector) the steady states ½ L V⁻¹ τ must equal the
//! projections of the exact inflow, entry by entry, for any state set. For uniform pressure
//! (infinitely many modes) the truncated model converges to the exact field as states are added.

use rotorfmu::inflow::peters_he::shape_functions::shape_coefficients;
use rotorfmu::inflow::peters_he::{PetersHe, StateIndex, StateSet};
use std::f64::consts::PI;

const SKEWS_DEG: [f64; 4] = [15.0, 30.0, 45.0, 60.0];

// ---------------------------------------------------------------------------------------------
// Quadrature
// ---------------------------------------------------------------------------------------------

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the three-term recurrence).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let legendre = |x: f64| {
        let (mut p0, mut p1) = (1.0, x);
        for k in 2..=n {
            let k = k as f64;
            let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
            p0 = p1;
            p1 = p2;
        }
        // P_n and P_n' (from P_{n−1}).
        (p1, n as f64 * (x * p1 - p0) / (x * x - 1.0))
    };
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (p, dp) = legendre(x);
                let step = p / dp;
                x -= step;
                if step.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(x);
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// Gauss–Legendre rule mapped to [a, b].
fn rule_on(n: usize, a: f64, b: f64) -> Vec<(f64, f64)> {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    gauss_legendre(n)
        .into_iter()
        .map(|(x, w)| (mid + half * x, half * w))
        .collect()
}

/// Adaptive bisection with an 8-point Gauss rule per panel (absolute tolerance `tol` per panel).
fn adaptive(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    fn panel(f: &dyn Fn(f64) -> f64, a: f64, b: f64, rule: &[(f64, f64)]) -> f64 {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        rule.iter()
            .map(|&(x, w)| half * w * f(mid + half * x))
            .sum()
    }
    fn refine(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        whole: f64,
        tol: f64,
        depth: u32,
        rule: &[(f64, f64)],
    ) -> f64 {
        let m = 0.5 * (a + b);
        let (left, right) = (panel(f, a, m, rule), panel(f, m, b, rule));
        // Per-panel tolerance, floored at the rounding noise of the panel values.
        let floor = 1e-14 * (left.abs() + right.abs());
        if (left + right - whole).abs() <= tol.max(floor) || depth == 0 {
            return left + right;
        }
        refine(f, a, m, left, tol, depth - 1, rule) + refine(f, m, b, right, tol, depth - 1, rule)
    }
    let rule = gauss_legendre(8);
    let whole = panel(f, a, b, &rule);
    refine(f, a, b, whole, tol, 30, &rule)
}

// ---------------------------------------------------------------------------------------------
// Route 1: Biot–Savart of the skewed ring-vortex cylinder
// ---------------------------------------------------------------------------------------------

/// Complete elliptic integrals K and E for complementary modulus k'² = `kc2` (AGM).
fn elliptic_ke(kc2: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0, kc2.sqrt());
    // E/K = 1 − Σ 2^(n−1) c_n², c_0² = k² = 1 − k'².
    let mut sum = 0.5 * (1.0 - kc2);
    let mut power = 0.5;
    for _ in 0..60 {
        let c = 0.5 * (a - b);
        let next = (0.5 * (a + b), (a * b).sqrt());
        power *= 2.0;
        sum += power * c * c;
        (a, b) = next;
        if c.abs() < 1e-17 * a {
            break;
        }
    }
    let k = PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// Axial velocity of a unit-radius ring vortex of unit circulation at distance `rho` from its axis
/// and `h` from its plane; 1/2 at the centre (closed form of the Biot–Savart integral).
fn ring_axial(rho: f64, h: f64) -> f64 {
    let outer = (1.0 + rho).powi(2) + h * h;
    let inner = (1.0 - rho).powi(2) + h * h;
    let (k, e) = elliptic_ke(inner / outer);
    (k + (1.0 - rho * rho - h * h) / inner * e) / (2.0 * PI * outer.sqrt())
}

/// The same by direct Biot–Savart quadrature round the ring (periodic trapezoid rule).
fn ring_axial_quadrature(rho: f64, h: f64, n: usize) -> f64 {
    (0..n)
        .map(|k| {
            let phi = 2.0 * PI * k as f64 / n as f64;
            // (t × (P − R))_z for P = (ρ, 0, h), R = (cos φ, sin φ, 0), t = (−sin φ, cos φ, 0).
            let cross = 1.0 - rho * phi.cos();
            let distance2 = rho * rho + 1.0 - 2.0 * rho * phi.cos() + h * h;
            cross / distance2.powf(1.5)
        })
        .sum::<f64>()
        / (2.0 * n as f64)
}

/// Normal inflow at disc-plane point (x, y) of the unit skewed cylinder, γ = 1 per unit length.
fn cylinder_inflow(x: f64, y: f64, skew: f64, tol: f64) -> f64 {
    let (sin, cos) = skew.sin_cos();
    // s = u/(1 − u) maps [0, 1) onto [0, ∞); the integrand decays like s⁻³.
    let integrand = |u: f64| {
        if u >= 1.0 {
            return 0.0;
        }
        let s = u / (1.0 - u);
        let rho = (x - s * sin).hypot(y);
        ring_axial(rho, s * cos) / (1.0 - u).powi(2)
    };
    adaptive(&integrand, 0.0, 1.0, tol)
}

// ---------------------------------------------------------------------------------------------
// Route 2: acceleration potential integrated along the upstream ray
// ---------------------------------------------------------------------------------------------

/// Chord from x in direction θ: ρ along the chord is −x·e + R cos φ with R = √((x·e)² + 1 − |x|²),
/// so ν = R sin φ along it; φ runs from 0 (edge) to φ0 (the point x).
struct Chord {
    e: [f64; 2],
    xe: f64,
    root: f64,
    phi0: f64,
}

impl Chord {
    fn new(x: [f64; 2], theta: f64) -> Self {
        let e = [theta.cos(), theta.sin()];
        let xe = x[0] * e[0] + x[1] * e[1];
        let root = (xe * xe + 1.0 - x[0] * x[0] - x[1] * x[1]).sqrt();
        let phi0 = (xe / root).clamp(-1.0, 1.0).acos();
        Self { e, xe, root, phi0 }
    }
}

/// w(x) for uniform Δp = 1 (γ = 1 at V = 1): the chord integral of ∇Δp is the edge jump.
fn uniform_load_inflow(x: [f64; 2], skew: f64, azimuths: usize) -> f64 {
    let s = skew.sin();
    let sum: f64 = (0..azimuths)
        .map(|k| {
            let chord = Chord::new(x, 2.0 * PI * k as f64 / azimuths as f64);
            // Edge point n = x + ρ_max e; the jump gives g = −n/(n·e), n·e = R.
            let rho_max = chord.root - chord.xe;
            let normal_x = x[0] + rho_max * chord.e[0];
            normal_x / chord.root / (1.0 + s * chord.e[0])
        })
        .sum();
    0.5 / skew.cos() + s / (4.0 * PI) * sum * 2.0 * PI / azimuths as f64
}

/// A Peters–He shape φ_n^m(r){cos, sin}(mψ) written as H(z)·A(r²), H = Re or Im of z^m, so that
/// its value and gradient are polynomials in (x, y). The crate's φ polynomials define what a state
/// means (they are checked orthonormal with weight rν in its unit tests); the reference inflow
/// itself uses none of the Peters–He coefficients.
#[derive(Clone, Debug)]
struct Shape {
    harmonic: usize,
    sine: bool,
    /// A(u) = Σ_k a_k u^k with φ_n^m(r) = r^m A(r²).
    a: Vec<f64>,
}

impl Shape {
    fn new(state: StateIndex, sine: bool) -> Self {
        let c = shape_coefficients(state.harmonic, state.radial);
        let a = (state.harmonic..c.len()).step_by(2).map(|q| c[q]).collect();
        Self {
            harmonic: state.harmonic,
            sine,
            a,
        }
    }

    /// z^m and z^(m−1) as (re, im).
    fn powers(&self, x: f64, y: f64) -> ((f64, f64), (f64, f64)) {
        let (mut re, mut im) = (1.0, 0.0);
        let mut previous = (0.0, 0.0);
        for _ in 0..self.harmonic {
            previous = (re, im);
            (re, im) = (re * x - im * y, re * y + im * x);
        }
        ((re, im), previous)
    }

    fn a_and_derivative(&self, u: f64) -> (f64, f64) {
        // Horner for A and A' together.
        let (mut value, mut slope) = (0.0, 0.0);
        for &c in self.a.iter().rev() {
            slope = slope * u + value;
            value = value * u + c;
        }
        (value, slope)
    }

    /// Value and gradient at (x, y).
    fn eval(&self, x: f64, y: f64) -> (f64, [f64; 2]) {
        let ((re, im), (pre, pim)) = self.powers(x, y);
        let m = self.harmonic as f64;
        let (h, grad_h) = if self.sine {
            (im, [m * pim, m * pre])
        } else {
            (re, [m * pre, -m * pim])
        };
        let (a, da) = self.a_and_derivative(x * x + y * y);
        (
            h * a,
            [
                a * grad_h[0] + h * 2.0 * da * x,
                a * grad_h[1] + h * 2.0 * da * y,
            ],
        )
    }
}

/// w(x) at V = 1 for the pressure mode Δp = ν·shape (route 2, smooth chord integrals).
fn mode_inflow(
    shape: &Shape,
    x: [f64; 2],
    skew: f64,
    azimuths: usize,
    chord_rule: &[(f64, f64)],
) -> f64 {
    let s = skew.sin();
    let nu_x = (1.0 - x[0] * x[0] - x[1] * x[1]).max(0.0).sqrt();
    let local = nu_x * shape.eval(x[0], x[1]).0 / (2.0 * skew.cos());
    if s == 0.0 {
        return local;
    }
    let sum: f64 = (0..azimuths)
        .map(|k| {
            let chord = Chord::new(x, 2.0 * PI * k as f64 / azimuths as f64);
            // ∂_x(νP) = ν ∂_xP − x P/ν and dρ = −R sin φ dφ = −ν dφ: the integrand is smooth in φ.
            let g_x: f64 = chord_rule
                .iter()
                .map(|&(t, w)| {
                    let phi = t * chord.phi0;
                    let (sin_phi, cos_phi) = phi.sin_cos();
                    let rho = -chord.xe + chord.root * cos_phi;
                    let (px, py) = (x[0] + rho * chord.e[0], x[1] + rho * chord.e[1]);
                    let (p, grad) = shape.eval(px, py);
                    let nu = chord.root * sin_phi;
                    w * chord.phi0 * (nu * nu * grad[0] - px * p)
                })
                .sum();
            g_x / (1.0 + s * chord.e[0])
        })
        .sum();
    local - s / (4.0 * PI) * sum * 2.0 * PI / azimuths as f64
}

// ---------------------------------------------------------------------------------------------
// Peters–He side and projections
// ---------------------------------------------------------------------------------------------

/// Disc grid for projections: r = sin β (Gauss in β), equally spaced ψ; weight includes r ν dr dψ.
struct ProjectionGrid {
    points: Vec<(f64, f64, f64)>,
}

impl ProjectionGrid {
    fn new(radial: usize, azimuths: usize) -> Self {
        let mut points = vec![];
        for (beta, w) in rule_on(radial, 0.0, PI / 2.0) {
            let (r, nu) = (beta.sin(), beta.cos());
            for k in 0..azimuths {
                let psi = 2.0 * PI * k as f64 / azimuths as f64;
                points.push((r, psi, w * nu * nu * r * 2.0 * PI / azimuths as f64));
            }
        }
        Self { points }
    }
}

/// Every state of a set as (shape, position in the state vector).
fn label(state: StateIndex, shape: &Shape) -> String {
    let family = if shape.sine { "s" } else { "c" };
    format!("({},{}){family}", state.harmonic, state.radial)
}

fn shapes_of(set: &StateSet) -> Vec<Shape> {
    set.cosine()
        .iter()
        .map(|&s| Shape::new(s, false))
        .chain(set.sine().iter().map(|&s| Shape::new(s, true)))
        .collect()
}

/// ν-weighted Galerkin projection of a field sampled on the grid onto every state's shape.
fn project(grid: &ProjectionGrid, field: &[f64], shapes: &[Shape]) -> Vec<f64> {
    shapes
        .iter()
        .map(|shape| {
            let norm = if shape.harmonic == 0 { 2.0 * PI } else { PI };
            grid.points
                .iter()
                .zip(field)
                .map(|(&(r, psi, w), f)| w * f * shape.eval(r * psi.cos(), r * psi.sin()).0)
                .sum::<f64>()
                / norm
        })
        .collect()
}

/// τ of a load density Δp(r, ψ) through the public load projection (dC_T/dr = 2rΔp).
fn load_vector(model: &PetersHe, density: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    let azimuths = 2 * model.state_set().max_harmonic() + 4;
    let (mut radii, mut psis, mut weights, mut lift) = (vec![], vec![], vec![], vec![]);
    for (beta, w) in rule_on(48, 0.0, PI / 2.0) {
        let r = beta.sin();
        for k in 0..azimuths {
            let psi = 2.0 * PI * k as f64 / azimuths as f64;
            radii.push(r);
            psis.push(psi);
            weights.push(w * beta.cos() / azimuths as f64);
            lift.push(2.0 * r * density(r, psi));
        }
    }
    model.load_vector(&radii, &psis, &weights, &lift, 1.0)
}

fn steady(model: &mut PetersHe, tau: &[f64], skew: f64) -> Vec<f64> {
    let mut states = vec![0.0; model.len()];
    model.steady_with_mass_flow_into(tau, (1.0, 1.0), skew, &mut states);
    states
}

// ---------------------------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------------------------

#[test]
fn ring_closed_form_matches_biot_savart_quadrature() {
    for &(rho, h) in &[
        (0.0, 0.0),
        (0.3, 0.1),
        (0.9, 0.4),
        (1.5, 0.2),
        (2.5, 1.7),
        (0.5, 3.0),
    ] {
        let closed = ring_axial(rho, h);
        let direct = ring_axial_quadrature(rho, h, 4000);
        assert!(
            (closed - direct).abs() < 1e-12,
            "ρ = {rho}, h = {h}: {closed} vs {direct}"
        );
    }
    assert!((ring_axial(0.0, 0.0) - 0.5).abs() < 1e-15);
}

/// cos(mψ) Fourier coefficient of f(r, ·) by the periodic trapezoid rule (2/N Σ f cos mψ).
fn cosine_harmonic(f: &dyn Fn(f64, f64) -> f64, r: f64, m: usize) -> f64 {
    let n = 48;
    (0..n)
        .map(|k| {
            let psi = 2.0 * PI * k as f64 / n as f64;
            f(r, psi) * (m as f64 * psi).cos()
        })
        .sum::<f64>()
        * if m == 0 { 1.0 } else { 2.0 }
        / n as f64
}

/// Exact uniform-load inflow at polar (r, ψ), γ = C_T/V = 1.
fn exact_uniform(r: f64, psi: f64, skew: f64) -> f64 {
    uniform_load_inflow([r * psi.cos(), r * psi.sin()], skew, 512)
}

#[test]
fn exact_disc_axial_limit_coleman_gradient_and_two_routes_agree() {
    // (a) Axial flow: the semi-infinite cylinder gives exactly γ/2 everywhere inside the disc.
    let points = [(0.0, 0.0), (0.5, 0.0), (-0.6, 0.3), (0.0, 0.8), (0.95, 0.1)];
    for &(x, y) in &points {
        let cylinder = cylinder_inflow(x, y, 0.0, 1e-13);
        let edge = uniform_load_inflow([x, y], 0.0, 64);
        assert!((cylinder - 0.5).abs() < 1e-11, "({x}, {y}): {cylinder}");
        assert!((edge - 0.5).abs() < 1e-14, "({x}, {y}): {edge}");
    }
    eprintln!(
        "χ     centre/(γ/2)  slope/centre (cylinder, edge route)   tan(χ/2)     max |route 1 − route 2|"
    );
    let h = 1e-4;
    for degrees in SKEWS_DEG {
        let skew = degrees.to_radians();
        let x = (skew / 2.0).tan();
        // (b) Coleman, Feingold & Stempin: centre value γ/2, centre slope / centre value tan(χ/2).
        let centre = cylinder_inflow(0.0, 0.0, skew, 1e-13);
        let slope = (cylinder_inflow(h, 0.0, skew, 1e-14) - cylinder_inflow(-h, 0.0, skew, 1e-14))
            / (2.0 * h);
        let edge_centre = uniform_load_inflow([0.0, 0.0], skew, 256);
        let edge_slope = (uniform_load_inflow([h, 0.0], skew, 256)
            - uniform_load_inflow([-h, 0.0], skew, 256))
            / (2.0 * h);
        // The two routes share nothing but the physics: compare them across the disc.
        let mut difference: f64 = 0.0;
        for &(px, py) in &[
            (0.5, 0.0),
            (-0.6, 0.3),
            (0.8, 0.0),
            (0.0, 0.8),
            (-0.8, 0.0),
            (0.6, -0.6),
        ] {
            let a = cylinder_inflow(px, py, skew, 1e-13);
            let b = uniform_load_inflow([px, py], skew, 512);
            difference = difference.max((a - b).abs());
            // The exact field is ½ + (odd in x): no even harmonics beyond the mean.
            let mirrored = uniform_load_inflow([-px, py], skew, 512);
            assert!(
                (b + mirrored - 1.0).abs() < 1e-13,
                "{degrees}°: ({px}, {py})"
            );
        }
        eprintln!(
            "{degrees:>4}°  {:.12}  {:.9}, {:.9}   {x:.9}  {difference:.1e}",
            centre / 0.5,
            slope / centre,
            edge_slope / edge_centre
        );
        assert!((centre - 0.5).abs() < 1e-11 && (edge_centre - 0.5).abs() < 1e-13);
        assert!(
            (slope / centre - x).abs() < 1e-7,
            "{degrees}°: {} vs {x}",
            slope / centre
        );
        assert!((edge_slope / edge_centre - x).abs() < 1e-7);
        assert!(
            difference < 1e-11,
            "{degrees}°: routes differ by {difference}"
        );
    }
    // Exact harmonics of the uniform load scale as X^m (m = 1, 3), the law L^c_{r0} ∝ 2X^r encodes.
    let reference = 30f64.to_radians();
    for m in [1, 3] {
        for r in [0.3, 0.6, 0.9] {
            let scaled = |skew: f64| {
                cosine_harmonic(&|r, psi| exact_uniform(r, psi, skew), r, m)
                    / (skew / 2.0).tan().powi(m as i32)
            };
            let base = scaled(reference);
            for degrees in SKEWS_DEG {
                let value = scaled(degrees.to_radians());
                assert!(
                    (value - base).abs() < 1e-9 * (1.0 + base.abs()),
                    "harmonic {m} at r = {r}, {degrees}°: {value} vs {base}"
                );
            }
        }
    }
}

#[test]
fn distributed_load_route_matches_nested_vortex_cylinders() {
    // An axisymmetric load Δp(r) with Δp(1) = 0 is a stack of uniform discs of radius a with
    // weight −Δp'(a): its wake is nested skewed cylinders, each the unit cylinder scaled by a. That
    // is route 1 (ring Biot–Savart); `mode_inflow` is route 2 (pressure-gradient chord integrals).
    let chord_rule = rule_on(20, 0.0, 1.0);
    let stack_rule = rule_on(32, 0.0, 1.0);
    let mut worst: f64 = 0.0;
    for radial in [1, 3] {
        let shape = Shape::new(
            StateIndex {
                harmonic: 0,
                radial,
            },
            false,
        );
        for degrees in [30.0, 60.0] {
            let skew = f64::to_radians(degrees);
            for &(x, y) in &[(0.3, 0.0), (-0.5, 0.2), (0.0, 0.6)] {
                let radius: f64 = f64::hypot(x, y);
                let split = radius.asin();
                // a = sin β, da = ν dβ: −Δp'(a)·ν = a·P(a) − ν²·∂_aP(a). The cylinder whose edge
                // passes through the point (β = split) is weakly singular: cluster nodes there.
                let weight = |beta: f64| {
                    let (a, nu) = (beta.sin(), beta.cos());
                    let (p, grad) = shape.eval(a, 0.0);
                    (a * p - nu * nu * grad[0]) * cylinder_inflow(x / a, y / a, skew, 1e-12)
                };
                let stacked: f64 = stack_rule
                    .iter()
                    .map(|&(u, w)| {
                        let jac = 3.0 * u * u * w;
                        let left = split * (1.0 - u.powi(3));
                        let right = split + (PI / 2.0 - split) * u.powi(3);
                        jac * (split * weight(left) + (PI / 2.0 - split) * weight(right))
                    })
                    .sum();
                let direct = mode_inflow(&shape, [x, y], skew, 256, &chord_rule);
                worst = worst.max((stacked - direct).abs());
                assert!(
                    (stacked - direct).abs() < 2e-6,
                    "(0, {radial}) at {degrees}°, ({x}, {y}): cylinders {stacked} vs {direct}"
                );
            }
        }
    }
    eprintln!(
        "pressure modes (0, 1), (0, 3): nested cylinders vs chord route, max |Δw| = {worst:.1e}"
    );
}

/// Shapes, loaded-mode index and Peters–He steady states for a unit load on one pressure mode.
fn mode_response(model: &mut PetersHe, shape: &Shape, skew: f64) -> Vec<f64> {
    let tau = load_vector(model, |r, psi| {
        (1.0 - r * r).max(0.0).sqrt() * shape.eval(r * psi.cos(), r * psi.sin()).0
    });
    steady(model, &tau, skew)
}

/// Exact (route 2) Galerkin projections of the inflow of one pressure mode onto `shapes`.
fn exact_mode_projection(
    shape: &Shape,
    shapes: &[Shape],
    skew: f64,
    grid: &ProjectionGrid,
    azimuths: usize,
    chord_rule: &[(f64, f64)],
) -> Vec<f64> {
    let field: Vec<f64> = grid
        .points
        .iter()
        .map(|&(r, psi, _)| {
            mode_inflow(
                shape,
                [r * psi.cos(), r * psi.sin()],
                skew,
                azimuths,
                chord_rule,
            )
        })
        .collect();
    project(grid, &field, shapes)
}

#[test]
fn peters_he_l_matrices_are_the_exact_galerkin_projections() {
    // A unit load on one pressure mode gives τ = unit vector, so the steady states ½ L V⁻¹ τ are one
    // column of ½L. Peters–He must equal the ν-weighted projection of the exact inflow onto every
    // state: every L^c and L^s column of the 4x6 set (24 states, harmonics 0–4, exponents of X up to
    // 8) at each skew, then the highest radial indices of the 2x15 set. Measured quadrature error
    // ≤ 1e-7 (grid 16×24, 96 chord directions × 12 nodes; 2e-10 at 20×24, 256 × 20); the skew-
    // dependent part of ½L is 0.01–0.3, so a wrong sign, factor or exponent in any X term fails.
    let tolerance = 2e-6;
    let set = StateSet::new(4, 6).unwrap();
    let mut model = PetersHe::new(set.clone());
    let shapes = shapes_of(&set);
    let labels: Vec<StateIndex> = set.cosine().iter().chain(set.sine()).copied().collect();
    let grid = ProjectionGrid::new(16, 24);
    let chord_rule = rule_on(12, 0.0, 1.0);
    // Hover columns, to report the size of the skew-dependent part being checked.
    let hover: Vec<Vec<f64>> = shapes
        .iter()
        .map(|shape| mode_response(&mut model, shape, 0.0))
        .collect();
    eprintln!("χ     set  states  entries  max |PH − exact|  max |½L(χ) − ½L(0)|  worst entry");
    for degrees in SKEWS_DEG {
        let skew = degrees.to_radians();
        let (mut worst, mut skew_part, mut at) = (0.0f64, 0.0f64, (0, 0));
        for (column, shape) in shapes.iter().enumerate() {
            let ph = mode_response(&mut model, shape, skew);
            let exact = exact_mode_projection(shape, &shapes, skew, &grid, 96, &chord_rule);
            for row in 0..shapes.len() {
                let error = (ph[row] - exact[row]).abs();
                if error > worst {
                    (worst, at) = (error, (row, column));
                }
                skew_part = skew_part.max((ph[row] - hover[column][row]).abs());
                assert!(
                    error < tolerance,
                    "{degrees}°: row {} column {}: PH {} exact {}",
                    label(labels[row], &shapes[row]),
                    label(labels[column], shape),
                    ph[row],
                    exact[row]
                );
            }
        }
        eprintln!(
            "{degrees:>4}°  4x6  {:>6}  {:>7}  {worst:>16.1e}  {skew_part:>19.3}  {} ← {}",
            shapes.len(),
            shapes.len() * shapes.len(),
            label(labels[at.0], &shapes[at.0]),
            label(labels[at.1], &shapes[at.1])
        );
    }
    // High radial indices (n up to 16): columns of the top cosine modes of the 2x15 set at 45°.
    let set = StateSet::new(2, 15).unwrap();
    let mut model = PetersHe::new(set.clone());
    let shapes = shapes_of(&set);
    let grid = ProjectionGrid::new(36, 24);
    let chord_rule = rule_on(20, 0.0, 1.0);
    let skew = 45f64.to_radians();
    let mut worst: f64 = 0.0;
    for (state, shape) in set.cosine().iter().zip(&shapes) {
        if state.radial < 14 {
            continue;
        }
        let ph = mode_response(&mut model, shape, skew);
        let exact = exact_mode_projection(shape, &shapes, skew, &grid, 96, &chord_rule);
        for row in 0..shapes.len() {
            worst = worst.max((ph[row] - exact[row]).abs());
        }
    }
    eprintln!(
        "  45°  2x15  {:>5}  columns (0,15), (1,14), (1,16), (2,15): max |PH − exact| {worst:.1e}",
        shapes.len()
    );
    assert!(worst < tolerance, "2x15: {worst}");
}

#[test]
fn peters_he_converges_to_the_skewed_cylinder_for_uniform_pressure() {
    // Uniform Δp = C_T is not a finite sum of pressure modes (they vanish at the edge), so the model
    // truncates the load as well as the inflow. Odd harmonics couple to the mean only through
    // n = j ± 1 (the r + m odd Γ), so for even Q every odd-harmonic state sees its whole load and
    // must equal the exact projection; even harmonics (exactly zero beyond the mean ½) carry only
    // load-truncation error, which decays slowly and is the same in hover.
    //
    // The centre slope is Σ_j c_j φ_j^1'(0) over the exact coefficients c_j: an alternating series
    // with terms ~ j^(−1/2) (15π/32 = 1.47, −0.83, +0.65, −0.56, … × λ0 X), so single partial sums
    // converge slowly from alternate sides and the mean of two consecutive ones (Q = 12, 14) is used.
    let grid = ProjectionGrid::new(40, 32);
    let radii: Vec<f64> = (0..=8).map(|i| 0.1 * i as f64).collect();
    let h = 1e-4;
    eprintln!(
        "χ     set   states  centre/λ0  slope/(λ0X)  mean(Q,Q−2)  exact  |Δ odd|/λ0 r≤0.8  |Δ w1c|/λ0  |Δλ|/λ0  √3α_1^0/λ0"
    );
    for degrees in SKEWS_DEG {
        let skew = degrees.to_radians();
        let x = (skew / 2.0).tan();
        let exact_odd = |r: f64, psi: f64| exact_uniform(r, psi, skew) - 0.5;
        let exact_first: Vec<f64> = radii
            .iter()
            .map(|&r| cosine_harmonic(&|r, psi| exact_uniform(r, psi, skew), r, 1))
            .collect();
        let field: Vec<f64> = grid
            .points
            .iter()
            .map(|&(r, psi, _)| exact_uniform(r, psi, skew))
            .collect();
        let mut previous_slope = f64::NAN;
        let mut odd_errors = vec![];
        for q in [2, 4, 6, 8, 10, 12, 14] {
            let set = StateSet::new(q.min(5), q).unwrap();
            let mut model = PetersHe::new(set.clone());
            let tau = load_vector(&model, |_, _| 1.0);
            let states = steady(&mut model, &tau, skew);
            // Odd-harmonic states equal the exact Galerkin coefficients.
            let shapes = shapes_of(&set);
            let exact = project(&grid, &field, &shapes);
            for (k, state) in set.cosine().iter().chain(set.sine()).enumerate() {
                if state.harmonic % 2 == 1 {
                    assert!(
                        (states[k] - exact[k]).abs() < 1e-6,
                        "{degrees}° Q = {q}: {state:?} PH {} exact {}",
                        states[k],
                        exact[k]
                    );
                }
            }
            let lambda = |r: f64, psi: f64| model.inflow_at(&states, r, psi);
            let centre = lambda(0.0, 0.0);
            let slope = (lambda(h, 0.0) - lambda(h, PI)) / (2.0 * h) / (0.5 * x);
            let (mut odd, mut first, mut full): (f64, f64, f64) = (0.0, 0.0, 0.0);
            for (&r, &exact_first) in radii.iter().zip(&exact_first) {
                first = first.max((cosine_harmonic(&lambda, r, 1) - exact_first).abs() / 0.5);
                for k in 0..48 {
                    let psi = 2.0 * PI * k as f64 / 48.0;
                    let ph_odd = 0.5 * (lambda(r, psi) - lambda(r, PI - psi));
                    odd = odd.max((ph_odd - exact_odd(r, psi)).abs() / 0.5);
                    full = full.max((lambda(r, psi) - exact_uniform(r, psi, skew)).abs() / 0.5);
                }
            }
            odd_errors.push(odd);
            let mean = 3f64.sqrt() * states[0] / 0.5;
            let pair = 0.5 * (slope + previous_slope);
            let pair_text = if pair.is_nan() {
                "—".to_string()
            } else {
                format!("{pair:.4}")
            };
            eprintln!(
                "{degrees:>4}°  {}x{q:<2}  {:>6}  {:>9.5}  {slope:>11.4}  {pair_text:>11}  {:>5.3}  {odd:>16.4}  {first:>10.4}  {full:>7.4}  {mean:>7.5}",
                q.min(5),
                set.len(),
                centre / 0.5,
                1.0
            );
            if q == 14 {
                // The Q = 12, 14 pair measured 0.9925 at every skew (the series is ∝ X exactly).
                assert!(
                    (pair - 1.0).abs() < 0.02,
                    "{degrees}°: centre slope pair {pair}"
                );
                // Mean inflow → momentum theory C_T/(2V) (measured 1.00029 at Q = 14).
                assert!((mean - 1.0).abs() < 1e-3, "{degrees}°: mean {mean}");
            }
            previous_slope = slope;
        }
        // Odd (skew-coupled) part in the interior converges: Q = 14 measured 0.0152–0.0156·X at all
        // four skews, where the odd part itself is up to 1.14·X (w1c at r = 0.8).
        assert!(
            odd_errors.windows(2).all(|pair| pair[1] < pair[0]),
            "{degrees}°: not converging {odd_errors:?}"
        );
        assert!(odd_errors[6] < 0.025 * x, "{degrees}°: {odd_errors:?}");
    }
}

#[test]
fn pitt_peters_coupling_is_the_converged_r_cos_psi_coefficient() {
    // The ν-weighted coefficient of φ_2^1 = √(15/2) r cos ψ, written as λc per C_T/V, from the exact
    // inflow: uniform pressure gives Pitt–Peters' 15π/64·X; elliptic pressure (the only load shape
    // the 3-state model can hold, same C_T) gives 3π/8·X. The 3-state Peters–He model reproduces the
    // elliptic value; any set that also carries the (0, 3) pressure mode reproduces 15π/64·X,
    // because φ_2^1 couples only to (0, 1) and (0, 3): (3π/8 − 9π/64)·X = 15π/64·X.
    let set = StateSet::new(1, 2).unwrap();
    let shapes = shapes_of(&set);
    let grid = ProjectionGrid::new(40, 32);
    let chord_rule = rule_on(12, 0.0, 1.0);
    let position = |set: &StateSet| {
        set.cosine()
            .iter()
            .position(|s| s.harmonic == 1 && s.radial == 2)
            .unwrap()
    };
    let root = 7.5f64.sqrt();
    let elliptic = Shape::new(
        StateIndex {
            harmonic: 0,
            radial: 1,
        },
        false,
    );
    eprintln!("χ     exact uniform  exact elliptic  PH 3-state  PH 1x2   (λc per C_T/V, ÷ X)");
    for degrees in SKEWS_DEG {
        let skew = degrees.to_radians();
        let x = (skew / 2.0).tan();
        let uniform: Vec<f64> = grid
            .points
            .iter()
            .map(|&(r, psi, _)| exact_uniform(r, psi, skew))
            .collect();
        let uniform = project(&grid, &uniform, &shapes)[position(&set)] * root / x;
        // Δp = (√3/2)·ν φ_1^0 = 1.5ν has C_T = 1 and τ_1^0 = √3/2, as the uniform load.
        let elliptic = 0.5
            * 3f64.sqrt()
            * exact_mode_projection(&elliptic, &shapes, skew, &grid, 96, &chord_rule)
                [position(&set)]
            * root
            / x;
        let mut three = PetersHe::new(StateSet::new(1, 1).unwrap());
        let tau = load_vector(&three, |_, _| 1.0);
        let three =
            steady(&mut three, &tau, skew)[position(&StateSet::new(1, 1).unwrap())] * root / x;
        let mut four = PetersHe::new(set.clone());
        let tau = load_vector(&four, |_, _| 1.0);
        let four = steady(&mut four, &tau, skew)[position(&set)] * root / x;
        eprintln!("{degrees:>4}°  {uniform:>13.6}  {elliptic:>14.6}  {three:>10.6}  {four:>7.6}");
        assert!(
            (uniform - 15.0 * PI / 64.0).abs() < 1e-6,
            "{degrees}°: {uniform}"
        );
        assert!(
            (elliptic - 3.0 * PI / 8.0).abs() < 1e-6,
            "{degrees}°: {elliptic}"
        );
        assert!((three - 3.0 * PI / 8.0).abs() < 1e-9, "{degrees}°: {three}");
        assert!((four - 15.0 * PI / 64.0).abs() < 1e-9, "{degrees}°: {four}");
    }
}
