//! `rotorfmu compare` on the real test-stand data in `../shared/data/` (Caradonna & Tung, NASA
//! TM-81232, 1981; Harrington, NACA TN-2318, 1951), run as a user runs it.
//!
//! The measured values are read here straight from the CSV files (not through the workbench's
//! loader), and the errors are recomputed from them: the numbers are checked against the data, and
//! against the error `tests/validation_datasets.rs` records for the same model and points.

use serde_json::Value;
use std::collections::HashMap;
use std::process::Command;

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/");
const AIRCRAFT: &str = "examples/aircraft/validation/";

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

fn compare_json(aircraft: &str, data: &str, extra: &[&str]) -> Value {
    let aircraft = format!("{AIRCRAFT}{aircraft}");
    let data = format!("{DATA}{data}");
    let mut args = vec![
        "compare",
        "--aircraft",
        &aircraft,
        "--data",
        &data,
        "--json",
    ];
    args.extend(extra);
    let (out, err, ok) = rotorfmu(&args);
    assert!(ok, "compare {data} failed: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("not JSON ({e}): {out}"))
}

/// Data rows of a shared CSV by file line (2 = first data row), cells by column name (the part
/// before ` [unit]`; the first column of that name).
fn csv_rows(file: &str) -> HashMap<usize, HashMap<String, String>> {
    let text = std::fs::read_to_string(format!("{DATA}{file}")).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.split(" [").next().unwrap().trim().to_string())
        .collect();
    lines
        .enumerate()
        .map(|(i, line)| {
            let mut row = HashMap::new();
            for (name, cell) in names.iter().zip(line.split(',')) {
                row.entry(name.clone())
                    .or_insert_with(|| cell.trim().to_string());
            }
            (i + 2, row)
        })
        .collect()
}

