"""Known answers for the independent generator (run: `cd tests/python && python -m unittest indep.test_known_answers`).

Each test checks the code against a closed form from the literature or an exact limit, never
against rotorfmu.
"""

import contextlib
import filecmp
import io
import json
import math
import tempfile
import unittest
from dataclasses import replace
from pathlib import Path

import numpy as np

from . import aircraft as aircraft_file
from . import atmosphere, bemt, datasets, hidden, logs, performance

T625 = aircraft_file.load(datasets.REPO / datasets.T625)
DRAGON = aircraft_file.load(datasets.REPO / datasets.DRAGON)


class IdealTwistBlade(bemt.Blade):
    """θ(r) = θ_0.75 · 0.75/r: uniform inflow in hover (the ideal twist, Leishman ch. 3)."""

    def pitch(self, r, theta75):
        return theta75[:, None] * 0.75 / r[None, :]


def ideal_blade(solidity=0.08, blades=4):
    return IdealTwistBlade(solidity, blades, 0.0, bemt.Section(5.73, 10.0, 0.0, 0.0, 0.0))


def conditions(mass, altitude_m=0.0, oat=288.15, wheel_m=math.nan):
    n = np.size(mass)
    return performance.Conditions(
        np.full(n, altitude_m), np.full(n, oat), np.atleast_1d(np.asarray(mass, dtype=float)), np.full(n, wheel_m)
    )


class Atmosphere(unittest.TestCase):
    def test_isa_density_matches_the_icao_table(self):
        # ICAO Doc 7488 standard-atmosphere table: 0, 1 000, 2 000, 3 000 m.
        for height, rho in [(0.0, 1.2250), (1000.0, 1.1117), (2000.0, 1.0066), (3000.0, 0.9093)]:
            self.assertAlmostEqual(float(atmosphere.density(height)), rho, delta=2e-4)

    def test_oat_enters_through_the_ideal_gas_law(self):
        warm = atmosphere.density(0.0, 303.15)
        self.assertAlmostEqual(float(warm), 1.2250 * 288.15 / 303.15, delta=2e-4)


