"""The committed data sets: which effect each hides, in which form, with which truth and seed.

Each set names the catalog effect (and form) that `rotorfmu diagnose` should find, with the
catalog parameters' true values, so tests/independent_generator.rs can grade the diagnosis.
"""

import json
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from . import aircraft as aircraft_file
from . import hidden as hidden_mod
from . import logs, performance
from .hidden import HiddenEffects

REPO = Path(__file__).resolve().parents[3]
T625 = "examples/aircraft/t625_class.toml"
DRAGON = "examples/aircraft/dragon50.toml"

# The workbench's bare base: every catalog effect off (WORKBENCH.md, `$BARE`).
BARE = "-induced_power_factor,-tip_loss,-ground_effect,-tail_rotor,-download,-drivetrain_losses,-vortex_ring_state"
BARE_TWIN = BARE + ",-rotor_interference"

# Seed 1 Table 1 sites; OAT of a warm test day at each (not ISA on purpose).
T625_SITES = [("kocaeli", 0.0, 24.0), ("ankara", 2750.0, 17.0), ("erzurum", 5700.0, 9.0)]
T625_MASSES = [4550.0 + 250.0 * i for i in range(7)]  # ≈ 250 kg steps to MTOW (Ün et al. §4)
T625_WHEEL_HEIGHTS = [5.0, 10.0, 15.0, 20.0, 30.0, 50.0, 75.0, 100.0]  # ft, Ün et al. §4: 5 … 100 ft
DRAGON_SITES = [("sea_level", 0.0, 16.0), ("hill_3000ft", 3000.0, 11.0), ("alpine_6000ft", 6000.0, 4.0)]
DRAGON_MASSES = [62.0 + 2.0 * i for i in range(13)]  # 62 … 86 kg (MTOW, Dragon 50 inflow paper Table 1)


@dataclass(frozen=True)
class Expect:
    """A hidden effect as the catalog should name it.

    effect: the catalog name; forms: words one of which the candidate's form must contain
    (empty: the effect has one form); parameters: catalog parameter → true value (catalog units);
    forms_match: the catalog has this very form, so a fitted interval should cover the truth."""

    effect: str
    forms: tuple = ()
    parameters: dict = field(default_factory=dict)
    forms_match: bool = True
    form_label: str = ""


@dataclass(frozen=True)
class Family:
    aircraft: str
    sites: list
    masses: list
    wheel_heights_ft: list | None
    conditions_seed: int
    power_noise: float
    collective_noise_deg: float
    power_decimals: int
    mass_scatter_kg: float
    mass_decimals: int


FAMILIES = {
    "t625": Family(T625, T625_SITES, T625_MASSES, T625_WHEEL_HEIGHTS, 625, 0.01, 0.1, 1, 2.0, 0),
    "dragon": Family(DRAGON, DRAGON_SITES, DRAGON_MASSES, None, 50, 0.015, 0.1, 3, 0.3, 2),
}


@dataclass(frozen=True)
class DataSet:
    name: str
    family: str
    kind: str  # null | single | double
    hidden: HiddenEffects
    expected: tuple
    base_effects: str  # `--effects` for compare/diagnose: what the base model has
    seed: int
    description: str

    @property
    def spec(self):
        return FAMILIES[self.family]

    @property
    def file(self):
        return f"{self.name}.csv"


def _kappa_power(value):
    return Expect("induced_power_factor", ("power",), {"kappa": value}, True, "κ on the power only, Ün et al. eq 6 as NDARC applies it")


def _kappa_inflow(value):
    return Expect("induced_power_factor", ("velocity",), {"kappa": value}, True, "κ on the induced velocity")


def _ground(strength):
    return Expect("ground_effect", ("cheeseman",), {"strength": strength}, True, "Cheeseman–Bennett")


def _download(fraction):
    return Expect("download", (), {"fraction": fraction})


def _drivetrain(efficiency, auxiliary_w):
    return Expect("drivetrain_losses", (), {"efficiency": efficiency, "auxiliary_power": auxiliary_w})


def _tail(kappa):
    return Expect("tail_rotor", (), {"kappa": kappa})


def _tip_loss(strength):
    # Prandtl's F per annulus; the catalog has it with a BEMT base (an effective radius otherwise).
    return Expect("tip_loss", ("annul", "prandtl_f"), {"strength": strength}, True, "Prandtl's F per annulus")


