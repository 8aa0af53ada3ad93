//! Runs call sequences against the FMUs and checks, after every call, what the FMU promises
//! (FMU.md): the state machine (an illegal call is Error and changes nothing), declared ranges
//! are accepted ranges, every value read after OK or Discard is finite, outputs under OK lie in
//! the physical envelope, a Discard keeps the last good outputs, an own saved state always
//! restores with the outputs it was saved with, a corrupt state is refused, a failed restore
//! changes nothing, no panic reaches the logger and no call hangs.

use std::collections::HashMap;
use std::ffi::c_int;
use std::time::Instant;

use rotorfmu::atmosphere::AirState;
use rotorfmu::fmi2::variables::{BaseType, Causality, SetPhase, Value, Variable};
use rotorfmu::model::FlightCondition;
use rotorfmu::simulation::{
    Envelope, RotorOutputs, Simulation, SimulationInputs, SimulationOptions, SimulationOutputs,
};

use super::api::{self, Creation, Fmu, Instance, State};
use super::sequence::{At, Mutation, Op, Rng};

/// A call longer than this is a failure (a hang); calls over one second are counted.
pub const HANG_SECONDS: f64 = 10.0;
/// Instances per sequence and FMU states per instance.
pub const SLOTS: usize = 3;
pub const SAVED: usize = 4;

const FIRST_INPUT: u32 = 1;
const FIRST_OUTPUT: u32 = 300;
const OUTPUT_COUNT: u32 = SimulationOutputs::SCALARS as u32;
const FIRST_ROTOR_OUTPUT: u32 = 400;

/// The instance states of FMI 2.0 co-simulation this FMU goes through.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// What a call may be made in (FMU.md, `state_machine.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Call {
    Setup,
    EnterInit,
    ExitInit,
    Terminate,
    GetValues,
    SetValues,
    DoStep,
}

fn allowed(call: Call, phase: Phase) -> bool {
    use Phase::*;
    match call {
        Call::Setup | Call::EnterInit => phase == Instantiated,
        Call::ExitInit => phase == Initialization,
        Call::Terminate => matches!(phase, StepComplete | StepFailed),
        Call::GetValues => phase != Instantiated,
        Call::SetValues => matches!(phase, Instantiated | Initialization | StepComplete),
        Call::DoStep => phase == StepComplete,
    }
}

/// A failed check: what kind, the details, and after which operation.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub kind: String,
    pub detail: String,
    pub op: usize,
}

/// Counts over a campaign.
#[derive(Debug, Clone, Default)]
pub struct Stats {
    pub sequences: u64,
    pub operations: u64,
    pub calls: u64,
    pub ok_steps: u64,
    pub discards: u64,
    pub restores: u64,
    pub crafted_refused: u64,
    pub crafted_accepted: u64,
    pub init_errors: u64,
    pub nonfinite_reads: u64,
    pub outside_envelope: u64,
    pub calls_over_one_second: u64,
    pub max_call_seconds: f64,
    pub max_call: String,
    /// The same by this thread's CPU time (what the call cost, whatever else the machine ran).
    pub cpu_over_one_second: u64,
    pub max_cpu_seconds: f64,
}

impl Stats {
    pub fn merge(&mut self, other: &Stats) {
        self.sequences += other.sequences;
        self.operations += other.operations;
        self.calls += other.calls;
        self.ok_steps += other.ok_steps;
        self.discards += other.discards;
        self.restores += other.restores;
        self.crafted_refused += other.crafted_refused;
        self.crafted_accepted += other.crafted_accepted;
        self.init_errors += other.init_errors;
        self.nonfinite_reads += other.nonfinite_reads;
        self.outside_envelope += other.outside_envelope;
        self.calls_over_one_second += other.calls_over_one_second;
        self.cpu_over_one_second += other.cpu_over_one_second;
        self.max_cpu_seconds = self.max_cpu_seconds.max(other.max_cpu_seconds);
        if other.max_call_seconds > self.max_call_seconds {
            self.max_call_seconds = other.max_call_seconds;
            self.max_call = other.max_call.clone();
        }
    }
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} sequences, {} operations, {} FMI calls; {} OK steps, {} Discards, {} own-state \
             restores, crafted states {} refused / {} accepted, {} initialization errors; \
             non-finite reads {}, outputs outside the envelope under OK {}, calls over 1 s {} \
             (longest {:.3} s: {}), over 1 s of CPU {} (most {:.3} s)",
            self.sequences,
            self.operations,
            self.calls,
            self.ok_steps,
            self.discards,
            self.restores,
            self.crafted_refused,
            self.crafted_accepted,
            self.init_errors,
            self.nonfinite_reads,
            self.outside_envelope,
            self.calls_over_one_second,
            self.max_call_seconds,
            self.max_call,
            self.cpu_over_one_second,
            self.max_cpu_seconds
        )
    }
}

/// A saved FMU state and what the harness knew when it was saved.
struct Saved {
    state: State,
    phase: Phase,
    time: f64,
    inputs: [f64; SimulationInputs::COUNT],
    outputs: Option<Vec<u64>>,
}

/// One instance and the harness's picture of it.
struct Slot {
    fmu: usize,
    instance: Instance,
    phase: Phase,
    time: f64,
    inputs: [f64; SimulationInputs::COUNT],
    saved: Vec<Option<Saved>>,
}

/// The FMUs under test.
pub struct Campaign {
    pub fmus: Vec<Fmu>,
}

pub struct Runner<'a> {
    campaign: &'a Campaign,
    slots: Vec<Option<Slot>>,
    pub stats: Stats,
    /// Models for the envelope check, per FMU and parameter set.
    envelopes: HashMap<String, Simulation>,
    op_index: usize,
    /// The operation being run, for reports.
    current: String,
}

type Check = Result<(), (String, String)>;

fn fail(kind: &str, detail: String) -> Check {
    Err((kind.to_owned(), detail))
}

