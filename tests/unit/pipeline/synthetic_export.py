#!/usr/bin/env python3
"""Writes a synthetic export (docs/export-format.md) holding every table and column the report
can read, including those no node writes yet: the 2w and 3w harmonics, the confined
flag, two velocity ratios, a second shear-modulus reading, mode-shape profiles and a friction
study at three mu_s. The numbers follow simple closed forms (a damped resonance that softens with
amplitude, Hertz-like power laws); test_report.cpp draws every figure from it.

    python3 synthetic_export.py DIR
"""

import csv
import json
import math
import os
import sys

SEED = 1  # the swept packing
MODULI_SEEDS = [1, 2, 3]  # packings with K and G (the sweeps drive only SEED's)
STRESSES = [50e3, 200e3, 700e3]
SWEPT = {50e3: [0.22], 700e3: [0.22, 50.0, 1000.0]}  # stress -> frictions swept
AMPLITUDES = [1e-8, 1e-7, 1e-6, 1e-5]
OMEGAS = [5e4 * 1.25**k for k in range(12)]
HEIGHT = {s: 1.0e-2 * (1 - 1e-4 * (s / 1e5) ** (2 / 3)) for s in STRESSES}
FLAGGED = (700e3, 0.22, 1e-5)  # the sweep with one step whose confinement was lost


