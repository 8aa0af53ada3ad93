"""FMPy's simulate_fmu on the rotor FMU in level-flight trim: weight and airspeed as start values,
then an input table stepping the airspeed to a second value halfway. Prints the power the FMU
reports before and after the step, one line each, for the Rust test to compare with `trim`.

usage: fmpy_level_trim.py FMU WEIGHT_N AIRSPEED_M_S SECOND_AIRSPEED_M_S
"""

import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu

path, weight, first, second = sys.argv[1], *map(float, sys.argv[2:5])
description = read_model_description(path)
names = [v.name for v in description.modelVariables]
assert "trim_level_flight" in names and "pitch_attitude" in names, names
table = np.array(
    [(0.0, first), (0.5, first), (0.5, second), (1.0, second)],
    dtype=[("time", np.float64), ("airspeed", np.float64)],
)
result = simulate_fmu(
    path,
    start_time=0.0,
    stop_time=1.0,
    output_interval=0.01,
    start_values={"trim_level_flight": True, "weight": weight, "airspeed": first},
    input=table,
    output=["power", "collective_used", "cyclic_longitudinal_used", "pitch_attitude", "airspeed"],
)
before = result[result["time"] <= 0.45]
after = result[result["time"] >= 0.6]
assert np.all(before["power"] == before["power"][-1]), "the power moved at constant inputs"
print(f"fmi {description.fmiVersion}")
print(f"power at {first} m/s: {float(before['power'][-1])!r} W")
print(f"power at {second} m/s: {float(after['power'][-1])!r} W")
print(f"pitch at {first} m/s: {float(before['pitch_attitude'][-1])!r} rad")
