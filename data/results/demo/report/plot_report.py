#!/usr/bin/env python3
"""Draws the paper's figures from a grainsweep export and writes report.md beside them.

`grainsweep report WORKFLOW --to DIR` exports the campaign to DIR/data (docs/export-format.md),
saves this script as DIR/plot_report.py and runs it; it can be rerun on its own:

    python3 DIR/plot_report.py --data DIR/data --to DIR

Every figure is registered in FIGURES with the export tables and columns it needs. A figure whose
tables or columns are absent, or whose campaign lacks what it shows (a second stress, a second
friction), is listed in the report with the reason instead of being drawn. Each drawn figure is
written as PNG and SVG with one or more sidecar CSV files: each sidecar holds rows of one export
table, cells copied verbatim, and the figure is drawn from the sidecars only, so they hold
exactly the plotted numbers (derived curves, such as a fitted power law or a predicted mode
shape, are drawn from numbers in the sidecars and named in the caption).
"""

import argparse
import csv
import json
import math
import os
import sys

PAPER_SWEEP_LOW_STRESS = 55e3  # Pa, Fig. 3a (the text also names 10 kPa)
PAPER_HIGH_STRESS = 695e3  # Pa, Figs. 3b, 6, 7, 9
FLAG_COLUMNS = ("confined",)  # per-step flags: 0 marks a step that lost its confinement
DPI = 150


def fail(text, code=2):
    sys.stderr.write("grainsweep report: " + text + "\n")
    sys.exit(code)


def import_matplotlib():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import colors, cm
    except ImportError as e:
        fail(
            "%s cannot import matplotlib (%s): install the Debian package python3-matplotlib "
            "(scripts/install-deps.sh installs it), or point GRAINSWEEP_PYTHON at an interpreter "
            "that has matplotlib" % (sys.executable, e),
            3,
        )
    matplotlib.rcParams.update(
        {
            "svg.hashsalt": "grainsweep",  # reproducible SVG ids
            "font.size": 9,
            "axes.titlesize": 9,
            "legend.fontsize": 7,
            "figure.dpi": DPI,
            "figure.constrained_layout.use": True,
            "axes.formatter.limits": (-3, 4),  # 1e5 rad/s as 1.0 x 1e5, not 100000
        }
    )
    return plt, colors, cm


# --- export tables -------------------------------------------------------------------------


class Table:
    """One exported CSV: its header and its rows as dicts of the cells' text."""

    def __init__(self, name, header, rows):
        self.name, self.header, self.rows = name, header, rows

    def missing(self, columns):
        return [c for c in columns if c not in self.header]


def load_tables(data_dir):
    tables = {}
    for name in sorted(os.listdir(data_dir)):
        if not name.endswith(".csv"):
            continue
        with open(os.path.join(data_dir, name), newline="") as f:
            reader = csv.reader(f)
            header = next(reader, [])
            rows = [dict(zip(header, r)) for r in reader]
        tables[name] = Table(name, header, rows)
    return tables


def present(table, columns):
    """The columns of `columns` that `table` has, in that order."""
    return [c for c in columns if c in table.header]


def num(row, column):
    return float(row[column])


def finite(row, *columns):
    return all(c in row and math.isfinite(float(row[c])) for c in columns)


def flagged(row):
    return any(row.get(c, "1") == "0" for c in FLAG_COLUMNS)


def distinct(rows, column):
    return sorted({num(r, column) for r in rows})


def nearest(values, target):
    return min(values, key=lambda v: abs(math.log(v / target))) if values else None


def fmt(x, digits=3):
    return "%.*g" % (digits, x) if math.isfinite(x) else "n/a"


def kpa(sigma):
    return "%s kPa" % fmt(sigma / 1e3)


def fmt_mu(mu):
    return "%g" % mu


def where(r):
    """The stress, sweep group and friction a table row belongs to, for the comparison table:
    several groups may sweep one stress (the friction study, a strong-drive window)."""
    return "%s (%s, mu_s = %s)" % (
        kpa(num(r, "stress_Pa")),
        r.get("sweep", "?"),
        r.get("friction", "?"),
    )


class Unsupported(Exception):
    """The campaign lacks what the figure shows; the message says what and why."""


