//! `--report DIR`: write the self-contained HTML page of a validation run.

use super::CliError;
use rotorfmu::workbench::report::{Stage, render};
use std::path::{Path, PathBuf};

/// Write `DIR/index.html`; returns its path.
pub fn write_report(
    dir: &Path,
    title: &str,
    data_file: &str,
    stages: &[Stage],
) -> Result<PathBuf, CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError(format!("{}: cannot create: {e}", dir.display())))?;
    let path = dir.join("index.html");
    std::fs::write(&path, render(title, data_file, stages))
        .map_err(|e| CliError(format!("{}: cannot write: {e}", path.display())))?;
    Ok(path)
}

/// Write an already rendered page to `DIR/index.html`; returns its path.
pub fn write_html(dir: &Path, html: &str) -> Result<PathBuf, CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError(format!("{}: cannot create: {e}", dir.display())))?;
    let path = dir.join("index.html");
    std::fs::write(&path, html)
        .map_err(|e| CliError(format!("{}: cannot write: {e}", path.display())))?;
    Ok(path)
}

/// The workbench half of `rotorfmu demo`: on embedded data, find the missing effect, add it,
/// watch the error fall; print the error-falls tables and write `build/report/`.
pub fn demo_story(overrides: &super::Overrides) -> Result<(), CliError> {
    use rotorfmu::aircraft::Aircraft;
    use rotorfmu::reference_data::{DRAGON50_HOVER_CSV, DRAGON50_TOML, T625_CLASS_TOML};
    use rotorfmu::workbench::diagnose::{DiagnoseOptions, SequenceStage, diagnose_sequence};
    use rotorfmu::workbench::measurements::{LoadOptions, Quantity, parse_measurements};

    const T625_HIDDEN: &str = include_str!("../../examples/data/t625_hidden_effects.csv");
    let options = LoadOptions {
        required: vec![Quantity::Mass, Quantity::Power],
        grouping_columns: Vec::new(),
    };
    let stories = [
        (
            "Dragon 50 hover flight test (12 points), isolated rotors",
            "dragon50.html",
            DRAGON50_TOML,
            false,
            "-rotor_interference",
            DRAGON50_HOVER_CSV,
            "data/dragon50_hover.csv",
            1,
        ),
        (
            "T625-class synthetic hover set with hidden ground effect and download (1 % / 0.1° noise)",
            "index.html",
            T625_CLASS_TOML,
            true,
            "",
            T625_HIDDEN,
            "examples/data/t625_hidden_effects.csv",
            3,
        ),
    ];
    let dir = Path::new("build/report");
    let mut pages = Vec::new();
    for (title, page, aircraft, bare, effects, csv, file, rounds) in stories {
        let model = super::Overrides {
            // The story's own effects, not the user's `--effects`.
            effects: Some(effects.to_string()),
            bare,
            ..overrides.clone()
        }
        .model(Aircraft::from_toml_str(aircraft)?)?;
        let set = parse_measurements(csv, file, &options)?;
        let diagnose_options = DiagnoseOptions {
            refit_base: true,
            ..DiagnoseOptions::default()
        };
        let stages: Vec<SequenceStage> =
            diagnose_sequence(&model, &set, &diagnose_options, rounds, &mut |_, _| {})
                .map_err(|e| CliError(e.to_string()))?;
        outln!();
        outln!("{title}: the error falls");
        outln!(
            "  model                      power mean  power RMS  collective RMS  verdict of diagnose"
        );
        for s in &stages {
            let (mean, rms) = s
                .comparison
                .power
                .as_ref()
                .map_or((f64::NAN, f64::NAN), |p| (p.percent.mean, p.percent.rms));
            let collective = s
                .comparison
                .collective_deg
                .as_ref()
                .map_or("-".to_string(), |e| format!("{:.2}°", e.rms));
            let verdict = s
                .diagnosis
                .as_ref()
                .map_or("-".to_string(), |d| d.verdict_sentence.clone());
            outln!(
                "  {:<26} {:+8.2} % {:8.2} %  {:>14}  {}",
                s.label,
                mean,
                rms,
                collective,
                verdict
            );
        }
        let report: Vec<Stage> = stages
            .iter()
            .map(|s| Stage {
                label: s.label.clone(),
                comparison: s.comparison.clone(),
                diagnosis: s.diagnosis.clone(),
            })
            .collect();
        pages.push((page, title, file, report));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError(format!("{}: cannot create: {e}", dir.display())))?;
    for (page, title, file, report) in &pages {
        let mut html = render(title, file, report);
        // Link the two pages of the story.
        let other = if *page == "index.html" {
            "<p>Next: <a href=\"dragon50.html\">Dragon 50 flight test</a></p>"
        } else {
            "<p>Back: <a href=\"index.html\">T625-class hidden effects</a></p>"
        };
        html = html.replacen("</h1>", &format!("</h1>\n{other}"), 1);
        let path = dir.join(page);
        std::fs::write(&path, html)
            .map_err(|e| CliError(format!("{}: cannot write: {e}", path.display())))?;
    }
    outln!();
    outln!("report written to {}", dir.join("index.html").display());
    Ok(())
}
