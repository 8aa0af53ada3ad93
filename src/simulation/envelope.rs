//! The physical envelope every state and output must lie in after a step: what the blades
//! could produce at all, with a margin, so that a diverged or unconverged answer is reported as
//! a failure instead of being passed on.
//!
//! A blade section of chord c at speed U feels at most a force ½ρU²c·c_F; a flat plate normal to
//! the flow has c_F ≈ 2 (Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3), and the envelope allows
//! twice that, C_F = 4. No section of rotor i moves faster than U_i = (1 + μ + |λ_f|)·ΩR, so with
//! the blade area σA:
//!
//! - |thrust_i| ≤ ½ρσA·U_i²·C_F = 2σ(1 + μ + |λ_f|)²·ρA(ΩR)²  (|C_T| ≤ 2σ(1 + μ + |λ_f|)²),
//! - |power_i| ≤ that force times ΩR (|C_P| the same bound), |torque_i| and each hub moment ≤
//!   that force times R,
//! - each inflow harmonic the blades see, and each inflow state, |λ| ≤ 1 + μ + |λ_f|,
//! - the sums over rotors by the sums of the bounds, the tail rotor by its power at the largest
//!   main-rotor torque, the engine power by (rotors + tail rotor)/η + auxiliary power, and the
//!   vertical acceleration by (Σ thrust bound + required lift)/mass,
//! - and every state and output finite.
//!
//! [`Envelope::at`] takes μ, λ_f, ρ and Ω of the step; [`Envelope::outer`] is the envelope of
//! every accepted input at once (the largest density, speed and climb), which is what a restored
//! FMU state is checked against: it holds whatever inputs were set after the state was saved.

use super::SimulationOutputs;
use super::limits::{COLLECTIVE, InputLimits, OUTSIDE_AIR_TEMPERATURE, PRESSURE_ALTITUDE};
use crate::aircraft::Configuration;
use crate::atmosphere::{AirState, STANDARD_GRAVITY};
use crate::effects::{download, drivetrain_losses, tail_rotor};
use crate::model::{MAX_ROTORS, OperatingPoint, ROTOR_SPEED_RATIO_RANGE, Rotorcraft};

/// Largest cyclic, pitch or roll angle an output may report \[rad\].
const RIGHT_ANGLE: f64 = std::f64::consts::FRAC_PI_2;

/// Largest force coefficient of a blade section the envelope allows (twice a flat plate's).
pub const FORCE_COEFFICIENT: f64 = 4.0;

/// Bounds of one rotor's outputs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct RotorBounds {
    /// |C_T| and |C_P| bound.
    coefficient: f64,
    thrust: f64,
    power: f64,
    /// Torque and hub moments.
    moment: f64,
    /// Inflow harmonics and states.
    inflow: f64,
    /// Induced velocity [m/s].
    velocity: f64,
}

/// Bounds of every state and output at one operating point (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    rotors: [RotorBounds; MAX_ROTORS],
    rotor_count: usize,
    thrust: f64,
    rotor_power: f64,
    tail_rotor_power: f64,
    engine_power: f64,
    vertical_acceleration: f64,
}

impl Envelope {
    /// The envelope at an operating point, for a gross weight \[N\].
    pub fn at(model: &Rotorcraft, op: &OperatingPoint, weight: f64) -> Envelope {
        let density = op.condition.air.density;
        let rotors = std::array::from_fn(|i| {
            if i >= model.rotor_count() {
                return RotorBounds::default();
            }
            let flow = op.flow(i);
            let speed = 1.0 + flow.advance_ratio.abs() + flow.freestream_inflow.abs();
            let tip_speed = op.omega(i) * model.radius(i);
            bounds(model, i, speed, op.thrust_unit(i), tip_speed)
        });
        Self::assemble(model, rotors, &[density], weight, op.required_lift)
    }

