"""README.md of tests/data/independent, rendered from the set definitions (so it cannot drift)."""

from . import datasets

_HOVER = "Ün, Gümüş, Malatyalı and Polat Aydemir, *Analysis and flight test comparison for hover performance* (T625 Gökbey)"
_TWIN = "*Comparison of different inflow models for intermeshing rotors* (DLR, Dragon 50 / superARTIS)"


def _value(name, value):
    if name == "auxiliary_power":
        return f"{value / 1000:g} kW"
    return f"{value:g}"


def _sites(family):
    spec = datasets.FAMILIES[family]
    return ", ".join(f"{name} {alt:g} ft / {oat:g} °C" for name, alt, oat in spec.sites)


def render(entries, level_entries=()):
    t625, dragon = datasets.FAMILIES["t625"], datasets.FAMILIES["dragon"]
    lines = [
        "# Independent-generator data sets",
        "",
        "Hover flight-test-like logs made by `tests/python/indep`, a second hover-performance code that",
        "shares no code with `src/`: its own blade-element momentum theory with Prandtl's tip loss iterated",
        "per annulus on 200 annuli, its own airfoil, trim, tail rotor, drivetrain and hidden effects. Only",
        "the geometry is shared: it reads the same aircraft files with Python's `tomllib`. The base model",
        "therefore differs from these data by a real model-form error, as it does from real measurements.",
        "This file is written by the generator; edit `tests/python/indep/datasets.py` or `readme.py`.",
        "",
        "Regenerate (numpy 2.4.6 in the venv; the output is byte-identical, checked by",
        "`tests/independent_generator.rs`):",
        "",
        "```sh",
        "cd tests/python && ../../.venv/bin/python -m indep generate      # or $ROTORFMU_PYTHON -m indep generate",
        "```",
        "",
        "## The generator's physics",
        "",
        "| part | form | reference |",
        "|---|---|---|",
        "| atmosphere | ISA pressure from the pressure altitude, density from the logged OAT | ICAO Doc 7488 |",
        "| annulus balance | 4Fλ_i(λ_c + λ_i + λ_int) r dr = ½σU²(c_l cos φ − c_d sin φ) dr, exact inflow angle φ, Newton per annulus | Leishman, *Principles of Helicopter Aerodynamics* (2006), ch. 3 |",
        "| tip loss | F = (2/π) acos(exp(−f/s)), f = (N_b/2)(1 − r)/(rφ), F and λ iterated to a fixed point; s = 0 off | Prandtl; Leishman ch. 3 |",
        "| section | c_l = aα to ±c_l,max, c_d = d0 + d1α + d2α² (the aircraft file's polar) | — |",
        "| power | C_P = Σ ½σU²(c_l sin φ + c_d cos φ) r dr; induced part Σ (λ_b − λ_c) dC_T | Leishman ch. 3 |",
        "| trim | secant on θ_0.75 to T = W(1 + f)/(n cos Γ) | Ün et al. §3.3 (download) |",
        "| tail rotor | T_TR = (P_MR/Ω)/L_tail; P_TR = κ_TR T_TR √(T_TR/2ρA_TR) + ρA_TR V_tip³ σ c_d0/8 | " + _HOVER + ", eqs 1, 3–5 |",
        "| engine power | P_eng = (P_MR + P_TR)/η + P_aux | Ün et al., eq 9 with an efficiency |",
        "| κ on the power | P_i → κ P_i after the trim; collective unchanged (as NDARC applies it) | Ün et al., eq 6 |",
        "| κ on the inflow | blades see κ λ_i, the momentum mass flow keeps λ_i: P_i ≈ κ P_i and the collective rises | momentum theory with a κ on the induced velocity |",
        "| ground effect | blades see λ_i (1 − s (R/4z)²), z = hub height above ground | Cheeseman & Bennett, ARC R&M 3021 (1955) |",
        "| Padthe coupling | λ_int = k · mean(λ_i of the other rotor) in the blade angle and in the mass flow (symmetric twin) | " + _TWIN + ", eqs 12–15, 17–19 |",
        "",
        "Known answers (`python -m unittest indep.test_known_answers`, run by `cargo test --test",
        "independent_generator`): ideal hover power and λ_h = √(C_T/2), Leishman's closed-form BEMT",
        "inflow, κ = 1 limits, the Cheeseman–Bennett ratio, √(1 + k) for the Padthe coupling in hover,",
        "Prandtl's F by hand, tail-rotor and drivetrain formulas, ISA densities, grid convergence of 200",
        "annuli, the noise's size and seeds, and that the committed files are what the generator writes.",
        "",
        "## Test conditions",
        "",
        f"- **T625 class** (`{t625.aircraft}`, main rotor and tail rotor): {_sites('t625')};"
        f" {len(t625.masses)} gross weights {t625.masses[0]:g}…{t625.masses[-1]:g} kg; wheel heights"
        f" {', '.join(f'{h:g}' for h in t625.wheel_heights_ft)} ft — {len(t625.sites) * len(t625.masses) * len(t625.wheel_heights_ft)} rows.",
        f"- **Dragon class** (`{dragon.aircraft}`, twin intermeshing rotors, out of ground effect):"
        f" {_sites('dragon')}; {len(dragon.masses)} masses {dragon.masses[0]:g}…{dragon.masses[-1]:g} kg —"
        f" {len(dragon.sites) * len(dragon.masses)} rows.",
        "- Logged conditions scatter like a real campaign's (seeded, the same for every set of a family:"
        f" T625 seed {t625.conditions_seed}, Dragon seed {dragon.conditions_seed}): pressure altitude ±15 ft,"
        " OAT ±1.2 °C, wheel height ±3 %, weight ±2 kg (Dragon ±0.3 kg) and 3.5 kg of fuel burnt per",
        "  hover point. The generator computes at the conditions as written (rounded), so the model sees",
        "  exactly what made the data.",
        f"- Noise: power × (1 + N(0, σ_P)), collective + N(0, σ_θ); T625 σ_P = {t625.power_noise:.1%},"
        f" Dragon σ_P = {dragon.power_noise:.1%}, both σ_θ = {t625.collective_noise_deg}°. Noise seed per set below.",
        "- Columns: `site [-]`, `pressure_altitude [ft]`, `oat [degC]`, `mass [kg]`, `wheel_height [ft]`",
        "  (T625 only), `power [kW]` (engine side), `collective [deg]` (θ at 0.75 R).",
        "",
        "## The sets",
        "",
        "`base` is the `--effects` the base model is run with (`BARE` = every catalog effect off, as in",
        "WORKBENCH.md; `BARE_TWIN` also switches `rotor_interference` off). *Expected* is what `diagnose`",
        "should name: the catalog effect, its form, and the true catalog parameter values. Forms marked",
        "✓ exist in the catalog with the same meaning, so the fitted interval should cover the truth.",
        "",
        "| set | kind | hidden (generator form) | expected (catalog) | truth | base | seed |",
        "|---|---|---|---|---|---|---|",
    ]
    for e in entries:
        expected = "; ".join(
            f"`{x['effect']}`" + (f" ({x['form']})" if x["form"] else "") + (" ✓" if x["forms_match"] else "")
            for x in e["expected"]
        ) or "nothing: consistent within tolerance"
        truth = "; ".join(", ".join(f"{k} = {_value(k, v)}" for k, v in x["parameters"].items()) for x in e["expected"]) or "—"
        base = "BARE_TWIN" if e["base_effects"] == datasets.BARE_TWIN else "BARE" if e["base_effects"] == datasets.BARE else e["base_effects"]
        lines.append(
            f"| `{e['file']}` | {e['kind']} | `{e['hidden']}` — {e['description']} | {expected} | {truth} | {base} | {e['seed']} |"
        )
    lines += [
        "",
        "`noise_free/` holds every set without noise. On the null sets that is the model-form error",
        "itself; on the others, switching the catalog effect on at the true values should move the base",
        "model's error by what the hidden effect adds, where the forms agree. Measure the base model's",
        "bias against the generator with",
        "",
        "```sh",
        f"BARE={datasets.BARE}",
        "rotorfmu compare --aircraft examples/aircraft/t625_class.toml --data tests/data/independent/noise_free/t625_null.csv --effects $BARE",
        "rotorfmu compare --aircraft examples/aircraft/dragon50.toml --data tests/data/independent/noise_free/dragon_null.csv --effects $BARE,-rotor_interference",
        "```",
        "",
        "`cargo test --release --test independent_generator` measures it (and requires ≥ 1 % somewhere),",
        "runs `rotorfmu diagnose --json` on every set and prints the table of verdicts.",
        "",
    ] + _level_lines(level_entries) + [
        "## Monte-Carlo replicates",
        "",
        "```sh",
        "cd tests/python",
        "python -m indep replicate --set t625_download --count 50 --first-seed 1 --out /tmp/mc_download",
        "python -m indep replicate --set t625_kappa_power --count 50 --scale 0.1 --out /tmp/mc_kappa      # a tenth of κ − 1",
        "python -m indep replicate --set t625_null --count 50 --hidden kappa_power=1.02 --out /tmp/mc_k102",
        "python -m indep replicate --set t625_kappa_power --count 50 --extra-conditions extra.csv --out /tmp/mc_kappa_plus",
        "```",
        "",
        "Replicate i has noise seed `first-seed + i − 1` and the family's conditions (plus any",
        "`--extra-conditions` rows: same CSV columns; `power`/`collective` ignored). `--scale X` moves every",
        "hidden parameter X times its distance from \"absent\" (κ − 1, strength, fraction, 1 − η, P_aux, k);",
        "the tail rotor's κ_TR has no absent value, set it with `--hidden`. Each folder gets a",
        "`manifest.json` in the format of the one here, with the truths updated.",
        "",
        "`python -m indep synth --aircraft A.toml --conditions C.csv --hidden SPEC [--noise 1%]",
        "[--collective-noise-deg 0.1] [--seed N] [--noise-free] -o out.csv` runs the generator on any",
        "conditions; `python -m indep list` prints every set's manifest entry.",
        "",
        "## manifest.json",
        "",
        "One entry per set: `file`, `kind` (null, single, double), `aircraft`, `base_effects`, `hidden`",
        "(the generator spec), `hidden_parameters` (SI), `expected` (per hidden effect: catalog `effect`,",
        "`forms` — words one of which the candidate's form must contain, empty when the effect has one form —,",
        "`parameters` with true values in catalog units, `forms_match`), `power_noise`,",
        "`collective_noise_deg`, `seed`, `conditions_seed`, `noise_free_file`.",
        "",
    ]
    return "\n".join(lines)