def _padthe(k):
    return Expect("rotor_interference", ("padthe",), {"k": k, "k_21": k}, True, "Padthe uniform coupling")


def expectations(hidden):
    """What the catalog should name for these hidden effects (one entry per effect present)."""
    null = HiddenEffects()
    found = []
    if hidden.kappa_power != null.kappa_power:
        found.append(_kappa_power(hidden.kappa_power))
    if hidden.kappa_inflow != null.kappa_inflow:
        found.append(_kappa_inflow(hidden.kappa_inflow))
    if hidden.ground_strength != null.ground_strength:
        found.append(_ground(hidden.ground_strength))
    if hidden.download_fraction != null.download_fraction:
        found.append(_download(hidden.download_fraction))
    if (hidden.drivetrain_efficiency, hidden.auxiliary_power) != (null.drivetrain_efficiency, null.auxiliary_power):
        found.append(_drivetrain(hidden.drivetrain_efficiency, hidden.auxiliary_power))
    if hidden.tail_rotor_kappa is not None:
        found.append(_tail(hidden.tail_rotor_kappa))
    if hidden.tip_loss_strength != null.tip_loss_strength:
        found.append(_tip_loss(hidden.tip_loss_strength))
    if hidden.interference_k != null.interference_k:
        found.append(_padthe(hidden.interference_k))
    return tuple(found)


H = HiddenEffects
SETS = [
    # ---- T625 class: main rotor + tail rotor aircraft, 3 sites × 7 weights × 8 wheel heights
    DataSet("t625_null", "t625", "null", H(), (), BARE, 1001, "nothing hidden: isolated main rotor, out of ground effect, shaft power"),
    DataSet("t625_kappa_power", "t625", "single", H(kappa_power=1.12), (_kappa_power(1.12),), BARE, 1002,
            "κ = 1.12 on the induced power only; collective unchanged"),
    DataSet("t625_kappa_inflow", "t625", "single", H(kappa_inflow=1.12), (_kappa_inflow(1.12),), BARE, 1003,
            "κ = 1.12 on the induced velocity the blades see; collective rises"),
    DataSet("t625_ground_cb", "t625", "single", H(ground_strength=1.0), (_ground(1.0),), BARE, 1004,
            "Cheeseman–Bennett ground effect, strength 1"),
    DataSet("t625_download", "t625", "single", H(download_fraction=0.03), (_download(0.03),), BARE, 1005,
            "fuselage download 3 % of the weight"),
    DataSet("t625_drivetrain", "t625", "single", H(drivetrain_efficiency=0.96, auxiliary_power=30_000.0),
            (_drivetrain(0.96, 30_000.0),), BARE, 1006, "transmission η = 0.96 and 30 kW accessory power"),
    DataSet("t625_tail_rotor", "t625", "single", H(tail_rotor_kappa=1.15), (_tail(1.15),), BARE, 1007,
            "tail-rotor power (torque balance, momentum × κ_TR = 1.15 + profile)"),
    DataSet("t625_tip_loss", "t625", "single", H(tip_loss_strength=1.0), (_tip_loss(1.0),), BARE, 1008,
            "Prandtl's tip loss F per annulus, strength 1"),
    DataSet("t625_ground_download", "t625", "double", H(ground_strength=1.0, download_fraction=0.03),
            (_ground(1.0), _download(0.03)), BARE, 1009, "Cheeseman–Bennett ground effect and 3 % download"),
    DataSet("t625_kappa_power_ground", "t625", "double", H(kappa_power=1.12, ground_strength=1.0),
            (_kappa_power(1.12), _ground(1.0)), BARE, 1010, "κ = 1.12 on the power and Cheeseman–Bennett ground effect"),
    DataSet("t625_tail_rotor_ground", "t625", "double", H(tail_rotor_kappa=1.15, ground_strength=1.0),
            (_tail(1.15), _ground(1.0)), BARE, 1011, "tail-rotor power and Cheeseman–Bennett ground effect"),
    # ---- Dragon class: twin intermeshing rotors, 3 altitudes × 13 weights, out of ground effect
    DataSet("dragon_null", "dragon", "null", H(), (), BARE_TWIN, 2001, "nothing hidden: isolated rotors"),
    DataSet("dragon_padthe", "dragon", "single", H(interference_k=0.92), (_padthe(0.92),), BARE_TWIN, 2002,
            "Padthe coupling k = 0.92 (the DLR paper's value) per annulus"),
    DataSet("dragon_kappa_power", "dragon", "single", H(kappa_power=1.15), (_kappa_power(1.15),), BARE_TWIN, 2003,
            "κ = 1.15 on the induced power only"),
    DataSet("dragon_kappa_inflow", "dragon", "single", H(kappa_inflow=1.15), (_kappa_inflow(1.15),), BARE_TWIN, 2004,
            "κ = 1.15 on the induced velocity (collective rises, like the coupling)"),
    DataSet("dragon_padthe_kappa_power", "dragon", "double", H(interference_k=0.92, kappa_power=1.10),
            (_padthe(0.92), _kappa_power(1.10)), BARE_TWIN, 2005, "Padthe k = 0.92 and κ = 1.10 on the power"),
]


