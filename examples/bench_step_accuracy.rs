//! What the time integrator changes in the FMU's outputs, and what a step costs: 1 ms steps over
//! Dragon 50 and T625-class trajectories (hover and forward flight; inputs held, stepped, and
//! changed every step), each output written to a CSV or compared with one written before.
//!
//!     cargo run --release --example bench_step_accuracy -- record before.csv
//!     cargo run --release --example bench_step_accuracy -- compare before.csv
//!
//! `compare` prints, per trajectory and output, the largest difference over the run relative to
//! the largest magnitude of that output in the run (so near-zero outputs such as hover λs do
//! not blow up), the blade-element work per step ([`rotorfmu::rotor::work`] units) and h·|λ_max|,
//! the 1 ms step times the fastest inflow mode at the start.
use rotorfmu::atmosphere::{AirState, STANDARD_GRAVITY};
use rotorfmu::model::FlightCondition;
use rotorfmu::reference_data::{DRAGON50_TOML, T625_CLASS_TOML};
use rotorfmu::simulation::{Simulation, SimulationOutputs};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Outputs recorded at every step.
const OUTPUTS: [&str; 8] = [
    "power",
    "torque",
    "thrust",
    "lambda0",
    "lambda_s",
    "lambda_c",
    "hub_roll_moment",
    "hub_pitch_moment",
];

fn values(out: &SimulationOutputs) -> [f64; 8] {
    [
        out.power,
        out.torque,
        out.thrust,
        out.lambda0,
        out.lambda_s,
        out.lambda_c,
        out.hub_roll_moment,
        out.hub_pitch_moment,
    ]
}

/// How the inputs move during a run.
#[derive(Clone, Copy)]
enum Inputs {
    /// Held at the steady start.
    Held,
    /// Collective +1° at t = 0, then held.
    CollectiveStep,
    /// Changed every step: collective ±0.5° at 3 Hz, rotor speed ±1 % at 1.7 Hz, weight ±2 %
    /// at 0.9 Hz.
    EveryStep,
}

struct Trajectory {
    name: &'static str,
    toml: &'static str,
    mass: f64,
    airspeed: f64,
    inputs: Inputs,
    steps: usize,
}

const TRAJECTORIES: [Trajectory; 8] = [
    Trajectory {
        name: "dragon50_hover_held",
        toml: DRAGON50_TOML,
        mass: 70.0,
        airspeed: 0.0,
        inputs: Inputs::Held,
        steps: 1000,
    },
    Trajectory {
        name: "dragon50_hover_collective_step",
        toml: DRAGON50_TOML,
        mass: 70.0,
        airspeed: 0.0,
        inputs: Inputs::CollectiveStep,
        steps: 1000,
    },
    Trajectory {
        name: "dragon50_hover_every_step",
        toml: DRAGON50_TOML,
        mass: 70.0,
        airspeed: 0.0,
        inputs: Inputs::EveryStep,
        steps: 2000,
    },
    Trajectory {
        name: "dragon50_20mps_every_step",
        toml: DRAGON50_TOML,
        mass: 70.0,
        airspeed: 20.0,
        inputs: Inputs::EveryStep,
        steps: 500,
    },
    Trajectory {
        name: "t625_hover_collective_step",
        toml: T625_CLASS_TOML,
        mass: 5500.0,
        airspeed: 0.0,
        inputs: Inputs::CollectiveStep,
        steps: 1000,
    },
    Trajectory {
        name: "t625_hover_every_step",
        toml: T625_CLASS_TOML,
        mass: 5500.0,
        airspeed: 0.0,
        inputs: Inputs::EveryStep,
        steps: 2000,
    },
    Trajectory {
        name: "t625_40mps_collective_step",
        toml: T625_CLASS_TOML,
        mass: 5500.0,
        airspeed: 40.0,
        inputs: Inputs::CollectiveStep,
        steps: 500,
    },
    Trajectory {
        name: "t625_40mps_every_step",
        toml: T625_CLASS_TOML,
        mass: 5500.0,
        airspeed: 40.0,
        inputs: Inputs::EveryStep,
        steps: 500,
    },
];

/// h·|λ_max| of a 1 ms step at the simulation's inputs and states (fastest inflow mode).
fn step_stiffness(sim: &Simulation) -> f64 {
    let i = sim.inputs();
    let condition = FlightCondition {
        air: AirState::isa(i.pressure_altitude, Some(i.outside_air_temperature)).unwrap(),
        weight: i.weight,
        rotor_speed: Some(i.rotor_speed),
        wheel_height: Some(i.height_above_ground),
        climb_rate: i.climb_rate,
        airspeed: i.airspeed,
    };
    let op = sim.model().operating_point(&condition).unwrap();
    let states = &sim.state_vector()[4..];
    1e-3 * sim.model().fastest_rate(&op, states)
}

