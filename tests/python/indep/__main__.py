"""Command line: `python -m indep {generate,replicate,synth,list}` (run from tests/python)."""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from . import aircraft as aircraft_file
from . import datasets, hidden, logs, performance, readme

DEFAULT_OUT = datasets.REPO / "tests" / "data" / "independent"


def percent(text):
    text = text.strip()
    return float(text[:-1]) / 100.0 if text.endswith("%") else float(text)


def generate(args):
    out = Path(args.out)
    (out / "noise_free").mkdir(parents=True, exist_ok=True)
    entries = []
    for data_set in datasets.SETS:
        datasets.write_set(data_set, out)
        datasets.write_set(data_set, out / "noise_free", noise=False)
        entry = datasets.manifest_entry(data_set)
        entry["noise_free_file"] = f"noise_free/{data_set.file}"
        entries.append(entry)
    datasets.write_manifest(out, entries)
    level_entries = []
    for data_set in datasets.LEVEL_SETS:
        log, result = datasets.level_truth(data_set)
        datasets.write_level_set(data_set, out, result=result, log=log)
        datasets.write_level_set(data_set, out / "noise_free", noise=False, result=result, log=log)
        level_entries.append(datasets.level_manifest_entry(data_set))
    datasets.write_level_manifest(out, level_entries)
    (out / "README.md").write_text(readme.render(entries, level_entries))
    print(f"{len(entries)} hover and {len(level_entries)} level-flight sets (and their noise-free twins) in {out}",
          file=sys.stderr)


def replicate(args):
    data_set = datasets.by_name(args.set)
    hidden_effects = data_set.hidden if args.hidden is None else hidden.parse(args.hidden)
    hidden_effects = datasets.scaled(hidden_effects, args.scale)
    log = datasets.campaign(data_set.family)
    if args.extra_conditions:
        log = log.extended(logs.read_conditions(args.extra_conditions))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    entries = []
    width = len(str(args.count))
    for index in range(args.count):
        seed = args.first_seed + index
        name = f"{data_set.name}_r{index + 1:0{width}d}.csv"
        datasets.write_set(data_set, out, seed=seed, log=log, hidden=hidden_effects, name=name)
        entry = datasets.manifest_entry(data_set, file=name, seed=seed, hidden=hidden_effects)
        entry["replicate"] = index + 1
        entry["scale"] = args.scale
        entry["extra_conditions"] = args.extra_conditions
        entries.append(entry)
    datasets.write_manifest(out, entries)
    print(f"{args.count} replicates of {data_set.name} ({hidden_effects.spec()}) in {out}", file=sys.stderr)


def synth(args):
    craft = aircraft_file.load(args.aircraft)
    log = logs.read_conditions(args.conditions)
    result = performance.hover(craft, hidden.parse(args.hidden), log.conditions())
    if args.noise_free:
        power, collective = result.engine_power / 1000.0, np.degrees(result.collective)
    else:
        power, collective = logs.measure(
            result.engine_power, result.collective, percent(args.noise), args.collective_noise_deg, args.seed
        )
    logs.write(args.output, log, power, collective, power_decimals=args.power_decimals)


def list_sets(_args):
    for data_set in datasets.SETS:
        print(json.dumps(datasets.manifest_entry(data_set), ensure_ascii=False))


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m indep", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)

    p = commands.add_parser("generate", help="write every committed set, the noise-free nulls, manifest.json and README.md")
    p.add_argument("--out", default=str(DEFAULT_OUT), help="folder (default tests/data/independent)")
    p.set_defaults(run=generate)

    p = commands.add_parser("replicate", help="N noise replicates of one set (Monte-Carlo studies)")
    p.add_argument("--set", required=True, help="set name (see `list`)")
    p.add_argument("--count", type=int, default=50)
    p.add_argument("--first-seed", type=int, default=1, help="replicate i uses noise seed FIRST + i − 1")
    p.add_argument("--scale", type=float, default=1.0, help="move every hidden parameter this many times its distance from absent")
    p.add_argument("--hidden", help="replace the set's hidden effects (spec as in `synth`)")
    p.add_argument("--extra-conditions", help="CSV of extra test points appended to the set's conditions")
    p.add_argument("--out", required=True)
    p.set_defaults(run=replicate)

    p = commands.add_parser("synth", help="any aircraft, conditions and hidden effects")
    p.add_argument("--aircraft", required=True)
    p.add_argument("--conditions", required=True, help="CSV with pressure_altitude, oat, mass (site, wheel_height optional)")
    p.add_argument("--hidden", default="none", help="e.g. kappa_power=1.12,ground_cb=1,download=0.03,"
                   "drivetrain.efficiency=0.96,drivetrain.auxiliary_kw=30,tail_rotor=1.15,padthe=0.92,tip_loss=1,kappa_inflow=1.1")
    p.add_argument("--noise", default="1%", help="power noise, one standard deviation")
    p.add_argument("--collective-noise-deg", type=float, default=0.1)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--noise-free", action="store_true")
    p.add_argument("--power-decimals", type=int, default=2)
    p.add_argument("-o", "--output", required=True)
    p.set_defaults(run=synth)

    p = commands.add_parser("list", help="print each set's manifest entry (JSON lines)")
    p.set_defaults(run=list_sets)

    args = parser.parse_args(argv)
    try:
        args.run(args)
    except (ValueError, RuntimeError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
