"""Aircraft geometry read from rotorfmu's aircraft TOML with `tomllib`.

Only numbers are taken from the file (radius, solidity, twist, polar, rotor speed, tail rotor,
hub height, cant); every formula that uses them lives in this package.
"""

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Rotor:
    """One lifting rotor; lengths in m, angles in rad, the polar in 1/rad and 1/rad²."""

    name: str
    radius: float
    blade_count: int
    solidity: float
    twist_per_radius: float  # dθ/d(r/R): linear twist over the whole radius (Leishman's θ_tw)
    root_cutout: float  # r/R where the lifting blade starts
    lift_slope: float
    cl_max: float
    drag_d0: float
    drag_d1: float
    drag_d2: float
    rotor_speed: float  # rad/s
    hub_height: float  # m above the wheels
    shaft_cant: float  # rad, thrust tilted from the vertical
    lock_number: float = 8.0  # γ = ρacR⁴/I_b, sets the coning in forward flight (level.py)

    @property
    def tip_speed(self):
        return self.rotor_speed * self.radius

    @property
    def disc_area(self):
        return math.pi * self.radius**2


@dataclass(frozen=True)
class TailRotor:
    radius: float
    blade_count: int
    solidity: float
    tip_speed: float  # m/s
    arm: float  # m, main shaft to tail-rotor hub
    cd0: float

    @property
    def disc_area(self):
        return math.pi * self.radius**2


@dataclass(frozen=True)
class Aircraft:
    name: str
    path: Path
    rotors: tuple
    tail_rotor: TailRotor | None
    download_fraction: float
    drivetrain_efficiency: float
    auxiliary_power: float  # W
    effects: dict  # the file's [effects] table, as written
    flat_plate_area: float = 0.0  # m², fuselage drag D = ½ρV²f (level.py)

    @property
    def is_twin(self):
        return len(self.rotors) == 2


def load(path):
    """Reads an aircraft file; raises ValueError naming the file and the missing key."""
    path = Path(path)
    with open(path, "rb") as handle:
        table = tomllib.load(handle)

    def need(section, key, where):
        if key not in section:
            raise ValueError(f"{path}: [{where}] has no `{key}`")
        return section[key]

    rotors = []
    for index, entry in enumerate(need(table, "rotor", "top level")):
        where = f"rotor #{index + 1}"
        radius = float(need(entry, "radius", where))
        polar = need(entry, "drag_polar", where)
        hub = entry.get("hub_position", [0.0, 0.0, 0.0])
        rotors.append(
            Rotor(
                name=entry.get("name", where),
                radius=radius,
                blade_count=int(need(entry, "blade_count", where)),
                solidity=float(need(entry, "solidity", where)),
                twist_per_radius=math.radians(float(entry.get("twist_deg", 0.0))),
                root_cutout=float(entry.get("root_cutout", 0.0)) / radius,
                lift_slope=float(need(entry, "lift_curve_slope", where)),
                cl_max=float(entry.get("cl_max", 10.0)),
                drag_d0=float(polar.get("d0", 0.0)),
                drag_d1=float(polar.get("d1", 0.0)),
                drag_d2=float(polar.get("d2", 0.0)),
                rotor_speed=float(need(entry, "rotor_speed_rpm", where)) * 2.0 * math.pi / 60.0,
                hub_height=float(hub[2]),
                shaft_cant=math.radians(float(entry.get("shaft_cant_deg", 0.0))),
                lock_number=float(entry.get("lock_number", 8.0)),
            )
        )
    if len(rotors) not in (1, 2):
        raise ValueError(f"{path}: {len(rotors)} rotors; this generator knows single and twin rotors")

    tail = None
    if "tail_rotor" in table:
        t = table["tail_rotor"]
        tail = TailRotor(
            radius=float(need(t, "radius", "tail_rotor")),
            blade_count=int(t.get("blade_count", 4)),
            solidity=float(need(t, "solidity", "tail_rotor")),
            tip_speed=float(need(t, "tip_speed", "tail_rotor")),
            arm=float(need(t, "arm", "tail_rotor")),
            cd0=float(need(t, "cd0", "tail_rotor")),
        )
    drivetrain = table.get("drivetrain", {})
    return Aircraft(
        name=table.get("name", path.stem),
        path=path,
        rotors=tuple(rotors),
        tail_rotor=tail,
        download_fraction=float(table.get("fuselage", {}).get("download_fraction", 0.0)),
        drivetrain_efficiency=float(drivetrain.get("efficiency", 1.0)),
        auxiliary_power=float(drivetrain.get("auxiliary_power", 0.0)),
        effects=table.get("effects", {}),
        flat_plate_area=float(table.get("fuselage", {}).get("flat_plate_area", 0.0)),
    )
