"""FMPy master-loop cost per communication step of the rotor FMU against the plain C do-nothing
FMU (`../shared/bench/nullfmu.c`, the floor of what any FMU costs an importer): per step, set 4
inputs, doStep 1 ms, get 8 outputs. Runs alternate between the two FMUs; the ratio printed is
median(rotor runs) / median(null runs), with every run and the machine load, since the machine
is shared. Any do-nothing FMU with at least 4 inputs and 8 outputs can stand in for the C one
(e.g. the Rust-shell `null_io.fmu`, to separate the shell's cost from the model's). Run by hand:

    cargo build --release                                  # the FMU library and rotorfmu
    target/release/rotorfmu fmu -o build/rotorfmu.fmu      # Dragon 50
    bash ../shared/bench/make_nullfmu.sh build/cnull       # build/cnull/NullFMU.fmu
    .venv/bin/python examples/bench_master_loop.py build/rotorfmu.fmu build/cnull/NullFMU.fmu
    .venv/bin/python examples/bench_master_loop.py build/rotorfmu.fmu build/cnull/NullFMU.fmu --vary

With --vary every input changes every step (collective, weight, rotor speed, airspeed), as in a
co-simulation with other FMUs: nothing the rotor FMU computed for the last step's inputs can be
reused.
"""

import argparse
import math
import os
import statistics
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROTOR_INPUTS = ["collective", "weight", "rotor_speed", "airspeed"]
ROTOR_OUTPUTS = ["power", "torque", "thrust", "lambda0", "collective_used", "rotor[1].power", "rotor[2].power", "vertical_acceleration"]


class Loop:
    """One instance in step mode and the references its loop sets and gets."""

    def __init__(self, path, inputs, outputs):
        description = read_model_description(path)
        variables = {v.name: v for v in description.modelVariables}
        self.slave = FMU2Slave(
            guid=description.guid,
            unzipDirectory=extract(path),
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName="bench",
        )
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.inputs = [variables[name].valueReference for name in inputs]
        self.values = [float(variables[name].start) for name in inputs]
        self.outputs = [variables[name].valueReference for name in outputs]
        self.time = 0.0
        self.schedule = None

    def vary(self, starts):
        """Change every input every step from now on (a table of 1 000 steps, repeated)."""
        self.schedule = varying_inputs(starts)

    def run(self, steps, step=1e-3):
        """Seconds per step of `steps` master-loop iterations."""
        slave, inputs, values, outputs = self.slave, self.inputs, self.values, self.outputs
        now = self.time
        if self.schedule is not None:
            schedule = self.schedule
            rows = len(schedule)
            start = time.perf_counter()
            for index in range(steps):
                slave.setReal(inputs, schedule[index % rows])
                slave.doStep(now, step)
                slave.getReal(outputs)
                now += step
            elapsed = time.perf_counter() - start
            self.time = now
            return elapsed / steps
        start = time.perf_counter()
        for _ in range(steps):
            slave.setReal(inputs, values)
            slave.doStep(now, step)
            slave.getReal(outputs)
            now += step
        elapsed = time.perf_counter() - start
        self.time = now
        return elapsed / steps


def varying_inputs(starts, rows=1000, step=1e-3):
    """Inputs that move every step around their start values: the first (collective) ±0.5° at
    3 Hz, the others ±2 %, ±1 %, ±1 % at 0.9, 1.7 and 2.3 Hz (an airspeed starting at 0 stays 0).
    One table for both FMUs, so the master does the same work for each."""
    table = []
    for row in range(rows):
        t = row * step
        table.append([
            starts[0] + math.radians(0.5) * math.sin(2 * math.pi * 3.0 * t),
            starts[1] * (1 + 0.02 * math.sin(2 * math.pi * 0.9 * t)),
            starts[2] * (1 + 0.01 * math.sin(2 * math.pi * 1.7 * t)),
            starts[3] * (1 + 0.01 * math.sin(2 * math.pi * 2.3 * t)),
        ])
    return table