def write(directory, name, rows):
    header = []
    for r in rows:
        header += [k for k in r if k not in header]
    with open(os.path.join(directory, name), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            w.writerow([repr(float(r[k])) if isinstance(r[k], float) else r[k] for k in header])


def resonance(stress, mode, amplitude):
    """A first (and second) mode that scales as sigma^(1/6) and softens above eps ~ 1e-4."""
    strain = amplitude / HEIGHT[stress]
    base = 1.5e5 * (stress / 695e3) ** (1 / 6) * (1 + 2 * mode)
    return base / (1 + (strain / 1e-4) ** 0.8), strain


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    samples = [
        {
            "seed": SEED,
            "stress_Pa": s,
            "height_m": HEIGHT[s],
            "packing_fraction": 0.605 + 0.01 * (s / 7e5),
            "coordination": 4.4 + 0.5 * (s / 7e5),
            "mass_kg": 1.15e-3,
            "stress_bottom_Pa": s,
            "stress_top_Pa": s,
        }
        for s in STRESSES
    ]
    write(out, "samples.csv", samples)
    # Each seed's moduli differ by a few percent and their exponents by 0.005.
    moduli = [
        {
            "seed": seed,
            "stress_Pa": s,
            "note": "ok",
            "bulk_Pa": 4e8 * (1 + 0.02 * (seed - 2)) * (s / 7e5) ** (0.38 + 0.005 * (seed - 2)),
            "shear_modulus_Pa": 2e8 * (1 - 0.02 * (seed - 2)) * (s / 7e5) ** 0.23,
            "shear_modulus_printed_Pa": 1e8 * (s / 7e5) ** 0.23,
        }
        for seed in MODULI_SEEDS
        for s in STRESSES
    ]
    write(out, "moduli_vs_stress.csv", moduli)
    fits = []
    for seed in MODULI_SEEDS:
        for q, a, c in (
            ("bulk", 0.38 + 0.005 * (seed - 2), 4e8 * (1 + 0.02 * (seed - 2)) / 7e5**0.38),
            ("shear_modulus", 0.23, 2e8 * (1 - 0.02 * (seed - 2)) / 7e5**0.23),
        ):
            fits.append(
                {
                    "seed": seed,
                    "quantity": q,
                    "note": "ok",
                    "exponent": a,
                    "prefactor": c,
                    "exponent_stderr": 0.01,
                    "confidence": 0.95,
                    "exponent_low": a - 0.03,
                    "exponent_high": a + 0.03,
                    "r_squared": 0.99,
                    "samples": 3.0,
                }
            )
    write(out, "power_laws.csv", fits)
    cycles = []
    for s in STRESSES:
        for test, sign in (("compression", -1.0), ("shear", 1.0)):
            for k in range(41):
                e = 1e-6 * (1 - abs(k / 10.0 % 4 - 2) if k else 0.0)
                cycles.append(
                    {
                        "seed": SEED,
                        "stress_Pa": s,
                        "test": test,
                        "cycle_time_s": 1e-3 * k,
                        "cycle_strain": sign * e,
                        "cycle_stress_Pa": (s if test == "compression" else 0.0) + 4e8 * e,
                    }
                )
    write(out, "cycles.csv", cycles)
    steps, modes, layer, profiles, soft, points = [], [], [], [], [], []
    for s, frictions in SWEPT.items():
        for mu in frictions:
            for ai, amp in enumerate(AMPLITUDES):
                w0, strain = resonance(s, 0, amp)
                coords = {
                    "sweep": "main",
                    "seed": SEED,
                    "stress_Pa": s,
                    "amplitude_m": amp,
                    "friction": mu,
                }
                for k, w in enumerate(OMEGAS):
                    gain = 20 / math.sqrt((1 - (w / w0) ** 2) ** 2 + (w / w0 / 20) ** 2)
                    flag = 1 if (s, mu, amp) == FLAGGED and k == 5 else 0
                    steps.append(
                        dict(
                            coords,
                            omega_rad_s=w,
                            local_strain=strain * gain,
                            phase_rad=0.1,
                            drive_strain=strain,
                            transfer=gain,
                            coordination=4.86 + 0.3 * strain / 1e-3,
                            slipping_ratio=0.2 * strain / 1e-3 / (1 + mu),
                            kinetic_energy_J=1e-9 * gain,
                            local_strain_h2=strain * gain * 0.05,
                            local_strain_h3=strain * gain * 0.02,
                            confined=1 - flag,
                        )
                    )
                for m in (0, 1) if s < 1e5 else (0,):
                    wm, _ = resonance(s, m, amp)
                    modes.append(
                        dict(
                            coords,
                            mode_id=m,
                            step=ai,
                            drive_strain=strain,
                            omega_rad_s=wm,
                            peak_height=strain * 20,
                            fate=0,
                            merged_into=-1,
                            end_step=-1,
                        )
                    )
                    if ai < 2:
                        ly = HEIGHT[s]
                        for j in range(8):
                            y = ly * (j + 0.5) / 8
                            shape = (
                                math.cos(math.pi * y / (2 * ly))
                                if m == 0 and s < 1e5
                                else math.cos(3 * math.pi * y / (2 * ly))
                                if m == 1
                                else math.sin(math.pi * y / ly)
                            )
                            profiles.append(
                                dict(
                                    coords,
                                    resonance=m,
                                    omega_rad_s=wm,
                                    step_omega_rad_s=wm,
                                    relative_height=y / ly,
                                    strain_amplitude=abs(shape) * strain * 20,
                                    strain_phase_rad=0.0,
                                    signed_strain=shape * strain * 20,
                                )
                            )
                flag = 1 if (s, mu, amp) == FLAGGED else 0
                layer.append(
                    {
                        "sweep": "main",
                        "seed": SEED,
                        "stress_Pa": s,
                        "friction": mu,
                        "mode": 0,
                        "amplitude_m": amp,
                        "drive_strain": strain,
                        "omega_rad_s": w0,
                        "local_strain": strain * 20,
                        "coordination": 4.86 - 0.2 * strain / 1e-3,
                        "slipping_ratio": 0.2 * strain / 1e-3 / (1 + mu),
                        "v_local_m_s": w0 * amp * 0.7,
                        "v_drive_m_s": w0 * amp,
                        "velocity_ratio_paper": 0.7 / (1 + strain / 1e-3),
                        "velocity_ratio_peak": 1 / (1 + strain / 1e-3),
                        "confined": 1 - flag,
                    }
                )
            soft.append(
                {
                    "sweep": "main",
                    "seed": SEED,
                    "stress_Pa": s,
                    "friction": mu,
                    "mode_id": 0,
                    "onset": 1e-4,
                    "plateau_omega_rad_s": resonance(s, 0, 1e-8)[0],
                    "threshold_omega_rad_s": 0.95 * resonance(s, 0, 1e-8)[0],
                }
            )
    for s in SWEPT:
        for amp in AMPLITUDES:
            w0, strain = resonance(s, 0, amp)
            points.append(
                {
                    "sweep": "main",
                    "seed": SEED,
                    "friction": 0.22,
                    "mode_id": 0,
                    "axis": "local_strain",
                    "stress_Pa": s,
                    "scaled_strain": strain * 20 * (1e5 / s) ** (2 / 3),
                    "scaled_omega_rad_s": w0 * (1e5 / s) ** (1 / 6),
                }
            )
    write(out, "steps.csv", steps)
    write(out, "modes.csv", modes)
    write(out, "softening.csv", soft)
    write(out, "layer_stats.csv", layer)
    write(out, "mode_shapes_strain_profile.csv", profiles)
    write(out, "collapse_points.csv", points)
    write(
        out,
        "collapse.csv",
        [
            {
                "sweep": "main",
                "seed": SEED,
                "friction": 0.22,
                "mode": 0,
                "axis": "local_strain",
                "note": "ok",
                "spread_scaled": 0.01,
                "spread_unscaled": 0.2,
                "quality": 20.0,
            }
        ],
    )
    sound = []
    for s in SWEPT:
        w0 = resonance(s, 0, 1e-8)[0]
        c = 2 * HEIGHT[s] * w0 / (2 * math.pi)
        sound.append(
            {
                "sweep": "main",
                "seed": SEED,
                "stress_Pa": s,
                "friction": 0.22,
                "omega_rad_s": w0,
                "height_m": HEIGHT[s],
                "speed_m_s": c,
                "modulus_grain_density_Pa": 2500.0 * c * c,
                "modulus_packing_density_Pa": 1500.0 * c * c,
                "cycles_p_wave_modulus_Pa": 1400.0 * c * c,
            }
        )
    write(out, "resonance_modulus_resonance_modulus.csv", sound)
    summary = {
        "workflow": "synthetic",
        "nodes": 0,
        "missing": [],
        "provenance": {
            "exported_by": {
                "program": "grainsweep",
                "version": "0",
                "git_commit": "unknown",
                "git_dirty": False,
                "build_type": "test",
                "arch_flags": "",
                "instruction_set": "scalar",
            },
            "computed_by": [],
        },
        "campaign": {
            "name": "synthetic",
            "description": "closed-form numbers for the report test",
            "samples": {
                "seeds": MODULI_SEEDS,
                "beads": 4100,
                "box_m": {"lx": 1e-2, "lz": 1e-2, "height": 2.5e-2},
                "stresses_Pa": STRESSES,
                "friction": 0.22,
            },
            "preparation_s": {"compaction": 0.2, "perturbation": 2.0, "relaxation": 7.8},
            "sweeps": [
                {
                    "name": "main",
                    "stresses_Pa": list(SWEPT),
                    "amplitudes_m": AMPLITUDES,
                    "friction": [0.22, 50.0, 1000.0],
                    "frequencies": len(OMEGAS),
                    "omega_from_rad_s": OMEGAS[0],
                    "omega_to_rad_s": OMEGAS[-1],
                    "periods": 100,
                    "averaging_periods": 60,
                    "samples_per_period": 50,
                }
            ],
            "analysis": {
                "softening_axis": "local_strain",
                "hertz_axis": "local_strain",
                "hertz_mode": 0,
            },
        },
    }
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


if __name__ == "__main__":
    main()
