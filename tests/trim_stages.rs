//! Trim's speed-ups change how the answer is found, not the answer: the coarse-twin first stage
//! and the flap angles solved as joint unknowns must land where the plain full-grid Newton and the
//! inner flap-balance solve put the trim.

use rotorfmu::aircraft::Aircraft;
use rotorfmu::model::{Controls, FlightCondition, MAX_ROTORS, Rotorcraft};
use rotorfmu::reference_data::{DRAGON50_TOML, T625_CLASS_TOML};
use rotorfmu::rotor::RotorLoads;
use rotorfmu::trim::{TrimProblem, TrimResult, newton, trim};

fn dragon50_cmtsvt(flapping: bool) -> Rotorcraft {
    let mut aircraft = Aircraft::from_toml_str(DRAGON50_TOML).unwrap();
    aircraft
        .effects
        .get_mut("rotor_interference")
        .unwrap()
        .model = Some("cmtsvt".into());
    aircraft.model.flapping = Some(flapping);
    Rotorcraft::new(aircraft).unwrap()
}

fn t625_flapping() -> Rotorcraft {
    let mut aircraft = Aircraft::from_toml_str(T625_CLASS_TOML).unwrap();
    aircraft.model.flapping = Some(true);
    Rotorcraft::new(aircraft).unwrap()
}

/// The trim checked against the model's own inner-solve formulation, and against a plain
/// full-grid Newton from the cold start (no coarse stage).
fn check(model: &Rotorcraft, condition: &FlightCondition) -> TrimResult {
    let trimmed = trim(model, condition).unwrap();
    let op = model.operating_point(condition).unwrap();
    let controls = Controls {
        collective: trimmed.collective,
        ..Default::default()
    };
    // Inner flap-balance solve at the trimmed collective and states: steady and in balance.
    let mut loads = vec![RotorLoads::default(); model.rotor_count()];
    let mut residual = vec![0.0; model.state_count()];
    model.steady_residual(&op, &controls, &trimmed.states, &mut loads, &mut residual);
    let worst = residual.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    assert!(worst < 1e-10, "inflow residual {worst:e}: {residual:?}");
    let force = model.vertical_force(&op, &loads);
    assert!(
        ((force - op.required_lift) / op.required_lift).abs() < 1e-10,
        "{force} vs {}",
        op.required_lift
    );
    let solved = model.aircraft_loads(&op, &controls, &trimmed.states);
    for (held, inner) in trimmed.loads.rotors.iter().zip(&solved.rotors) {
        for h in 0..3 {
            let (a, b) = (
                held.coefficients.flapping[h],
                inner.coefficients.flapping[h],
            );
            assert!((a - b).abs() < 1e-10, "flapping {h}: trim {a} vs solve {b}");
        }
    }
    assert!(((trimmed.power() - solved.engine_power) / solved.engine_power).abs() < 1e-10);
    // The plain full-grid Newton from the cold start finds the same trim.
    let problem = TrimProblem::new(model, &op);
    let start = problem.pack(
        model.collective_guess(&op),
        &model.momentum_states(&op),
        &[[0.0; 3]; MAX_ROTORS],
    );
    let plain = newton::solve_joint(&problem, start, None).unwrap();
    let mut states = vec![0.0; model.state_count()];
    let mut flapping = [[0.0; 3]; MAX_ROTORS];
    let collective = problem.unpack(&plain.unknowns, &mut states, &mut flapping);
    assert!(
        (collective - trimmed.collective).abs() < 1e-11,
        "{collective} vs {}",
        trimmed.collective
    );
    for (a, b) in states.iter().zip(&trimmed.states) {
        assert!((a - b).abs() < 1e-11, "{states:?} vs {:?}", trimmed.states);
    }
    trimmed
}

#[test]
fn coupled_twin_rotor_hover_trims_agree_with_the_inner_flap_solve_and_the_plain_newton() {
    for flapping in [false, true] {
        let model = dragon50_cmtsvt(flapping);
        assert!(
            model.coarse_twin().is_some(),
            "Dragon 50 has 24 azimuth stations"
        );
        for mass in [60.0, 70.0, 80.0] {
            let trimmed = check(&model, &FlightCondition::hover_sea_level(mass));
            let roll = trimmed.loads.rotors[0].hub_roll_moment;
            eprintln!(
                "flapping {flapping}, {mass} kg: collective {:.5} rad, roll moment {roll:.3} N m, {} full-grid Newton iterations",
                trimmed.collective, trimmed.iterations
            );
            // CMTSVT's lateral gradient flaps the discs: a hub moment with flapping on.
            assert!(!flapping || roll.abs() > 0.1, "{roll}");
        }
    }
}

#[test]
fn flapping_single_rotor_in_forward_flight_trims_to_the_same_answer() {
    let model = t625_flapping();
    for airspeed in [10.0, 30.0] {
        let mut condition = FlightCondition::hover_sea_level(5500.0);
        condition.airspeed = airspeed;
        let trimmed = check(&model, &condition);
        let beta = trimmed.loads.rotors[0].coefficients.flapping;
        eprintln!("{airspeed} m/s: β = {beta:?}");
        // Without cyclic the disc flaps back: with β = β0 + β1c cos ψ and ψ = 0 aft, the blade is
        // low over the tail, β1c < 0; coning is up.
        assert!(beta[0] > 0.0 && beta[1] < 0.0, "{beta:?}");
    }
}

#[test]
fn staged_trims_across_speed_and_weight_converge_or_fail_with_a_typed_error() {
    // Every speed of the single rotor with flapping (joint flap unknowns, coarse twin) converges
    // to the same answer as the plain Newton; weights beyond the twin rotor's capability end in
    // InsufficientThrust, not a panic or a silent wrong trim.
    let model = t625_flapping();
    for airspeed in [0.0, 5.0, 20.0, 40.0, 60.0] {
        let mut condition = FlightCondition::hover_sea_level(5500.0);
        condition.airspeed = airspeed;
        check(&model, &condition);
    }
    let model = dragon50_cmtsvt(true);
    match trim(&model, &FlightCondition::hover_sea_level(400.0)) {
        Err(rotorfmu::trim::TrimError::InsufficientThrust {
            required,
            available,
        }) => assert!(available < required, "{available} vs {required}"),
        other => panic!("400 kg on the Dragon 50: {other:?}"),
    }
}