impl<'a> Runner<'a> {
    pub fn new(campaign: &'a Campaign) -> Runner<'a> {
        Runner {
            campaign,
            slots: (0..SLOTS).map(|_| None).collect(),
            stats: Stats::default(),
            envelopes: HashMap::new(),
            op_index: 0,
            current: String::new(),
        }
    }

    /// Runs a given sequence; the first failed check ends it.
    pub fn run(&mut self, ops: &[Op]) -> Result<(), Failure> {
        for (index, op) in ops.iter().enumerate() {
            self.op_index = index;
            self.execute(op).map_err(|(kind, detail)| Failure {
                kind,
                detail,
                op: index,
            })?;
        }
        self.finish();
        Ok(())
    }

    /// Generates and runs `count` operations from a seed; returns the operations run.
    pub fn run_generated(&mut self, seed: u64, count: usize) -> (Vec<Op>, Result<(), Failure>) {
        let mut rng = Rng::new(seed);
        let mut ops = Vec::with_capacity(count);
        for index in 0..count {
            let op = self.generate(&mut rng);
            ops.push(op.clone());
            self.op_index = index;
            if let Err((kind, detail)) = self.execute(&op) {
                return (
                    ops,
                    Err(Failure {
                        kind,
                        detail,
                        op: index,
                    }),
                );
            }
        }
        self.finish();
        (ops, Ok(()))
    }

    fn finish(&mut self) {
        self.stats.sequences += 1;
        for slot in &mut self.slots {
            *slot = None;
        }
    }

    /// Times one FMI call on an instance.
    fn call<T>(
        &mut self,
        slot: usize,
        what: &str,
        body: impl FnOnce(&Instance) -> T,
    ) -> Result<T, (String, String)> {
        let start = (Instant::now(), thread_cpu_seconds());
        let result = body(&self.slots[slot].as_ref().expect("occupied").instance);
        self.timed(what, start)?;
        Ok(result)
    }

    /// Counts a call that started at `start` (wall clock and this thread's CPU time); a hang
    /// is a failure.
    fn timed(&mut self, what: &str, start: (Instant, f64)) -> Check {
        let seconds = start.0.elapsed().as_secs_f64();
        let cpu = thread_cpu_seconds() - start.1;
        self.stats.calls += 1;
        if seconds > 1.0 {
            self.stats.calls_over_one_second += 1;
        }
        if cpu > 1.0 {
            self.stats.cpu_over_one_second += 1;
        }
        self.stats.max_cpu_seconds = self.stats.max_cpu_seconds.max(cpu);
        if seconds > self.stats.max_call_seconds {
            self.stats.max_call_seconds = seconds;
            self.stats.max_call = format!("{what} in `{}`", self.current);
        }
        if seconds > HANG_SECONDS {
            return fail("hang", format!("{what} took {seconds:.1} s"));
        }
        Ok(())
    }

    fn fmu(&self, slot: usize) -> &'a Fmu {
        &self.campaign.fmus[self.slots[slot].as_ref().expect("occupied").fmu]
    }

    /// Checks the status of a call on an instance against what it must be.
    fn expect(&self, slot: usize, what: &str, status: c_int, allowed: &[c_int]) -> Check {
        let s = self.slots[slot].as_ref().unwrap();
        if let Some(message) = s.instance.panic_message() {
            return fail("panic", format!("{what}: {message}"));
        }
        if !allowed.contains(&status) {
            let names: Vec<&str> = allowed.iter().map(|&a| api::status_name(a)).collect();
            return fail(
                &format!("status {what}"),
                format!(
                    "{what} in {:?} returned {}, expected {}: {}",
                    s.phase,
                    api::status_name(status),
                    names.join(" or "),
                    s.instance.last_message()
                ),
            );
        }
        if status == api::ERROR && s.instance.last_message().is_empty() {
            return fail(
                "silent-error",
                format!("{what} returned Error without a message"),
            );
        }
        Ok(())
    }

    /// A call out of order: must be Error, with the phase unchanged.
    fn illegal(&mut self, slot: usize, what: &str, status: c_int) -> Check {
        self.expect(slot, what, status, &[api::ERROR])?;
        let message = self.slots[slot].as_ref().unwrap().instance.last_message();
        if !message.contains("illegal call sequence") {
            return fail(
                "illegal-call-message",
                format!("{what} out of order logged {message:?}"),
            );
        }
        Ok(())
    }