    /// The envelope of every input the limits accept: the densest air, the fastest rotor and the
    /// largest airspeed and climb rate, the nondimensional inflow at the slowest rotor.
    pub fn outer(model: &Rotorcraft, limits: &InputLimits) -> Envelope {
        let density = AirState::isa(PRESSURE_ALTITUDE.0, Some(OUTSIDE_AIR_TEMPERATURE.0))
            .map_or(f64::INFINITY, |air| air.density);
        let (slow, fast) = ROTOR_SPEED_RATIO_RANGE;
        let airspeed = limits.range(7).max;
        let climb = limits.range(6).max.abs().max(limits.range(6).min.abs());
        let rotors = std::array::from_fn(|i| {
            if i >= model.rotor_count() {
                return RotorBounds::default();
            }
            let nominal_tip = model.aircraft().rotors[i].nominal_rotor_speed() * model.radius(i);
            let fastest_tip = fast * nominal_tip;
            // Dimensional bounds grow with the fastest section, (ΩR + V + |V_c|)², at the fastest
            // rotor; the nondimensional inflow bound is largest at the slowest rotor.
            let section = (fastest_tip + airspeed + climb) / fastest_tip;
            let thrust_unit = density * model.disc_area(i) * fastest_tip * fastest_tip;
            let mut b = bounds(model, i, section, thrust_unit, fastest_tip);
            let slowest_tip = slow * nominal_tip;
            b.inflow = 1.0 + (airspeed + climb) / slowest_tip;
            b.coefficient = 0.5 * FORCE_COEFFICIENT * model.solidity(i) * b.inflow * b.inflow;
            b.velocity = fastest_tip + airspeed + climb;
            b
        });
        // The heaviest lift over the lightest mass.
        let lift =
            download::required_rotor_lift(limits.range(1).max, model.physics().download_fraction);
        let thinnest = AirState::isa(PRESSURE_ALTITUDE.1, Some(OUTSIDE_AIR_TEMPERATURE.1))
            .map_or(f64::MIN_POSITIVE, |air| air.density);
        let mut envelope = Self::assemble(
            model,
            rotors,
            &[density, thinnest],
            limits.range(1).min,
            lift,
        );
        // At the corners of the input box a step's bound equals this one up to round-off.
        envelope.scale(1.0 + 1e-9);
        envelope
    }

    fn scale(&mut self, factor: f64) {
        for r in &mut self.rotors {
            for value in [
                &mut r.coefficient,
                &mut r.thrust,
                &mut r.power,
                &mut r.moment,
                &mut r.inflow,
                &mut r.velocity,
            ] {
                *value *= factor;
            }
        }
        for value in [
            &mut self.thrust,
            &mut self.rotor_power,
            &mut self.tail_rotor_power,
            &mut self.engine_power,
            &mut self.vertical_acceleration,
        ] {
            *value *= factor;
        }
    }

    /// The whole-aircraft bounds from the rotors'; `densities` are those the tail rotor's power
    /// is bounded over (its induced part falls with density, its profile part rises).
    fn assemble(
        model: &Rotorcraft,
        rotors: [RotorBounds; MAX_ROTORS],
        densities: &[f64],
        weight: f64,
        required_lift: f64,
    ) -> Envelope {
        let count = model.rotor_count();
        let used = &rotors[..count];
        let thrust: f64 = used.iter().map(|r| r.thrust).sum();
        let rotor_power: f64 = used.iter().map(|r| r.power).sum();
        let torque: f64 = used.iter().map(|r| r.moment).sum();
        let tail_rotor_power = match (
            model.physics().tail_rotor,
            &model.aircraft().tail_rotor,
            model.configuration(),
        ) {
            (Some(kappa), Some(tail), Configuration::SingleMainRotor) => densities
                .iter()
                .map(|&density| tail_rotor::tail_rotor_power(torque, tail, density, kappa).1)
                .sum(),
            _ => 0.0,
        };
        let engine_power = match model.physics().drivetrain {
            Some((efficiency, auxiliary)) => {
                drivetrain_losses::engine_power(rotor_power + tail_rotor_power, efficiency, 0.0)
                    + auxiliary.abs()
            }
            None => rotor_power + tail_rotor_power,
        };
        Envelope {
            rotors,
            rotor_count: count,
            thrust,
            rotor_power,
            tail_rotor_power,
            engine_power,
            vertical_acceleration: (thrust + required_lift) / (weight / STANDARD_GRAVITY),
        }
    }

