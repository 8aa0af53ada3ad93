//! The workbench on public level-flight data, through the CLI: UH-60A main-rotor power in level
//! flight (US Army Engineering Flight Activity tests in Ballin, NASA TM-88360, 1987, Fig. B1(i);
//! data/level_flight/README.md), read by `rotorfmu compare` and `rotorfmu diagnose` as written.
//! The measured values come from the CSV; the bands are around the values in VALIDATION.md.

use serde_json::Value;
use std::process::Command;

const KT: f64 = 1852.0 / 3600.0;

fn dir() -> String {
    format!("{}/data/level_flight", env!("CARGO_MANIFEST_DIR"))
}

fn data_file() -> String {
    format!("{}/uh60a_level_flight.csv", dir())
}

fn aircraft_file() -> String {
    format!("{}/uh60a.toml", dir())
}

/// (airspeed [m/s], main-rotor power [W]) of every row, read from the SI columns.
fn measured() -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(data_file()).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (v, p) = (column("airspeed [m/s]"), column("main_rotor_power [W]"));
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[v].parse().unwrap(), cells[p].parse().unwrap())
        })
        .collect()
}

fn run(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorfmu"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "rotorfmu {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The file with only the rows at or above `kt` (the clean polar, 50–163 kt), in a temporary
/// directory; `rename` replaces the power header (to read the same numbers as engine-side power).
fn subset(kt: f64, rename: Option<&str>) -> (tempfile::TempDir, String) {
    let text = std::fs::read_to_string(data_file()).unwrap();
    let mut lines = text.lines();
    let mut header = lines.next().unwrap().to_string();
    if let Some(name) = rename {
        header = header.replace("main_rotor_power", name);
    }
    let mut out = header + "\n";
    for l in lines {
        let airspeed_kt: f64 = l.split(',').next().unwrap().parse().unwrap();
        if airspeed_kt >= kt {
            out.push_str(l);
            out.push('\n');
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("uh60a.csv");
    std::fs::write(&path, out).unwrap();
    let path = path.to_str().unwrap().to_string();
    (dir, path)
}

fn compare(data: &str) -> Vec<(f64, f64)> {
    let json = run(&[
        "compare",
        "--aircraft",
        &aircraft_file(),
        "--data",
        data,
        "--json",
    ]);
    json["comparison"]["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["measured_power"].as_f64().unwrap(),
                p["predicted_power"].as_f64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn compare_reads_main_rotor_power_and_predicts_the_main_rotor_alone() {
    let rows = measured();
    let points = compare(&data_file());
    assert_eq!(points.len(), rows.len(), "every row is compared");
    // The loader's measured power is the file's (the hp column, which agrees with the W one).
    for ((_, file_power), (loaded, _)) in rows.iter().zip(&points) {
        assert!(
            (loaded / file_power - 1.0).abs() < 1e-5,
            "{loaded} vs {file_power}"
        );
    }
    // Error at 50–163 kt against the CSV's values: RMS 14.6 % (VALIDATION.md), ±1 point.
    let errors: Vec<f64> = rows
        .iter()
        .zip(&points)
        .filter(|((v, _), _)| *v >= 50.0 * KT)
        .map(|((_, m), (_, predicted))| 100.0 * (predicted - m) / m)
        .collect();
    assert_eq!(errors.len(), 6);
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    assert!((rms - 14.6).abs() < 1.0, "RMS {rms:.2} % at 50–163 kt");

    // The same numbers as a `power` column are compared with the engine-side power, which adds
    // the tail rotor and the losses: more, at every point.
    let (_dir, engine_file) = subset(0.0, Some("power"));
    let engine = compare(&engine_file);
    for ((_, main_rotor), (_, engine_side)) in points.iter().zip(&engine) {
        assert!(
            engine_side > &(main_rotor * 1.02),
            "engine side {engine_side} vs main rotor {main_rotor}"
        );
    }
}

#[test]
fn diagnose_names_parasite_area_on_the_level_flight_polar() {
    // The aircraft's fuselage-only flat-plate area, switched off: diagnose must find it missing
    // and recover f from the measured polar.
    let file_area = 2.19;
    let (_dir, polar) = subset(50.0, None);
    let json = run(&[
        "diagnose",
        "--aircraft",
        &aircraft_file(),
        "--data",
        &polar,
        "--effects",
        "-parasite_drag",
        "--json",
    ]);
    assert_eq!(json["points"].as_u64(), Some(6));
    assert_eq!(
        json["verdict"].as_str(),
        Some("parasite_drag"),
        "{}",
        json["verdict_sentence"]
    );
    let winner = &json["ranking"][0];
    assert_eq!(winner["effect"].as_str(), Some("parasite_drag"));
    assert_eq!(winner["named"].as_bool(), Some(true));
    let f = winner["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "flat_plate_area")
        .unwrap();
    let value = f["value"].as_f64().unwrap();
    let low = f["interval"][0].as_f64().unwrap();
    let high = f["interval"][1].as_f64().unwrap();
    // Measured: 3.13 m² [2.47, 3.79]. The data ask for more than the fuselage alone (hub and
    // rotor drag), and the interval says so.
    assert!((value - 3.13).abs() < 0.25, "f = {value}");
    assert!(low <= value && value <= high);
    assert!(
        low > file_area,
        "interval [{low}, {high}] includes the fuselage-only {file_area}"
    );
    let rms_after = winner["rms_after_pct"].as_f64().unwrap();
    assert!(rms_after < 5.0, "power RMS after {rms_after:.2} %");
}