    fn execute(&mut self, op: &Op) -> Check {
        self.stats.operations += 1;
        self.current = op.to_string();
        let slot = op.slot();
        if let Op::Instantiate { slot, fmu, how } = *op {
            return self.instantiate(slot, fmu, how);
        }
        if self.slots.get(slot).is_none_or(Option::is_none) {
            return Ok(()); // nothing there (a minimised sequence may refer to a freed slot)
        }
        let phase = self.slots[slot].as_ref().unwrap().phase;
        match op {
            Op::Instantiate { .. } => unreachable!(),
            Op::Free { .. } => {
                let s = self.slots[slot].take().unwrap();
                let start = (Instant::now(), thread_cpu_seconds());
                drop(s);
                self.timed("fmi2FreeInstance", start)
            }
            Op::Setup { start, stop, .. } => {
                let (start, stop) = (*start, *stop);
                let status = self.call(slot, "fmi2SetupExperiment", |i| {
                    i.setup_experiment(start, stop)
                })?;
                if !allowed(Call::Setup, phase) {
                    return self.illegal(slot, "fmi2SetupExperiment", status);
                }
                let valid = start.is_finite() && stop.is_none_or(|s| !s.is_nan() && s >= start);
                let expected = if valid { api::OK } else { api::ERROR };
                self.expect(slot, "fmi2SetupExperiment", status, &[expected])?;
                if valid {
                    self.slot(slot).time = start;
                }
                Ok(())
            }
            Op::EnterInit { .. } => {
                let status = self.call(slot, "fmi2EnterInitializationMode", |i| {
                    i.enter_initialization_mode()
                })?;
                if !allowed(Call::EnterInit, phase) {
                    return self.illegal(slot, "fmi2EnterInitializationMode", status);
                }
                self.expect(slot, "fmi2EnterInitializationMode", status, &[api::OK])?;
                self.slot(slot).phase = Phase::Initialization;
                Ok(())
            }
            Op::ExitInit { .. } => {
                let status = self.call(slot, "fmi2ExitInitializationMode", |i| {
                    i.exit_initialization_mode()
                })?;
                if !allowed(Call::ExitInit, phase) {
                    return self.illegal(slot, "fmi2ExitInitializationMode", status);
                }
                self.expect(
                    slot,
                    "fmi2ExitInitializationMode",
                    status,
                    &[api::OK, api::ERROR],
                )?;
                if status == api::OK {
                    self.slot(slot).phase = Phase::StepComplete;
                    self.read_outputs(slot, "after fmi2ExitInitializationMode", true)?;
                } else {
                    self.stats.init_errors += 1;
                    self.slot(slot).phase = Phase::Error;
                }
                Ok(())
            }
            Op::Terminate { .. } => {
                let status = self.call(slot, "fmi2Terminate", |i| i.terminate())?;
                if !allowed(Call::Terminate, phase) {
                    return self.illegal(slot, "fmi2Terminate", status);
                }
                self.expect(slot, "fmi2Terminate", status, &[api::OK])?;
                self.slot(slot).phase = Phase::Terminated;
                Ok(())
            }
            Op::Reset { .. } => {
                let status = self.call(slot, "fmi2Reset", |i| i.reset())?;
                self.expect(slot, "fmi2Reset", status, &[api::OK])?;
                let starts = start_inputs(self.fmu(slot));
                let s = self.slot(slot);
                s.phase = Phase::Instantiated;
                s.time = 0.0;
                s.inputs = starts;
                Ok(())
            }
            Op::CancelStep { .. } => {
                let status = self.call(slot, "fmi2CancelStep", |i| i.cancel_step())?;
                self.expect(slot, "fmi2CancelStep", status, &[api::ERROR])
            }
            Op::SetReal { refs, values, .. } => self.set_real(slot, refs, values),
            Op::SetInteger { refs, values, .. } => {
                self.set_discrete(slot, BaseType::Integer, refs, values)
            }
            Op::SetBoolean { refs, values, .. } => {
                self.set_discrete(slot, BaseType::Boolean, refs, values)
            }
            Op::GetReal { refs, .. } => {
                let mut values = vec![0.0; refs.len()];
                let status = self.call(slot, "fmi2GetReal", |i| i.get_real(refs, &mut values))?;
                if !allowed(Call::GetValues, phase) {
                    return self.illegal(slot, "fmi2GetReal", status);
                }
                let known = refs
                    .iter()
                    .all(|&r| self.fmu(slot).info.variable(r, BaseType::Real).is_some());
                let expected: &[c_int] = match (known, phase) {
                    (false, _) => &[api::ERROR],
                    (true, Phase::Initialization) => &[api::OK, api::ERROR],
                    (true, _) => &[api::OK],
                };
                self.expect(slot, "fmi2GetReal", status, expected)?;
                if status == api::OK
                    && let Some((r, v)) = refs.iter().zip(&values).find(|(_, v)| !v.is_finite())
                {
                    self.stats.nonfinite_reads += 1;
                    return fail(
                        "nonfinite-read",
                        format!("fmi2GetReal OK in {phase:?} but vr {r} = {v}"),
                    );
                }
                Ok(())
            }
            Op::GetInteger { refs, .. } => {
                let mut values = vec![0; refs.len()];
                let status =
                    self.call(slot, "fmi2GetInteger", |i| i.get_integer(refs, &mut values))?;
                if !allowed(Call::GetValues, phase) {
                    return self.illegal(slot, "fmi2GetInteger", status);
                }
                let info = &self.fmu(slot).info;
                let known = refs
                    .iter()
                    .all(|&r| info.variable(r, BaseType::Integer).is_some());
                self.expect(
                    slot,
                    "fmi2GetInteger",
                    status,
                    &[if known { api::OK } else { api::ERROR }],
                )?;
                if status == api::OK {
                    for (&r, &v) in refs.iter().zip(&values) {
                        let variable = info.variable(r, BaseType::Integer).unwrap();
                        if !integer_in_range(info, variable, v) {
                            return fail(
                                "integer-out-of-range",
                                format!(
                                    "fmi2GetInteger({}) = {v} outside its declared range",
                                    variable.name
                                ),
                            );
                        }
                    }
                }
                Ok(())
            }
            Op::ReadOutputs { .. } => {
                if !allowed(Call::GetValues, phase) {
                    let refs = output_refs(self.fmu(slot));
                    let mut values = vec![0.0; refs.len()];
                    let status =
                        self.call(slot, "fmi2GetReal", |i| i.get_real(&refs, &mut values))?;
                    return self.illegal(slot, "fmi2GetReal", status);
                }
                let in_init = phase == Phase::Initialization;
                self.read_outputs(slot, "fmi2GetReal(outputs)", !in_init)
                    .map(|_| ())
            }
            Op::DoStep { at, step, .. } => self.do_step(slot, *at, *step),
            Op::GetState { saved, .. } => self.get_state(slot, *saved),
            Op::SetState { saved, .. } => self.set_state(slot, *saved),
            Op::FreeState { saved, .. } => {
                let Some(mut entry) = self.slot(slot).saved.get_mut(*saved).and_then(Option::take)
                else {
                    return Ok(());
                };
                let status =
                    self.call(slot, "fmi2FreeFMUstate", |i| i.free_state(&mut entry.state))?;
                self.expect(slot, "fmi2FreeFMUstate", status, &[api::OK])?;
                if !entry.state.is_null() {
                    return fail(
                        "freestate-not-nulled",
                        "fmi2FreeFMUstate left the pointer".into(),
                    );
                }
                Ok(())
            }
            Op::RoundTrip {
                saved,
                into,
                mutation,
                ..
            } => self.round_trip(slot, *saved, *into, *mutation),
            Op::ReplayCheck { step, .. } => self.replay_check(slot, *step),
        }
    }

    fn inst(&self, slot: usize) -> &Instance {
        &self.slots[slot].as_ref().unwrap().instance
    }

    fn slot(&mut self, slot: usize) -> &mut Slot {
        self.slots[slot].as_mut().unwrap()
    }

    fn instantiate(&mut self, slot: usize, fmu: usize, how: u8) -> Check {
        if slot >= SLOTS || fmu >= self.campaign.fmus.len() {
            return Ok(());
        }
        self.slots[slot] = None;
        let creation = match how {
            1 => Creation::WrongGuid,
            2 => Creation::MissingResources,
            3 => Creation::MutatedResources,
            4 => Creation::ModelExchange,
            _ => Creation::Valid,
        };
        let campaign = self.campaign;
        let name = format!("fuzz{slot}");
        let start = (Instant::now(), thread_cpu_seconds());
        let instance = Instance::create(&campaign.fmus[fmu], &name, creation);
        self.timed("fmi2Instantiate", start)?;
        match (instance, creation) {
            (Some(instance), Creation::Valid) => {
                self.slots[slot] = Some(Slot {
                    fmu,
                    instance,
                    phase: Phase::Instantiated,
                    time: 0.0,
                    inputs: start_inputs(&campaign.fmus[fmu]),
                    saved: (0..SAVED).map(|_| None).collect(),
                });
                Ok(())
            }
            (None, Creation::Valid) => fail(
                "instantiate-refused-valid",
                campaign.fmus[fmu].label.to_string(),
            ),
            (Some(_), other) => fail("instantiate-accepted-invalid", format!("{other:?}")),
            (None, _) => Ok(()),
        }
    }

    fn set_real(&mut self, slot: usize, refs: &[u32], values: &[f64]) -> Check {
        let phase = self.slots[slot].as_ref().unwrap().phase;
        let status = self.call(slot, "fmi2SetReal", |i| i.set_real(refs, values))?;
        if !allowed(Call::SetValues, phase) {
            return self.illegal(slot, "fmi2SetReal", status);
        }
        let info = &self.fmu(slot).info;
        let mut all_valid = true;
        let mut only_inputs = true;
        for (&r, &v) in refs.iter().zip(values) {
            match info.variable(r, BaseType::Real) {
                Some(variable) if settable(variable, phase) && real_in_range(variable, v) => {
                    only_inputs &= variable.causality == Causality::Input;
                }
                _ => all_valid = false,
            }
        }
        let expected: &[c_int] = match (all_valid, only_inputs) {
            (false, _) => &[api::ERROR],
            (true, true) => &[api::OK],
            // An effect parameter in range can still make a model that does not build.
            (true, false) => &[api::OK, api::ERROR],
        };
        self.expect(slot, "fmi2SetReal", status, expected)?;
        if status == api::OK {
            let s = self.slot(slot);
            for (&r, &v) in refs.iter().zip(values) {
                if let Some(index) = r
                    .checked_sub(FIRST_INPUT)
                    .filter(|&i| (i as usize) < SimulationInputs::COUNT)
                {
                    s.inputs[index as usize] = v;
                }
            }
        }
        Ok(())
    }