    /// The first inflow state outside its bound or not finite, as a message (`per` states per
    /// rotor, rotors one after the other).
    pub fn check_states(&self, states: &[f64], per: usize) -> Result<(), String> {
        for (k, &x) in states.iter().enumerate() {
            let rotor = k / per.max(1);
            let bound = self.rotors[rotor.min(MAX_ROTORS - 1)].inflow;
            let inside = x.abs() <= bound; // false for NaN
            if !inside {
                return Err(format!(
                    "inflow state {} of rotor {} is {x:e}, outside the physical envelope |λ| ≤ {bound:.3}",
                    k % per.max(1) + 1,
                    rotor + 1
                ));
            }
        }
        Ok(())
    }

    /// The first output outside its bound or not finite, as a message.
    pub fn check_outputs(&self, o: &SimulationOutputs) -> Result<(), String> {
        // Every step checks its outputs: test them all at once without names, and word the
        // reason (the first output refused) only when one is.
        if self.outputs_inside(o) {
            Ok(())
        } else {
            self.first_output_outside(o)
        }
    }

    /// Whether every output passes [`Self::first_output_outside`]'s checks (non-short-circuit
    /// `&`, so the compares do not branch).
    fn outputs_inside(&self, o: &SimulationOutputs) -> bool {
        let within = |value: f64, bound: f64| value.abs() <= bound; // false for NaN
        let first = &self.rotors[0];
        let total_moment: f64 = self.rotors.iter().map(|r| r.moment).sum();
        let collective = COLLECTIVE.0.abs().max(COLLECTIVE.1);
        let mut inside = within(o.power, self.engine_power)
            & within(o.power_induced, self.rotor_power)
            & within(o.power_profile, self.rotor_power)
            & within(o.power_tail_rotor, self.tail_rotor_power)
            & within(o.power_losses, self.engine_power)
            & within(o.torque, total_moment)
            & within(o.thrust, self.thrust)
            & within(o.lambda0, first.inflow)
            & within(o.lambda_s, first.inflow)
            & within(o.lambda_c, first.inflow)
            & within(o.induced_velocity, first.velocity)
            & within(o.thrust_coefficient, first.coefficient)
            & within(o.power_coefficient, first.coefficient)
            & within(o.vertical_acceleration, self.vertical_acceleration)
            & within(o.hub_roll_moment, total_moment)
            & within(o.hub_pitch_moment, total_moment)
            & within(o.collective_used, collective)
            & o.figure_of_merit.is_finite()
            & o.air_density.is_finite()
            & o.climb_rate.is_finite()
            & o.height_above_ground.is_finite()
            & (o.rotors.len() == self.rotor_count);
        for (r, b) in o.rotors.iter().zip(&self.rotors) {
            inside &= within(r.thrust, b.thrust)
                & within(r.power, b.power)
                & within(r.torque, b.moment)
                & within(r.lambda0, b.inflow)
                & within(r.lambda_s, b.inflow)
                & within(r.lambda_c, b.inflow)
                & within(r.hub_roll_moment, b.moment)
                & within(r.hub_pitch_moment, b.moment);
        }
        inside
    }