class Sidecar:
    """Rows of one export table (cells verbatim) restricted to `columns`: what a figure plots."""

    def __init__(self, name, source, columns, rows):
        self.name, self.source, self.columns = name, source, list(columns)
        self.rows = [{c: r[c] for c in self.columns} for r in rows]

    def write(self, directory):
        with open(os.path.join(directory, self.name), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(self.columns)
            for r in self.rows:
                w.writerow([r[c] for c in self.columns])


class Plot:
    def __init__(self, sidecars, draw, caption, notes=()):
        self.sidecars, self.draw, self.caption, self.notes = sidecars, draw, caption, list(notes)


class Figure:
    def __init__(self, fid, paper, title, needs, build):
        self.id, self.paper, self.title, self.needs, self.build = fid, paper, title, needs, build


FIGURES = []


def figure(fid, paper, title, needs):
    """Registers a figure. `needs`: {table: ([columns], what produces them)}."""

    def register(build):
        FIGURES.append(Figure(fid, paper, title, needs, build))
        return build

    return register


def unmet_needs(fig, tables):
    for table, (columns, producer) in fig.needs.items():
        if table not in tables:
            return "the export has no %s (%s)" % (table, producer)
        if not tables[table].rows:
            return "%s has no rows: no such node of the campaign is in the cache (%s)" % (
                table,
                producer,
            )
        lacking = tables[table].missing(columns)
        if lacking:
            return "%s has no column %s (%s)" % (table, ", ".join(lacking), producer)
    return None


class Context:
    def __init__(self, tables, summary):
        self.tables, self.summary = tables, summary
        self.campaign = summary.get("campaign", {})

    def rows(self, table):
        return self.tables[table].rows if table in self.tables else []

    def baseline_friction(self, rows):
        """The material's friction when the rows have it (the paper's mu_s = 0.22), else the
        smallest friction in the rows."""
        values = distinct(rows, "friction")
        material = self.campaign.get("samples", {}).get("friction")
        return material if material in values else values[0]

    def first_seed(self, rows):
        return min(int(r["seed"]) for r in rows)

    def sample_text(self):
        s = self.campaign.get("samples", {})
        box = s.get("box_m", {})
        prep = self.campaign.get("preparation_s", {})
        seeds = s.get("seeds", [])
        text = "%s beads in a %s x %s mm periodic cell, seed%s %s" % (
            s.get("beads", "?"),
            fmt(box.get("lx", float("nan")) * 1e3),
            fmt(box.get("lz", float("nan")) * 1e3),
            "s" if len(seeds) > 1 else "",
            ", ".join(str(x) for x in seeds),
        )
        if prep:
            text += "; preparation %s / %s / %s s (compaction / perturbation / relaxation)" % (
                fmt(prep.get("compaction", float("nan"))),
                fmt(prep.get("perturbation", float("nan"))),
                fmt(prep.get("relaxation", float("nan"))),
            )
        return text

    def plan_text(self, sweep):
        for s in self.campaign.get("sweeps", []):
            if s.get("name") == sweep:
                return (
                    "plan '%s': %d frequencies %s to %s rad/s, N = %d periods per frequency, "
                    "the last N' = %d averaged, %d samples per period"
                    % (
                        sweep,
                        s["frequencies"],
                        fmt(s["omega_from_rad_s"]),
                        fmt(s["omega_to_rad_s"]),
                        s["periods"],
                        s["averaging_periods"],
                        s["samples_per_period"],
                    )
                )
        return "plan '%s'" % sweep


def amplitudes_text(rows):
    values = distinct(rows, "amplitude_m")
    return "A_drive = " + ", ".join(fmt(a) for a in values) + " m"


# Two-sided 95 % Student-t quantiles by degrees of freedom (beyond the table: the normal's 1.96
# plus the first correction term, within 0.5 % of the exact quantile).
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def mean_interval(values):
    """Mean, sample standard deviation and the 95 % Student-t interval of the mean."""
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan"), float("nan"), float("nan")
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    t = T975.get(n - 1, 1.96 + 2.4 / (n - 1))
    half = t * sd / math.sqrt(n)
    return mean, sd, mean - half, mean + half


def seed_statistics(xs, ys):
    """(x, mean, standard deviation) of the ys at each distinct x, by increasing x; the deviation
    of a single value is 0."""
    out = []
    for x in sorted(set(xs)):
        at = [y for xx, y in zip(xs, ys) if xx == x]
        mean, sd, _, _ = mean_interval(at)
        out.append((x, mean, sd if len(at) > 1 else 0.0))
    return out


def select(rows, **equal):
    """Rows whose numeric columns equal the given values (seed compared as an integer)."""
    out = []
    for r in rows:
        ok = True
        for column, value in equal.items():
            if column == "seed":
                ok = ok and int(r["seed"]) == value
            elif column == "sweep":
                ok = ok and r["sweep"] == value
            else:
                ok = ok and num(r, column) == value
        if ok:
            out.append(r)
    return out


def flag_note(rows, excluded):
    n = sum(1 for r in rows if flagged(r))
    if not n:
        return None
    how = "left out" if excluded else "drawn as grey crosses"
    return "%d step%s flagged confined = 0 (lost confinement) %s" % (n, "s" if n > 1 else "", how)


# --- figures ---------------------------------------------------------------------------------

STEPS = "steps.csv"
STEP_KEYS = ["sweep", "seed", "stress_Pa", "amplitude_m", "friction", "omega_rad_s"]
SWEEP_PRODUCER = "spectrum nodes: the campaign's frequency sweeps"


@figure(
    "fig2_moduli",
    "Fig. 2",
    "Bulk and shear moduli K and G against the confining stress",
    {
        "moduli_vs_stress.csv": (
            ["seed", "stress_Pa", "bulk_Pa", "shear_modulus_Pa"],
            "moduli nodes: compression and shear cycles",
        )
    },
)
def fig2(ctx, plt, colors, cm):
    rows = [r for r in ctx.rows("moduli_vs_stress.csv") if r.get("note") == "ok"]
    rows = [r for r in rows if finite(r, "bulk_Pa", "shear_modulus_Pa")]
    if not rows:
        notes = {r.get("note", "") for r in ctx.rows("moduli_vs_stress.csv")}
        raise Unsupported("no sample has both moduli: " + "; ".join(sorted(notes)))
    table = ctx.tables["moduli_vs_stress.csv"]
    # Every modulus the export carries: K and G, and any further reading of them.
    series = [
        c
        for c in table.header
        if (c.startswith("bulk") or c.startswith("shear_modulus")) and c.endswith("_Pa")
    ]
    points = Sidecar(
        "fig2_moduli_points.csv", "moduli_vs_stress.csv", ["seed", "stress_Pa"] + series, rows
    )
    sidecars, notes = [points], []
    fits = [
        r
        for r in ctx.rows("power_laws.csv")
        if r.get("note") == "ok" and r.get("quantity", "") + "_Pa" in series
    ]
    fit_columns = [
        "seed",
        "quantity",
        "exponent",
        "exponent_low",
        "exponent_high",
        "confidence",
        "prefactor",
    ]
    if fits and not ctx.tables["power_laws.csv"].missing(fit_columns):
        sidecars.append(Sidecar("fig2_moduli_fits.csv", "power_laws.csv", fit_columns, fits))
    else:
        reasons = {r.get("note", "") for r in ctx.rows("power_laws.csv")} - {"ok"}
        notes.append(
            "no power-law fit: " + ("; ".join(sorted(reasons)) or "power_laws.csv has none")
        )
    cycle_columns = ["seed", "stress_Pa", "test", "cycle_strain", "cycle_stress_Pa"]
    cycle_rows = ctx.rows("cycles.csv")
    if cycle_rows and not ctx.tables["cycles.csv"].missing(cycle_columns):
        sigmas = distinct(cycle_rows, "stress_Pa")
        sigma = sigmas[len(sigmas) // 2]
        seed = ctx.first_seed(cycle_rows)
        cycle_rows = select(cycle_rows, stress_Pa=sigma, seed=seed)
        sidecars.append(Sidecar("fig2_cycles.csv", "cycles.csv", cycle_columns, cycle_rows))
    else:
        notes.append("no cycle curves: cycles.csv is empty (no compression or shear node)")

    seeds = sorted({int(r["seed"]) for r in rows})
    many_seeds = len(seeds) > 1

    def draw():
        has_cycles = any(s.name == "fig2_cycles.csv" for s in sidecars)
        fig, axes = plt.subplots(
            1,
            3 if has_cycles else 1,
            figsize=(12 if has_cycles else 5, 4),
            squeeze=False,
            gridspec_kw={"width_ratios": [1.6, 1, 1] if has_cycles else [1]},
        )
        ax = axes[0][0]
        markers = "osD^v<>"
        for i, col in enumerate(series):
            xs = [num(r, "stress_Pa") for r in points.rows if finite(r, col)]
            ys = [num(r, col) for r in points.rows if finite(r, col)]
            label = "K" if col == "bulk_Pa" else "G" if col == "shear_modulus_Pa" else col
            if many_seeds:
                stats = seed_statistics(xs, ys)
                line = ax.errorbar(
                    [x for x, _, _ in stats],
                    [m for _, m, _ in stats],
                    yerr=[sd for _, _, sd in stats],
                    fmt=markers[i % len(markers)],
                    capsize=2,
                    label="%s: mean and standard deviation over %d seeds" % (label, len(seeds)),
                )[0]
                ax.plot(xs, ys, ".", color=line.get_color(), ms=2, alpha=0.5)
            else:
                line = ax.plot(xs, ys, markers[i % len(markers)], label=label)[0]
            fits_of = [
                f
                for f in (
                    sidecars[1].rows
                    if len(sidecars) > 1 and sidecars[1].name.endswith("fits.csv")
                    else []
                )
                if f["quantity"] + "_Pa" == col and xs
            ]
            if many_seeds and fits_of:
                mean, sd, low, high = mean_interval([num(g, "exponent") for g in fits_of])
                seeds_text = "%s fits, one per seed: exponent %s +- %s (95%% CI of the mean %s)" % (
                    label,
                    fmt(mean),
                    fmt(sd, 2),
                    "[%s, %s]" % (fmt(low), fmt(high)),
                )
            for j, f in enumerate(fits_of):
                a, c = num(f, "exponent"), num(f, "prefactor")
                lo, hi = min(xs), max(xs)
                grid = [lo * (hi / lo) ** (k / 40) for k in range(41)]
                if many_seeds:
                    text = seeds_text
                else:
                    text = "%s fit (seed %s): exponent %s [%s, %s] (%s%%)" % (
                        label,
                        f["seed"],
                        fmt(a),
                        fmt(num(f, "exponent_low")),
                        fmt(num(f, "exponent_high")),
                        fmt(100 * num(f, "confidence")),
                    )
                ax.plot(
                    grid,
                    [c * x**a for x in grid],
                    "-",
                    color=line.get_color(),
                    lw=0.8,
                    alpha=0.6 if many_seeds else 1.0,
                    label=text if j == 0 else None,
                )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("confining stress sigma [Pa]")
        ax.set_ylabel("modulus [Pa]")
        ax.set_title("(a) K and G against sigma")
        ax.legend(fontsize=6)
        if has_cycles:
            cyc = sidecars[-1]
            for j, test in enumerate(("compression", "shear")):
                a2 = axes[0][1 + j]
                rs = [r for r in cyc.rows if r["test"] == test]
                a2.plot(
                    [num(r, "cycle_strain") for r in rs],
                    [num(r, "cycle_stress_Pa") for r in rs],
                    "-",
                    lw=0.8,
                )
                a2.set_xlabel("strain " + ("eps_yy" if test == "compression" else "eps_yx"))
                a2.set_ylabel(
                    "stress " + ("sigma_yy" if test == "compression" else "sigma_yx") + " [Pa]"
                )
                a2.set_title(
                    "(%s) %s cycle at %s"
                    % ("bc"[j], test, kpa(num(rs[0], "stress_Pa")) if rs else "")
                )
        return fig

    caption = (
        "K and G of each prepared sample against sigma (log-log) with the least-squares power laws "
        "and their confidence intervals (power_laws.csv; the paper: K ~ sigma^0.379, G ~ sigma^0.233); "
        "the compression and shear cycles of the middle stress. Sample: %s." % ctx.sample_text()
    )
    if many_seeds:
        caption += (
            " With %d seeds, each stress shows the seeds' mean and sample standard deviation "
            "(small dots: the seeds), and the fits are one per seed; the legend gives their "
            "exponents' mean, standard deviation and the Student-t 95%% interval of the mean."
            % len(seeds)
        )
    return Plot(sidecars, draw, caption, notes)


@figure(
    "fig3_sweeps",
    "Fig. 3",
    "Frequency sweeps: local strain against frequency, coloured by drive strain",
    {STEPS: (STEP_KEYS + ["drive_strain", "local_strain"], SWEEP_PRODUCER)},
)
def fig3(ctx, plt, colors, cm):
    rows = ctx.rows(STEPS)
    mu = ctx.baseline_friction(rows)
    seed = ctx.first_seed(rows)
    rows = select(rows, friction=mu, seed=seed)
    stresses = distinct(rows, "stress_Pa")
    low, high = nearest(stresses, PAPER_SWEEP_LOW_STRESS), nearest(stresses, PAPER_HIGH_STRESS)
    panels = [low] if low == high else [low, high]
    notes = []
    if len(panels) == 1:
        notes.append("the campaign sweeps one stress only: one panel")
    harmonics = present(ctx.tables[STEPS], ("local_strain_h2", "local_strain_h3"))
    if not harmonics:
        notes.append(
            "harmonics not marked: steps.csv has no local_strain_h2 / local_strain_h3 "
            "(the 2w and 3w amplitudes of eps_local)"
        )
    flags = present(ctx.tables[STEPS], FLAG_COLUMNS)
    columns = STEP_KEYS + ["drive_strain", "local_strain"] + harmonics + flags
    chosen = [r for r in rows if num(r, "stress_Pa") in panels]
    side = Sidecar("fig3_sweeps.csv", STEPS, columns, chosen)
    note = flag_note(chosen, False)
    if note:
        notes.append(note)

    def draw():
        fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 3.4), squeeze=False)
        strains = [num(r, "drive_strain") for r in side.rows]
        norm = colors.LogNorm(
            vmin=min(strains), vmax=max(strains) * (1.0001 if max(strains) > min(strains) else 10)
        )
        for ax, sigma in zip(axes[0], panels):
            for amp in distinct(select(side.rows, stress_Pa=sigma), "amplitude_m"):
                rs = sorted(
                    select(side.rows, stress_Pa=sigma, amplitude_m=amp),
                    key=lambda r: num(r, "omega_rad_s"),
                )
                colour = cm.viridis(norm(sum(num(r, "drive_strain") for r in rs) / len(rs)))
                good = [r for r in rs if not flagged(r)]
                ax.plot(
                    [num(r, "omega_rad_s") for r in good],
                    [num(r, "local_strain") for r in good],
                    "-",
                    color=colour,
                    lw=1,
                )
                for h, style in zip(harmonics, ("--", ":")):
                    ax.plot(
                        [num(r, "omega_rad_s") for r in good],
                        [num(r, h) for r in good],
                        style,
                        color=colour,
                        lw=0.7,
                    )
                bad = [r for r in rs if flagged(r)]
                ax.plot(
                    [num(r, "omega_rad_s") for r in bad],
                    [num(r, "local_strain") for r in bad],
                    "x",
                    color="0.5",
                )
            ax.set_yscale("log")
            ax.set_xlabel("omega [rad/s]")
            ax.set_ylabel("eps_local")
            ax.set_title("sigma = %s, mu_s = %s" % (kpa(sigma), fmt_mu(mu)))
        fig.colorbar(
            cm.ScalarMappable(norm=norm, cmap=cm.viridis), ax=list(axes[0]), label="eps_drive"
        )
        return fig

    caption = (
        "eps_local (detrended sine fit of the probe layer) against omega at %s; one curve per drive "
        "amplitude (%s), coloured by eps_drive%s. Sample: %s; %s."
        % (
            " and ".join(kpa(s) for s in panels),
            amplitudes_text(chosen),
            "; the 2w (dashed) and 3w (dotted) amplitudes mark the harmonics" if harmonics else "",
            ctx.sample_text(),
            ctx.plan_text(chosen[0]["sweep"]),
        )
    )
    return Plot([side], draw, caption, notes)