    fn set_discrete(&mut self, slot: usize, base: BaseType, refs: &[u32], values: &[i32]) -> Check {
        let phase = self.slots[slot].as_ref().unwrap().phase;
        let (what, status) = match base {
            BaseType::Integer => (
                "fmi2SetInteger",
                self.call(slot, "fmi2SetInteger", |i| i.set_integer(refs, values))?,
            ),
            _ => (
                "fmi2SetBoolean",
                self.call(slot, "fmi2SetBoolean", |i| i.set_boolean(refs, values))?,
            ),
        };
        if !allowed(Call::SetValues, phase) {
            return self.illegal(slot, what, status);
        }
        let info = &self.fmu(slot).info;
        let all_valid = refs.iter().zip(values).all(|(&r, &v)| {
            info.variable(r, base).is_some_and(|variable| {
                settable(variable, phase)
                    && (base == BaseType::Boolean || integer_in_range(info, variable, v))
            })
        });
        let expected: &[c_int] = match (all_valid, base) {
            (false, _) => &[api::ERROR],
            (true, BaseType::Integer) => &[api::OK],
            // Switching an effect on can make a model that does not build (coupling and BEMT).
            (true, _) => &[api::OK, api::ERROR],
        };
        self.expect(slot, what, status, expected)
    }

    /// Reads every output; `must` = the read must succeed. Returns the values' bits.
    fn read_outputs(
        &mut self,
        slot: usize,
        what: &str,
        must: bool,
    ) -> Result<Option<Vec<u64>>, (String, String)> {
        let refs = output_refs(self.fmu(slot));
        let mut values = vec![0.0; refs.len()];
        let status = self.call(slot, "fmi2GetReal(outputs)", |i| {
            i.get_real(&refs, &mut values)
        })?;
        let allowed_statuses: &[c_int] = if must {
            &[api::OK]
        } else {
            &[api::OK, api::ERROR]
        };
        self.expect(slot, what, status, allowed_statuses)?;
        if status != api::OK {
            return Ok(None);
        }
        if let Some((r, v)) = refs.iter().zip(&values).find(|(_, v)| !v.is_finite()) {
            self.stats.nonfinite_reads += 1;
            let phase = self.slots[slot].as_ref().unwrap().phase;
            return Err((
                "nonfinite-read".into(),
                format!("{what} in {phase:?}: vr {r} = {v}"),
            ));
        }
        Ok(Some(values.iter().map(|v| v.to_bits()).collect()))
    }

