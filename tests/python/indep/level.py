"""Level-flight performance of a single main rotor aircraft: a blade-element rotor integrated over
azimuth and radius, trimmed in the tip-path plane against weight and fuselage drag.

Frames and forms (Johnson, *Helicopter Theory*, 1980, ch. 5; Leishman, *Principles of Helicopter
Aerodynamics*, 2nd ed., 2006, ch. 5). Nondimensional on ΩR and ρπR²(ΩR)²; arrays are
(points, azimuths, annuli).

- Tip-path plane (TPP) tilted forward by α; μ = V cos α/ΩR. The blades flap with the TPP: in its
  frame only the coning β_0 is left, so U_P = λ + μ β_0 cos ψ (no flap rates).
- Inflow: uniform Glauert, λ = μ tan α + λ_i, λ_i = C_T / (2 √(μ² + λ²)) (Leishman eq 2.122).
- Section: U_T = r + μ sin ψ, U_R = μ cos ψ, pitch θ = θ_0.75 + θ_tw (r − 0.75) + θ_1c cos ψ +
  θ_1s sin ψ; lift from (U_T, U_P) on c_l = aα (clipped at c_l,max), drag along the whole relative
  velocity (U_T, U_R, U_P) with the file's polar, so the radial flow adds profile power (the yawed
  flow drag, Johnson §5.12). Reverse flow (U_T < 0): no lift, drag d0 along the flow.
- Rotor forces per blade element (Johnson §5.2): F_z = ½U(c_l U_T − c_d' U_P),
  F_x = ½U(c_l U_P + c_d' U_T), F_r = ½ c_d U_tot U_R − β_0 F_z, with c_d' = c_d U_tot/U;
  C_T = σ⟨Σ F_z dr⟩, C_Q = σ⟨Σ F_x r dr⟩, C_H = σ⟨Σ (F_x sin ψ + F_r cos ψ) dr⟩ (⟨⟩: azimuth mean).
- Trim: cyclic (θ_1c, θ_1s) zeroes the first-harmonic flap moment, so the TPP stays where the force
  balance puts it; collective gives C_T. Coning β_0 = (γ/a) ⟨Σ F_z r dr⟩ (central hinge).
- Force balance in the wind frame, fuselage drag D = ½ρV²f (Leishman §5.2):
  T sin α = D + H cos α, T cos α = W + H sin α.
- Tail rotor and drivetrain as performance.py does them, with the tail rotor's induced velocity in
  edgewise flight from Glauert, v = T_TR / (2ρA_TR √(V² + v²)).
"""

from dataclasses import dataclass

import numpy as np

from . import atmosphere, bemt
from .hidden import HiddenEffects

AZIMUTHS = 72
KNOT = 1852.0 / 3600.0  # m/s


@dataclass(frozen=True)
class LevelConditions:
    """Level-flight test points (SI)."""

    pressure_altitude: np.ndarray  # m
    oat: np.ndarray  # K
    mass: np.ndarray  # kg
    airspeed: np.ndarray  # m/s, true airspeed

    def __len__(self):
        return self.mass.size


@dataclass
class LevelResult:
    engine_power: np.ndarray  # W
    main_rotor_power: np.ndarray  # W
    tail_rotor_power: np.ndarray  # W
    induced_power: np.ndarray  # W, T v_i
    parasite_power: np.ndarray  # W, D V
    collective: np.ndarray  # rad, θ_0.75
    cyclic: np.ndarray  # rad, (θ_1c, θ_1s) relative to the TPP, shape (points, 2)
    disc_tilt: np.ndarray  # rad, TPP forward tilt α
    coning: np.ndarray  # rad
    advance_ratio: np.ndarray
    thrust_coefficient: np.ndarray
    h_force_coefficient: np.ndarray
    inflow: np.ndarray  # λ (total, through the TPP)
    density: np.ndarray
    drag: np.ndarray  # N, fuselage
    iterations: int


@dataclass(frozen=True)
class _Loads:
    thrust: np.ndarray  # C_T
    torque: np.ndarray  # C_Q
    h_force: np.ndarray  # C_H
    flap_moments: np.ndarray  # (points, 3): ⟨M⟩, 2⟨M cos ψ⟩, 2⟨M sin ψ⟩ per blade (no σ)