class MomentumLimits(unittest.TestCase):
    root = 0.2

    def trimmed(self, ct, **options):
        grid = bemt.Grid.equal(self.root)
        theta, solution = performance.trim_collective(ideal_blade(), grid, np.array([ct]), **options)
        return theta[0], solution

    def test_ideal_hover_power_is_momentum_theory(self):
        # Seed 1 eq 1: P = T √(T/(2ρA)), i.e. C_P = C_T^1.5/√2 over the loaded annulus; λ_h = √(C_T/2).
        for ct in (0.004, 0.008):
            _, solution = self.trimmed(ct)
            annulus = 1.0 - self.root**2
            self.assertAlmostEqual(solution.power[0] / (ct**1.5 / math.sqrt(2.0 * annulus)), 1.0, delta=2e-3)
            self.assertAlmostEqual(float(np.mean(solution.induced)) / math.sqrt(ct / (2.0 * annulus)), 1.0, delta=2e-3)

    def test_newton_solver_reproduces_leishmans_closed_form(self):
        # Small angles, F = 1, no drag: λ(r) = √((σa/16)² + σaθr/8) − σa/16 (Leishman ch. 3, closed-form BEMT).
        sigma, a = 0.08, 5.73
        blade = bemt.Blade(sigma, 4, 0.0, bemt.Section(a, 10.0, 0.0, 0.0, 0.0))
        grid = bemt.Grid.equal(0.2)
        theta = math.radians(4.0)
        solution = bemt.solve(blade, grid, np.array([theta]))
        closed = np.sqrt((sigma * a / 16.0) ** 2 + sigma * a * theta * grid.r / 8.0) - sigma * a / 16.0
        # The exact inflow angle differs from the small-angle one by O(φ²) ≈ 1 % at the root.
        np.testing.assert_allclose(solution.induced[0], closed, rtol=2e-2)
        np.testing.assert_allclose(solution.induced[0, -50:], closed[-50:], rtol=2e-3)

    def test_kappa_on_the_inflow_scales_induced_power_and_raises_collective(self):
        theta_1, base = self.trimmed(0.006)
        theta_k, scaled = self.trimmed(0.006, inflow_gain=1.2)
        self.assertAlmostEqual(scaled.induced_power[0] / base.induced_power[0], 1.2, delta=1e-3)
        self.assertGreater(theta_k, theta_1 + math.radians(0.3))

    def test_cheeseman_bennett_ratio(self):
        # Cheeseman & Bennett: v_IGE = v (1 − (R/4z)²), so at equal thrust P_IGE/P_OGE = 1 − (R/4z)²
        # (equivalently their T_IGE/T_OGE = 1/(1 − (R/4z)²) at constant power and inflow).
        for z_over_r in (0.75, 1.0, 2.0):
            factor = performance.cheeseman_bennett_factor(1.0, z_over_r, 1.0)
            self.assertAlmostEqual(float(factor), 1.0 - 1.0 / (16.0 * z_over_r**2), places=14)
            _, oge = self.trimmed(0.006)
            _, ige = self.trimmed(0.006, inflow_gain=factor)
            self.assertAlmostEqual(ige.power[0] / oge.power[0], 1.0 - 1.0 / (16.0 * z_over_r**2), delta=1e-3)
        self.assertEqual(float(performance.cheeseman_bennett_factor(1.0, math.nan, 1.0)), 1.0)

    def test_padthe_symmetric_hover_factor_is_sqrt_one_plus_k(self):
        # Seed 2 eqs 12–19 with a uniform load: λ = (1 + k) λ_ii, λ_ii = λ_h/√(1 + k) → P_i ∝ √(1 + k).
        _, isolated = self.trimmed(0.005)
        for k in (0.0, 0.5, 0.92):
            _, coupled = self.trimmed(0.005, interference_k=k)
            self.assertAlmostEqual(coupled.power[0] / isolated.power[0], math.sqrt(1.0 + k), delta=1e-3)


class TipLoss(unittest.TestCase):
    def test_prandtl_function(self):
        # Prandtl's F by hand at r = 0.9, φ = 0.1, N_b = 4: f = 2.222…, F = (2/π) acos(e^−f).
        f = 0.5 * 4 * 0.1 / (0.9 * 0.1)
        expected = 2.0 / math.pi * math.acos(math.exp(-f))
        self.assertAlmostEqual(float(bemt.prandtl_tip_loss(0.9, 0.1, 4, 1.0)), expected, places=14)
        self.assertAlmostEqual(float(bemt.prandtl_tip_loss(0.9, 0.1, 4, 2.0)),
                               2.0 / math.pi * math.acos(math.exp(-f / 2.0)), places=14)
        self.assertEqual(float(bemt.prandtl_tip_loss(0.9, 0.1, 4, 0.0)), 1.0)
        self.assertLess(float(bemt.prandtl_tip_loss(0.99999, 0.05, 4, 1.0)), 0.05)

    def test_tip_loss_raises_power_like_an_effective_radius(self):
        # Johnson's B = 1 − √(2C_T)/N_b: the induced power rises by ≈ 1/B − 1. Prandtl's F per
        # annulus is a different form, so only the size is compared (within 40 %).
        point = conditions(5500.0)
        base = performance.hover(T625, hidden.HiddenEffects(), point)
        lossy = performance.hover(T625, hidden.HiddenEffects(tip_loss_strength=1.0), point)
        rise = lossy.induced_power[0] / base.induced_power[0] - 1.0
        b = 1.0 - math.sqrt(2.0 * base.thrust_coefficient[0]) / T625.rotors[0].blade_count
        self.assertAlmostEqual(rise / (1.0 / b - 1.0), 1.0, delta=0.4)
        self.assertGreater(lossy.collective[0], base.collective[0])

    def test_two_hundred_annuli_are_converged(self):
        point = conditions(6050.0)
        effects = hidden.HiddenEffects(tip_loss_strength=1.0)
        fine = performance.hover(T625, effects, point, annuli=1000)
        used = performance.hover(T625, effects, point, annuli=bemt.ANNULI)
        self.assertAlmostEqual(used.engine_power[0] / fine.engine_power[0], 1.0, delta=1e-4)