def null_loop(null_fmu):
    """The do-nothing FMU's loop: its first 4 inputs and first 8 outputs."""
    variables = read_model_description(null_fmu).modelVariables
    null_inputs = [v.name for v in variables if v.causality == "input"][: len(ROTOR_INPUTS)]
    null_outputs = [v.name for v in variables if v.causality == "output"][: len(ROTOR_OUTPUTS)]
    if (len(null_inputs), len(null_outputs)) != (len(ROTOR_INPUTS), len(ROTOR_OUTPUTS)):
        raise SystemExit(f"{null_fmu} needs at least {len(ROTOR_INPUTS)} inputs and {len(ROTOR_OUTPUTS)} outputs")
    return Loop(null_fmu, null_inputs, null_outputs)


def measure(rotor_fmu, null_fmu, runs=5, steps=20000, vary=False):
    rotor = Loop(rotor_fmu, ROTOR_INPUTS, ROTOR_OUTPUTS)
    null = null_loop(null_fmu)
    if vary:
        rotor.vary(rotor.values)
        null.vary(rotor.values)
    rotor.run(steps // 10)  # warm up caches and the inflow transient
    null.run(steps // 10)
    pairs = []
    for index in range(runs):
        # Alternate which goes first, so a load change within a pair hits both orders.
        if index % 2 == 0:
            pair = (rotor.run(steps), null.run(steps))
        else:
            pair = tuple(reversed((null.run(steps), rotor.run(steps))))
        pairs.append(pair)
    return pairs


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("rotor_fmu")
    parser.add_argument("null_fmu", help="NullFMU.fmu built by ../shared/bench/make_nullfmu.sh")
    parser.add_argument("--runs", type=int, default=5, help="alternating runs (at least 3)")
    parser.add_argument("--steps", type=int, default=20000, help="steps per run")
    parser.add_argument("--vary", action="store_true",
                        help="change every input every step (as a co-simulation with other FMUs does)")
    parser.add_argument("--only", choices=["rotor", "null"], help="run that loop once, untimed (for callgrind)")
    arguments = parser.parse_args()
    if arguments.only:
        rotor = Loop(arguments.rotor_fmu, ROTOR_INPUTS, ROTOR_OUTPUTS)
        loop = rotor if arguments.only == "rotor" else null_loop(arguments.null_fmu)
        if arguments.vary:
            loop.vary(rotor.values)
        loop.run(arguments.steps)
        raise SystemExit(0)
    if arguments.runs < 3:
        parser.error("--runs must be at least 3")
    null_name = read_model_description(arguments.null_fmu).modelName
    load_before = os.getloadavg()
    pairs = measure(arguments.rotor_fmu, arguments.null_fmu, arguments.runs, arguments.steps, arguments.vary)
    load_after = os.getloadavg()
    held = "changed every step" if arguments.vary else "held"
    print(f"master loop: set {len(ROTOR_INPUTS)} inputs ({held}), doStep 1 ms, get {len(ROTOR_OUTPUTS)} outputs; "
          f"{arguments.runs} alternating runs of {arguments.steps} steps")
    print(f"load average (1/5/15 min): before {load_before[0]:.2f}/{load_before[1]:.2f}/{load_before[2]:.2f}, "
          f"after {load_after[0]:.2f}/{load_after[1]:.2f}/{load_after[2]:.2f}, on {os.cpu_count()} cores")
    for index, (rotor_step, null_step) in enumerate(pairs, 1):
        print(f"run {index}: rotorfmu {rotor_step * 1e6:.2f} us, {null_name} {null_step * 1e6:.2f} us, ratio {rotor_step / null_step:.3f}")
    rotor_median = statistics.median(p[0] for p in pairs)
    null_median = statistics.median(p[1] for p in pairs)
    print(f"median: rotorfmu {rotor_median * 1e6:.2f} us, {null_name} {null_median * 1e6:.2f} us")
    print(f"ratio: {rotor_median / null_median:.3f}")