/// Steady start at the trajectory's airspeed (collective trimmed to the weight), then `steps`
/// steps of 1 ms; returns every step's outputs, the median work per step and h·|λ_max| at the
/// start.
fn run(t: &Trajectory) -> (Vec<[f64; 8]>, u64, f64) {
    let mut sim = Simulation::from_toml_str(t.toml, None).unwrap();
    let mut options = sim.options().clone();
    options.trim_collective = true;
    sim.set_options(options.clone()).unwrap();
    let mut inputs = *sim.inputs();
    inputs.weight = t.mass * STANDARD_GRAVITY;
    inputs.airspeed = t.airspeed;
    sim.set_inputs(inputs);
    sim.initialize().unwrap();
    options.trim_collective = false;
    inputs.collective = sim.outputs().collective_used;
    sim.set_options(options).unwrap();
    sim.set_inputs(inputs);
    let start = inputs;
    let stiffness = step_stiffness(&sim);
    let mut rows = Vec::with_capacity(t.steps);
    let mut work = Vec::with_capacity(t.steps);
    for step in 0..t.steps {
        let time = step as f64 * 1e-3;
        let two_pi = 2.0 * std::f64::consts::PI;
        match t.inputs {
            Inputs::Held => {}
            Inputs::CollectiveStep => inputs.collective = start.collective + 1f64.to_radians(),
            Inputs::EveryStep => {
                inputs.collective =
                    start.collective + 0.5f64.to_radians() * (two_pi * 3.0 * time).sin();
                inputs.rotor_speed = start.rotor_speed * (1.0 + 0.01 * (two_pi * 1.7 * time).sin());
                inputs.weight = start.weight * (1.0 + 0.02 * (two_pi * 0.9 * time).sin());
            }
        }
        sim.set_inputs(inputs);
        sim.step(1e-3)
            .unwrap_or_else(|e| panic!("{} step {step}: {e}", t.name));
        rows.push(values(sim.outputs()));
        work.push(sim.last_call_work());
    }
    work.sort_unstable();
    (rows, work[work.len() / 2], stiffness)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: bench_step_accuracy record|compare FILE.csv";
    let (mode, path) = match (args.get(1), args.get(2)) {
        (Some(m), Some(p)) if m == "record" || m == "compare" => (m.as_str(), p.as_str()),
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    let runs: Vec<_> = TRAJECTORIES.iter().map(|t| (t.name, run(t))).collect();
    if mode == "record" {
        let mut csv = format!("trajectory,step,{}\n", OUTPUTS.join(","));
        for (name, (rows, ..)) in &runs {
            for (step, row) in rows.iter().enumerate() {
                let cells: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
                writeln!(csv, "{name},{step},{}", cells.join(",")).unwrap();
            }
        }
        std::fs::write(path, csv).unwrap_or_else(|e| panic!("{path}: {e}"));
        for (name, (_, work, stiffness)) in &runs {
            println!("{name}: median work per step {work}, h|λ_max| {stiffness:.3}");
        }
        return;
    }
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut before: BTreeMap<String, Vec<Vec<f64>>> = BTreeMap::new();
    for (number, line) in text.lines().enumerate().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        let row = cells[2..]
            .iter()
            .map(|c| {
                c.parse()
                    .unwrap_or_else(|e| panic!("{path}:{}: {e}", number + 1))
            })
            .collect();
        before.entry(cells[0].to_string()).or_default().push(row);
    }
    println!(
        "largest difference over each run / largest |value| in the run (before = {path})\n\
         {:<32} {:>6} {:>6} {}",
        "trajectory",
        "work",
        "h|λ|",
        OUTPUTS.map(|o| format!("{o:>17}")).join("")
    );
    let mut worst = [0.0f64; 8];
    for (name, (rows, work, stiffness)) in &runs {
        let old = &before[*name];
        let mut cells = String::new();
        for (j, worst) in worst.iter_mut().enumerate() {
            let scale = old.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
            let diff = rows
                .iter()
                .zip(old)
                .map(|(a, b)| (a[j] - b[j]).abs())
                .fold(0.0, f64::max);
            // An output that is round-off around zero (the twin rotors' summed roll moment in
            // forward flight, ~1e-14 N m) has no size to compare with: its absolute difference
            // is shown, marked "abs".
            if scale > 1e-9 {
                let relative = diff / scale;
                *worst = worst.max(relative);
                write!(cells, " {relative:>16.2e}").unwrap();
            } else {
                write!(cells, " {:>16}", format!("{diff:.1e} abs")).unwrap();
            }
        }
        println!("{name:<32} {work:>6} {stiffness:>6.3}{cells}");
    }
    println!(
        "{:<32} {:>6} {:>6}{}",
        "largest",
        "",
        "",
        worst.map(|w| format!(" {w:>16.2e}")).join("")
    );
}