    /// The checks of [`Self::check_outputs`] one at a time, naming the first output refused.
    fn first_output_outside(&self, o: &SimulationOutputs) -> Result<(), String> {
        let first = &self.rotors[0];
        let bounded = [
            ("power", o.power, self.engine_power),
            ("power_induced", o.power_induced, self.rotor_power),
            ("power_profile", o.power_profile, self.rotor_power),
            (
                "power_tail_rotor",
                o.power_tail_rotor,
                self.tail_rotor_power,
            ),
            ("power_losses", o.power_losses, self.engine_power),
            (
                "torque",
                o.torque,
                self.rotors.iter().map(|r| r.moment).sum(),
            ),
            ("thrust", o.thrust, self.thrust),
            ("lambda0", o.lambda0, first.inflow),
            ("lambda_s", o.lambda_s, first.inflow),
            ("lambda_c", o.lambda_c, first.inflow),
            ("induced_velocity", o.induced_velocity, first.velocity),
            (
                "thrust_coefficient",
                o.thrust_coefficient,
                first.coefficient,
            ),
            ("power_coefficient", o.power_coefficient, first.coefficient),
            (
                "vertical_acceleration",
                o.vertical_acceleration,
                self.vertical_acceleration,
            ),
        ];
        let total_moment: f64 = self.rotors.iter().map(|r| r.moment).sum();
        let unbounded_but_finite = [
            ("figure_of_merit", o.figure_of_merit),
            ("air_density", o.air_density),
            ("heave.climb_rate", o.climb_rate),
            ("heave.height_above_ground", o.height_above_ground),
        ];
        let collective = COLLECTIVE.0.abs().max(COLLECTIVE.1);
        for (name, value, bound) in bounded.into_iter().chain([
            ("hub_roll_moment", o.hub_roll_moment, total_moment),
            ("hub_pitch_moment", o.hub_pitch_moment, total_moment),
            ("collective_used", o.collective_used, collective),
            ("power_parasite", o.power_parasite, self.rotor_power),
            // No trim or cyclic input tilts anything beyond a right angle.
            ("cyclic_lateral_used", o.cyclic_lateral_used, RIGHT_ANGLE),
            (
                "cyclic_longitudinal_used",
                o.cyclic_longitudinal_used,
                RIGHT_ANGLE,
            ),
            ("pitch_attitude", o.pitch_attitude, RIGHT_ANGLE),
            ("roll_attitude", o.roll_attitude, RIGHT_ANGLE),
        ]) {
            let inside = value.abs() <= bound; // false for NaN
            if !inside {
                return Err(outside(name, value, bound));
            }
        }
        for (name, value) in unbounded_but_finite {
            if !value.is_finite() {
                return Err(format!("{name} is {value}, not finite"));
            }
        }
        if o.rotors.len() != self.rotor_count {
            return Err(format!(
                "{} rotor outputs for {} rotors",
                o.rotors.len(),
                self.rotor_count
            ));
        }
        for (i, (r, b)) in o.rotors.iter().zip(&self.rotors).enumerate() {
            for (name, value, bound) in [
                ("thrust", r.thrust, b.thrust),
                ("power", r.power, b.power),
                ("torque", r.torque, b.moment),
                ("lambda0", r.lambda0, b.inflow),
                ("lambda_s", r.lambda_s, b.inflow),
                ("lambda_c", r.lambda_c, b.inflow),
                ("hub_roll_moment", r.hub_roll_moment, b.moment),
                ("hub_pitch_moment", r.hub_pitch_moment, b.moment),
            ] {
                let inside = value.abs() <= bound; // false for NaN
                if !inside {
                    return Err(outside(&format!("rotor[{}].{name}", i + 1), value, bound));
                }
            }
        }
        Ok(())
    }
}

/// Bounds of rotor `i` for a fastest-section speed ratio `speed` = U/ΩR.
fn bounds(
    model: &Rotorcraft,
    i: usize,
    speed: f64,
    thrust_unit: f64,
    tip_speed: f64,
) -> RotorBounds {
    let coefficient = 0.5 * FORCE_COEFFICIENT * model.solidity(i) * speed * speed;
    let thrust = coefficient * thrust_unit;
    RotorBounds {
        coefficient,
        thrust,
        power: thrust * tip_speed,
        moment: thrust * model.radius(i),
        inflow: speed,
        velocity: speed * tip_speed,
    }
}