@figure(
    "fig4_resonance",
    "Fig. 4",
    "Resonance frequency against local strain (a) and the Hertz-scaled collapse (b)",
    {
        "modes.csv": (
            ["sweep", "seed", "stress_Pa", "friction", "mode_id", "omega_rad_s", "peak_height"],
            "mode_tracking nodes: resonances tracked over the amplitudes",
        )
    },
)
def fig4(ctx, plt, colors, cm):
    rows = ctx.rows("modes.csv")
    rows = [r for r in rows if not flagged(r) and finite(r, "omega_rad_s", "peak_height")]
    if not rows:
        raise Unsupported("modes.csv holds no resonance with a finite frequency and height")
    mu = ctx.baseline_friction(rows)
    rows = select(rows, friction=mu)
    columns = [
        "sweep",
        "seed",
        "stress_Pa",
        "friction",
        "mode_id",
        "amplitude_m",
        "omega_rad_s",
        "peak_height",
    ]
    columns = present(ctx.tables["modes.csv"], columns)
    modes = Sidecar("fig4a_modes.csv", "modes.csv", columns, rows)
    sidecars, notes = [modes], []
    points = (
        select(ctx.rows("collapse_points.csv"), friction=mu)
        if "collapse_points.csv" in ctx.tables
        else []
    )
    if points:
        cols = present(
            ctx.tables["collapse_points.csv"],
            (
                "sweep",
                "seed",
                "friction",
                "mode_id",
                "axis",
                "stress_Pa",
                "scaled_strain",
                "scaled_omega_rad_s",
            ),
        )
        sidecars.append(Sidecar("fig4b_collapse.csv", "collapse_points.csv", cols, points))
    else:
        reasons = {r.get("note", "") for r in ctx.rows("collapse.csv")} - {"ok"}
        notes.append(
            "panel (b) not drawn: no collapsed points (%s)"
            % ("; ".join(sorted(reasons)) or "no hertz_collapse node")
        )

    def draw():
        fig, axes = plt.subplots(
            1, len(sidecars), figsize=(4.6 * len(sidecars), 3.4), squeeze=False
        )
        stresses = distinct(modes.rows, "stress_Pa")
        palette = {s: cm.plasma(i / max(1, len(stresses))) for i, s in enumerate(stresses)}
        ax = axes[0][0]
        markers = "os^Dv"
        for s in stresses:
            for m in distinct(select(modes.rows, stress_Pa=s), "mode_id"):
                rs = select(modes.rows, stress_Pa=s, mode_id=m)
                ax.plot(
                    [num(r, "peak_height") for r in rs],
                    [num(r, "omega_rad_s") for r in rs],
                    markers[int(m) % len(markers)] + "-",
                    color=palette[s],
                    ms=4,
                    lw=0.7,
                    label="%s, mode %d" % (kpa(s), int(m)),
                )
        ax.set_xscale("log")
        ax.set_xlabel("eps_local at the resonance (peak height)")
        ax.set_ylabel("omega [rad/s]")
        ax.set_title("(a) tracked resonances, mu_s = %s" % fmt_mu(mu))
        ax.legend()
        if len(sidecars) > 1:
            ax = axes[0][1]
            pts = sidecars[1]
            # One line per stress and mode, as in (a): a line joining two modes would cross the
            # gap between their branches.
            for s in distinct(pts.rows, "stress_Pa"):
                for k, m in enumerate(distinct(select(pts.rows, stress_Pa=s), "mode_id")):
                    rs = select(pts.rows, stress_Pa=s, mode_id=m)
                    ax.plot(
                        [num(r, "scaled_strain") for r in rs],
                        [num(r, "scaled_omega_rad_s") for r in rs],
                        markers[int(m) % len(markers)] + "-",
                        ms=4,
                        lw=0.7,
                        color=palette.get(s, "k"),
                        label=kpa(s) if k == 0 else None,
                    )
            ax.set_xscale("log")
            ax.set_xlabel("scaled strain eps (sigma_ref/sigma)^(2/3)")
            ax.set_ylabel("scaled omega (sigma_ref/sigma)^(1/6) [rad/s]")
            ax.set_title("(b) Hertz scaling")
            ax.legend()
        return fig

    caption = (
        "(a) Resonance frequencies of the tracked modes (one line per stress and mode) against the "
        "local strain at the peak; (b) the same scaled by Hertz theory (omega ~ sigma^1/6, "
        "eps ~ sigma^2/3; collapse_points.csv). mu_s = %s. Sample: %s."
        % (fmt_mu(mu), ctx.sample_text())
    )
    return Plot(sidecars, draw, caption, notes)


