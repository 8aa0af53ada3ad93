//! `rotorfmu diagnose` against data it did not make: the sets in `tests/data/independent/`,
//! written by the independent hover-performance code in `tests/python/indep/` (its own BEMT with
//! Prandtl's F on 200 annuli, its own trim, tail rotor and hidden-effect forms; no code shared
//! with `src/`). See `tests/data/independent/README.md` for what each set hides.
//!
//! - `generator_known_answers_and_committed_sets`: the generator's Python known-answer tests
//!   (hover and level flight), and that the committed CSVs (the level-flight sets and
//!   `level_manifest.json` too) are byte for byte what it writes.
//! - `base_model_form_bias_is_at_least_one_percent`: the bare base model against the noise-free
//!   null sets; a generator within 1 % everywhere would not be independent enough.
//! - `independent_sets_diagnosis_table`: runs `rotorfmu diagnose --json` through the CLI on every
//!   set (the aircraft file's inflow model and a BEMT base) and prints the table; asserts only
//!   that the default base returns a diagnosis.
//! - `independent_sets_meet_the_diagnosis_acceptance` (ignored until the diagnosis under
//!   model-form error lands): the acceptance, asserted by [`assert_acceptance`].

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use serde_json::Value;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn data_dir() -> PathBuf {
    repo().join("tests/data/independent")
}

/// `ROTORFMU_PYTHON`, else the repo's `.venv`; it needs numpy (pinned in `.ci/run`).
fn python() -> PathBuf {
    if let Some(python) = std::env::var_os("ROTORFMU_PYTHON") {
        return PathBuf::from(python);
    }
    let venv = repo().join(".venv/bin/python");
    assert!(
        venv.exists(),
        "no Python for the independent generator: set ROTORFMU_PYTHON or create {} \
         (`python3 -m venv .venv && .venv/bin/pip install numpy==2.4.6`)",
        venv.display()
    );
    venv
}

// ---------------------------------------------------------------------------------------------
// The manifest: what each set hides and how the catalog should name it.

#[derive(Debug, Clone)]
struct Expected {
    effect: String,
    /// Words one of which the candidate's form must contain; empty: the effect has one form.
    forms: Vec<String>,
    parameters: Vec<(String, f64)>,
    forms_match: bool,
}

#[derive(Debug, Clone)]
struct DataSet {
    name: String,
    file: String,
    kind: String,
    aircraft: String,
    base_effects: String,
    hidden: String,
    power_noise: f64,
    collective_noise_deg: f64,
    expected: Vec<Expected>,
    noise_free_file: Option<String>,
}