class Aircraft(unittest.TestCase):
    def test_trim_meets_the_weight_with_download_and_cant(self):
        for craft, mass, fraction in [(T625, 5500.0, 0.03), (DRAGON, 75.0, 0.0)]:
            point = conditions(mass)
            result = performance.hover(craft, hidden.HiddenEffects(download_fraction=fraction), point)
            rotor = craft.rotors[0]
            thrust = mass * atmosphere.STANDARD_GRAVITY * (1 + fraction) / (len(craft.rotors) * math.cos(rotor.shaft_cant))
            expected = thrust / (float(result.density[0]) * rotor.disc_area * rotor.tip_speed**2)
            self.assertAlmostEqual(result.thrust_coefficient[0] / expected, 1.0, places=12)

    def test_kappa_equal_to_one_is_the_null_model(self):
        point = conditions([4600.0, 6000.0])
        null = performance.hover(T625, hidden.HiddenEffects(), point)
        for effects in (hidden.HiddenEffects(kappa_power=1.0), hidden.HiddenEffects(kappa_inflow=1.0)):
            other = performance.hover(T625, effects, point)
            np.testing.assert_array_equal(other.engine_power, null.engine_power)
            np.testing.assert_array_equal(other.collective, null.collective)

    def test_kappa_on_the_power_leaves_the_collective(self):
        point = conditions([4600.0, 6000.0])
        null = performance.hover(T625, hidden.HiddenEffects(), point)
        kappa = performance.hover(T625, hidden.HiddenEffects(kappa_power=1.2), point)
        np.testing.assert_array_equal(kappa.collective, null.collective)
        np.testing.assert_allclose(kappa.engine_power - null.engine_power, 0.2 * null.induced_power, rtol=1e-12)

    def test_tail_rotor_is_torque_balance_plus_momentum(self):
        craft = replace(T625, tail_rotor=replace(T625.tail_rotor, cd0=0.0))
        point = conditions(5500.0)
        result = performance.hover(craft, hidden.HiddenEffects(tail_rotor_kappa=1.0), point)
        tail = craft.tail_rotor
        thrust = result.main_rotor_power[0] / craft.rotors[0].rotor_speed / tail.arm  # Ün et al. eq 5
        ideal = thrust * math.sqrt(thrust / (2.0 * float(result.density[0]) * tail.disc_area))
        self.assertAlmostEqual(result.tail_rotor_power[0] / ideal, 1.0, places=12)
        # Profile power, Ün et al. eqs 3–4 at μ = 0.
        with_profile = performance.hover(T625, hidden.HiddenEffects(tail_rotor_kappa=1.0), point)
        profile = float(result.density[0]) * tail.disc_area * tail.tip_speed**3 * tail.solidity * T625.tail_rotor.cd0 / 8
        self.assertAlmostEqual(with_profile.tail_rotor_power[0] - result.tail_rotor_power[0], profile, delta=1e-6 * profile)

    def test_drivetrain_is_uen_eq_9_with_an_efficiency(self):
        point = conditions(5500.0)
        base = performance.hover(T625, hidden.HiddenEffects(tail_rotor_kappa=1.1), point)
        lossy = performance.hover(
            T625, hidden.HiddenEffects(tail_rotor_kappa=1.1, drivetrain_efficiency=0.95, auxiliary_power=40e3), point
        )
        self.assertAlmostEqual(lossy.engine_power[0], (base.main_rotor_power[0] + base.tail_rotor_power[0]) / 0.95 + 40e3, places=6)

    def test_padthe_needs_twin_rotors(self):
        with self.assertRaises(ValueError):
            performance.hover(T625, hidden.HiddenEffects(interference_k=0.9), conditions(5000.0))


