//! `rotorfmu compare`: predicted against measured power and collective at every test point of
//! flight data; on test-stand data, every measured quantity at the measured controls.

use super::{CliError, Overrides, load_aircraft};
use clap::Args;
use rotorfmu::workbench::compare::{Comparison, compare};
use rotorfmu::workbench::measurements::{
    ErrorKind, LoadOptions, MeasurementKind, MeasurementSet, Quantity, load_measurements,
};
use rotorfmu::workbench::report::Stage;
use rotorfmu::workbench::spanwise::{
    SpanwiseComparison, compare_spanwise, is_spanwise_header, load_spanwise,
};
use rotorfmu::workbench::stand::{STAND_QUANTITIES, Setting, StandComparison, compare_stand};
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Aircraft file (TOML).
    #[arg(long)]
    pub aircraft: PathBuf,
    /// Measurements (CSV, `name [unit]` headers): flight data (mass, power, collective) or
    /// test-stand data (collective, rotor speed, thrust, torque or their coefficients).
    #[arg(long)]
    pub data: PathBuf,
    /// Columns to treat as groupings even when numeric (e.g. flight numbers), comma separated.
    #[arg(long, value_delimiter = ',')]
    pub group: Vec<String>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Test-stand data: use only the rows whose text column reads this value, e.g.
    /// `--where rotor=6ft_constant_chord` (one rotor of a file that holds several).
    #[arg(long = "where", value_name = "COLUMN=VALUE")]
    pub select: Option<String>,
    /// Also write a self-contained HTML report to DIR/index.html.
    #[arg(long)]
    pub report: Option<PathBuf>,
    #[command(flatten)]
    pub model: Overrides,
}

/// Read a flight-data file that must have a mass or weight and a measured power, and at least
/// one usable test point. A test-stand file is refused with a sentence that says so.
pub fn load_data(path: &Path, group: &[String]) -> Result<MeasurementSet, CliError> {
    let options = LoadOptions {
        required: vec![Quantity::Mass, Quantity::Power],
        grouping_columns: group.to_vec(),
    };
    let set = load_measurements(path, &options).map_err(|e| {
        if matches!(e.kind, ErrorKind::MissingRequiredColumn { .. })
            && load_as_written(path, group).is_ok_and(|s| s.kind == MeasurementKind::Stand)
        {
            return CliError(format!(
                "{}: test-stand measurements (thrust, torque or their coefficients, no mass): \
                 this command reads flight data (mass or weight, and power); \
                 `rotorfmu compare` reads stand data",
                e.file
            ));
        }
        CliError(e.to_string())
    })?;
    require_points(&set)?;
    Ok(set)
}

/// Read flight data (as [`load_data`]) or test-stand data, whichever the columns say.
fn load_any(path: &Path, group: &[String]) -> Result<MeasurementSet, CliError> {
    let set = load_as_written(path, group)?;
    if set.kind == MeasurementKind::Flight {
        return load_data(path, group);
    }
    require_points(&set)?;
    Ok(set)
}

/// The file with no column required (its kind decides what is needed).
pub fn load_as_written(path: &Path, group: &[String]) -> Result<MeasurementSet, CliError> {
    let options = LoadOptions {
        required: Vec::new(),
        grouping_columns: group.to_vec(),
    };
    load_measurements(path, &options).map_err(|e| CliError(e.to_string()))
}

/// A file without a usable test point is an error: nothing can be compared with it.
pub fn require_points(set: &MeasurementSet) -> Result<(), CliError> {
    if !set.points.is_empty() {
        return Ok(());
    }
    if set.rejected_rows.is_empty() {
        return Err(CliError(format!(
            "{}: no test points: the file has a header but no data rows",
            set.file
        )));
    }
    let reasons: Vec<String> = set
        .rejected_rows
        .iter()
        .take(5)
        .map(|r| format!("  line {}: {}", r.line, r.reason))
        .collect();
    let more = set.rejected_rows.len().saturating_sub(reasons.len());
    Err(CliError(format!(
        "{}: no usable test points: all {} data rows were rejected\n{}{}",
        set.file,
        set.rejected_rows.len(),
        reasons.join("\n"),
        if more > 0 {
            format!("\n  … and {more} more")
        } else {
            String::new()
        }
    )))
}