    fn do_step(&mut self, slot: usize, at: At, step: f64) -> Check {
        let (phase, time) = {
            let s = self.slots[slot].as_ref().unwrap();
            (s.phase, s.time)
        };
        let point = match at {
            At::Now => time,
            At::Offset(offset) => time + offset,
        };
        let before = if allowed(Call::GetValues, phase) && phase != Phase::Initialization {
            self.read_outputs(slot, "fmi2GetReal(outputs) before fmi2DoStep", true)?
        } else {
            None
        };
        let status = self.call(slot, "fmi2DoStep", |i| i.do_step(point, step))?;
        if !allowed(Call::DoStep, phase) {
            return self.illegal(slot, "fmi2DoStep", status);
        }
        let good_step = step > 0.0 && step.is_finite();
        let good_point = (point - time).abs() <= 0.5e-9 * time.abs().max(1.0);
        let near_point = (point - time).abs() <= 2e-9 * time.abs().max(1.0); // false for NaN
        let bad_point = !near_point;
        let expected: &[c_int] = if !good_step || bad_point {
            &[api::ERROR]
        } else if good_point {
            &[api::OK, api::DISCARD]
        } else {
            &[api::OK, api::DISCARD, api::ERROR]
        };
        self.expect(slot, "fmi2DoStep", status, expected)?;
        match status {
            api::OK => {
                self.stats.ok_steps += 1;
                let s = self.slot(slot);
                s.time = point + step;
                let new_time = s.time;
                let outputs =
                    self.read_outputs(slot, "fmi2GetReal(outputs) after an OK step", true)?;
                let (status, last) =
                    self.call(slot, "fmi2GetRealStatus", |i| i.last_successful_time())?;
                self.expect(slot, "fmi2GetRealStatus", status, &[api::OK])?;
                if last.to_bits() != new_time.to_bits() {
                    return fail(
                        "last-successful-time",
                        format!("{last} after a step to {new_time}"),
                    );
                }
                self.check_envelope(slot, outputs.as_deref().unwrap())
            }
            api::DISCARD => {
                self.stats.discards += 1;
                self.slot(slot).phase = Phase::StepFailed;
                let after =
                    self.read_outputs(slot, "fmi2GetReal(outputs) after a Discard", true)?;
                if before.is_some() && after != before {
                    return fail(
                        "discard-changed-outputs",
                        "the outputs after a Discard are not the last good ones".into(),
                    );
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Outputs under OK inside the documented envelope, at the inputs the harness set and the
    /// parameters the FMU reports.
    fn check_envelope(&mut self, slot: usize, bits: &[u64]) -> Check {
        let fmu = self.fmu(slot);
        let (key, options, effects) = self.read_parameters(slot)?;
        let simulation = match self.envelopes.get(&key) {
            Some(simulation) => simulation,
            None => {
                // Effects first: the aircraft file's inflow model fits its own effects.
                let mut simulation = Simulation::from_toml_str(&fmu.aircraft_toml, None)
                    .map_err(|e| ("envelope-model".to_owned(), e.to_string()))?;
                for (name, value) in &effects {
                    let result = match name.split_once('.') {
                        Some((effect, "enabled")) => {
                            simulation.set_effect_enabled(effect, *value != 0.0)
                        }
                        Some((effect, parameter)) => {
                            // The FMU shows the catalog's degree parameters (`…_deg`, unit
                            // "deg") in rad under the name without the suffix, as rotor_fmu does.
                            let degrees = format!("{parameter}_deg");
                            let in_degrees = rotorfmu::effects::find(effect).is_some_and(|spec| {
                                spec.parameters()
                                    .iter()
                                    .any(|p| p.name == degrees && p.unit == "deg")
                            });
                            if in_degrees {
                                simulation.set_effect_parameter(
                                    effect,
                                    &degrees,
                                    value.to_degrees(),
                                )
                            } else {
                                simulation.set_effect_parameter(effect, parameter, *value)
                            }
                        }
                        None => Ok(()),
                    };
                    result.map_err(|e| ("envelope-model".to_owned(), format!("{name}: {e}")))?;
                }
                simulation
                    .set_options(options)
                    .map_err(|e| ("envelope-model".to_owned(), e.to_string()))?;
                self.envelopes.entry(key.clone()).or_insert(simulation)
            }
        };
        let values: Vec<f64> = bits.iter().map(|&b| f64::from_bits(b)).collect();
        let scalars: [f64; SimulationOutputs::SCALARS] =
            values[..SimulationOutputs::SCALARS].try_into().unwrap();
        let rotors = values[SimulationOutputs::SCALARS..]
            .chunks_exact(RotorOutputs::COUNT)
            .map(|c| RotorOutputs::from_array(c.try_into().unwrap()))
            .collect();
        let outputs = SimulationOutputs::from_scalars(scalars, rotors);
        let s = self.slots[slot].as_ref().unwrap();
        let inputs = SimulationInputs::from_array(s.inputs);
        let heave = simulation.options().heave_dynamics;
        let (height, climb) = if heave {
            (outputs.height_above_ground, outputs.climb_rate)
        } else {
            (inputs.height_above_ground, inputs.climb_rate)
        };
        let condition = FlightCondition {
            air: AirState::isa(
                inputs.pressure_altitude,
                Some(inputs.outside_air_temperature),
            )
            .map_err(|e| ("envelope-inputs".to_owned(), e.to_string()))?,
            weight: inputs.weight,
            rotor_speed: Some(inputs.rotor_speed),
            wheel_height: Some(height.max(0.0)),
            climb_rate: climb,
            airspeed: inputs.airspeed,
        };
        let op = simulation
            .model()
            .operating_point(&condition)
            .map_err(|e| ("envelope-inputs".to_owned(), e.to_string()))?;
        if let Err(reason) =
            Envelope::at(simulation.model(), &op, inputs.weight).check_outputs(&outputs)
        {
            self.stats.outside_envelope += 1;
            return fail("outside-envelope-under-ok", reason);
        }
        Ok(())
    }

    /// The parameters as the FMU reports them: a cache key, the options and the effect values.
    #[allow(clippy::type_complexity)]
    fn read_parameters(
        &mut self,
        slot: usize,
    ) -> Result<(String, SimulationOptions, Vec<(String, f64)>), (String, String)> {
        let fmu = self.fmu(slot);
        let parameters: Vec<&Variable> = fmu
            .info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .collect();
        let mut read = |base: BaseType| -> Result<Vec<(String, f64)>, (String, String)> {
            let chosen: Vec<&&Variable> = parameters
                .iter()
                .filter(|v| v.value.base_type() == base)
                .collect();
            let refs: Vec<u32> = chosen.iter().map(|v| v.value_reference).collect();
            let values: Vec<f64> = match base {
                BaseType::Real => {
                    let mut values = vec![0.0; refs.len()];
                    let status = self.call(slot, "fmi2GetReal(parameters)", |i| {
                        i.get_real(&refs, &mut values)
                    })?;
                    self.expect(slot, "fmi2GetReal(parameters)", status, &[api::OK])?;
                    values
                }
                _ => {
                    let mut values = vec![0; refs.len()];
                    let status =
                        self.call(slot, "fmi2GetInteger/Boolean(parameters)", |i| match base {
                            BaseType::Integer => i.get_integer(&refs, &mut values),
                            _ => i.get_boolean(&refs, &mut values),
                        })?;
                    self.expect(
                        slot,
                        "fmi2GetInteger/Boolean(parameters)",
                        status,
                        &[api::OK],
                    )?;
                    values.into_iter().map(f64::from).collect()
                }
            };
            Ok(chosen.iter().map(|v| v.name.clone()).zip(values).collect())
        };
        let mut all = read(BaseType::Integer)?;
        all.extend(read(BaseType::Boolean)?);
        all.extend(read(BaseType::Real)?);
        let value = |name: &str| all.iter().find(|(n, _)| n == name).map_or(0.0, |(_, v)| *v);
        let inflow = match value("inflow_model") as i32 {
            1 => "uniform".to_owned(),
            2 => "bemt".to_owned(),
            3 => "pitt_peters".to_owned(),
            _ => format!(
                "peters_he:{}x{}",
                value("peters_he_max_harmonic"),
                value("peters_he_max_power")
            ),
        };
        let options = SimulationOptions {
            inflow,
            trim_collective: value("trim_collective") != 0.0,
            trim_level_flight: value("trim_level_flight") != 0.0,
            heave_dynamics: value("heave_dynamics") != 0.0,
            radial_stations: value("radial_stations") as usize,
            azimuth_stations: value("azimuth_stations") as usize,
        };
        let effects: Vec<(String, f64)> = all
            .iter()
            .filter(|(n, _)| n.contains('.'))
            .cloned()
            .collect();
        let key = format!("{} {all:?}", fmu.label);
        Ok((key, options, effects))
    }

    fn get_state(&mut self, slot: usize, saved: usize) -> Check {
        let saved = saved.min(SAVED - 1);
        let phase = self.slots[slot].as_ref().unwrap().phase;
        let outputs = if matches!(
            phase,
            Phase::StepComplete | Phase::StepFailed | Phase::Terminated
        ) {
            self.read_outputs(slot, "fmi2GetReal(outputs) before fmi2GetFMUstate", true)?
        } else {
            None
        };
        let mut state = self.slots[slot].as_ref().unwrap().saved[saved]
            .as_ref()
            .map_or(std::ptr::null_mut(), |s| s.state);
        let previous = state;
        let status = self.call(slot, "fmi2GetFMUstate", |i| i.get_state(&mut state))?;
        self.expect(slot, "fmi2GetFMUstate", status, &[api::OK])?;
        if !previous.is_null() && state != previous {
            return fail(
                "getstate-moved",
                "fmi2GetFMUstate into a state moved it".into(),
            );
        }
        let s = self.slot(slot);
        s.saved[saved] = Some(Saved {
            state,
            phase: s.phase,
            time: s.time,
            inputs: s.inputs,
            outputs,
        });
        Ok(())
    }

    fn set_state(&mut self, slot: usize, saved: usize) -> Check {
        let Some(state) = self.slots[slot]
            .as_ref()
            .unwrap()
            .saved
            .get(saved)
            .and_then(|s| s.as_ref().map(|s| s.state))
        else {
            return Ok(());
        };
        let status = self.call(slot, "fmi2SetFMUstate", |i| i.set_state(state))?;
        if status != api::OK {
            let message = self.inst(slot).last_message();
            return fail(
                "restore-refused-own",
                format!(
                    "fmi2SetFMUstate of an own state returned {}: {message}",
                    api::status_name(status)
                ),
            );
        }
        self.expect(slot, "fmi2SetFMUstate", status, &[api::OK])?;
        self.stats.restores += 1;
        self.after_restore(slot, saved)
    }

    /// The harness's picture follows the restored state; the outputs must be the saved ones.
    fn after_restore(&mut self, slot: usize, saved: usize) -> Check {
        let s = self.slot(slot);
        let entry = s.saved[saved].as_ref().unwrap();
        let (phase, time, inputs, outputs) =
            (entry.phase, entry.time, entry.inputs, entry.outputs.clone());
        s.phase = phase;
        s.time = time;
        s.inputs = inputs;
        if let Some(expected) = outputs {
            let now =
                self.read_outputs(slot, "fmi2GetReal(outputs) after fmi2SetFMUstate", true)?;
            if now.as_ref() != Some(&expected) {
                let refs = output_refs(self.fmu(slot));
                let now = now.unwrap();
                let (i, _) = now
                    .iter()
                    .zip(&expected)
                    .enumerate()
                    .find(|(_, (a, b))| a != b)
                    .unwrap();
                return fail(
                    "restore-outputs-differ",
                    format!(
                        "vr {} = {:e} after the restore, {:e} when saved",
                        refs[i],
                        f64::from_bits(now[i]),
                        f64::from_bits(expected[i])
                    ),
                );
            }
        }
        Ok(())
    }

    /// The serialized current state (to see that a refused restore changed nothing).
    fn current_bytes(&mut self, slot: usize) -> Result<Vec<u8>, (String, String)> {
        let mut state: State = std::ptr::null_mut();
        let status = self.call(slot, "fmi2GetFMUstate", |i| i.get_state(&mut state))?;
        self.expect(slot, "fmi2GetFMUstate", status, &[api::OK])?;
        let bytes = self.call(slot, "fmi2SerializeFMUstate", |i| i.serialize(state))?;
        let status = self.call(slot, "fmi2FreeFMUstate", |i| i.free_state(&mut state))?;
        self.expect(slot, "fmi2FreeFMUstate", status, &[api::OK])?;
        bytes.map_err(|status| ("serialize-failed".into(), api::status_name(status).into()))
    }

    fn round_trip(&mut self, slot: usize, saved: usize, into: usize, mutation: Mutation) -> Check {
        let Some(state) = self.slots[slot]
            .as_ref()
            .unwrap()
            .saved
            .get(saved)
            .and_then(|s| s.as_ref().map(|s| s.state))
        else {
            return Ok(());
        };
        let into = if self.slots.get(into).is_some_and(Option::is_some) {
            into
        } else {
            slot
        };
        let bytes = self
            .call(slot, "fmi2SerializeFMUstate", |i| i.serialize(state))?
            .map_err(|status| {
                (
                    "serialize-failed".to_owned(),
                    format!("own state: {}", api::status_name(status)),
                )
            })?;
        let mut bytes = bytes;
        let at = |fraction: f64, len: usize| {
            ((fraction.clamp(0.0, 1.0) * len as f64) as usize).min(len.saturating_sub(1))
        };
        match mutation {
            Mutation::None => {}
            Mutation::Flip(fraction) => {
                let i = at(fraction, bytes.len());
                bytes[i] ^= 0x5a;
            }
            Mutation::Truncate(fraction) => bytes.truncate(at(fraction, bytes.len())),
            Mutation::Craft(fraction, value) => {
                let i = at(fraction, bytes.len().saturating_sub(16)).max(8);
                bytes[i..i + 8].copy_from_slice(&value.to_le_bytes());
                let n = bytes.len();
                let sum = rotorfmu::fmi2::model_description::fnv1a64(
                    &bytes[..n - 8],
                    0xcbf2_9ce4_8422_2325,
                );
                bytes[n - 8..].copy_from_slice(&sum.to_le_bytes());
            }
        }
        // A state of the other aircraft's FMU has another GUID: refused however it was altered.
        let same_fmu =
            self.slots[slot].as_ref().unwrap().fmu == self.slots[into].as_ref().unwrap().fmu;
        let mut copy: State = std::ptr::null_mut();
        let status = self.call(into, "fmi2DeSerializeFMUstate", |i| {
            i.deserialize(&bytes, &mut copy)
        })?;
        match (mutation, same_fmu) {
            (_, false) | (Mutation::Flip(_) | Mutation::Truncate(_), _) => {
                return self.expect(
                    into,
                    "fmi2DeSerializeFMUstate(corrupt or foreign)",
                    status,
                    &[api::ERROR],
                );
            }
            (Mutation::None, true) => {
                self.expect(into, "fmi2DeSerializeFMUstate(own)", status, &[api::OK])?
            }
            (Mutation::Craft(..), true) => {
                self.expect(
                    into,
                    "fmi2DeSerializeFMUstate(crafted)",
                    status,
                    &[api::OK, api::ERROR],
                )?;
                if status != api::OK {
                    self.stats.crafted_refused += 1;
                    return Ok(());
                }
            }
        }
        let crafted = matches!(mutation, Mutation::Craft(..));
        let before = if crafted {
            Some(self.current_bytes(into)?)
        } else {
            None
        };
        let status = self.call(into, "fmi2SetFMUstate", |i| i.set_state(copy))?;
        let mut result = Ok(());
        if crafted {
            self.expect(
                into,
                "fmi2SetFMUstate(crafted)",
                status,
                &[api::OK, api::ERROR],
            )?;
            if status == api::ERROR {
                self.stats.crafted_refused += 1;
                if self.current_bytes(into)? != before.unwrap() {
                    result = fail(
                        "refused-restore-changed-state",
                        "a crafted state that was refused changed the instance".into(),
                    );
                }
            } else {
                self.stats.crafted_accepted += 1;
                // Whatever it holds, every value read must be finite; then the instance is
                // retired (its phase and inputs are the crafted state's, unknown here).
                let refs = output_refs(self.fmu(into));
                let mut values = vec![0.0; refs.len()];
                let status = self.call(into, "fmi2GetReal", |i| i.get_real(&refs, &mut values))?;
                if status == api::OK && values.iter().any(|v| !v.is_finite()) {
                    self.stats.nonfinite_reads += 1;
                    result = fail(
                        "nonfinite-read",
                        "outputs after a crafted state restored".into(),
                    );
                }
                let mut copy = copy;
                let _ = self.inst(into).free_state(&mut copy);
                self.slots[into] = None;
                return result;
            }
        } else {
            if status != api::OK {
                return fail(
                    "restore-refused-own",
                    format!("deserialized own state: {}", self.inst(into).last_message()),
                );
            }
            self.stats.restores += 1;
            // The copy stands for the saved state it came from.
            let entry = self.slots[slot].as_ref().unwrap().saved[saved]
                .as_ref()
                .unwrap();
            let meta = (entry.phase, entry.time, entry.inputs, entry.outputs.clone());
            let target = self.slot(into);
            let keep = target.saved[0].take();
            target.saved[0] = Some(Saved {
                state: std::ptr::null_mut(),
                phase: meta.0,
                time: meta.1,
                inputs: meta.2,
                outputs: meta.3,
            });
            result = self.after_restore(into, 0);
            self.slot(into).saved[0] = keep;
        }
        let status = self.call(into, "fmi2FreeFMUstate", |i| i.free_state(&mut copy))?;
        self.expect(into, "fmi2FreeFMUstate", status, &[api::OK])?;
        result
    }

    /// Save, step, restore, step again: a restored state continues exactly as it did.
    fn replay_check(&mut self, slot: usize, step: f64) -> Check {
        let (phase, time) = {
            let s = self.slots[slot].as_ref().unwrap();
            (s.phase, s.time)
        };
        if phase != Phase::StepComplete {
            return Ok(());
        }
        let mut state: State = std::ptr::null_mut();
        let status = self.call(slot, "fmi2GetFMUstate", |i| i.get_state(&mut state))?;
        self.expect(slot, "fmi2GetFMUstate", status, &[api::OK])?;
        let mut runs = Vec::new();
        for round in 0..2 {
            let status = self.call(slot, "fmi2DoStep", |i| i.do_step(time, step))?;
            let outputs = if status == api::OK || status == api::DISCARD {
                self.read_outputs(slot, "fmi2GetReal(outputs) in a replay", true)?
            } else {
                None
            };
            runs.push((status, outputs));
            if round == 0 {
                let status = self.call(slot, "fmi2SetFMUstate", |i| i.set_state(state))?;
                if status != api::OK {
                    return fail(
                        "restore-refused-own",
                        format!("replay: {}", self.inst(slot).last_message()),
                    );
                }
                self.stats.restores += 1;
            }
        }
        let status = self.call(slot, "fmi2FreeFMUstate", |i| i.free_state(&mut state))?;
        self.expect(slot, "fmi2FreeFMUstate", status, &[api::OK])?;
        if runs[0] != runs[1] {
            return fail(
                "replay-differs",
                format!(
                    "the step after the restore returned {} (first {}) or other outputs",
                    api::status_name(runs[1].0),
                    api::status_name(runs[0].0)
                ),
            );
        }
        let s = self.slot(slot);
        match runs[1].0 {
            api::OK => s.time = time + step,
            api::DISCARD => s.phase = Phase::StepFailed,
            _ => {}
        }
        Ok(())
    }
}

fn settable(variable: &Variable, phase: Phase) -> bool {
    let set_phase = match phase {
        Phase::Instantiated => SetPhase::BeforeInitialization,
        Phase::Initialization => SetPhase::Initialization,
        _ => SetPhase::Simulation,
    };
    variable.settable(set_phase)
}

fn real_in_range(variable: &Variable, value: f64) -> bool {
    let Value::Real { min, max, .. } = variable.value else {
        return false;
    };
    value.is_finite() && min.is_none_or(|m| value >= m) && max.is_none_or(|m| value <= m)
}

fn integer_in_range(info: &rotorfmu::fmi2::ModelInfo, variable: &Variable, value: i32) -> bool {
    match variable.value {
        Value::Integer { min, max, .. } => {
            min.is_none_or(|m| value >= m) && max.is_none_or(|m| value <= m)
        }
        Value::Enumeration { type_name, .. } => info
            .enumerations
            .iter()
            .filter(|e| e.name == type_name)
            .any(|e| e.items.iter().any(|item| item.1 == value)),
        _ => false,
    }
}

/// Start values of the inputs (what an instance has after instantiation and reset).
pub fn start_inputs(fmu: &Fmu) -> [f64; SimulationInputs::COUNT] {
    std::array::from_fn(|i| {
        match fmu
            .info
            .variable(FIRST_INPUT + i as u32, BaseType::Real)
            .map(|v| &v.value)
        {
            Some(Value::Real {
                start: Some(start), ..
            }) => *start,
            _ => f64::NAN,
        }
    })
}

/// Every output value reference: the scalars, then each rotor's.
pub fn output_refs(fmu: &Fmu) -> Vec<u32> {
    let rotors = fmu
        .info
        .variables
        .iter()
        .filter(|v| v.value_reference >= FIRST_ROTOR_OUTPUT && v.value_reference < 1000)
        .count()
        / RotorOutputs::COUNT;
    (FIRST_OUTPUT..FIRST_OUTPUT + OUTPUT_COUNT)
        .chain((0..rotors as u32).flat_map(|r| {
            let base = FIRST_ROTOR_OUTPUT + 10 * r;
            base..base + RotorOutputs::COUNT as u32
        }))
        .collect()
}

/// CPU time of the calling thread [s].
fn thread_cpu_seconds() -> f64 {
    let mut time = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid clock id and a valid out-pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut time) };
    time.tv_sec as f64 + time.tv_nsec as f64 * 1e-9
}

/// Adversarial and plausible values.
const ADVERSARIAL: [f64; 16] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    1e308,
    -1e308,
    f64::MIN_POSITIVE,
    4.9e-324,
    -4.9e-324,
    1e300,
    -1e300,
    1e9,
    -1e9,
    1e-300,
    -273.15,
];

impl Runner<'_> {
    /// The next operation for the instances as they are now: mostly what an importer would
    /// call, often with values at or beyond the declared ranges, sometimes out of order.
    fn generate(&self, rng: &mut Rng) -> Op {
        let occupied: Vec<usize> = (0..SLOTS).filter(|&s| self.slots[s].is_some()).collect();
        if occupied.is_empty() || (occupied.len() < SLOTS && rng.chance(0.03)) {
            let slot = (0..SLOTS).find(|&s| self.slots[s].is_none()).unwrap();
            let how = if rng.chance(0.1) {
                1 + rng.below(4) as u8
            } else {
                0
            };
            return Op::Instantiate {
                slot,
                fmu: rng.below(self.campaign.fmus.len()),
                how,
            };
        }
        let slot = rng.pick(&occupied);
        let s = self.slots[slot].as_ref().unwrap();
        let fmu = &self.campaign.fmus[s.fmu];
        let saved = rng.below(SAVED);
        let roll = rng.unit();
        // Out-of-order calls now and then, whatever the phase.
        if roll < 0.04 {
            return match rng.below(6) {
                0 => Op::DoStep {
                    slot,
                    at: At::Now,
                    step: 0.01,
                },
                1 => Op::ExitInit { slot },
                2 => Op::EnterInit { slot },
                3 => Op::Terminate { slot },
                4 => Op::CancelStep { slot },
                _ => Op::Setup {
                    slot,
                    start: 0.0,
                    stop: None,
                },
            };
        }
        if roll < 0.06 {
            return Op::Free { slot };
        }
        if roll < 0.10 {
            return match rng.below(4) {
                0 => Op::GetState { slot, saved },
                1 => Op::SetState { slot, saved },
                2 => Op::FreeState { slot, saved },
                _ => Op::RoundTrip {
                    slot,
                    saved,
                    into: other_slot(rng, &occupied, slot),
                    mutation: mutation(rng),
                },
            };
        }
        match s.phase {
            Phase::Instantiated => match rng.below(10) {
                0..=2 => self.set_values(rng, slot, fmu, true),
                3 => Op::Setup {
                    slot,
                    start: if rng.chance(0.9) {
                        0.0
                    } else {
                        rng.pick(&ADVERSARIAL)
                    },
                    stop: rng.chance(0.3).then(|| rng.range(-1.0, 100.0)),
                },
                4 => Op::Reset { slot },
                _ => Op::EnterInit { slot },
            },
            Phase::Initialization => match rng.below(10) {
                0..=2 => self.set_values(rng, slot, fmu, true),
                3 => Op::ReadOutputs { slot },
                4 => Op::GetReal {
                    slot,
                    refs: some_refs(rng, fmu),
                },
                5 => Op::GetInteger {
                    slot,
                    refs: vec![100, 103, 104, 105, 106],
                },
                _ => Op::ExitInit { slot },
            },
            Phase::StepComplete => match rng.below(20) {
                0..=9 => Op::DoStep {
                    slot,
                    at: at(rng),
                    step: step(rng),
                },
                10..=13 => self.set_values(rng, slot, fmu, false),
                14 => Op::ReadOutputs { slot },
                15 => Op::GetState { slot, saved },
                16 => Op::SetState { slot, saved },
                17 => Op::RoundTrip {
                    slot,
                    saved,
                    into: other_slot(rng, &occupied, slot),
                    mutation: mutation(rng),
                },
                18 => {
                    if rng.chance(0.5) {
                        Op::ReplayCheck {
                            slot,
                            step: step(rng),
                        }
                    } else {
                        Op::Terminate { slot }
                    }
                }
                _ => Op::Reset { slot },
            },
            Phase::StepFailed => match rng.below(6) {
                0 | 1 => Op::SetState { slot, saved },
                2 => Op::Reset { slot },
                3 => Op::ReadOutputs { slot },
                4 => Op::Terminate { slot },
                _ => Op::DoStep {
                    slot,
                    at: At::Now,
                    step: 0.01,
                },
            },
            Phase::Terminated | Phase::Error => match rng.below(4) {
                0 => Op::SetState { slot, saved },
                1 => Op::ReadOutputs { slot },
                _ => Op::Reset { slot },
            },
        }
    }