class Sets(unittest.TestCase):
    def test_hidden_spec_round_trips(self):
        for data_set in datasets.SETS:
            self.assertEqual(hidden.parse(data_set.hidden.spec()), data_set.hidden)
        with self.assertRaises(ValueError):
            hidden.parse("kappa=1.1")

    def test_each_sets_expectation_follows_from_its_hidden_effects(self):
        for data_set in datasets.SETS:
            key = lambda e: e.effect
            self.assertEqual(sorted(data_set.expected, key=key), sorted(datasets.expectations(data_set.hidden), key=key))
            self.assertEqual(data_set.kind, {0: "null", 1: "single", 2: "double"}[len(data_set.expected)])

    def test_noise_has_the_stated_size_and_seed(self):
        truth = np.full(20_000, 1.0e6)
        power, collective = logs.measure(truth, np.zeros(20_000), 0.01, 0.1, seed=7)
        self.assertAlmostEqual(float(np.std(power / 1000.0 - 1.0)), 0.01, delta=3e-4)
        self.assertAlmostEqual(float(np.std(collective)), 0.1, delta=3e-3)
        again, _ = logs.measure(truth, np.zeros(20_000), 0.01, 0.1, seed=7)
        other, _ = logs.measure(truth, np.zeros(20_000), 0.01, 0.1, seed=8)
        np.testing.assert_array_equal(power, again)
        self.assertFalse(np.array_equal(power, other))

    def test_committed_sets_are_what_the_generator_writes(self):
        from . import __main__ as cli

        committed = datasets.REPO / "tests" / "data" / "independent"
        with tempfile.TemporaryDirectory() as folder:
            with contextlib.redirect_stderr(io.StringIO()):
                self.assertEqual(cli.main(["generate", "--out", folder]), 0)
            produced = sorted(p.relative_to(folder) for p in Path(folder).rglob("*") if p.is_file())
            stored = sorted(p.relative_to(committed) for p in committed.rglob("*") if p.is_file())
            self.assertEqual(produced, stored)
            for name in produced:
                self.assertTrue(filecmp.cmp(Path(folder) / name, committed / name, shallow=False),
                                f"{name} differs from what `python -m indep generate` writes")

    def test_replicates_differ_only_by_noise(self):
        from . import __main__ as cli

        with tempfile.TemporaryDirectory() as folder:
            with contextlib.redirect_stderr(io.StringIO()):
                self.assertEqual(cli.main(["replicate", "--set", "t625_download", "--count", "2", "--first-seed", "40",
                                           "--scale", "0.5", "--out", folder]), 0)
            first = (Path(folder) / "t625_download_r1.csv").read_text().splitlines()
            second = (Path(folder) / "t625_download_r2.csv").read_text().splitlines()
            self.assertEqual(len(first), len(second))
            self.assertNotEqual(first[1:], second[1:])
            conditions_only = [",".join(line.split(",")[:5]) for line in first]
            self.assertEqual(conditions_only, [",".join(line.split(",")[:5]) for line in second])
            manifest = (Path(folder) / "manifest.json").read_text()
            self.assertIn('"fraction": 0.015', manifest)
        with tempfile.TemporaryDirectory() as folder:
            with contextlib.redirect_stderr(io.StringIO()):
                self.assertEqual(cli.main(["replicate", "--set", "t625_null", "--count", "1", "--hidden",
                                           "kappa_power=1.02", "--out", folder]), 0)
            entry = json.loads((Path(folder) / "manifest.json").read_text())["sets"][0]
            self.assertEqual(entry["expected"][0]["effect"], "induced_power_factor")
            self.assertAlmostEqual(entry["expected"][0]["parameters"]["kappa"], 1.02)