def by_name(name):
    for data_set in SETS:
        if data_set.name == name:
            return data_set
    raise ValueError(f"no data set `{name}`; known: {', '.join(s.name for s in SETS)}")


def campaign(family):
    spec = FAMILIES[family]
    return logs.hover_campaign(
        spec.sites, spec.masses, spec.wheel_heights_ft, spec.conditions_seed,
        mass_scatter_kg=spec.mass_scatter_kg, mass_decimals=spec.mass_decimals,
    )


def truth(data_set, log=None, hidden=None):
    """Noise-free engine power [W] and collective [rad] at the set's conditions."""
    log = campaign(data_set.family) if log is None else log
    craft = aircraft_file.load(REPO / data_set.spec.aircraft)
    result = performance.hover(craft, data_set.hidden if hidden is None else hidden, log.conditions())
    return log, result


def write_set(data_set, folder, *, seed=None, noise=True, log=None, hidden=None, name=None):
    """Writes one set (noise from `seed`, default the set's own); returns the file path."""
    log, result = truth(data_set, log, hidden)
    spec = data_set.spec
    if noise:
        power, collective = logs.measure(
            result.engine_power, result.collective, spec.power_noise, spec.collective_noise_deg,
            data_set.seed if seed is None else seed,
        )
    else:
        power, collective = result.engine_power / 1000.0, np.degrees(result.collective)
    path = Path(folder) / (name or data_set.file)
    logs.write(path, log, power, collective, power_decimals=spec.power_decimals)
    return path


def manifest_entry(data_set, *, file=None, seed=None, hidden=None):
    """The set's manifest entry; with `hidden`, for a replicate with other hidden effects."""
    spec = data_set.spec
    expected = data_set.expected if hidden is None else expectations(hidden)
    hidden = data_set.hidden if hidden is None else hidden
    return {
        "name": data_set.name,
        "file": file or data_set.file,
        "kind": data_set.kind,
        "aircraft": spec.aircraft,
        "base_effects": data_set.base_effects,
        "hidden": hidden_mod.HiddenEffects.spec(hidden),
        "hidden_parameters": {k: v for k, v in asdict(hidden).items() if v != getattr(HiddenEffects(), k)},
        "expected": [
            {"effect": e.effect, "forms": list(e.forms), "form": e.form_label, "parameters": e.parameters,
             "forms_match": e.forms_match}
            for e in expected
        ],
        "power_noise": spec.power_noise,
        "collective_noise_deg": spec.collective_noise_deg,
        "seed": data_set.seed if seed is None else seed,
        "conditions_seed": spec.conditions_seed,
        "description": data_set.description,
    }


def scaled(hidden, factor):
    """The hidden effects with each parameter moved `factor` × its distance from "absent"."""
    null = HiddenEffects()
    if factor != 1.0 and hidden.tail_rotor_kappa is not None:
        raise ValueError("the tail rotor has no 'absent' value to scale from; set its κ with --hidden")
    values = {}
    for key, value in asdict(hidden).items():
        absent = getattr(null, key)
        if value is not None and absent is not None:
            values[key] = absent + factor * (value - absent)
    return replace(hidden, **values)