fn manifest() -> Vec<DataSet> {
    let path = data_dir().join("manifest.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let json: Value = serde_json::from_str(&text).unwrap();
    let text_of = |v: &Value, key: &str| v[key].as_str().unwrap_or_default().to_string();
    json["sets"]
        .as_array()
        .expect("manifest has sets")
        .iter()
        .map(|s| DataSet {
            name: text_of(s, "name"),
            file: text_of(s, "file"),
            kind: text_of(s, "kind"),
            aircraft: text_of(s, "aircraft"),
            base_effects: text_of(s, "base_effects"),
            hidden: text_of(s, "hidden"),
            power_noise: s["power_noise"].as_f64().unwrap(),
            collective_noise_deg: s["collective_noise_deg"].as_f64().unwrap(),
            noise_free_file: s["noise_free_file"].as_str().map(str::to_string),
            expected: s["expected"]
                .as_array()
                .unwrap()
                .iter()
                .map(|e| Expected {
                    effect: text_of(e, "effect"),
                    forms: e["forms"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|f| f.as_str().unwrap().to_string())
                        .collect(),
                    parameters: e["parameters"]
                        .as_object()
                        .unwrap()
                        .iter()
                        .map(|(k, v)| (k.clone(), v.as_f64().unwrap()))
                        .collect(),
                    forms_match: e["forms_match"].as_bool().unwrap(),
                })
                .collect(),
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// The generator's own tests and the committed files.

#[test]
fn generator_known_answers_and_committed_sets() {
    let output = Command::new("timeout")
        .arg("300")
        .arg(python())
        .args(["-m", "unittest", "-v", "indep.test_known_answers"])
        .current_dir(repo().join("tests/python"))
        .output()
        .expect("python runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    println!("{stderr}");
    assert!(
        output.status.success(),
        "the independent generator's known-answer tests failed (numpy missing? \
         `$ROTORFMU_PYTHON -m pip install numpy==2.4.6`):\n{stderr}"
    );
    // The check that the committed CSVs are the generator's output ran, and nothing was skipped.
    assert!(
        stderr.lines().any(
            |l| l.starts_with("test_committed_sets_are_what_the_generator_writes")
                && l.ends_with("... ok")
        ),
        "the committed-sets check did not run"
    );
    // The level-flight generator's known answers ran too (its sets are in the byte-for-byte check).
    assert!(
        stderr
            .lines()
            .filter(|l| l.starts_with("test_level_") && l.ends_with("... ok"))
            .count()
            >= 4,
        "the level-flight known-answer tests did not run"
    );
    assert!(!stderr.contains("skipped"), "a generator test was skipped");
}

// ---------------------------------------------------------------------------------------------
// The base model's own model-form error against the generator.

fn rotorfmu(args: &[String]) -> (bool, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_rotorfmu"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("rotorfmu runs");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Per-point (power error %, collective error deg) of `rotorfmu compare`, or its error.
fn compare_errors(
    aircraft: &Path,
    file: &str,
    effects: &str,
    inflow: Option<&str>,
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let mut args = vec![
        "compare".to_string(),
        "--aircraft".into(),
        aircraft.display().to_string(),
        "--data".into(),
        data_dir().join(file).display().to_string(),
        format!("--effects={effects}"),
        "--json".into(),
    ];
    if let Some(inflow) = inflow {
        args.push(format!("--inflow={inflow}"));
    }
    let (ok, stdout, stderr) = rotorfmu(&args);
    if !ok {
        return Err(stderr.trim().lines().last().unwrap_or("failed").to_string());
    }
    let json: Value = serde_json::from_str(&stdout).map_err(|e| e.to_string())?;
    let failed = json["comparison"]["failed"].as_array().unwrap();
    if !failed.is_empty() {
        return Err(format!("points that do not trim in {file}: {failed:?}"));
    }
    let points = json["comparison"]["points"].as_array().unwrap();
    let column = |key: &str| points.iter().map(|p| p[key].as_f64().unwrap()).collect();
    Ok((column("power_error_pct"), column("collective_error_deg")))
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, e| m.max(e.abs()))
}

#[test]
fn base_model_form_bias_is_at_least_one_percent() {
    let nulls: Vec<DataSet> = manifest()
        .into_iter()
        .filter(|s| s.kind == "null")
        .collect();
    assert!(nulls.len() >= 2, "a null set per aircraft family");
    println!("model-form error of the bare base model on the noise-free null sets (power, %):");
    for set in &nulls {
        let file = set
            .noise_free_file
            .as_deref()
            .expect("null sets have a noise-free twin");
        for inflow in [None, Some("bemt")] {
            let (errors, _) =
                compare_errors(&repo().join(&set.aircraft), file, &set.base_effects, inflow)
                    .unwrap_or_else(|e| panic!("compare on {file}: {e}"));
            let n = errors.len() as f64;
            let mean = errors.iter().sum::<f64>() / n;
            let rms = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
            let max = max_abs(&errors);
            println!(
                "  {:<12} base inflow {:<16} mean {mean:+.2} %, RMS {rms:.2} %, max |e| {max:.2} % ({} points)",
                set.name,
                inflow.unwrap_or("(aircraft file)"),
                errors.len()
            );
            if inflow.is_none() {
                assert!(
                    max >= 1.0,
                    "{}: the base model is within {max:.2} % of the generator everywhere: \
                     not independent enough (must be ≥ 1 % somewhere)",
                    set.name
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Form agreement: the catalog effect switched on at the generator's true values should move the
// base model's error on the noise-free set by exactly what the hidden effect adds, i.e. leave the
// same error as on the noise-free null. This separates a form mismatch from a diagnosis failure.

/// Largest per-point change of the error (power %, collective deg) at which two forms agree.
const FORM_AGREEMENT: (f64, f64) = (0.5, 0.1);

/// Whether the catalog's form of `expected` on this base is the generator's (by name).
fn catalog_form_matches(expected: &Expected, inflow: Option<&str>) -> bool {
    expected.forms_match
        && (expected.forms.is_empty()
            || expected
                .forms
                .iter()
                .any(|w| implicit_form(&expected.effect, inflow).contains(w.as_str())))
}

/// The aircraft file with the expected effects on at their true values, or why it cannot be
/// written (a form today's catalog does not have).
fn aircraft_with_truth(set: &DataSet, folder: &Path) -> Result<PathBuf, String> {
    let source = repo().join(&set.aircraft);
    let mut table: toml::Table = std::fs::read_to_string(&source).unwrap().parse().unwrap();
    let effects = table
        .entry("effects")
        .or_insert_with(|| toml::Value::Table(toml::Table::new()))
        .as_table_mut()
        .unwrap();
    for expected in &set.expected {
        if !catalog_form_matches(expected, None) && !catalog_form_matches(expected, Some("bemt")) {
            return Err(format!(
                "the catalog has no {} form to set",
                expected.describe()
            ));
        }
        let entry = effects
            .entry(expected.effect.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
            .unwrap();
        entry.remove("enabled");
        for (name, value) in &expected.parameters {
            entry.insert(name.clone(), toml::Value::Float(*value));
        }
    }
    let path = folder.join(format!("{}.toml", set.name));
    std::fs::write(&path, toml::to_string(&table).unwrap()).unwrap();
    Ok(path)
}

/// The base's `--effects` with the expected effects switched on instead of off.
fn effects_with_truth(set: &DataSet) -> String {
    let mut effects: Vec<String> = set
        .base_effects
        .split(',')
        .filter(|e| !set.expected.iter().any(|x| *e == format!("-{}", x.effect)))
        .map(str::to_string)
        .collect();
    effects.extend(set.expected.iter().map(|x| format!("+{}", x.effect)));
    effects.join(",")
}

struct Agreement {
    set: String,
    base: &'static str,
    power: f64,
    collective: f64,
    asserted: bool,
    note: String,
}

fn form_agreement() -> Vec<Agreement> {
    let sets = manifest();
    let folder = tempfile::tempdir().unwrap();
    let mut rows = Vec::new();
    for set in sets.iter().filter(|s| s.kind != "null") {
        let null = sets
            .iter()
            .find(|n| n.kind == "null" && n.aircraft == set.aircraft)
            .expect("a null set per aircraft");
        for inflow in [None, Some("bemt")] {
            let base = inflow.unwrap_or("file");
            let aircraft = match aircraft_with_truth(set, folder.path()) {
                Ok(path) => path,
                Err(why) => {
                    rows.push(Agreement {
                        set: set.name.clone(),
                        base,
                        power: f64::NAN,
                        collective: f64::NAN,
                        asserted: false,
                        note: why,
                    });
                    continue;
                }
            };
            let asserted = set.expected.iter().all(|e| catalog_form_matches(e, inflow));
            let reference = compare_errors(
                &repo().join(&null.aircraft),
                null.noise_free_file.as_deref().unwrap(),
                &null.base_effects,
                inflow,
            );
            let with_truth = compare_errors(
                &aircraft,
                set.noise_free_file.as_deref().unwrap(),
                &effects_with_truth(set),
                inflow,
            );
            let (reference, with_truth) = match (reference, with_truth) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(e), _) | (_, Err(e)) => {
                    rows.push(Agreement {
                        set: set.name.clone(),
                        base,
                        power: f64::NAN,
                        collective: f64::NAN,
                        asserted,
                        note: format!("compare failed: {e}"),
                    });
                    continue;
                }
            };
            let power: Vec<f64> = with_truth
                .0
                .iter()
                .zip(&reference.0)
                .map(|(a, b)| a - b)
                .collect();
            let collective: Vec<f64> = with_truth
                .1
                .iter()
                .zip(&reference.1)
                .map(|(a, b)| a - b)
                .collect();
            let note = if asserted {
                String::new()
            } else {
                "forms differ by design".to_string()
            };
            rows.push(Agreement {
                set: set.name.clone(),
                base,
                power: max_abs(&power),
                collective: max_abs(&collective),
                asserted,
                note,
            });
        }
    }
    rows
}

fn agrees(row: &Agreement) -> bool {
    row.power <= FORM_AGREEMENT.0 && row.collective <= FORM_AGREEMENT.1
}

fn print_agreement(rows: &[Agreement]) {
    println!(
        "form agreement: catalog effect at the generator's truth vs the hidden effect, noise-free \
         (max per-point change of the error against the null's; agree ≤ {} % / {}°)",
        FORM_AGREEMENT.0, FORM_AGREEMENT.1
    );
    for row in rows {
        println!(
            "  {:<27} base {:<5} power {:>6.2} %  collective {:>6.3}°  {}{}",
            row.set,
            row.base,
            row.power,
            row.collective,
            if row.power.is_nan() {
                "—"
            } else if agrees(row) {
                "agree"
            } else {
                "DIFFER"
            },
            if row.note.is_empty() {
                String::new()
            } else {
                format!(" ({})", row.note)
            }
        );
    }
}

#[test]
fn catalog_forms_agree_with_the_generator_where_they_match() {
    let rows = form_agreement();
    print_agreement(&rows);
    let failures: Vec<String> = rows
        .iter()
        .filter(|r| r.base == "file" && r.asserted && !agrees(r))
        .map(|r| {
            format!(
                "{}: power {:.2} %, collective {:.3}° {}",
                r.set, r.power, r.collective, r.note
            )
        })
        .collect();
    assert!(
        failures.is_empty(),
        "catalog forms that should match the generator's do not (aircraft file's base):\n  {}",
        failures.join("\n  ")
    );
}

// ---------------------------------------------------------------------------------------------
// Diagnose on every set, once per test binary.

/// One `diagnose --json` run (`--rounds 3 --refit-base` on two-effect sets): the set, its base
/// inflow override, and the parsed answer (or the CLI's error).
struct Run {
    set: DataSet,
    inflow: Option<&'static str>,
    json: Result<Value, String>,
}

fn run_diagnose(set: &DataSet, inflow: Option<&'static str>) -> Run {
    let rounds = if set.kind == "double" { 3 } else { 1 };
    let mut args = vec![
        "diagnose".to_string(),
        "--aircraft".into(),
        set.aircraft.clone(),
        "--data".into(),
        data_dir().join(&set.file).display().to_string(),
        format!("--effects={}", set.base_effects),
        format!("--power-noise={}%", set.power_noise * 100.0),
        format!("--collective-noise-deg={}", set.collective_noise_deg),
        format!("--rounds={rounds}"),
        "--json".into(),
    ];
    if set.kind == "double" {
        // WORKBENCH.md's multi-effect command: earlier fits readjust as effects are added.
        args.push("--refit-base".into());
    }
    if let Some(inflow) = inflow {
        args.push(format!("--inflow={inflow}"));
    }
    let (ok, stdout, stderr) = rotorfmu(&args);
    let json = if ok {
        serde_json::from_str(&stdout).map_err(|e| format!("not JSON: {e}"))
    } else {
        Err(stderr.trim().lines().last().unwrap_or("failed").to_string())
    };
    Run {
        set: set.clone(),
        inflow,
        json,
    }
}

fn runs() -> &'static [Run] {
    static RUNS: OnceLock<Vec<Run>> = OnceLock::new();
    RUNS.get_or_init(|| {
        let sets = manifest();
        let mut runs: Vec<Run> = sets.iter().map(|s| run_diagnose(s, None)).collect();
        runs.extend(sets.iter().map(|s| run_diagnose(s, Some("bemt"))));
        runs
    })
}

// ---------------------------------------------------------------------------------------------
// Grading. A ranking entry names its effect in `effect`; its form is read from `form`,
// `variant` or `model` when present, else from a suffix of the name (`effect:form`,
// `effect.form`, `effect(form)`), else it is the catalog's single form today.

fn implicit_form(effect: &str, inflow: Option<&str>) -> &'static str {
    match effect {
        "induced_power_factor" => "induced_velocity",
        "tip_loss" if inflow == Some("bemt") => "prandtl_f_per_annulus",
        "tip_loss" => "effective_radius",
        "ground_effect" => "cheeseman_bennett",
        "rotor_interference" => "padthe",
        _ => "",
    }
}

/// The catalog's effect names, longest first, to split `effect_form` names.
const CATALOG: [&str; 10] = [
    "induced_power_factor",
    "rotor_interference",
    "profile_drag_rise",
    "drivetrain_losses",
    "vortex_ring_state",
    "compressibility",
    "ground_effect",
    "tail_rotor",
    "download",
    "tip_loss",
];

/// (effect, form) of a candidate named `name`, with `explicit` form text if the JSON has one.
fn identify(name: &str, explicit: Option<&str>, inflow: Option<&str>) -> (String, String) {
    let effect = CATALOG
        .iter()
        .find(|e| name.starts_with(**e))
        .copied()
        .unwrap_or(name);
    let suffix = name[effect.len()..]
        .trim_start_matches([':', '.', '(', '/', ' ', '_', '-'])
        .trim_end_matches(')');
    let form = match (explicit, suffix) {
        (Some(f), _) if !f.is_empty() => f.to_string(),
        (_, s) if !s.is_empty() => s.to_string(),
        _ => implicit_form(effect, inflow).to_string(),
    };
    (effect.to_string(), form.to_lowercase())
}

fn explicit_form(entry: &Value) -> Option<&str> {
    ["form", "variant", "model"]
        .iter()
        .find_map(|key| entry.get(*key).and_then(Value::as_str))
}

fn matches(candidate: &(String, String), expected: &Expected) -> bool {
    candidate.0 == expected.effect
        && (expected.forms.is_empty() || expected.forms.iter().any(|w| candidate.1.contains(w)))
}

fn label(candidate: &(String, String)) -> String {
    if candidate.1.is_empty() {
        candidate.0.clone()
    } else {
        format!("{} [{}]", candidate.0, candidate.1)
    }
}

/// Whether the identifiability list flags `winner` and a candidate matching `expected` as not
/// separable (|cos| ≥ 0.95, with the collective when it is measured).
fn flagged_together(
    json: &Value,
    winner: &(String, String),
    expected: &Expected,
    inflow: Option<&str>,
) -> bool {
    let uses_collective = json["uses_collective"].as_bool().unwrap_or(false);
    json["identifiability"]
        .as_array()
        .into_iter()
        .flatten()
        .any(|pair| {
            let names: Vec<(String, String)> = pair["effects"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .map(|n| identify(n, None, inflow))
                .collect();
            let cosine = if uses_collective {
                pair["cosine_with_collective"]
                    .as_f64()
                    .or(pair["cosine"].as_f64())
            } else {
                pair["cosine"].as_f64()
            };
            cosine.is_none_or(|c| c.abs() >= 0.95)
                && names.iter().any(|n| n.0 == winner.0 && n.1 == winner.1)
                && names.iter().any(|n| matches(n, expected))
        })
}

#[derive(Default)]
struct Grade {
    verdict: String,
    fitted: String,
    rms: String,
    /// Acceptance failures; empty = this run meets the acceptance.
    failures: Vec<String>,
    /// Interval coverage of the truth: (covered, checked).
    coverage: (usize, usize),
}

/// A fitted parameter: name, value, 95 % interval.
type Fitted = (String, f64, Option<(f64, f64)>);

fn parameter_text(entry: &Value) -> Vec<Fitted> {
    entry["parameters"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| {
            let interval = p["interval"]
                .as_array()
                .and_then(|i| Some((i.first()?.as_f64()?, i.get(1)?.as_f64()?)));
            (
                p["name"].as_str().unwrap_or("?").to_string(),
                p["value"].as_f64().unwrap_or(f64::NAN),
                interval,
            )
        })
        .collect()
}

fn fmt_value(name: &str, value: f64) -> String {
    if name == "auxiliary_power" {
        format!("{:.1} kW", value / 1000.0)
    } else {
        format!("{value:.4}")
    }
}

/// Checks the fitted parameters of `entry` against the truth of `expected`.
fn check_coverage(entry: &Value, expected: &Expected, grade: &mut Grade) -> String {
    let mut text = Vec::new();
    for (name, value, interval) in parameter_text(entry) {
        let truth = expected.parameters.iter().find(|(n, _)| *n == name);
        let interval_text = interval
            .map(|(lo, hi)| format!(" [{}, {}]", fmt_value(&name, lo), fmt_value(&name, hi)))
            .unwrap_or_default();
        let mut line = format!("{name} {}{interval_text}", fmt_value(&name, value));
        if let (Some((_, truth)), true) = (truth, expected.forms_match) {
            grade.coverage.1 += 1;
            let covered = interval.is_some_and(|(lo, hi)| lo <= *truth && *truth <= hi);
            if covered {
                grade.coverage.0 += 1;
                line.push_str(" covers");
            } else {
                line.push_str(&format!(" misses {}", fmt_value(&name, *truth)));
                grade.failures.push(format!(
                    "{name} interval{interval_text} does not cover the truth {}",
                    fmt_value(&name, *truth)
                ));
            }
        }
        text.push(line);
    }
    text.join(", ")
}

fn grade(run: &Run) -> Grade {
    let mut grade = Grade::default();
    let json = match &run.json {
        Ok(json) => json,
        Err(error) => {
            grade.verdict = format!("ERROR: {error}");
            grade.failures.push(format!("diagnose failed: {error}"));
            return grade;
        }
    };
    let inflow = run.inflow;
    let set = &run.set;
    let ranking: Vec<&Value> = json["ranking"].as_array().into_iter().flatten().collect();
    let winner_entry = ranking.first().copied();
    let winner = winner_entry.map(|e| {
        identify(
            e["effect"].as_str().unwrap_or("?"),
            explicit_form(e),
            inflow,
        )
    });
    let within = json["within_tolerance"].as_bool() == Some(true)
        || json["verdict_sentence"]
            .as_str()
            .is_some_and(|s| s.contains("consistent within tolerance"));
    let verdict_named = !json["verdict"].is_null();

    match set.kind.as_str() {
        "null" => {
            grade.verdict = if verdict_named {
                format!("missing: {}", label(winner.as_ref().unwrap()))
            } else if within {
                "consistent within tolerance".into()
            } else {
                "no significant effect (no tolerance verdict)".into()
            };
            if let (true, Some(entry)) = (verdict_named, winner_entry) {
                grade.fitted = check_coverage(entry, &Expected::none(), &mut grade);
                grade.rms = rms_pair(entry);
            }
            if !within {
                grade
                    .failures
                    .push("a null set must be \"consistent within tolerance\"".into());
            }
        }
        "single" => {
            let expected = &set.expected[0];
            match (verdict_named, &winner, winner_entry) {
                (true, Some(winner), Some(entry)) => {
                    grade.verdict = label(winner);
                    grade.rms = rms_pair(entry);
                    if matches(winner, expected) {
                        grade.fitted = check_coverage(entry, expected, &mut grade);
                    } else {
                        grade.fitted = check_coverage(entry, &Expected::none(), &mut grade);
                        if flagged_together(json, winner, expected, inflow) {
                            grade.verdict.push_str(" (flagged with the truth)");
                        } else {
                            grade.failures.push(format!(
                                "named {} first, the hidden effect is {}",
                                label(winner),
                                expected.describe()
                            ));
                        }
                    }
                }
                _ => {
                    grade.verdict = "nothing named".into();
                    grade
                        .failures
                        .push(format!("the hidden {} was not named", expected.describe()));
                }
            }
        }
        _ => {
            let sequence: Vec<&Value> = json["sequence"].as_array().into_iter().flatten().collect();
            let named: Vec<(String, String)> = sequence
                .iter()
                .filter_map(|stage| {
                    let verdict = stage["verdict"].as_str()?;
                    // `model` in a stage is the model's label, not a form.
                    let form = ["verdict_form", "form", "variant"]
                        .iter()
                        .find_map(|key| stage.get(*key).and_then(Value::as_str));
                    Some(identify(verdict, form, inflow))
                })
                .collect();
            grade.verdict = if named.is_empty() {
                "nothing named".into()
            } else {
                named.iter().map(label).collect::<Vec<_>>().join(" → ")
            };
            grade.rms = sequence
                .iter()
                .filter_map(|s| s["rms_pct"].as_f64())
                .map(|r| format!("{r:.2}"))
                .collect::<Vec<_>>()
                .join(" → ");
            let first_two = &named[..named.len().min(2)];
            for expected in &set.expected {
                if !first_two.iter().any(|n| matches(n, expected)) {
                    grade.failures.push(format!(
                        "{} not named in the first two rounds",
                        expected.describe()
                    ));
                }
            }
            // Per-round fits, when the sequence carries them.
            let mut fitted = Vec::new();
            for (stage, name) in sequence.iter().skip(1).zip(&named) {
                if stage.get("parameters").is_none() {
                    continue;
                }
                if let Some(expected) = set.expected.iter().find(|e| matches(name, e)) {
                    fitted.push(check_coverage(stage, expected, &mut grade));
                }
            }
            grade.fitted = if fitted.is_empty() {
                "(per-round fits not in the JSON)".into()
            } else {
                fitted.join("; ")
            };
        }
    }
    grade
}

fn rms_pair(entry: &Value) -> String {
    match (
        entry["rms_before_pct"].as_f64(),
        entry["rms_after_pct"].as_f64(),
    ) {
        (Some(before), Some(after)) => format!("{before:.2} → {after:.2}"),
        _ => String::new(),
    }
}

impl Expected {
    fn none() -> Expected {
        Expected {
            effect: String::new(),
            forms: vec![],
            parameters: vec![],
            forms_match: false,
        }
    }

    fn describe(&self) -> String {
        if self.forms.is_empty() {
            self.effect.clone()
        } else {
            format!("{} [{}]", self.effect, self.forms.join("|"))
        }
    }
}

/// Prints the table; returns per base (sets meeting the acceptance, intervals covering the
/// truth, intervals checked).
fn print_table(runs: &[Run]) -> BTreeMap<String, (usize, usize, usize)> {
    let mut passed = BTreeMap::new();
    println!(
        "\n{:<27} {:<11} {:<40} {:<5} {:<58} {:<22} fitted (interval)",
        "set", "base", "hidden truth", "pass", "verdict", "power RMS %"
    );
    for run in runs {
        let grade = grade(run);
        let base = run.inflow.unwrap_or("file");
        let ok = grade.failures.is_empty();
        let tally = passed.entry(base.to_string()).or_insert((0, 0, 0));
        tally.0 += ok as usize;
        tally.1 += grade.coverage.0;
        tally.2 += grade.coverage.1;
        println!(
            "{:<27} {:<11} {:<40} {:<5} {:<58} {:<22} {}",
            run.set.name,
            base,
            run.set.hidden,
            if ok { "yes" } else { "NO" },
            grade.verdict,
            grade.rms,
            grade.fitted
        );
        for failure in &grade.failures {
            println!("{:<27} {:<11}   ✘ {failure}", "", "");
        }
    }
    passed
}

#[test]
fn independent_sets_diagnosis_table() {
    let runs = runs();
    let passed = print_table(runs);
    let per_base = runs.len() / 2;
    for (base, (count, covered, checked)) in &passed {
        println!(
            "base inflow `{base}`: acceptance met on {count} of {per_base} sets; \
             {covered} of {checked} checked intervals cover the truth"
        );
    }
    for run in runs.iter().filter(|r| r.inflow.is_none()) {
        assert!(
            run.json.is_ok(),
            "diagnose on {} with the aircraft file's base returned no diagnosis: {}",
            run.set.name,
            run.json.as_ref().err().unwrap()
        );
    }
}

/// The acceptance on independent-generator sets: every single-effect set names the hidden effect
/// in the right form first (or a flagged non-separable group containing it), every two-effect set
/// names both in the first two rounds, every null set is "consistent within tolerance" at the
/// default tolerance, and where the catalog has the generator's form the fitted intervals cover
/// the truth (and that form, switched on at the truth, reproduces the generator's effect). Both
/// bases (the aircraft file's inflow and BEMT) must return a diagnosis.
fn assert_acceptance(runs: &[Run], agreement: &[Agreement]) {
    let mut failures: Vec<String> = agreement
        .iter()
        .filter(|r| r.asserted && !agrees(r))
        .map(|r| {
            format!(
                "{} (base {}): the catalog's form differs from the generator's: power {:.2} %, \
                 collective {:.3}° {}",
                r.set, r.base, r.power, r.collective, r.note
            )
        })
        .collect();
    for run in runs {
        for failure in grade(run).failures {
            failures.push(format!(
                "{} (base {}): {failure}",
                run.set.name,
                run.inflow.unwrap_or("file")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} acceptance failures on independent-generator sets:\n  {}",
        failures.len(),
        failures.join("\n  ")
    );
}

/// The part of the acceptance that holds today, asserted in full: with a BEMT base (whose
/// model-form error against the generator, 0.7 % T625 class and 0.05 % Dragon class in power, is
/// inside the default tolerance) every null set is "consistent within tolerance" and every
/// single-effect set names its hidden effect in the generator's form, intervals covering the truth.
#[test]
fn bemt_base_meets_the_acceptance_on_null_and_single_effect_sets() {
    let mut failures = Vec::new();
    let mut graded = 0;
    for run in runs()
        .iter()
        .filter(|r| r.inflow == Some("bemt") && r.set.kind != "double")
    {
        graded += 1;
        for failure in grade(run).failures {
            failures.push(format!("{} (base bemt): {failure}", run.set.name));
        }
    }
    assert!(
        graded >= 10,
        "only {graded} null/single sets in the manifest"
    );
    assert!(
        failures.is_empty(),
        "{} acceptance failures with a BEMT base:\n  {}",
        failures.len(),
        failures.join("\n  ")
    );
}

#[test]
#[ignore = "full acceptance, both bases and the two-effect sets: not reached. Measured: BEMT base \
            15 of 16 sets (t625_tail_rotor_ground: κ on the power takes the tail rotor's share); \
            the aircraft file's Pitt–Peters base 3 of 16 (its 2.7–3.5 % model-form error against \
            the generator is beyond the tolerance, so the nulls rightly name a missing effect)"]
fn independent_sets_meet_the_diagnosis_acceptance() {
    let runs = runs();
    let agreement = form_agreement();
    print_agreement(&agreement);
    print_table(runs);
    assert_acceptance(runs, &agreement);
}

#[test]
fn grading_reads_forms_from_fields_suffixes_or_the_catalog_default() {
    let kappa_power = Expected {
        effect: "induced_power_factor".into(),
        forms: vec!["power".into()],
        parameters: vec![],
        forms_match: true,
    };
    // Today's catalog has κ only on the induced velocity.
    assert!(!matches(
        &identify("induced_power_factor", None, None),
        &kappa_power
    ));
    assert!(matches(
        &identify("induced_power_factor", Some("power_only"), None),
        &kappa_power
    ));
    assert!(matches(
        &identify("induced_power_factor:power", None, None),
        &kappa_power
    ));
    assert!(matches(
        &identify("induced_power_factor_power_only", None, None),
        &kappa_power
    ));
    assert_eq!(
        identify("ground_effect", Some("hayden"), None),
        ("ground_effect".to_string(), "hayden".to_string())
    );
    let tip = Expected {
        effect: "tip_loss".into(),
        forms: vec!["annul".into(), "prandtl_f".into()],
        parameters: vec![],
        forms_match: true,
    };
    assert!(matches(&identify("tip_loss", None, Some("bemt")), &tip));
    assert!(!matches(&identify("tip_loss", None, None), &tip));
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/independent/manifest.json");
    assert!(path.exists(), "the committed sets' manifest");
}