    fn set_values(&self, rng: &mut Rng, slot: usize, fmu: &Fmu, parameters: bool) -> Op {
        let most = if rng.chance(0.2) { 10 } else { 3 };
        let count = 1 + rng.below(most);
        let kind = if parameters { rng.below(10) } else { 0 };
        let candidates: Vec<&Variable> = fmu
            .info
            .variables
            .iter()
            .filter(|v| match kind {
                0..=5 => v.causality == Causality::Input,
                6 | 7 => {
                    v.causality == Causality::Parameter && v.value.base_type() == BaseType::Real
                }
                8 => v.value.base_type() == BaseType::Integer,
                _ => v.value.base_type() == BaseType::Boolean,
            })
            .collect();
        let mut refs = Vec::new();
        let mut reals = Vec::new();
        let mut integers = Vec::new();
        for _ in 0..count {
            let variable = candidates[rng.below(candidates.len())];
            // Now and then a reference that is not there or of another type.
            refs.push(if rng.chance(0.03) {
                rng.pick(&[0, 11, 99, 107, 320, 399, 999, u32::MAX, 300])
            } else {
                variable.value_reference
            });
            match variable.value {
                Value::Real {
                    min, max, start, ..
                } => reals.push(real_value(rng, min, max, start)),
                Value::Integer { min, max, .. } => {
                    integers.push(integer_value(rng, variable.value_reference, min, max))
                }
                Value::Enumeration { .. } => integers.push(if rng.chance(0.9) {
                    1 + rng.below(4) as i32
                } else {
                    rng.pick(&[0, 5, -1, i32::MAX])
                }),
                Value::Boolean { .. } => integers.push(if rng.chance(0.95) {
                    rng.below(2) as i32
                } else {
                    rng.pick(&[2, -1])
                }),
            }
        }
        match kind {
            0..=7 => Op::SetReal {
                slot,
                refs,
                values: reals,
            },
            8 => Op::SetInteger {
                slot,
                refs,
                values: integers,
            },
            _ => Op::SetBoolean {
                slot,
                refs,
                values: integers,
            },
        }
    }
}