def write_manifest(folder, entries):
    with open(Path(folder) / "manifest.json", "w") as handle:
        json.dump({"generator": "tests/python/indep", "sets": entries}, handle, indent=1, ensure_ascii=False)
        handle.write("\n")


# ---- Level flight (level.py): power against airspeed, single main rotor aircraft only.

# Two of the hover sites, three gross weights, 20 … 120 kt in 20-kt steps (one speed sweep per
# weight, fuel burning between points), as a level-flight performance campaign flies them.
LEVEL_SITES = [("kocaeli", 0.0, 24.0), ("erzurum", 5700.0, 9.0)]
LEVEL_MASSES = [4800.0, 5500.0, 6200.0]
LEVEL_SPEEDS_KT = [20.0, 40.0, 60.0, 80.0, 100.0, 120.0]
LEVEL_CONDITIONS_SEED = 6251
# The level base: BARE leaves the file's parasite_drag and radial_flow_drag on.
LEVEL_BASE = BARE


@dataclass(frozen=True)
class LevelSet:
    name: str
    kind: str  # null | single
    flat_plate_area: float | None  # m²; None: the aircraft file's
    expected: tuple
    base_effects: str
    seed: int
    description: str
    aircraft: str = T625
    power_noise: float = 0.01
    power_decimals: int = 1

    @property
    def file(self):
        return f"{self.name}.csv"


LEVEL_SETS = [
    LevelSet("t625_level_null", "null", None, (), LEVEL_BASE, 3001,
             "nothing hidden: the file's flat-plate area (1.8 m²), isolated main rotor, shaft power"),
    LevelSet("t625_level_parasite", "single", 2.6, (Expect("parasite_drag", (), {"flat_plate_area": 2.6}),),
             LEVEL_BASE + ",-parasite_drag", 3002,
             "flat-plate area 2.6 m² (the file says 1.8); the base has no fuselage drag"),
]


def level_by_name(name):
    for data_set in LEVEL_SETS:
        if data_set.name == name:
            return data_set
    raise ValueError(f"no level-flight set `{name}`; known: {', '.join(s.name for s in LEVEL_SETS)}")


def level_campaign():
    return logs.level_campaign(LEVEL_SITES, LEVEL_MASSES, LEVEL_SPEEDS_KT, LEVEL_CONDITIONS_SEED)


def level_truth(data_set, log=None):
    """Noise-free level-flight result at the set's conditions."""
    from . import level

    log = level_campaign() if log is None else log
    craft = aircraft_file.load(REPO / data_set.aircraft)
    return log, level.trim(craft, HiddenEffects(), log.conditions(), flat_plate_area=data_set.flat_plate_area)


def write_level_set(data_set, folder, *, noise=True, seed=None, result=None, log=None):
    if result is None:
        log, result = level_truth(data_set, log)
    if noise:
        power, _ = logs.measure(result.engine_power, result.collective, data_set.power_noise, 0.0,
                                data_set.seed if seed is None else seed)
    else:
        power = result.engine_power / 1000.0
    path = Path(folder) / data_set.file
    logs.write_level(path, log, power, power_decimals=data_set.power_decimals)
    return path


def level_manifest_entry(data_set):
    craft = aircraft_file.load(REPO / data_set.aircraft)
    return {
        "name": data_set.name,
        "file": data_set.file,
        "noise_free_file": f"noise_free/{data_set.file}",
        "kind": data_set.kind,
        "aircraft": data_set.aircraft,
        "base_effects": data_set.base_effects,
        "hidden": "none" if data_set.flat_plate_area is None else f"flat_plate_area={data_set.flat_plate_area:g}",
        "file_flat_plate_area": craft.flat_plate_area,
        "expected": [
            {"effect": e.effect, "forms": list(e.forms), "form": e.form_label, "parameters": e.parameters,
             "forms_match": e.forms_match}
            for e in data_set.expected
        ],
        "power_noise": data_set.power_noise,
        "seed": data_set.seed,
        "conditions_seed": LEVEL_CONDITIONS_SEED,
        "description": data_set.description,
    }


def write_level_manifest(folder, entries):
    with open(Path(folder) / "level_manifest.json", "w") as handle:
        json.dump({"generator": "tests/python/indep (level.py)", "sets": entries}, handle, indent=1, ensure_ascii=False)
        handle.write("\n")
