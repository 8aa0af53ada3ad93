//! `rotorfmu diagnose` on level-flight data it did not make: the `t625_level_*` sets in
//! `tests/data/independent/`, written by `tests/python/indep/level.py` (its own blade-element
//! rotor integrated over 72 azimuths × 200 annuli, trimmed in the tip-path plane against weight and
//! fuselage drag, Glauert uniform inflow; no code shared with `src/`). What each set hides is in
//! `tests/data/independent/level_manifest.json`; that the files are what the generator writes is
//! checked by `tests/independent_generator.rs`.
//!
//! Measured on the committed sets (T625 class, 36 points, 20–120 kt, 4.8–6.2 t, 0 and 5 700 ft):
//! the bare base against the noise-free null differs by RMS 0.34 % (max 0.70 %), inside the
//! workbench's 1.5 % power tolerance; the hidden area 2.6 m² is recovered as 2.574 [2.398, 2.750].

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn data(file: &str) -> String {
    repo()
        .join("tests/data/independent")
        .join(file)
        .display()
        .to_string()
}

struct LevelSet {
    file: String,
    noise_free_file: String,
    aircraft: String,
    base_effects: String,
    file_area: f64,
    /// The hidden flat-plate area [m²], if any.
    hidden_area: Option<f64>,
}

fn level_set(name: &str) -> LevelSet {
    let text = std::fs::read_to_string(data("level_manifest.json")).unwrap();
    let json: Value = serde_json::from_str(&text).unwrap();
    let entry = json["sets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == name)
        .unwrap_or_else(|| panic!("{name} in level_manifest.json"));
    let text_of = |key: &str| entry[key].as_str().unwrap().to_string();
    LevelSet {
        file: text_of("file"),
        noise_free_file: text_of("noise_free_file"),
        aircraft: text_of("aircraft"),
        base_effects: text_of("base_effects"),
        file_area: entry["file_flat_plate_area"].as_f64().unwrap(),
        hidden_area: entry["expected"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["effect"] == "parasite_drag")
            .map(|e| e["parameters"]["flat_plate_area"].as_f64().unwrap()),
    }
}

fn rotorfmu(args: &[String]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorfmu"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("the binary runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn diagnose(set: &LevelSet, file: &str, effects: &str) -> Value {
    rotorfmu(&[
        "diagnose".into(),
        "--aircraft".into(),
        set.aircraft.clone(),
        "--data".into(),
        data(file),
        format!("--effects={effects}"),
        "--json".into(),
    ])
}

/// The fitted flat-plate area and its interval of a named parasite_drag at the top of the ranking.
fn named_area(d: &Value) -> (f64, f64, f64) {
    let first = &d["ranking"][0];
    assert_eq!(first["effect"], "parasite_drag", "{:#}", d["ranking"]);
    assert_eq!(first["named"], true, "{}", d["verdict_sentence"]);
    assert_eq!(d["verdict"], "parasite_drag", "{}", d["verdict_sentence"]);
    let area = first["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "flat_plate_area")
        .unwrap();
    let [low, high] = [0, 1].map(|i| area["interval"][i].as_f64().unwrap());
    println!(
        "  {}; power RMS {:.2} % → {:.2} %",
        d["verdict_sentence"].as_str().unwrap(),
        first["rms_before_pct"].as_f64().unwrap(),
        first["rms_after_pct"].as_f64().unwrap()
    );
    (area["value"].as_f64().unwrap(), low, high)
}

#[test]
fn base_model_form_error_on_the_noise_free_level_null_is_inside_the_tolerance() {
    let set = level_set("t625_level_null");
    let json = rotorfmu(&[
        "compare".into(),
        "--aircraft".into(),
        set.aircraft.clone(),
        "--data".into(),
        data(&set.noise_free_file),
        format!("--effects={}", set.base_effects),
        "--json".into(),
    ]);
    assert!(json["comparison"]["failed"].as_array().unwrap().is_empty());
    let errors: Vec<f64> = json["comparison"]["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["power_error_pct"].as_f64().unwrap())
        .collect();
    let n = errors.len() as f64;
    let mean = errors.iter().sum::<f64>() / n;
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    let max = errors.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
    println!(
        "bare base vs the noise-free level null: mean {mean:+.2} %, RMS {rms:.2} %, max |e| {max:.2} % ({} points)",
        errors.len()
    );
    assert_eq!(errors.len(), 36);
    // Measured 0.34 % RMS, 0.70 % max: smaller than the 1 % noise, inside the 1.5 % tolerance.
    assert!(rms < 1.5, "model-form RMS {rms:.2} % exceeds the tolerance");
}

#[test]
fn a_hidden_parasite_area_from_the_independent_generator_is_named_and_recovered() {
    let set = level_set("t625_level_parasite");
    let truth = set.hidden_area.expect("the parasite set hides an area");
    assert!(set.base_effects.contains("-parasite_drag"));
    println!(
        "t625_level_parasite (hidden f = {truth} m², file {}):",
        set.file_area
    );
    let (value, low, high) = named_area(&diagnose(&set, &set.file, &set.base_effects));
    assert!(
        low <= truth && truth <= high,
        "f = {value:.3} [{low:.3}, {high:.3}]"
    );
    assert!((value - truth).abs() < 0.1 * truth, "f = {value:.3}");
}

#[test]
fn the_level_null_names_nothing_and_gives_back_the_file_area() {
    let set = level_set("t625_level_null");
    assert!(set.hidden_area.is_none());
    // The base with the file's fuselage drag: nothing to name.
    let d = diagnose(&set, &set.file, &set.base_effects);
    println!(
        "t625_level_null, base with parasite_drag: {}",
        d["verdict_sentence"]
    );
    assert_eq!(d["within_tolerance"], true, "{}", d["verdict_sentence"]);
    assert!(d["verdict"].is_null(), "{}", d["verdict_sentence"]);
    // The base without it: parasite_drag is named, and the fitted area covers the file's.
    println!("t625_level_null, base without parasite_drag:");
    let effects = format!("{},-parasite_drag", set.base_effects);
    let (value, low, high) = named_area(&diagnose(&set, &set.file, &effects));
    assert!(
        low <= set.file_area && set.file_area <= high,
        "f = {value:.3} [{low:.3}, {high:.3}], file {}",
        set.file_area
    );
}
