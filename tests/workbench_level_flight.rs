//! The workbench on level-flight data: points with an airspeed are trimmed in level flight (force
//! balance with fuselage drag), so `diagnose` can name a missing parasite area and recover it.
//! The data are synthetic from this model (`synth`); the same claim on data from the independent
//! generator's level-flight sets is `tests/independent_level_flight.rs`.

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

const AIRCRAFT: &str = "examples/aircraft/t625_class.toml";
/// Hover, 4.8–6.2 t, sea level and 5 000 ft, 20–120 kt.
const CONDITIONS: &str = "examples/data/t625_level_conditions.csv";
/// The hidden flat-plate area [m²] (the aircraft file says 1.8).
const HIDDEN_AREA: f64 = 2.6;

fn rotorfmu(args: &[&str]) -> (String, String, bool) {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorfmu"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        out.status.success(),
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorfmu-workbench-level-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn diagnose(aircraft: &str, data: &str, extra: &[&str]) -> Value {
    let mut args = vec!["diagnose", "--aircraft", aircraft, "--data", data, "--json"];
    args.extend_from_slice(extra);
    let (out, err, ok) = rotorfmu(&args);
    assert!(ok, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn a_hidden_parasite_area_is_named_and_recovered_and_the_true_one_is_left_alone() {
    // The truth: the same aircraft with a larger flat-plate area.
    let text =
        std::fs::read_to_string(format!("{}/{AIRCRAFT}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let line = text
        .lines()
        .find(|l| l.starts_with("flat_plate_area ="))
        .unwrap();
    let truth_text = text.replace(line, &format!("flat_plate_area = {HIDDEN_AREA}"));
    assert_ne!(truth_text, text);
    let truth = scratch("truth.toml");
    std::fs::write(&truth, truth_text).unwrap();
    let data = scratch("level.csv");
    let (_, err, ok) = rotorfmu(&[
        "synth",
        "--aircraft",
        truth.to_str().unwrap(),
        "--conditions",
        CONDITIONS,
        "--seed",
        "7",
        "-o",
        data.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(err.contains("36 points written"), "{err}");

    // The base without fuselage drag: parasite_drag is named, f recovered within its interval.
    let d = diagnose(
        AIRCRAFT,
        data.to_str().unwrap(),
        &["--effects", "-parasite_drag"],
    );
    let first = &d["ranking"][0];
    assert_eq!(first["effect"], "parasite_drag", "{:#}", d["ranking"]);
    assert_eq!(first["named"], true);
    assert_eq!(d["verdict"], "parasite_drag");
    let area = first["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "flat_plate_area")
        .unwrap();
    let value = area["value"].as_f64().unwrap();
    let [low, high] = [0, 1].map(|i| area["interval"][i].as_f64().unwrap());
    println!(
        "flat_plate_area {value:.3} [{low:.3}, {high:.3}] m² (hidden {HIDDEN_AREA}); power RMS {:.2} % → {:.2} %",
        first["rms_before_pct"].as_f64().unwrap(),
        first["rms_after_pct"].as_f64().unwrap()
    );
    assert!(low <= HIDDEN_AREA && HIDDEN_AREA <= high, "{area:#}");
    assert!((value - HIDDEN_AREA).abs() < 0.1 * HIDDEN_AREA, "{area:#}");
    assert!(first["rms_after_pct"].as_f64().unwrap() < 1.5);

    // The base with the true area: nothing is named.
    let null = diagnose(truth.to_str().unwrap(), data.to_str().unwrap(), &[]);
    assert_eq!(
        null["within_tolerance"], true,
        "{}",
        null["verdict_sentence"]
    );
    assert!(null["verdict"].is_null(), "{}", null["verdict_sentence"]);
}