def _loads(blade, grid, psi, mu, lam, coning, controls):
    """Azimuth/radius integral of the blade-element forces (module docstring)."""
    r = grid.r[None, None, :]
    dr = grid.dr[None, None, :]
    sin = np.sin(psi)[None, :, None]
    cos = np.cos(psi)[None, :, None]
    mu3 = mu[:, None, None]
    ut = r + mu3 * sin
    ur = mu3 * cos
    up = lam[:, None, None] + mu3 * coning[:, None, None] * cos
    theta0, theta1c, theta1s = (controls[:, i, None, None] for i in range(3))
    theta = theta0 + blade.twist_per_radius * (r - 0.75) + theta1c * cos + theta1s * sin
    forward = ut > 0.0
    alpha = np.where(forward, theta - np.arctan2(up, np.where(forward, ut, 1.0)), 0.0)
    cl, _, cd, _ = blade.section.coefficients(alpha)
    cl = np.where(forward, cl, 0.0)
    cd = np.where(forward, cd, blade.section.d0)
    speed = np.sqrt(ut * ut + up * up)
    total = np.sqrt(ut * ut + up * up + ur * ur)
    fz = 0.5 * (speed * cl * ut - total * cd * up)
    fx = 0.5 * (speed * cl * up + total * cd * ut)
    fr = 0.5 * total * cd * ur - coning[:, None, None] * fz
    sigma = blade.solidity
    moment = (fz * r * dr).sum(axis=2)  # (points, azimuths)
    return _Loads(
        thrust=sigma * (fz * dr).sum(axis=2).mean(axis=1),
        torque=sigma * (fx * r * dr).sum(axis=2).mean(axis=1),
        h_force=sigma * ((fx * sin + fr * cos) * dr).sum(axis=2).mean(axis=1),
        flap_moments=np.stack(
            [moment.mean(axis=1), 2.0 * (moment * cos[0, :, 0]).mean(axis=1), 2.0 * (moment * sin[0, :, 0]).mean(axis=1)],
            axis=1,
        ),
    )


def _control_residual(loads, target):
    """(C_T − target)/σ, first-harmonic flap moments: zero at the trimmed controls."""
    return np.stack([loads.thrust - target, loads.flap_moments[:, 1], loads.flap_moments[:, 2]], axis=1)


def _glauert_inflow(mu, tan_tilt, ct, start):
    """λ = μ tan α + C_T / (2√(μ² + λ²)) by Newton's method (Leishman eq 2.122)."""
    lam = start.copy()
    for _ in range(50):
        root = np.sqrt(mu * mu + lam * lam)
        residual = lam - mu * tan_tilt - ct / (2.0 * root)
        slope = 1.0 + ct * lam / (2.0 * root**3)
        step = residual / slope
        lam = lam - step
        if np.max(np.abs(step)) < 1e-15:
            return lam
    raise RuntimeError("Glauert inflow did not converge")