fn real_value(rng: &mut Rng, min: Option<f64>, max: Option<f64>, start: Option<f64>) -> f64 {
    let (low, high) = (min.unwrap_or(-1e3), max.unwrap_or(1e3));
    let start = start.unwrap_or(0.5 * (low + high));
    let roll = rng.unit();
    if roll < 0.55 {
        // Plausible: near the start value, inside the range.
        (start + (high - low) * 0.05 * rng.range(-1.0, 1.0)).clamp(low, high)
    } else if roll < 0.70 {
        rng.range(low, high)
    } else if roll < 0.80 {
        rng.pick(&[
            low,
            high,
            f64::from_bits(low.to_bits() + 1).min(high),
            high.next_down(),
        ])
    } else if roll < 0.88 {
        rng.pick(&[
            low - 1e-9 * low.abs().max(1.0),
            high + 1e-9 * high.abs().max(1.0),
            low.next_down(),
            high.next_up(),
        ])
    } else {
        rng.pick(&ADVERSARIAL)
    }
}

fn integer_value(rng: &mut Rng, reference: u32, min: Option<i32>, max: Option<i32>) -> i32 {
    let (low, high) = (min.unwrap_or(0), max.unwrap_or(100));
    let roll = rng.unit();
    if roll < 0.1 {
        return rng.pick(&[low - 1, high + 1, i32::MIN, i32::MAX, 0, -1]);
    }
    if roll < 0.13 {
        return rng.pick(&[low, high]); // the expensive corners (budget-bound)
    }
    match reference {
        // Stations: mostly small grids, so sequences stay quick.
        103 | 104 => low + rng.below(16) as i32,
        // Peters–He orders: mostly small sets (a harmonic above the power is refused later).
        105 | 106 => rng.below(5) as i32,
        _ => low + rng.below((high - low + 1).max(1) as usize) as i32,
    }
}