/// Mean and RMS of `errors`.
fn mean_rms(errors: &[f64]) -> (f64, f64) {
    let n = errors.len() as f64;
    (
        errors.iter().sum::<f64>() / n,
        (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
    )
}

/// Percent errors of `quantity`: predicted (from the JSON points) against the value in the CSV
/// column `column`, for the lines `keep` accepts.
fn errors_against_csv(
    json: &Value,
    file: &str,
    quantity: &str,
    column: &str,
    keep: &dyn Fn(&HashMap<String, String>) -> bool,
) -> Vec<f64> {
    let rows = csv_rows(file);
    let mut errors = Vec::new();
    for point in json["comparison"]["points"].as_array().unwrap() {
        let line = point["line"].as_u64().unwrap() as usize;
        let row = &rows[&line];
        if !keep(row) {
            continue;
        }
        let measured: f64 = row[column].parse().unwrap();
        let predicted = point["values"][quantity]["predicted"].as_f64().unwrap();
        assert_eq!(
            point["values"][quantity]["measured"].as_f64().unwrap(),
            measured,
            "line {line}: the loader's {quantity} is not the file's"
        );
        errors.push(100.0 * (predicted / measured - 1.0));
    }
    errors
}

#[test]
fn caradonna_tung_thrust_coefficient_at_the_measured_collective() {
    for (extra, recorded_mean, recorded_rms) in [
        // BEMT + Prandtl tip loss (the aircraft file) and plain BEMT: the values
        // tests/validation_datasets.rs records for the same model.
        (&[][..], 25.74, 26.71),
        (&["--effects", "-tip_loss"][..], 35.31, 36.01),
    ] {
        let json = compare_json("caradonna_tung.toml", "caradonna_tung_hover.csv", extra);
        assert_eq!(json["kind"], "stand");
        let c = &json["comparison"];
        assert_eq!(c["quantities"], serde_json::json!(["thrust_coefficient"]));
        assert!(
            c["failed"].as_array().unwrap().is_empty(),
            "{}",
            c["failed"]
        );
        let errors = errors_against_csv(
            &json,
            "caradonna_tung_hover.csv",
            "thrust_coefficient",
            "CT",
            &|_| true,
        );
        assert_eq!(errors.len(), 13, "every row of the file is compared");
        let (mean, rms) = mean_rms(&errors);
        let reported = c["thrust_coefficient"]["percent"]["mean"].as_f64().unwrap();
        assert!((reported - mean).abs() < 1e-9, "{reported} vs {mean}");
        assert!((c["thrust_coefficient"]["percent"]["rms"].as_f64().unwrap() - rms).abs() < 1e-9);
        // BEMT over-predicts this low-aspect-ratio rotor at every collective.
        assert!(errors.iter().all(|e| *e > 0.0), "{errors:?}");
        assert!(
            (mean - recorded_mean).abs() <= 1.0 && (rms - recorded_rms).abs() <= 1.0,
            "{extra:?}: C_T error mean {mean:.2} %, RMS {rms:.2} % (recorded {recorded_mean}, \
             {recorded_rms})"
        );
    }
}

#[test]
fn harrington_power_coefficient_at_the_measured_thrust() {
    // (file, recorded mean, recorded RMS of C_P error over the `ok` and `overlap` points):
    // tests/validation_datasets.rs, BEMT + Prandtl for the single rotors, uniform inflow + κ +
    // Padthe k = 1 for the coaxial ones (what each aircraft file switches on).
    for (set, recorded_mean, recorded_rms) in [
        ("harrington_rotor1_single", -0.38, 4.18),
        ("harrington_rotor2_single", 0.89, 3.44),
        ("harrington_rotor1_coax", -0.47, 6.08),
        ("harrington_rotor2_coax", 6.63, 9.13),
    ] {
        let file = format!("{set}.csv");
        let json = compare_json(&format!("{set}.toml"), &file, &[]);
        let c = &json["comparison"];
        assert_eq!(
            c["quantities"],
            serde_json::json!(["power_coefficient_at_thrust", "figure_of_merit_at_thrust"]),
            "{set}: no collective in the file, so only the at-thrust readings"
        );
        let rows = csv_rows(&file);
        assert_eq!(c["points"].as_array().unwrap().len(), rows.len(), "{set}");
        let all = errors_against_csv(&json, &file, "power_coefficient_at_thrust", "CP", &|_| true);
        let (mean_all, _) = mean_rms(&all);
        let reported = c["power_coefficient_at_thrust"]["percent"]["mean"]
            .as_f64()
            .unwrap();
        assert!(
            (reported - mean_all).abs() < 1e-9,
            "{set}: {reported} vs {mean_all}"
        );
        let located = errors_against_csv(&json, &file, "power_coefficient_at_thrust", "CP", &|r| {
            matches!(r["quality"].as_str(), "ok" | "overlap")
        });
        let (mean, rms) = mean_rms(&located);
        assert!(
            (mean - recorded_mean).abs() <= 1.0 && (rms - recorded_rms).abs() <= 1.0,
            "{set}: C_P error over ok + overlap points mean {mean:.2} %, RMS {rms:.2} % \
             (recorded {recorded_mean}, {recorded_rms})"
        );
        // The model trims to the measured thrust, so its figure of merit is the file's C_T with
        // the predicted C_P: C_T^1.5/(√2 C_P) (the file's FM column is rounded to 3 decimals).
        for point in c["points"].as_array().unwrap() {
            let line = point["line"].as_u64().unwrap() as usize;
            let ct: f64 = rows[&line]["CT"].parse().unwrap();
            let cp = point["values"]["power_coefficient_at_thrust"]["predicted"]
                .as_f64()
                .unwrap();
            let fm = &point["values"]["figure_of_merit_at_thrust"];
            let expected = ct.powf(1.5) / (2f64.sqrt() * cp);
            let predicted = fm["predicted"].as_f64().unwrap();
            assert!(
                (predicted / expected - 1.0).abs() < 1e-6,
                "{set} line {line}: FM {predicted}, C_T^1.5/(√2 C_P) {expected}"
            );
            let file_fm: f64 = rows[&line]["FM"].parse().unwrap();
            assert_eq!(fm["measured"].as_f64().unwrap(), file_fm);
        }
    }
}

#[test]
fn stand_data_in_text_diagnose_report_and_a_bad_unit() {
    let aircraft = format!("{AIRCRAFT}caradonna_tung.toml");
    let data = format!("{DATA}caradonna_tung_hover.csv");
    let (out, err, ok) = rotorfmu(&["compare", "--aircraft", &aircraft, "--data", &data]);
    assert!(ok, "{err}");
    assert!(out.contains("13 points, test stand"), "{out}");
    assert!(
        out.contains("C_T at the measured collective and rotor speed (thrust_coefficient):"),
        "{out}"
    );
    assert!(out.contains("thrust_coefficient error: mean +25."), "{out}");
    assert!(out.contains("where it fails: thrust_coefficient"), "{out}");

    // diagnose and the HTML report read stand data too (tests/workbench_stand_diagnose.rs has
    // the diagnosis itself): text out, a page with one measured-vs-predicted plot per quantity.
    let (out, err, ok) = rotorfmu(&["diagnose", "--aircraft", &aircraft, "--data", &data]);
    assert!(ok, "{err}");
    assert!(
        out.contains("base model: tip_loss (13 points") && out.contains("missing effect: "),
        "{out}"
    );
    let report = std::env::temp_dir().join(format!("rotorfmu-stand-{}", std::process::id()));
    let (_, err, ok) = rotorfmu(&[
        "compare",
        "--aircraft",
        &aircraft,
        "--data",
        &data,
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert!(
        html.contains("measured vs predicted thrust_coefficient") && html.contains("<svg"),
        "{html}"
    );
    let _ = std::fs::remove_dir_all(&report);

    // Flight data without power still says which column is missing.
    let bad = std::env::temp_dir().join(format!("rotorfmu-stand-{}.csv", std::process::id()));
    std::fs::write(&bad, "mass [kg],collective [deg]\n3000,8\n").unwrap();
    let (_, err, ok) = rotorfmu(&[
        "compare",
        "--aircraft",
        &aircraft,
        "--data",
        bad.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("required column power is missing"),
        "{err}"
    );
    std::fs::write(&bad, "collective [deg],rpm [1/min],CT [%]\n8,1250,0.46\n").unwrap();
    let (_, err, ok) = rotorfmu(&[
        "compare",
        "--aircraft",
        &aircraft,
        "--data",
        bad.to_str().unwrap(),
    ]);
    std::fs::remove_file(&bad).ok();
    assert!(!ok);
    assert!(
        err.contains("line 1, column 3 (`CT [%]`): `%` is not a unit of thrust_coefficient"),
        "{err}"
    );
}

#[test]
fn dimensional_stand_data_agrees_with_its_coefficients() {
    // The same Caradonna–Tung points written as a whirl tower would log them: thrust in N at
    // ISA sea level. The model must give the same percent error as on C_T.
    let rows = csv_rows("caradonna_tung_hover.csv");
    let radius = 1.143;
    let area = std::f64::consts::PI * radius * radius;
    let mut csv = String::from("collective [deg],rotor_speed [rpm],thrust [N]\n");
    let mut lines: Vec<&usize> = rows.keys().collect();
    lines.sort();
    for line in lines {
        let row = &rows[line];
        let rpm: f64 = row["rpm"].parse().unwrap();
        let ct: f64 = row["CT"].parse().unwrap();
        let tip = rpm * std::f64::consts::PI / 30.0 * radius;
        csv.push_str(&format!(
            "{},{rpm},{:.6}\n",
            row["collective"],
            ct * 1.225 * area * tip * tip
        ));
    }
    let path = std::env::temp_dir().join(format!("rotorfmu-stand-n-{}.csv", std::process::id()));
    std::fs::write(&path, csv).unwrap();
    let (out, err, ok) = rotorfmu(&[
        "compare",
        "--aircraft",
        &format!("{AIRCRAFT}caradonna_tung.toml"),
        "--data",
        path.to_str().unwrap(),
        "--json",
    ]);
    std::fs::remove_file(&path).ok();
    assert!(ok, "{err}");
    let dimensional: Value = serde_json::from_str(&out).unwrap();
    let coefficients = compare_json("caradonna_tung.toml", "caradonna_tung_hover.csv", &[]);
    let mean = |v: &Value, q: &str| v["comparison"][q]["percent"]["mean"].as_f64().unwrap();
    let (n, c) = (
        mean(&dimensional, "thrust"),
        mean(&coefficients, "thrust_coefficient"),
    );
    assert!((n - c).abs() < 1e-3, "thrust {n} % vs C_T {c} %");
}