/// What the loader did without being asked: defaults, notes and rejected rows, one line each.
pub fn loader_sentences(set: &MeasurementSet) -> Vec<String> {
    let mut lines: Vec<String> = set.defaults_applied.iter().map(|d| d.sentence()).collect();
    lines.extend(set.notes.iter().cloned());
    lines.extend(
        set.rejected_rows
            .iter()
            .map(|r| format!("line {} not used: {}", r.line, r.reason)),
    );
    lines
}

pub fn run(args: &CompareArgs, overrides: &Overrides) -> Result<(), CliError> {
    let model = overrides.model(load_aircraft(&args.aircraft)?)?;
    if is_spanwise_file(&args.data) {
        return run_spanwise(args, &model);
    }
    let set = load_any(&args.data, &args.group)?;
    if set.kind == MeasurementKind::Stand {
        let set = select(set, args.select.as_deref())?;
        return run_stand(args, &model, &set);
    }
    let comparison = compare(&model, &set);
    if let Some(dir) = &args.report {
        let effects = model.effects().enabled_names();
        let stage = Stage {
            label: if effects.is_empty() {
                format!("{} (no effects)", model.aircraft().name)
            } else {
                format!("{} ({})", model.aircraft().name, effects.join(", "))
            },
            comparison: comparison.clone(),
            diagnosis: None,
        };
        let path = super::report::write_report(dir, "rotorfmu compare", &set.file, &[stage])?;
        errln!("report written to {}", path.display());
    }
    if args.json {
        let value = json!({
            "aircraft": model.aircraft().name,
            "effects": model.effects().enabled_names(),
            "data": set.file,
            "kind": set.kind,
            "loader": loader_sentences(&set),
            "comparison": comparison,
        });
        outln!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    outln!(
        "{} against {} ({} points), effects: {}",
        model.aircraft().name,
        set.file,
        set.points.len(),
        effect_list(&model.effects().enabled_names())
    );
    for line in loader_sentences(&set) {
        outln!("  note: {line}");
    }
    print_comparison(&comparison);
    Ok(())
}

/// `--where COLUMN=VALUE` on a stand set.
pub fn select(set: MeasurementSet, select: Option<&str>) -> Result<MeasurementSet, CliError> {
    let Some(text) = select else {
        return Ok(set);
    };
    let (column, value) = text
        .split_once('=')
        .ok_or_else(|| CliError(format!("--where {text}: use COLUMN=VALUE")))?;
    let set = rotorfmu::workbench::stand::select_rows(&set, column.trim(), value.trim())
        .map_err(CliError)?;
    require_points(&set)?;
    Ok(set)
}

/// Whether a file's header is that of spanwise stations (an `r/R` column).
pub fn is_spanwise_file(path: &Path) -> bool {
    std::fs::read_to_string(path).is_ok_and(|text| {
        text.lines()
            .find(|l| !l.trim().is_empty())
            .is_some_and(is_spanwise_header)
    })
}

/// `compare` on spanwise stations: measured against BEMT c_l along r/R, per run.
fn run_spanwise(args: &CompareArgs, model: &rotorfmu::model::Rotorcraft) -> Result<(), CliError> {
    let set = load_spanwise(&args.data).map_err(CliError)?;
    let comparison = compare_spanwise(model, &set).map_err(CliError)?;
    if let Some(dir) = &args.report {
        let html = rotorfmu::workbench::report::render_stand(
            "rotorfmu compare",
            &set.file,
            &[],
            &[(model_label(model), comparison.clone())],
            None,
        );
        let path = super::report::write_html(dir, &html)?;
        errln!("report written to {}", path.display());
    }
    if args.json {
        let value = json!({
            "aircraft": model.aircraft().name,
            "effects": model.effects().enabled_names(),
            "data": set.file,
            "kind": "spanwise",
            "comparison": { "section_lift_coefficient": comparison },
        });
        outln!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    outln!(
        "{} against {} ({} stations in {} runs, spanwise c_l by BEMT), effects: {}",
        model.aircraft().name,
        set.file,
        comparison.count,
        comparison.runs.len(),
        effect_list(&model.effects().enabled_names())
    );
    print_spanwise(&comparison);
    Ok(())
}

/// "Caradonna-Tung model rotor (tip_loss)".
pub fn model_label(model: &rotorfmu::model::Rotorcraft) -> String {
    let effects = model.effects().enabled_names();
    if effects.is_empty() {
        format!("{} (no effects)", model.aircraft().name)
    } else {
        format!("{} ({})", model.aircraft().name, effects.join(", "))
    }
}

/// The spanwise comparison as text (shared with `diagnose`).
pub fn print_spanwise(c: &SpanwiseComparison) {
    for run in &c.runs {
        outln!();
        outln!("run {} (collective {:.2}°):", run.run, run.collective_deg);
        outln!(" line |  r/R  | c_l meas | c_l pred |  error");
        for p in &run.points {
            outln!(
                " {:4} | {:5.3} | {:8.4} | {:8.4} | {:+7.4}",
                p.line,
                p.r,
                p.measured,
                p.predicted,
                p.error
            );
        }
        outln!(
            "run {}: c_l RMS error {:.4}, mean {:+.4}",
            run.run,
            run.rms,
            run.mean
        );
    }
    outln!(
        "section_lift_coefficient error: RMS {:.4}, mean {:+.4} ({} stations)",
        c.rms,
        c.mean,
        c.count
    );
}

/// `compare` on test-stand data: every measured quantity at the measured controls.
fn run_stand(
    args: &CompareArgs,
    model: &rotorfmu::model::Rotorcraft,
    set: &MeasurementSet,
) -> Result<(), CliError> {
    let comparison = compare_stand(model, set);
    if let Some(dir) = &args.report {
        let html = rotorfmu::workbench::report::render_stand(
            "rotorfmu compare",
            &set.file,
            &[(model_label(model), comparison.clone())],
            &[],
            None,
        );
        let path = super::report::write_html(dir, &html)?;
        errln!("report written to {}", path.display());
    }
    if comparison.quantities.is_empty() && comparison.failed.is_empty() {
        return Err(CliError(format!(
            "{}: nothing to compare: no point measures a positive thrust, torque or power at a \
             collective, or a torque or power together with a positive thrust",
            set.file
        )));
    }
    if args.json {
        let value = json!({
            "aircraft": model.aircraft().name,
            "effects": model.effects().enabled_names(),
            "data": set.file,
            "kind": set.kind,
            "loader": loader_sentences(set),
            "comparison": comparison,
        });
        outln!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    outln!(
        "{} against {} ({} points, test stand), effects: {}",
        model.aircraft().name,
        set.file,
        set.points.len(),
        effect_list(&model.effects().enabled_names())
    );
    for line in loader_sentences(set).iter().chain(&comparison.notes) {
        outln!("  note: {line}");
    }
    print_stand_comparison(&comparison);
    Ok(())
}

/// The human-readable stand comparison: one block per measured quantity.
fn print_stand_comparison(c: &StandComparison) {
    for q in &STAND_QUANTITIES {
        let Some(e) = c.quantity(q.key) else {
            continue;
        };
        outln!();
        outln!("{} ({}):", e.description, q.key);
        let (angle, unit) = match q.setting {
            Setting::Collective => ("θ0 [deg]", q.unit),
            Setting::Thrust => ("θ0 trim", q.unit),
        };
        let unit = if unit == "-" {
            String::new()
        } else {
            format!(" [{unit}]")
        };
        outln!(
            " line | {angle:>8} | Ω [rpm] | {:>14} | {:>14} |  err %",
            format!("measured{unit}"),
            format!("predicted{unit}")
        );
        for p in &c.points {
            let Some(v) = p.values.get(q.key) else {
                continue;
            };
            let angle = match q.setting {
                Setting::Collective => p.collective,
                Setting::Thrust => p.collective_at_thrust,
            };
            outln!(
                " {:4} | {:>8} | {:7.0} | {:>14} | {:>14} | {:>6}",
                p.line,
                angle.map_or("-".into(), |a| format!("{:.2}", a.to_degrees())),
                p.rotor_speed * 30.0 / std::f64::consts::PI,
                significant(v.measured),
                significant(v.predicted),
                v.error_pct.map_or("-".into(), |e| format!("{e:+.2}"))
            );
        }
        outln!(
            "{} error: mean {:+.2} %, RMS {:.2} %, max |e| {:.2} % ({} points{})",
            q.key,
            e.errors.percent.mean,
            e.errors.percent.rms,
            e.errors.percent.max_abs,
            e.lines.len(),
            if e.not_positive > 0 {
                format!(
                    "; {} with a measurement ≤ 0 left out, no percent error",
                    e.not_positive
                )
            } else {
                String::new()
            }
        );
        outln!("{} error [%] against each condition:", q.key);
        print_trends(&e.trends);
        outln!("where it fails: {}", e.where_it_fails);
    }
    for f in &c.failed {
        outln!(" {:4} | could not be predicted: {}", f.line, f.reason);
    }
}

/// Four significant digits, fixed or exponent as the size asks.
fn significant(v: f64) -> String {
    if v != 0.0 && !(0.01..1e6).contains(&v.abs()) {
        format!("{v:.4e}")
    } else {
        format!("{v:.4}")
    }
}

/// The human-readable comparison (shared with `diagnose`).
pub fn print_comparison(c: &Comparison) {
    outln!();
    outln!(
        " line | P meas [kW] | P pred [kW] |  err %  | θ0 meas | θ0 pred | err [deg] | z/R  | CT/σ"
    );
    for p in &c.points {
        let opt = |v: Option<f64>, f: &dyn Fn(f64) -> String| v.map_or("     -".into(), f);
        outln!(
            " {:4} | {:>11} | {:11.1} | {:>7} | {:>7} | {:7.2} | {:>9} | {:4.2} | {:.3}",
            p.line,
            opt(p.measured_power, &|v| format!("{:.1}", v / 1000.0)),
            p.predicted_power / 1000.0,
            opt(p.power_error_pct, &|v| format!("{v:+.2}")),
            opt(p.measured_collective, &|v| format!("{:.2}", v.to_degrees())),
            p.predicted_collective.to_degrees(),
            opt(p.collective_error_deg, &|v| format!("{v:+.2}")),
            p.derived.z_over_r.min(99.0),
            p.derived.ct_over_sigma,
        );
    }
    for f in &c.failed {
        outln!(" {:4} | trim failed: {}", f.line, f.reason);
    }
    outln!();
    if let Some(e) = &c.power {
        outln!(
            "power error: mean {:+.2} %, RMS {:.2} %, max |e| {:.2} %  ({:+.1} / {:.1} / {:.1} kW)",
            e.percent.mean,
            e.percent.rms,
            e.percent.max_abs,
            e.absolute.mean / 1000.0,
            e.absolute.rms / 1000.0,
            e.absolute.max_abs / 1000.0
        );
    }
    if let Some(e) = &c.collective_deg {
        outln!(
            "collective error: mean {:+.2}°, RMS {:.2}°, max |e| {:.2}°",
            e.mean,
            e.rms,
            e.max_abs
        );
    }
    if !c.failed.is_empty() {
        outln!(
            "{} point(s) could not be trimmed (listed above)",
            c.failed.len()
        );
    }
    outln!();
    outln!("power error [%] against each condition:");
    print_trends(&c.trends);
    outln!();
    outln!("where it fails: {}", c.where_it_fails);
}

fn print_trends(trends: &[rotorfmu::workbench::compare::ResidualTrend]) {
    for t in trends {
        match (t.correlation, t.slope_pct_per_unit) {
            (Some(r), Some(s)) => outln!(
                "  {:<20} correlation {:+.2}, slope {:+.3} %{}",
                t.condition,
                r,
                s,
                if t.unit == "-" || t.unit.is_empty() {
                    String::new()
                } else {
                    format!("/{}", t.unit)
                }
            ),
            _ => outln!("  {:<20} constant on this data", t.condition),
        }
    }
}

/// `a, b, c`, or `none`.
pub fn effect_list(names: &[&str]) -> String {
    if names.is_empty() {
        "none".to_string()
    } else {
        names.join(", ")
    }
}