class LevelFlight(unittest.TestCase):
    """level.py: hover limit, force balance, the energy method, the data sets' columns."""

    @classmethod
    def setUpClass(cls):
        from . import level

        cls.level = level
        cls.craft = aircraft_file.load(datasets.REPO / datasets.T625)

    def conditions(self, speeds_kt, mass=5500.0):
        n = len(speeds_kt)
        return self.level.LevelConditions(np.zeros(n), np.full(n, 288.15), np.full(n, mass),
                                          np.asarray(speeds_kt, dtype=float) * self.level.KNOT)

    def test_level_hover_limit_is_uniform_inflow_momentum_theory(self):
        result = self.level.trim(self.craft, hidden.HiddenEffects(), self.conditions([1e-6]))
        thrust = 5500.0 * atmosphere.STANDARD_GRAVITY
        rho = result.density[0]
        ideal = thrust * math.sqrt(thrust / (2.0 * rho * self.craft.rotors[0].disc_area))
        self.assertAlmostEqual(result.induced_power[0] / ideal, 1.0, delta=1e-6)
        self.assertLess(abs(result.disc_tilt[0]), 1e-8)
        self.assertLess(np.max(np.abs(result.cyclic)), 1e-6)

    def test_level_force_balance_holds_at_the_trim(self):
        level = self.level
        speeds = [20.0, 60.0, 100.0, 120.0]
        result = level.trim(self.craft, hidden.HiddenEffects(), self.conditions(speeds))
        rotor = self.craft.rotors[0]
        scale = result.density * rotor.disc_area * rotor.tip_speed**2
        thrust, h = result.thrust_coefficient * scale, result.h_force_coefficient * scale
        a = result.disc_tilt
        weight = 5500.0 * atmosphere.STANDARD_GRAVITY
        np.testing.assert_allclose(thrust * np.cos(a) - h * np.sin(a), weight, rtol=1e-9)
        np.testing.assert_allclose(thrust * np.sin(a) - h * np.cos(a), result.drag, rtol=1e-7, atol=1e-6)
        # The disc tilts forward by more than D/W: the rotor's own H-force adds to the drag.
        self.assertTrue(np.all(a > np.arctan(result.drag / weight)))

    def test_level_power_is_the_energy_method_for_a_constant_drag_section(self):
        # c_d = d0 (no d2, no stall): P = T v_i + σ c_d0/8 (1 + 4.65 μ²) ρAV_T³ + D V within 0.5 %
        # at μ ≤ 0.29 (Leishman §5.2; measured: −0.35 % at worst, at 100 kt).
        rotor = replace(self.craft.rotors[0], drag_d2=0.0)
        craft = replace(self.craft, rotors=(rotor,))
        result = self.level.trim(craft, hidden.HiddenEffects(), self.conditions([40.0, 60.0, 80.0, 100.0, 120.0]))
        profile = (result.density * rotor.disc_area * rotor.tip_speed**3 * rotor.solidity * rotor.drag_d0 / 8.0
                   * (1.0 + 4.65 * result.advance_ratio**2))
        energy = result.induced_power + profile + result.parasite_power
        np.testing.assert_allclose(result.main_rotor_power, energy, rtol=5e-3)

    def test_level_sets_have_an_airspeed_column_and_the_hidden_area(self):
        committed = datasets.REPO / "tests" / "data" / "independent"
        manifest = json.loads((committed / "level_manifest.json").read_text())
        names = [entry["name"] for entry in manifest["sets"]]
        self.assertEqual(names, [s.name for s in datasets.LEVEL_SETS])
        for entry in manifest["sets"]:
            header = (committed / entry["file"]).read_text().splitlines()[0]
            self.assertIn("airspeed [kt]", header)
            self.assertEqual(entry["file_flat_plate_area"], self.craft.flat_plate_area)
        parasite = datasets.level_by_name("t625_level_parasite")
        _, hidden_result = datasets.level_truth(parasite)
        _, null_result = datasets.level_truth(datasets.level_by_name("t625_level_null"))
        # Only the drag differs: D scales with f exactly.
        np.testing.assert_allclose(hidden_result.drag / null_result.drag, 2.6 / self.craft.flat_plate_area, rtol=1e-12)


if __name__ == "__main__":
    unittest.main()