MODE_SHAPES = "mode_shapes_strain_profile.csv"


@figure(
    "fig5_mode_shapes",
    "Fig. 5",
    "Strain profiles at the first modes against the lambda/4, 3 lambda/4 and lambda/2 shapes",
    {
        MODE_SHAPES: (
            ["seed", "stress_Pa", "resonance", "relative_height", "signed_strain"],
            "mode_shapes nodes: the strain between adjacent slabs at each resonance of a sweep",
        ),
    },
)
def fig5(ctx, plt, colors, cm):
    rows = [r for r in ctx.rows(MODE_SHAPES) if finite(r, "relative_height", "signed_strain")]
    if "friction" in ctx.tables[MODE_SHAPES].header:
        rows = select(rows, friction=ctx.baseline_friction(rows))
    seed = ctx.first_seed(rows)
    rows = select(rows, seed=seed)
    if "sweep" in ctx.tables[MODE_SHAPES].header:
        # One sweep group (the first in the campaign's order that has profiles).
        rows = [r for r in rows if r["sweep"] == rows[0]["sweep"]] if rows else rows
    if "amplitude_m" in ctx.tables[MODE_SHAPES].header:
        # The linear regime: the smallest drive amplitude of each stress.
        keep = []
        for s in distinct(rows, "stress_Pa"):
            rs = select(rows, stress_Pa=s)
            keep += select(rs, amplitude_m=min(distinct(rs, "amplitude_m")))
        rows = keep
    stresses = distinct(rows, "stress_Pa")
    low, high = nearest(stresses, PAPER_SWEEP_LOW_STRESS), nearest(stresses, PAPER_HIGH_STRESS)
    panels = [(low, 0), (low, 1), (high, 0)]
    panels = [
        p
        for i, p in enumerate(panels)
        if p not in panels[:i] and select(rows, stress_Pa=p[0], resonance=p[1])
    ]
    if not panels:
        raise Unsupported("%s has no profile of the first or second resonance" % MODE_SHAPES)
    chosen = [r for r in rows if (num(r, "stress_Pa"), num(r, "resonance")) in panels]
    columns = present(
        ctx.tables[MODE_SHAPES],
        (
            "sweep",
            "seed",
            "stress_Pa",
            "amplitude_m",
            "friction",
            "resonance",
            "omega_rad_s",
            "relative_height",
            "signed_strain",
        ),
    )
    side = Sidecar("fig5_mode_shapes.csv", MODE_SHAPES, columns, chosen)

    def shapes(h):
        # Strain profiles of a column with a strain node at the top (lambda/4, 3 lambda/4), the
        # paper's lambda/2 as its text describes it (small at both ends), and the lambda/2
        # strain of a column clamped at both ends (largest at the ends).
        return {
            "lambda/4": math.cos(math.pi * h / 2),
            "3 lambda/4": math.cos(3 * math.pi * h / 2),
            "lambda/2 as printed": math.sin(math.pi * h),
            "lambda/2 clamped ends": math.cos(math.pi * h),
        }

    def draw():
        fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.6), squeeze=False)
        for ax, (s, m) in zip(axes[0], panels):
            rs = sorted(
                select(side.rows, stress_Pa=s, resonance=m), key=lambda r: num(r, "relative_height")
            )
            hs = [num(r, "relative_height") for r in rs]
            data = [num(r, "signed_strain") for r in rs]
            ax.plot(data, hs, "o", ms=4, color="k", label="DEM")
            fine = [k / 60 for k in range(61)]
            for name, style in zip(shapes(0), ("-", "--", ":", "-.")):
                f = [shapes(h)[name] for h in hs]
                scale = sum(d * g for d, g in zip(data, f)) / max(1e-300, sum(g * g for g in f))
                ax.plot([scale * shapes(h)[name] for h in fine], fine, style, lw=0.8, label=name)
            omega = num(rs[0], "omega_rad_s") if rs and "omega_rad_s" in rs[0] else float("nan")
            ax.set_xlabel("signed eps (between slabs)")
            ax.set_ylabel("y / l_y")
            ax.set_title("%s, resonance %d (%.3g rad/s)" % (kpa(s), int(m) + 1, omega))
            ax.legend()
        return fig

    caption = (
        "Signed strain amplitude between adjacent slabs against relative height at the first "
        "resonances (lowest drive amplitude), with the standing-wave strain shapes cos(pi h/2) "
        "(lambda/4), cos(3 pi h/2) (3 lambda/4), the paper's lambda/2 as its text describes it "
        "(sin(pi h), small at both walls) and the lambda/2 strain of a column clamped at both ends "
        "(cos(pi h)), each scaled to the data by least squares. Sample: %s." % ctx.sample_text()
    )
    return Plot([side], draw, caption)


