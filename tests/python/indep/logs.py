"""Flight-test-like logs: test conditions, measurement noise, and the CSV format of the workbench
(header cells `name [unit]`, a text `site` column, kW, kg, ft, degC, deg)."""

import csv
from dataclasses import dataclass, replace

import numpy as np

from .atmosphere import FEET
from .performance import Conditions

KELVIN = 273.15

# unit → (scale, offset) to SI: si = value * scale + offset
_UNITS = {
    "pressure_altitude": {"ft": (FEET, 0.0), "m": (1.0, 0.0)},
    "oat": {"degC": (1.0, KELVIN), "K": (1.0, 0.0)},
    "mass": {"kg": (1.0, 0.0), "lb": (0.45359237, 0.0)},
    "wheel_height": {"ft": (FEET, 0.0), "m": (1.0, 0.0)},
}


@dataclass(frozen=True)
class Log:
    """Test points as logged: the site and the conditions in log units, rounded as written."""

    site: tuple  # str per row
    pressure_altitude_ft: np.ndarray
    oat_degc: np.ndarray
    mass_kg: np.ndarray
    wheel_height_ft: np.ndarray | None  # None: out of ground effect, no column
    mass_decimals: int = 0

    def __len__(self):
        return len(self.site)

    def conditions(self):
        wheel = np.full(len(self), np.nan) if self.wheel_height_ft is None else self.wheel_height_ft * FEET
        return Conditions(
            pressure_altitude=self.pressure_altitude_ft * FEET,
            oat=self.oat_degc + KELVIN,
            mass=np.asarray(self.mass_kg, dtype=float),
            wheel_height=wheel,
        )

    def extended(self, other):
        """This log with another's rows appended (both with or both without wheel heights)."""
        if (self.wheel_height_ft is None) != (other.wheel_height_ft is None):
            raise ValueError("extra conditions must have a wheel_height column exactly when the set has one")
        wheel = None if self.wheel_height_ft is None else np.concatenate([self.wheel_height_ft, other.wheel_height_ft])
        return replace(
            self,
            site=self.site + other.site,
            pressure_altitude_ft=np.concatenate([self.pressure_altitude_ft, other.pressure_altitude_ft]),
            oat_degc=np.concatenate([self.oat_degc, other.oat_degc]),
            mass_kg=np.concatenate([self.mass_kg, other.mass_kg]),
            wheel_height_ft=wheel,
        )


def hover_campaign(sites, masses, wheel_heights_ft, seed, *, fuel_burn_kg=3.5, mass_scatter_kg=2.0, mass_decimals=0):
    """A hover campaign like Ün et al. §4: at each site and gross weight, stabilised hovers at the
    wheel heights in turn (fuel burns between points). `sites` = [(name, altitude ft, OAT degC)];
    wheel_heights_ft None = out of ground effect (one point per weight). Conditions scatter as
    logged ones do (altimetry ±15 ft, OAT drift ±1.2 °C, wheel height ±3 %, weight ± `mass_scatter_kg`),
    from `seed`."""
    rng = np.random.default_rng(seed)
    heights = [None] if wheel_heights_ft is None else list(wheel_heights_ft)
    rows = []
    for site, altitude, oat in sites:
        for mass in masses:
            for index, height in enumerate(heights):
                rows.append((site, altitude, oat, mass - fuel_burn_kg * index, height))
    count = len(rows)
    altitude_scatter = rng.normal(0.0, 15.0, count)
    oat_scatter = rng.normal(0.0, 1.2, count)
    mass_scatter = rng.normal(0.0, mass_scatter_kg, count)
    height_scatter = rng.normal(0.0, 0.03, count)
    altitude = np.array([r[1] for r in rows], dtype=float) + altitude_scatter
    return Log(
        site=tuple(r[0] for r in rows),
        pressure_altitude_ft=np.maximum(np.round(altitude / 10.0) * 10.0, 0.0),
        oat_degc=np.round(np.array([r[2] for r in rows], dtype=float) + oat_scatter, 1),
        mass_kg=np.round(np.array([r[3] for r in rows], dtype=float) + mass_scatter, mass_decimals),
        wheel_height_ft=None
        if wheel_heights_ft is None
        else np.round(np.array([r[4] for r in rows], dtype=float) * (1.0 + height_scatter), 1),
        mass_decimals=mass_decimals,
    )


def measure(truth_power_w, truth_collective_rad, power_noise, collective_noise_deg, seed):
    """Measured power [kW] and collective [deg]: power × (1 + N(0, σ_P)), collective + N(0, σ_θ).
    Draw order: every row's power noise, then every row's collective noise."""
    rng = np.random.default_rng(seed)
    count = truth_power_w.size
    power = truth_power_w * (1.0 + power_noise * rng.standard_normal(count)) / 1000.0
    collective = np.degrees(truth_collective_rad) + collective_noise_deg * rng.standard_normal(count)
    return power, collective