def _level_lines(entries):
    """The level-flight section: physics, conditions, sets (from level_manifest.json entries)."""
    if not entries:
        return []
    sites = ", ".join(f"{name} {altitude:.0f} ft / {oat:.0f} °C" for name, altitude, oat in datasets.LEVEL_SITES)
    masses = ", ".join(f"{m:.0f}" for m in datasets.LEVEL_MASSES)
    speeds = datasets.LEVEL_SPEEDS_KT
    lines = [
        "## Level flight",
        "",
        "`tests/python/indep/level.py` trims a single main rotor aircraft in level flight with its own",
        "blade-element rotor, integrated over 72 azimuths and the same 200 annuli (Johnson, *Helicopter",
        "Theory*, 1980, ch. 5; Leishman, *Principles of Helicopter Aerodynamics*, 2006, ch. 5):",
        "",
        "| part | form |",
        "|---|---|",
        "| frame | tip-path plane tilted forward by α; blades flap with it, only the coning β_0 is left: U_P = λ + μβ_0 cos ψ |",
        "| inflow | uniform Glauert, λ = μ tan α + C_T/(2√(μ² + λ²)) (Leishman eq 2.122) |",
        "| section | U_T = r + μ sin ψ, U_R = μ cos ψ; lift from (U_T, U_P), c_l = aα to ±c_l,max; drag along the whole velocity (U_T, U_R, U_P), the file's polar (yawed-flow drag); reverse flow: no lift, drag d0 |",
        "| rotor forces | C_T, C_Q, C_H (H from F_x sin ψ + F_r cos ψ, F_r with −β_0 F_z) as azimuth means of radial sums |",
        "| trim | Newton on (θ_0.75, θ_1c, θ_1s) for C_T and zero first-harmonic flap moment; coning β_0 = (γ/a)⟨∫F_z r dr⟩ (central hinge) |",
        "| force balance | T sin α = D + H cos α, T cos α = W + H sin α, D = ½ρV²f (Leishman §5.2) |",
        "| power | main-rotor shaft power ΩQ; tail rotor and drivetrain as in hover when hidden (Glauert edgewise inflow on the tail rotor) |",
        "",
        "Known answers: the hover limit is uniform-inflow momentum theory; the force balance holds at the",
        "trim; with a constant-drag section the power is the energy method T v_i + σc_d0/8 (1 + 4.65μ²)",
        "ρAV_T³ + DV within 0.5 % up to μ 0.29.",
        "",
        f"Conditions (conditions seed {datasets.LEVEL_CONDITIONS_SEED}): {sites}; gross weights {masses} kg;",
        f"true airspeed {speeds[0]:.0f} … {speeds[-1]:.0f} kt in {speeds[1] - speeds[0]:.0f}-kt steps, one sweep per weight",
        f"(8 kg of fuel between points) — {len(datasets.LEVEL_SITES) * len(datasets.LEVEL_MASSES) * len(speeds)} rows.",
        "Scatter: altitude ±15 ft, OAT ±1.2 °C, weight ±2 kg, airspeed ±0.5 kt. Columns: `site [-]`,",
        "`pressure_altitude [ft]`, `oat [degC]`, `mass [kg]`, `airspeed [kt]`, `power [kW]` (main-rotor",
        "shaft power, no collective column). What each set hides is in `level_manifest.json`.",
        "",
        "| set | kind | hidden | expected (catalog) | base | noise | seed |",
        "|---|---|---|---|---|---|---|",
    ]
    for entry in entries:
        expected = "; ".join(
            f"`{e['effect']}` " + ", ".join(f"{k} = {v:g} m²" for k, v in e["parameters"].items())
            for e in entry["expected"]
        ) or "nothing: consistent within tolerance"
        base = "BARE" if entry["base_effects"] == datasets.BARE else "BARE,-parasite_drag"
        lines.append(
            f"| `{entry['file']}` | {entry['kind']} | {entry['description']} | {expected} | {base} "
            f"| {entry['power_noise'] * 100:.1f}% | {entry['seed']} |"
        )
    lines += [
        "",
        "`BARE` here leaves the aircraft file's `parasite_drag` and `radial_flow_drag` on.",
        "`tests/independent_level_flight.rs` measures the base's model-form error on the noise-free",
        "null and runs `rotorfmu diagnose --json` on both sets:",
        "",
        "```sh",
        "rotorfmu compare --aircraft examples/aircraft/t625_class.toml --data tests/data/independent/noise_free/t625_level_null.csv --effects $BARE",
        "rotorfmu diagnose --aircraft examples/aircraft/t625_class.toml --data tests/data/independent/t625_level_parasite.csv --effects $BARE,-parasite_drag",
        "```",
        "",
    ]
    return lines