fn at(rng: &mut Rng) -> At {
    let roll = rng.unit();
    if roll < 0.9 {
        At::Now
    } else if roll < 0.95 {
        At::Offset(1e-13)
    } else {
        At::Offset(rng.pick(&[1.0, -1.0, 1e-3, f64::NAN]))
    }
}

fn step(rng: &mut Rng) -> f64 {
    let roll = rng.unit();
    if roll < 0.75 {
        rng.pick(&[1e-3, 2e-3, 5e-3, 1e-2, 2e-2])
    } else if roll < 0.85 {
        rng.range(0.02, 1.0)
    } else if roll < 0.90 {
        rng.pick(&[10.0, 100.0, 1e6, 1e300, 1e-9, 4.9e-324])
    } else {
        rng.pick(&[0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY])
    }
}

fn mutation(rng: &mut Rng) -> Mutation {
    match rng.below(5) {
        0 => Mutation::None,
        1 => Mutation::Flip(rng.unit()),
        2 => Mutation::Truncate(rng.unit()),
        _ => Mutation::Craft(rng.unit(), rng.pick(&ADVERSARIAL)),
    }
}

/// Mostly the same instance, sometimes another one.
fn other_slot(rng: &mut Rng, occupied: &[usize], slot: usize) -> usize {
    if rng.chance(0.7) {
        slot
    } else {
        rng.pick(occupied)
    }
}

fn some_refs(rng: &mut Rng, fmu: &Fmu) -> Vec<u32> {
    let outputs = output_refs(fmu);
    (0..1 + rng.below(6))
        .map(|_| {
            if rng.chance(0.9) {
                rng.pick(&outputs)
            } else {
                rng.pick(&[1, 2, 1001, 0, 12345])
            }
        })
        .collect()
}