def write(path, log, power_kw, collective_deg, *, power_decimals):
    header = ["site [-]", "pressure_altitude [ft]", "oat [degC]", "mass [kg]"]
    if log.wheel_height_ft is not None:
        header.append("wheel_height [ft]")
    header += ["power [kW]", "collective [deg]"]
    with open(path, "w", newline="") as handle:
        out = csv.writer(handle, lineterminator="\n")
        out.writerow(header)
        for i in range(len(log)):
            row = [log.site[i], f"{log.pressure_altitude_ft[i]:.0f}", f"{log.oat_degc[i]:.1f}", f"{log.mass_kg[i]:.{log.mass_decimals}f}"]
            if log.wheel_height_ft is not None:
                row.append(f"{log.wheel_height_ft[i]:.1f}")
            row += [f"{power_kw[i]:.{power_decimals}f}", f"{collective_deg[i]:.2f}"]
            out.writerow(row)


def read_conditions(path):
    """Reads test conditions (the same CSV format; power/collective columns ignored): `site [-]`
    (optional), `pressure_altitude [ft|m]`, `oat [degC|K]`, `mass [kg|lb]`, `wheel_height [ft|m]`
    (optional). Values are kept in log units (ft, degC, kg)."""
    with open(path, newline="") as handle:
        table = list(csv.reader(handle))
    if not table:
        raise ValueError(f"{path}: empty file")
    columns = {}
    for index, cell in enumerate(table[0]):
        name, _, unit = cell.strip().partition("[")
        columns[name.strip()] = (index, unit.rstrip("]").strip())
    for needed in ("pressure_altitude", "oat", "mass"):
        if needed not in columns:
            raise ValueError(f"{path}: line 1: no `{needed}` column")

    def column(name, to_unit):
        index, unit = columns[name]
        if unit not in _UNITS[name]:
            raise ValueError(f"{path}: line 1: unit `{unit}` of `{name}` not one of {', '.join(_UNITS[name])}")
        scale, offset = _UNITS[name][unit]
        to_scale, to_offset = _UNITS[name][to_unit]
        values = []
        for line, row in enumerate(table[1:], start=2):
            try:
                values.append((float(row[index]) * scale + offset - to_offset) / to_scale)
            except (ValueError, IndexError):
                raise ValueError(f"{path}: line {line}, column {index + 1}: `{name}` is not a number") from None
        return np.array(values)

    rows = len(table) - 1
    site = tuple(row[columns["site"][0]] for row in table[1:]) if "site" in columns else ("extra",) * rows
    return Log(
        site=site,
        pressure_altitude_ft=column("pressure_altitude", "ft"),
        oat_degc=column("oat", "degC"),
        mass_kg=column("mass", "kg"),
        wheel_height_ft=column("wheel_height", "ft") if "wheel_height" in columns else None,
        mass_decimals=2,
    )


@dataclass(frozen=True)
class LevelLog:
    """Level-flight test points as logged (ft, degC, kg, kt), rounded as written."""

    site: tuple
    pressure_altitude_ft: np.ndarray
    oat_degc: np.ndarray
    mass_kg: np.ndarray
    airspeed_kt: np.ndarray

    def __len__(self):
        return len(self.site)

    def conditions(self):
        from .level import KNOT, LevelConditions

        return LevelConditions(
            pressure_altitude=self.pressure_altitude_ft * FEET,
            oat=self.oat_degc + KELVIN,
            mass=np.asarray(self.mass_kg, dtype=float),
            airspeed=self.airspeed_kt * KNOT,
        )


def level_campaign(sites, masses, speeds_kt, seed, *, fuel_burn_kg=8.0):
    """A level-flight speed sweep at each site and gross weight (fuel burns between points).
    Conditions scatter as logged ones do (altimetry ±15 ft, OAT ±1.2 °C, weight ±2 kg, true
    airspeed ±0.5 kt), from `seed`."""
    rng = np.random.default_rng(seed)
    rows = [(site, altitude, oat, mass - fuel_burn_kg * i, speed)
            for site, altitude, oat in sites for mass in masses for i, speed in enumerate(speeds_kt)]
    count = len(rows)
    altitude = np.array([r[1] for r in rows]) + rng.normal(0.0, 15.0, count)
    oat = np.array([r[2] for r in rows]) + rng.normal(0.0, 1.2, count)
    mass = np.array([r[3] for r in rows]) + rng.normal(0.0, 2.0, count)
    speed = np.array([r[4] for r in rows]) + rng.normal(0.0, 0.5, count)
    return LevelLog(
        site=tuple(r[0] for r in rows),
        pressure_altitude_ft=np.maximum(np.round(altitude / 10.0) * 10.0, 0.0),
        oat_degc=np.round(oat, 1),
        mass_kg=np.round(mass, 0),
        airspeed_kt=np.round(speed, 1),
    )


def write_level(path, log, power_kw, *, power_decimals):
    with open(path, "w", newline="") as handle:
        out = csv.writer(handle, lineterminator="\n")
        out.writerow(["site [-]", "pressure_altitude [ft]", "oat [degC]", "mass [kg]", "airspeed [kt]", "power [kW]"])
        for i in range(len(log)):
            out.writerow([log.site[i], f"{log.pressure_altitude_ft[i]:.0f}", f"{log.oat_degc[i]:.1f}",
                          f"{log.mass_kg[i]:.0f}", f"{log.airspeed_kt[i]:.1f}", f"{power_kw[i]:.{power_decimals}f}"])