LAYER = "layer_stats.csv"
LAYER_KEYS = ["sweep", "seed", "stress_Pa", "friction", "mode"]
LAYER_PRODUCER = "layer_stats nodes: probe-layer statistics at each tracked resonance"


def strain_axis(table):
    return "local_strain" if "local_strain" in table.header else "drive_strain"


def trusted_layer_rows(ctx):
    """layer_stats.csv without the rows of flagged steps, and the baseline friction of the rest."""
    table = ctx.tables[LAYER]
    rows = [r for r in table.rows if not flagged(r)]
    return table, rows, ctx.baseline_friction(rows)


@figure(
    "fig6_velocity_ratio",
    "Fig. 6",
    "v_local / v_drive against strain near 695 kPa",
    {LAYER: (LAYER_KEYS + ["velocity_ratio_peak"], LAYER_PRODUCER)},
)
def fig6(ctx, plt, colors, cm):
    table, rows, mu = trusted_layer_rows(ctx)
    rows = select(rows, friction=mu, seed=ctx.first_seed(rows))
    sigma = nearest(distinct(rows, "stress_Pa"), PAPER_HIGH_STRESS)
    rows = select(rows, stress_Pa=sigma)
    ratios = [c for c in table.header if c.startswith("velocity_ratio")]
    x = strain_axis(table)
    columns = present(
        table, LAYER_KEYS + ["amplitude_m", "drive_strain", "local_strain", "omega_rad_s"] + ratios
    )
    side = Sidecar("fig6_velocity_ratio.csv", LAYER, columns, rows)
    notes = []
    if abs(math.log(sigma / PAPER_HIGH_STRESS)) > math.log(1.5):
        notes.append("the campaign has no stress near 695 kPa: drawn at %s" % kpa(sigma))
    if len(ratios) < 2:
        notes.append(
            "one definition of v_local only (%s); the paper's (E_kin = M_g v^2/2 with the packing mass) is not exported under its own column"
            % ", ".join(ratios)
        )

    def draw():
        fig, ax = plt.subplots(figsize=(4.6, 3.4))
        rs = sorted(side.rows, key=lambda r: num(r, x))
        for c, m in zip(ratios, "os^D"):
            good = [r for r in rs if finite(r, x, c)]
            ax.plot(
                [num(r, x) for r in good], [num(r, c) for r in good], m + "-", ms=4, lw=0.8, label=c
            )
        ax.axhline(1.0, color="0.6", lw=0.6)
        ax.set_xscale("log")
        ax.set_xlabel(x.replace("_", " ") + " at the resonance")
        ax.set_ylabel("v_local / v_drive")
        ax.set_title(
            "sigma = %s, mu_s = %s, mode %s" % (kpa(sigma), fmt_mu(mu), side.rows[0]["mode"])
        )
        ax.legend()
        return fig

    caption = (
        "Ratio of the probe layer's velocity to the wall's peak velocity omega A at the first "
        "resonance, one point per drive amplitude (%s), at %s (the paper: 695 kPa, about 1 at low "
        "strain, 0.5 at high). Sample: %s." % (amplitudes_text(rows), kpa(sigma), ctx.sample_text())
    )
    return Plot([side], draw, caption, notes)


