//! Profiling driver for the Dragon 50 CMTSVT hover trim (rigid hub, or with flapping given
//! `flap`): one trim in units of one full-grid evaluation (one sweep per rotor), a ratio that
//! stays meaningful on a loaded machine.
use rotorfmu::aircraft::Aircraft;
use rotorfmu::model::{Controls, FlightCondition, Rotorcraft};
use rotorfmu::reference_data::DRAGON50_TOML;
use rotorfmu::rotor::RotorLoads;
use rotorfmu::trim::trim;
use std::time::Instant;

fn main() {
    let flapping = std::env::args().nth(1).is_some_and(|a| a == "flap");
    let mut aircraft = Aircraft::from_toml_str(DRAGON50_TOML).unwrap();
    let interference = aircraft.effects.get_mut("rotor_interference").unwrap();
    interference.model = Some("cmtsvt".into());
    aircraft.model.flapping = Some(flapping);
    let model = Rotorcraft::new(aircraft).unwrap();
    let condition = FlightCondition::hover_sea_level(70.0);
    let trimmed = trim(&model, &condition).unwrap();
    let n = 400;
    let start = Instant::now();
    for _ in 0..n {
        std::hint::black_box(trim(&model, std::hint::black_box(&condition)).unwrap());
    }
    let per_trim = start.elapsed().as_secs_f64() / n as f64;
    let op = model.operating_point(&condition).unwrap();
    let controls = Controls {
        collective: trimmed.collective,
        ..Default::default()
    };
    let mut loads = vec![RotorLoads::default(); model.rotor_count()];
    let mut residual = vec![0.0; model.state_count()];
    let m = 4000;
    let start = Instant::now();
    for _ in 0..m {
        model.steady_residual(
            &op,
            &controls,
            std::hint::black_box(&trimmed.states),
            &mut loads,
            &mut residual,
        );
    }
    let per_residual = start.elapsed().as_secs_f64() / m as f64;
    // One sweep per rotor: the flap angles held at the trimmed ones.
    let mut held = [[0.0; 3]; 2];
    for (h, r) in held.iter_mut().zip(&trimmed.loads.rotors) {
        *h = r.coefficients.flapping;
    }
    let start = Instant::now();
    for _ in 0..m {
        model.steady_residual_at_flapping(
            &op,
            &controls,
            std::hint::black_box(&trimmed.states),
            Some(&held),
            &mut loads,
            &mut residual,
        );
    }
    let per_sweep = start.elapsed().as_secs_f64() / m as f64;
    println!(
        "trim {:.1} µs = {:.1} full-grid evaluations of {:.2} µs (one with the flap balance solved: {:.2} µs); Newton iterations {}",
        per_trim * 1e6,
        per_trim / per_sweep,
        per_sweep * 1e6,
        per_residual * 1e6,
        trimmed.iterations
    );
}
