//! A user's effect that acts inside the blade-element sweep, through the CLI: the example
//! `custom_section_drag` is the rotorfmu CLI plus a leading-edge-erosion drag increment the
//! catalog does not have. synth hides it in data (noise on), diagnose names it first and
//! recovers its parameter, and `--apply` writes it into the aircraft file.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const BARE: &str = "-induced_power_factor,-tip_loss,-ground_effect,-tail_rotor,-download,\
-drivetrain_losses,-vortex_ring_state";

/// The example binary, built once by this test (integration tests get no path to examples).
fn example_binary() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let status = Command::new(env!("CARGO"))
        .args([
            "build",
            "--release",
            "--quiet",
            "--example",
            "custom_section_drag",
        ])
        .current_dir(root)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the example builds");
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let binary = target.join("release").join("examples").join(format!(
        "custom_section_drag{}",
        std::env::consts::EXE_SUFFIX
    ));
    assert!(binary.exists(), "{}", binary.display());
    binary
}

fn run(binary: &Path, args: &[&str]) -> (String, String, bool) {
    let out = Command::new(binary)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the example runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        out.status.success(),
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorfmu-effect-hooks-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn diagnose_names_a_users_section_drag_effect_hidden_in_synthetic_data() {
    let binary = example_binary();
    let (out, err, ok) = run(&binary, &["effects"]);
    assert!(ok, "{err}");
    assert!(out.contains("leading_edge_erosion"), "{out}");

    // Hidden at a tip increment of 0.006 (not its default 0.004, where the fit starts).
    let truth = 0.006;
    let aircraft = scratch("eroded.toml");
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/aircraft/t625_class.toml"),
    )
    .unwrap();
    std::fs::write(
        &aircraft,
        format!("{base}\n[effects.leading_edge_erosion]\ntip_drag_increment = {truth}\n"),
    )
    .unwrap();
    let data = scratch("eroded.csv");
    let conditions = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/data/t625_hover_conditions.csv")
        .display()
        .to_string();
    let hidden = format!("{BARE},+leading_edge_erosion");
    let (_, err, ok) = run(
        &binary,
        &[
            "synth",
            "--aircraft",
            aircraft.to_str().unwrap(),
            "--conditions",
            &conditions,
            "--effects",
            &hidden,
            "--noise",
            "1%",
            "--seed",
            "5",
            "-o",
            data.to_str().unwrap(),
        ],
    );
    assert!(ok, "{err}");
    let hidden_list = err.split("hidden effects on: ").nth(1).unwrap_or_default();
    assert!(
        hidden_list
            .split(';')
            .next()
            .unwrap()
            .contains("leading_edge_erosion"),
        "{err}"
    );

    // The plain aircraft (the erosion off): diagnose must find it among the catalog.
    let plain = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/aircraft/t625_class.toml")
        .display()
        .to_string();
    let fixed = scratch("fixed.toml");
    let (out, err, ok) = run(
        &binary,
        &[
            "diagnose",
            "--aircraft",
            &plain,
            "--data",
            data.to_str().unwrap(),
            "--effects",
            BARE,
            "--apply",
            fixed.to_str().unwrap(),
            "--json",
        ],
    );
    assert!(ok, "{err}");
    let d: Value = serde_json::from_str(&out).unwrap();
    let ranking = d["ranking"].as_array().unwrap();
    let labels: Vec<&str> = ranking
        .iter()
        .map(|r| r["label"].as_str().unwrap())
        .collect();
    assert_eq!(d["verdict"], "leading_edge_erosion", "{labels:?}");
    assert_eq!(ranking[0]["effect"], "leading_edge_erosion");
    assert_eq!(ranking[0]["named"], true);
    let parameter = &ranking[0]["parameters"][0];
    assert_eq!(parameter["name"], "tip_drag_increment");
    let value = parameter["value"].as_f64().unwrap();
    let interval: Vec<f64> = parameter["interval"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!(
        interval[0] <= truth && truth <= interval[1],
        "fitted {value}, interval {interval:?}, truth {truth}"
    );
    assert!((value / truth - 1.0).abs() < 0.25, "fitted {value}");
    // The runner-up explains the data worse.
    assert!(
        ranking[0]["rms_after_pct"].as_f64().unwrap()
            < ranking[1]["rms_after_pct"].as_f64().unwrap()
    );

    // --apply wrote the user's effect with its fitted value; compare with it shows the error fall.
    let text = std::fs::read_to_string(&fixed).unwrap();
    assert!(text.contains("[effects.leading_edge_erosion]"), "{text}");
    let rms = |aircraft: &str, effects: &str| -> f64 {
        let (out, err, ok) = run(
            &binary,
            &[
                "compare",
                "--aircraft",
                aircraft,
                "--data",
                data.to_str().unwrap(),
                "--effects",
                effects,
                "--json",
            ],
        );
        assert!(ok, "{err}");
        let c: Value = serde_json::from_str(&out).unwrap();
        c["comparison"]["power"]["percent"]["rms"].as_f64().unwrap()
    };
    let before = rms(&plain, BARE);
    let after = rms(fixed.to_str().unwrap(), BARE);
    assert!(after < 0.6 * before, "power RMS {before} % → {after} %");
}