@figure(
    "fig7_contacts_vs_omega",
    "Fig. 7",
    "Coordination number and slipping contact ratio against frequency for three amplitudes",
    {STEPS: (STEP_KEYS + ["local_strain", "coordination", "slipping_ratio"], SWEEP_PRODUCER)},
)
def fig7(ctx, plt, colors, cm):
    rows = ctx.rows(STEPS)
    mu = ctx.baseline_friction(rows)
    rows = select(rows, friction=mu, seed=ctx.first_seed(rows))
    sigma = nearest(distinct(rows, "stress_Pa"), PAPER_HIGH_STRESS)
    rows = select(rows, stress_Pa=sigma)
    amps = distinct(rows, "amplitude_m")
    picked = sorted({amps[0], amps[len(amps) // 2], amps[-1]})
    notes = []
    if len(picked) < 3:
        notes.append(
            "the campaign has %d amplitude%s at this stress; the figure needs 3 for the linear, transition and softened regimes"
            % (len(picked), "s" if len(picked) > 1 else "")
        )
    if abs(math.log(sigma / PAPER_HIGH_STRESS)) > math.log(1.5):
        notes.append("the campaign has no stress near 695 kPa: drawn at %s" % kpa(sigma))
    flags = present(ctx.tables[STEPS], FLAG_COLUMNS)
    chosen = [r for r in rows if num(r, "amplitude_m") in picked]
    side = Sidecar(
        "fig7_contacts_vs_omega.csv",
        STEPS,
        STEP_KEYS + ["drive_strain", "local_strain", "coordination", "slipping_ratio"] + flags,
        chosen,
    )
    note = flag_note(chosen, False)
    if note:
        notes.append(note)
    names = (
        ["lowest amplitude", "middle amplitude", "highest amplitude"]
        if len(picked) == 3
        else ["amplitude %d" % (i + 1) for i in range(len(picked))]
    )

    def draw():
        fig, axes = plt.subplots(1, len(picked), figsize=(3.6 * len(picked), 3.4), squeeze=False)
        for ax, amp, name in zip(axes[0], picked, names):
            rs = sorted(select(side.rows, amplitude_m=amp), key=lambda r: num(r, "omega_rad_s"))
            w = [num(r, "omega_rad_s") for r in rs]
            spectrum = ax.twinx()
            spectrum.plot(w, [num(r, "local_strain") for r in rs], "-", color="tab:blue", lw=0.8)
            spectrum.set_yticks([])
            spectrum.set_ylim(bottom=0)
            ax.plot(w, [100 * num(r, "slipping_ratio") for r in rs], "k.-", lw=0.8, label="SCR")
            z = ax.twinx()
            z.plot(w, [num(r, "coordination") for r in rs], "r.-", lw=0.8)
            z.set_ylabel("<Z_c>", color="r")
            for r in rs:
                if flagged(r):
                    ax.plot(
                        [num(r, "omega_rad_s")], [100 * num(r, "slipping_ratio")], "x", color="0.5"
                    )
            ax.set_xlabel("omega [rad/s]")
            ax.set_ylabel("<SCR> [%]")
            ax.set_title("%s: A = %s m" % (name, fmt(amp)))
        return fig

    caption = (
        "<SCR> (black, left, percent), <Z_c> (red, right) and the eps_local spectrum (blue, "
        "scaled) of the probe layer against omega at %s, mu_s = %s, for the lowest, middle and "
        "highest drive amplitude (%s). Sample: %s; %s."
        % (
            kpa(sigma),
            fmt_mu(mu),
            amplitudes_text(chosen),
            ctx.sample_text(),
            ctx.plan_text(chosen[0]["sweep"]),
        )
    )
    return Plot([side], draw, caption, notes)


@figure(
    "fig8_coordination_at_resonance",
    "Fig. 8",
    "<Z_c> at the first resonance against local strain, all stresses",
    {LAYER: (LAYER_KEYS + ["coordination"], LAYER_PRODUCER)},
)
def fig8(ctx, plt, colors, cm):
    table, rows, mu = trusted_layer_rows(ctx)
    rows = select(rows, friction=mu)
    x = strain_axis(table)
    columns = present(
        table, LAYER_KEYS + ["amplitude_m", "drive_strain", "local_strain", "coordination"]
    )
    side = Sidecar("fig8_coordination_at_resonance.csv", LAYER, columns, rows)

    def draw():
        fig, ax = plt.subplots(figsize=(4.6, 3.4))
        for (s, seed), m in zip(
            sorted({(num(r, "stress_Pa"), int(r["seed"])) for r in side.rows}), "osD^v<>" * 10
        ):
            rs = sorted(select(side.rows, stress_Pa=s, seed=seed), key=lambda r: num(r, x))
            ax.plot(
                [num(r, x) for r in rs],
                [num(r, "coordination") for r in rs],
                m + "-",
                ms=4,
                lw=0.8,
                label="%s, seed %d" % (kpa(s), seed),
            )
        ax.set_xscale("log")
        ax.set_xlabel(x.replace("_", " ") + " at the resonance")
        ax.set_ylabel("<Z_c> of the probe layer")
        ax.set_title("first mode, mu_s = %s" % fmt_mu(mu))
        ax.legend()
        return fig

    caption = (
        "Mean coordination number of the probe layer at the first resonance, one point per drive "
        "amplitude, one line per stress (paper: constant at low strain, falling at high). "
        "mu_s = %s. Sample: %s." % (fmt_mu(mu), ctx.sample_text())
    )
    return Plot([side], draw, caption)


@figure(
    "fig9_friction",
    "Fig. 9",
    "The friction study: resonance, <Z_c> and <SCR> against local strain for several mu_s",
    {LAYER: (LAYER_KEYS + ["omega_rad_s", "coordination", "slipping_ratio"], LAYER_PRODUCER)},
)
def fig9(ctx, plt, colors, cm):
    table, rows, _ = trusted_layer_rows(ctx)
    rows = select(rows, seed=ctx.first_seed(rows))
    sigma = nearest(distinct(rows, "stress_Pa"), PAPER_HIGH_STRESS)
    rows = select(rows, stress_Pa=sigma)
    frictions = distinct(rows, "friction")
    if len(frictions) < 2:
        raise Unsupported(
            "the sweeps at %s use one friction (mu_s = %s); the study needs sweeps at two or more "
            "(the paper: 0.22, 50, 1000 at 695 kPa)"
            % (kpa(sigma), ", ".join(fmt_mu(f) for f in frictions))
        )
    x = strain_axis(table)
    columns = present(
        table,
        LAYER_KEYS
        + [
            "amplitude_m",
            "drive_strain",
            "local_strain",
            "omega_rad_s",
            "coordination",
            "slipping_ratio",
        ],
    )
    side = Sidecar("fig9_friction.csv", LAYER, columns, rows)

    def draw():
        fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
        for mu, m in zip(frictions, "os^Dv"):
            rs = sorted(select(side.rows, friction=mu), key=lambda r: num(r, x))
            xs = [num(r, x) for r in rs]
            for ax, col in zip(axes, ("omega_rad_s", "coordination", "slipping_ratio")):
                ax.plot(
                    xs,
                    [num(r, col) for r in rs],
                    m + "-",
                    ms=4,
                    lw=0.8,
                    label="mu_s = %s" % fmt_mu(mu),
                )
        for ax, label, tag in zip(axes, ("omega [rad/s]", "<Z_c>", "<SCR>"), "abc"):
            ax.set_xscale("log")
            ax.set_xlabel(x.replace("_", " ") + " at the resonance")
            ax.set_ylabel(label)
            ax.set_title("(%s) %s" % (tag, kpa(sigma)))
            ax.legend()
        axes[2].set_yscale("log")
        return fig

    caption = (
        "First resonance (a), <Z_c> (b) and <SCR> (c) of the probe layer against local strain at "
        "%s for mu_s = %s. Sample: %s."
        % (kpa(sigma), ", ".join(fmt_mu(f) for f in frictions), ctx.sample_text())
    )
    return Plot([side], draw, caption)


# --- paper against ours ------------------------------------------------------------------------


def range_agreement(lo, hi, low, high):
    """How our range [lo, hi] sits against the paper's [low, high]."""
    if low <= lo and hi <= high:
        return "inside the paper's range"
    if hi < low:
        return "below the paper's range (our highest %+.0f%% from its low end)" % (
            100 * (hi - low) / low
        )
    if lo > high:
        return "above the paper's range (our lowest %+.0f%% from its high end)" % (
            100 * (lo - high) / high
        )
    return "overlaps the paper's range"


def relative(value, paper):
    return (
        "%+.0f%% from %s" % (100 * (value - paper) / paper, fmt(paper))
        if math.isfinite(value)
        else "n/a"
    )


def comparison(ctx):
    rows = []

    def add(quantity, paper, ours, agreement):
        rows.append({"quantity": quantity, "paper": paper, "ours": ours, "agreement": agreement})

    fits = [r for r in ctx.rows("power_laws.csv") if r.get("note") == "ok"]
    for quantity, name, paper in (
        ("bulk", "K exponent", 0.379),
        ("shear_modulus", "G exponent", 0.233),
    ):
        mine = [r for r in fits if r.get("quantity") == quantity]
        if not mine:
            reasons = {
                r.get("note", "")
                for r in ctx.rows("power_laws.csv")
                if r.get("quantity") == quantity
            }
            add(
                name,
                fmt(paper),
                "n/a",
                "no fit: " + ("; ".join(sorted(reasons)) or "no moduli_vs_stress node"),
            )
            continue
        ours, agree = [], []
        for r in mine:
            a, lo, hi = num(r, "exponent"), num(r, "exponent_low"), num(r, "exponent_high")
            ours.append(
                "%s [%s, %s] (seed %s, %s stresses)"
                % (
                    fmt(a),
                    fmt(lo),
                    fmt(hi),
                    r["seed"],
                    fmt(num(r, "samples")) if finite(r, "samples") else "?",
                )
            )
            agree.append(
                "paper inside our %s%% CI" % fmt(100 * num(r, "confidence"))
                if lo <= paper <= hi
                else "paper outside our CI (ours %+.0f%%)" % (100 * (a - paper) / paper)
            )
        if len(mine) > 1:
            mean, sd, lo, hi = mean_interval([num(r, "exponent") for r in mine])
            inside = sum(num(r, "exponent_low") <= paper <= num(r, "exponent_high") for r in mine)
            ours = [
                "%s +- %s over %d seeds (95%% CI of the mean [%s, %s]); per seed: %s"
                % (fmt(mean), fmt(sd, 2), len(mine), fmt(lo), fmt(hi), ", ".join(ours))
            ]
            agree = [
                "%s; paper inside %d of the %d seeds' own fit CIs"
                % (
                    (
                        "paper inside the 95% CI of the seeds' mean"
                        if lo <= paper <= hi
                        else "paper outside the 95%% CI of the seeds' mean (mean %+.0f%%)"
                        % (100 * (mean - paper) / paper)
                    ),
                    inside,
                    len(mine),
                )
            ]
        add(name, fmt(paper), "; ".join(ours), "; ".join(agree))

    samples = ctx.rows("samples.csv")
    for column, name, low, high in (
        ("coordination", "Z_c of the samples", 4.38, 4.95),
        ("packing_fraction", "packing fraction phi", 0.60, 0.62),
    ):
        values = [num(r, column) for r in samples if finite(r, column)]
        if values:
            lo, hi = min(values), max(values)
            add(
                name,
                "%s-%s" % (fmt(low), fmt(high)),
                "%s-%s (%d samples)" % (fmt(lo, 4), fmt(hi, 4), len(values)),
                range_agreement(lo, hi, low, high),
            )
        else:
            add(name, "%s-%s" % (fmt(low), fmt(high)), "n/a", "no prepared sample in the export")

    modes = [
        r for r in ctx.rows("modes.csv") if finite(r, "omega_rad_s") and r.get("mode_id") == "0"
    ]
    if modes and "amplitude_m" in ctx.tables["modes.csv"].header:
        mu = ctx.baseline_friction(modes)
        modes = select(modes, friction=mu)
        sigma = nearest(distinct(modes, "stress_Pa"), PAPER_HIGH_STRESS)
        at = select(modes, stress_Pa=sigma)
        first = min(at, key=lambda r: num(r, "amplitude_m"))
        w = num(first, "omega_rad_s")
        ly_rows = select(samples, stress_Pa=sigma, seed=int(first["seed"]))
        ly = num(ly_rows[0], "height_m") if ly_rows else float("nan")
        add(
            "omega_1 near 695 kPa, and omega_1 l_y",
            "1.5e5 rad/s; omega l_y = 1.8e3 m rad/s with the printed l_y = 1.2 cm (1.5e3 with the l_y = 1.0 cm that 4100 beads at phi = 0.61 give)",
            "%s rad/s at %s, lowest amplitude; l_y = %s m; omega l_y = %s m rad/s"
            % (fmt(w), kpa(sigma), fmt(ly), fmt(w * ly)),
            "omega l_y is %s of the paper's (printed l_y)" % fmt(w * ly / 1.8e3, 2)
            if math.isfinite(ly)
            else "n/a",
        )
    else:
        add("omega_1 near 695 kPa", "1.5e5 rad/s", "n/a", "no tracked mode 0 in modes.csv")

    soft = [r for r in ctx.rows("softening.csv") if r.get("mode_id") == "0"]
    if soft:
        onsets = [
            "%s at %s" % (fmt(num(r, "onset")), where(r))
            for r in soft
            if "onset" in r
        ]
        found = [num(r, "onset") for r in soft if "onset" in r and finite(r, "onset")]
        axis = ctx.campaign.get("analysis", {}).get("softening_axis", "")
        add(
            "softening onset (mode 0)",
            "linear below eps_drive ~ 1e-4",
            "; ".join(onsets) + (" (on the %s axis)" % axis if axis else ""),
            ("onsets between %s and %s" % (fmt(min(found)), fmt(max(found))))
            if found
            else "no onset within the amplitudes run",
        )
    else:
        add("softening onset", "eps_drive ~ 1e-4", "n/a", "no softening.csv rows")

    layer = [r for r in ctx.rows(LAYER) if not flagged(r)]
    if layer:
        mu = ctx.baseline_friction(layer)
        sel = select(layer, friction=mu)
        sigma = nearest(distinct(sel, "stress_Pa"), PAPER_HIGH_STRESS)
        sel = sorted(
            select(sel, stress_Pa=sigma, seed=ctx.first_seed(sel)),
            key=lambda r: num(r, "amplitude_m"),
        )
        z = [num(r, "coordination") for r in sel]
        add(
            "<Z_c> at resonance: linear regime, and its maximum",
            "4.86; up to 5.71 at the transition",
            "%s at the lowest amplitude; max %s (%s)" % (fmt(z[0], 4), fmt(max(z), 4), kpa(sigma)),
            "linear %s; max %s" % (relative(z[0], 4.86), relative(max(z), 5.71)),
        )
        for c in [c for c in ctx.tables[LAYER].header if c.startswith("velocity_ratio")]:
            vals = [num(r, c) for r in sel if finite(r, c)]
            if vals:
                add(
                    "v_local/v_drive (%s), lowest to highest amplitude" % c,
                    "about 1 down to 0.5",
                    "%s to %s (%s)" % (fmt(vals[0]), fmt(vals[-1]), kpa(sigma)),
                    "ratio falls by a factor %s (paper: 2)" % fmt(vals[0] / vals[-1], 2)
                    if vals[-1] > 0
                    else "n/a",
                )
    else:
        add("<Z_c> at resonance", "4.86; up to 5.71", "n/a", "no layer_stats rows")

    sound = [
        r
        for r in ctx.rows("resonance_modulus_resonance_modulus.csv")
        if finite(r, "stress_Pa", "modulus_packing_density_Pa", "modulus_grain_density_Pa")
    ]
    if sound:
        parts = []
        for r in sound:
            m = num(r, "cycles_p_wave_modulus_Pa") if finite(r, "cycles_p_wave_modulus_Pa") else None
            parts.append(
                "%s: rho_grain c^2 = %s, phi rho c^2 = %s Pa%s"
                % (
                    where(r),
                    fmt(num(r, "modulus_grain_density_Pa")),
                    fmt(num(r, "modulus_packing_density_Pa")),
                    " against M = K + 4G/3 = %s Pa (%s)"
                    % (fmt(m), fmt(num(r, "modulus_packing_density_Pa") / m, 2))
                    if m
                    else "",
                )
            )
        add(
            "rho c^2 from the first resonance (lambda = 2 l_y) against M = K + 4G/3 from the cycles",
            "K = rho c^2 ~ 625 MPa at 695 kPa (rho = 2500 kg/m^3), consistent with the static test",
            "; ".join(parts),
            "ratio phi rho c^2 / M in parentheses",
        )
    else:
        add(
            "rho c^2 from the resonance against the cycles' moduli",
            "K = rho c^2 ~ 625 MPa at 695 kPa (c = lambda omega / 2 pi, lambda = 2 l_y)",
            "n/a",
            "no resonance_modulus rows in the export",
        )

    steps = ctx.rows(STEPS)
    if steps and "slipping_ratio" in ctx.tables[STEPS].header:
        mu = ctx.baseline_friction(steps)
        sel = [
            r for r in select(steps, friction=mu) if not flagged(r) and finite(r, "slipping_ratio")
        ]
        sigma = nearest(distinct(sel, "stress_Pa"), PAPER_HIGH_STRESS)
        best = max(select(sel, stress_Pa=sigma), key=lambda r: num(r, "slipping_ratio"))
        add(
            "largest <SCR> near 695 kPa",
            "about 20% (695 kPa)",
            "%s%% (%s, A = %s m, omega = %s rad/s)"
            % (
                fmt(100 * num(best, "slipping_ratio")),
                kpa(num(best, "stress_Pa")),
                fmt(num(best, "amplitude_m")),
                fmt(num(best, "omega_rad_s")),
            ),
            "%s of the paper's" % fmt(num(best, "slipping_ratio") / 0.20, 2),
        )
        frictions = distinct(steps, "friction")
        if len(frictions) >= 2:

            def peak_scr(m):
                vals = [
                    num(r, "slipping_ratio")
                    for r in select(steps, friction=m)
                    if not flagged(r) and finite(r, "slipping_ratio")
                ]
                return max(vals) if vals else float("nan")

            lo, hi = frictions[0], frictions[-1]
            ratio = peak_scr(lo) / peak_scr(hi) if peak_scr(hi) > 0 else float("inf")
            add(
                "largest <SCR> at mu_s = %s over that at mu_s = %s" % (fmt_mu(lo), fmt_mu(hi)),
                "about 1e3 (0.22 against 1000)",
                fmt(ratio),
                "ours %s of the paper's" % fmt(ratio / 1e3, 2),
            )
        else:
            add(
                "<SCR> ratio, mu_s = 0.22 against 1000",
                "about 1e3",
                "n/a",
                "the campaign sweeps one friction (mu_s = %s)" % fmt_mu(frictions[0]),
            )
    else:
        add("largest <SCR>", "about 20%", "n/a", "no sweep steps in the export")
    return rows


# --- output ----------------------------------------------------------------------------------


def provenance_text(summary):
    p = summary.get("provenance", {})

    def one(x):
        if not x.get("git_commit"):
            return "an unrecorded build"
        return "grainsweep %s, commit %s%s, %s build (%s), pair kernel %s" % (
            x.get("version", "?"),
            x.get("git_commit", "?")[:12],
            " (modified)" if x.get("git_dirty") else "",
            x.get("build_type", "?"),
            x.get("arch_flags", "?"),
            x.get("instruction_set", "?"),
        )

    exported = p.get("exported_by")
    computed = p.get("computed_by", [])
    text = "Exported by %s." % one(exported) if exported else ""
    if computed:
        text += " Cached results computed by: " + "; ".join(one(x) for x in computed) + "."
    return text


def write_report(out_dir, summary, results, table):
    drawn = [r for r in results if r["status"] == "drawn"]
    lines = ["# grainsweep report: %s" % summary.get("workflow", "?"), ""]
    desc = summary.get("campaign", {}).get("description")
    if desc:
        lines += [desc, ""]
    lines += [
        provenance_text(summary),
        "",
        "The numbers behind every figure are in figures/*.csv (rows of the export in data/, docs/export-format.md).",
    ]
    missing = summary.get("missing", [])
    if missing:
        lines += [
            "",
            "**%d node(s) of the campaign are not in the cache**; figures use what is: %s"
            % (len(missing), ", ".join(missing)),
        ]
    lines += ["", "## Figures", ""]
    for r in drawn:
        lines += [
            "### %s: %s" % (r["paper"], r["title"]),
            "",
            "![%s](figures/%s.png)" % (r["id"], r["id"]),
            "",
        ]
        lines += ["*%s*" % r["caption"], ""]
        for n in r["notes"]:
            lines += ["- Note: %s" % n]
        lines += [
            "- Files: [SVG](figures/%s.svg); plotted numbers: %s"
            % (
                r["id"],
                ", ".join("[%s](figures/%s)" % (s["file"], s["file"]) for s in r["sidecars"]),
            ),
            "",
        ]
    lines += ["## Not drawn", ""]
    not_drawn = [r for r in results if r["status"] != "drawn"]
    partial = [(r, n) for r in drawn for n in r["notes"] if n.startswith("panel")]
    if not_drawn or partial:
        lines += ["| figure | reason |", "| --- | --- |"]
        for r in not_drawn:
            lines += ["| %s: %s | %s |" % (r["paper"], r["title"], r["reason"])]
        for r, n in partial:
            lines += [
                "| %s, %s | %s |" % (r["paper"], n.split(" not drawn")[0], n.split(": ", 1)[-1])
            ]
    else:
        lines += ["Every figure was drawn."]
    lines += [
        "",
        "## Paper against ours",
        "",
        "| quantity | paper | ours | agreement |",
        "| --- | --- | --- | --- |",
    ]
    for row in table:
        lines += [
            "| %s | %s | %s | %s |"
            % tuple(row[k].replace("|", "/") for k in ("quantity", "paper", "ours", "agreement"))
        ]
    lines += [""]
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", required=True, help="the export directory (grainsweep export)")
    parser.add_argument("--to", required=True, help="where report.md and figures/ go")
    args = parser.parse_args()
    plt, colors, cm = import_matplotlib()
    if not os.path.isfile(os.path.join(args.data, "summary.json")):
        fail(
            "%s holds no export (summary.json is missing): run grainsweep export first" % args.data
        )
    with open(os.path.join(args.data, "summary.json")) as f:
        summary = json.load(f)
    tables = load_tables(args.data)
    ctx = Context(tables, summary)
    fig_dir = os.path.join(args.to, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    results = []
    for fig in FIGURES:
        entry = {
            "id": fig.id,
            "paper": fig.paper,
            "title": fig.title,
            "status": "not drawn",
            "reason": "",
            "caption": "",
            "notes": [],
            "files": [],
            "sidecars": [],
        }
        reason = unmet_needs(fig, tables)
        plot = None
        if reason is None:
            try:
                plot = fig.build(ctx, plt, colors, cm)
            except Unsupported as e:
                reason = str(e)
        if plot is None:
            entry["reason"] = reason
            results.append(entry)
            continue
        for s in plot.sidecars:
            s.write(fig_dir)
        drawing = plot.draw()
        for ext in ("png", "svg"):
            name = "%s.%s" % (fig.id, ext)
            drawing.savefig(
                os.path.join(fig_dir, name),
                dpi=DPI,
                metadata={"Date": None} if ext == "svg" else {"Software": None},
            )
            entry["files"].append("figures/" + name)
        plt.close(drawing)
        entry.update(status="drawn", caption=plot.caption, notes=plot.notes)
        entry["sidecars"] = [
            {"file": s.name, "source": s.source, "columns": s.columns, "rows": len(s.rows)}
            for s in plot.sidecars
        ]
        results.append(entry)
    table = comparison(ctx)
    write_report(args.to, summary, results, table)
    with open(os.path.join(args.to, "figures.json"), "w") as f:
        json.dump({"figures": results, "comparison": table}, f, indent=2)
        f.write("\n")
    for r in results:
        if r["status"] == "drawn":
            print("drawn      %-32s %s" % (r["id"], "; ".join(r["notes"])))
        else:
            print("not drawn  %-32s %s" % (r["id"], r["reason"]))


if __name__ == "__main__":
    main()