fn outside(name: &str, value: f64, bound: f64) -> String {
    if value.is_finite() {
        format!("{name} = {value:e} is outside the physical envelope ±{bound:e}")
    } else {
        format!("{name} is {value}, not finite")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference_data::{DRAGON50_TOML, T625_CLASS_TOML};
    use crate::simulation::{Simulation, SimulationInputs};

    fn fields(e: &Envelope) -> Vec<f64> {
        let mut v = vec![
            e.thrust,
            e.rotor_power,
            e.tail_rotor_power,
            e.engine_power,
            e.vertical_acceleration,
        ];
        for r in &e.rotors[..e.rotor_count] {
            v.extend([
                r.coefficient,
                r.thrust,
                r.power,
                r.moment,
                r.inflow,
                r.velocity,
            ]);
        }
        v
    }

    /// What a restored state is checked against holds whatever accepted inputs are set: every
    /// step's envelope lies inside the outer one (corners of the input box and random points,
    /// with the tail rotor and drivetrain effects on).
    #[test]
    fn every_step_envelope_lies_inside_the_outer_envelope() {
        for toml in [DRAGON50_TOML, T625_CLASS_TOML] {
            let mut sim = Simulation::from_toml_str(toml, None).unwrap();
            for effect in ["tail_rotor", "drivetrain_losses", "download"] {
                sim.set_effect_enabled(effect, true).unwrap();
            }
            let limits = *sim.limits();
            let outer = fields(&Envelope::outer(sim.model(), &limits));
            let mut state = 0x2545_f491_4f6c_dd1du64;
            let mut unit = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            for case in 0..2000 {
                let values: [f64; 10] = std::array::from_fn(|i| {
                    let r = limits.range(i);
                    let u = if case < 1024 {
                        ((case >> i) & 1) as f64 // the corners
                    } else {
                        unit()
                    };
                    r.min + u * (r.max - r.min)
                });
                let inputs = SimulationInputs::from_array(values);
                let air = AirState::isa(
                    inputs.pressure_altitude,
                    Some(inputs.outside_air_temperature),
                )
                .unwrap();
                let condition = crate::model::FlightCondition {
                    air,
                    weight: inputs.weight,
                    rotor_speed: Some(inputs.rotor_speed),
                    wheel_height: Some(inputs.height_above_ground),
                    climb_rate: inputs.climb_rate,
                    airspeed: inputs.airspeed,
                };
                let op = sim.model().operating_point(&condition).unwrap();
                let at = fields(&Envelope::at(sim.model(), &op, inputs.weight));
                for (k, (a, o)) in at.iter().zip(&outer).enumerate() {
                    assert!(a <= o, "field {k}: {a:e} > outer {o:e} at {inputs:?}");
                }
            }
        }
    }

    /// The envelope is a bound on nonsense, not on flight: a trimmed hover uses a small part of
    /// it (thrust under a tenth, power under a hundredth of the bound).
    #[test]
    fn trimmed_flight_is_far_inside_the_envelope() {
        for toml in [DRAGON50_TOML, T625_CLASS_TOML] {
            for airspeed in [0.0, 30.0] {
                let mut sim = Simulation::from_toml_str(toml, None).unwrap();
                let mut options = sim.options().clone();
                options.trim_collective = true;
                sim.set_options(options).unwrap();
                let mut inputs = *sim.inputs();
                inputs.airspeed = airspeed;
                sim.set_inputs(inputs);
                sim.initialize().unwrap();
                let air = AirState::isa(0.0, Some(288.15)).unwrap();
                let condition = crate::model::FlightCondition {
                    air,
                    weight: inputs.weight,
                    rotor_speed: Some(inputs.rotor_speed),
                    wheel_height: Some(inputs.height_above_ground),
                    climb_rate: 0.0,
                    airspeed,
                };
                let op = sim.model().operating_point(&condition).unwrap();
                let envelope = Envelope::at(sim.model(), &op, inputs.weight);
                let o = sim.outputs();
                assert!(
                    o.thrust.abs() < 0.1 * envelope.thrust,
                    "{} vs {}",
                    o.thrust,
                    envelope.thrust
                );
                assert!(
                    o.power.abs() < 0.05 * envelope.engine_power,
                    "{} vs {}",
                    o.power,
                    envelope.engine_power
                );
                envelope.check_outputs(o).unwrap();
            }
        }
    }
}