def trim(aircraft, hidden: HiddenEffects, conditions: LevelConditions, *, flat_plate_area=None,
         annuli=bemt.ANNULI, azimuths=AZIMUTHS, tolerance=1e-11, max_iterations=300):
    """Trimmed level flight at every condition; `flat_plate_area` [m²] replaces the file's."""
    if aircraft.is_twin:
        raise ValueError("level flight: this generator trims single main rotor aircraft only")
    from .performance import blade_of  # late: performance imports nothing from here

    rotor = aircraft.rotors[0]
    blade = blade_of(rotor)
    grid = bemt.Grid.equal(rotor.root_cutout, annuli)
    psi = 2.0 * np.pi * np.arange(azimuths) / azimuths
    f = aircraft.flat_plate_area if flat_plate_area is None else flat_plate_area

    rho = atmosphere.density(conditions.pressure_altitude, conditions.oat)
    speed = np.asarray(conditions.airspeed, dtype=float)
    weight = conditions.mass * atmosphere.STANDARD_GRAVITY * (1.0 + hidden.download_fraction)
    drag = 0.5 * rho * speed**2 * f
    vt = rotor.tip_speed
    scale = rho * rotor.disc_area * vt**2
    cw, cd_fuselage = weight / scale, drag / scale
    v_ratio = speed / vt

    tilt = np.arctan2(cd_fuselage, cw)
    ct = np.hypot(cw, cd_fuselage)
    mu = v_ratio * np.cos(tilt)
    lam = _glauert_inflow(mu, np.tan(tilt), ct, np.sqrt(ct / 2.0) + mu * np.tan(tilt))
    sigma_a = blade.solidity * blade.section.lift_slope
    controls = np.zeros((len(conditions), 3))
    controls[:, 0] = 6.0 * ct / sigma_a + 1.5 * lam
    coning = np.zeros(len(conditions))
    gamma_over_a = rotor.lock_number / blade.section.lift_slope
    step_size = 1e-4
    for iteration in range(1, max_iterations + 1):
        # One Newton step on the controls with a finite-difference Jacobian (nearly linear in θ).
        loads = _loads(blade, grid, psi, mu, lam, coning, controls)
        residual = _control_residual(loads, ct)
        jacobian = np.empty((len(conditions), 3, 3))
        for j in range(3):
            probe = controls.copy()
            probe[:, j] += step_size
            jacobian[:, :, j] = (_control_residual(_loads(blade, grid, psi, mu, lam, coning, probe), ct) - residual) / step_size
        controls = controls - np.linalg.solve(jacobian, residual[:, :, None])[:, :, 0]
        loads = _loads(blade, grid, psi, mu, lam, coning, controls)
        # Force balance → tilt and thrust; Glauert → inflow; flap moment → coning.
        h = loads.h_force
        new_tilt = np.arctan2(cd_fuselage + h * np.cos(tilt), cw + h * np.sin(tilt))
        new_ct = np.hypot(cd_fuselage + h * np.cos(tilt), cw + h * np.sin(tilt))
        new_mu = v_ratio * np.cos(new_tilt)
        new_lam = _glauert_inflow(new_mu, np.tan(new_tilt), new_ct, lam)
        new_coning = gamma_over_a * loads.flap_moments[:, 0]
        change = max(
            np.max(np.abs(new_tilt - tilt)), np.max(np.abs(new_lam - lam)), np.max(np.abs(new_coning - coning)),
            np.max(np.abs(_control_residual(loads, ct))), np.max(np.abs(new_ct - ct)),
        )
        tilt, ct, mu, lam, coning = new_tilt, new_ct, new_mu, new_lam, new_coning
        if change < tolerance:
            break
    else:
        raise RuntimeError(f"level-flight trim did not converge in {max_iterations} iterations (last change {change:.2e})")

    power_scale = scale * vt
    main_power = loads.torque * power_scale
    induced_ratio = lam - mu * np.tan(tilt)
    induced = hidden.kappa_power * ct * induced_ratio * power_scale
    main_power = main_power + (hidden.kappa_power - 1.0) * ct * induced_ratio * power_scale

    tail_power = np.zeros_like(main_power)
    if hidden.tail_rotor_kappa is not None:
        tail = aircraft.tail_rotor
        if tail is None:
            raise ValueError(f"{aircraft.path}: a hidden tail rotor needs a [tail_rotor] table")
        tail_thrust = main_power / rotor.rotor_speed / tail.arm
        hover_v = np.sqrt(tail_thrust / (2.0 * rho * tail.disc_area))
        v = hover_v.copy()
        for _ in range(100):  # Glauert in edgewise flight: v² √(V² + v²) = v_h² · v_h
            v = hover_v**2 / np.sqrt(speed**2 + v**2)
        profile = rho * tail.disc_area * tail.tip_speed**3 * tail.solidity * tail.cd0 / 8.0
        tail_power = hidden.tail_rotor_kappa * tail_thrust * v + profile

    engine = (main_power + tail_power) / hidden.drivetrain_efficiency + hidden.auxiliary_power
    return LevelResult(
        engine_power=engine,
        main_rotor_power=main_power,
        tail_rotor_power=tail_power,
        induced_power=induced,
        parasite_power=drag * speed,
        collective=controls[:, 0],
        cyclic=controls[:, 1:],
        disc_tilt=tilt,
        coning=coning,
        advance_ratio=mu,
        thrust_coefficient=ct,
        h_force_coefficient=loads.h_force,
        inflow=lam,
        density=rho,
        drag=drag,
        iterations=iteration,
    )
