"""MIL-F-8785C charts with their Level regions: CAP against zeta_sp, and zeta_d against omega_nd.

The region coordinates are computed from the rules' own option tables (stabcheck's
configuration, stabcheck/data/profiles.yaml, profile ``mil-f-8785c``), so a chart and a
check can never disagree about where a Level ends:

- CAP chart: Level k is zeta_min(k) <= zeta_sp <= zeta_max(k) (mil-short-period-damping,
  Table IV, p. 13) and CAP_min(k) <= CAP <= CAP_max(k) (mil-short-period-frequency,
  Figures 1-3, pp. 14-16), CAP = omega_nsp^2 / (n/alpha) [1/(g s^2)]. The frequency
  floors omega_nsp >= floor(k) [rad/s] become CAP >= floor(k)^2 / (n/alpha) when an
  n/alpha [g/rad] is given, and a Level whose n/alpha minimum is not met is empty. The
  chart's Level is the worse of the two rules' Levels, as MIL-F-8785C §3.2.2.1 grades the
  short period.
- Dutch-roll chart: Level k is omega_nd >= omega_min(k) and zeta_d >= the governing
  minimum of Table VI (p. 22), computed by the rule's own ``required_damping`` (so the
  zeta_d omega_nd hyperbola, the roll-coupling increment for a given |phi/beta|_d, and the
  Class III cap are the rule's).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stabcheck.rules.mil import dutch_roll as mil_dutch_roll
from stabcheck.rules.mil.levels import LEVELS, Grading

LEVEL_COLOURS = {1: "#cfe8cf", 2: "#fbefc4", 3: "#f6d2d2"}
LEVEL_HATCHES = {1: "", 2: "..", 3: "//"}


@dataclass(frozen=True, slots=True)
class Region:
    """Level ``level``'s rectangle on the CAP chart: zeta [-] and CAP [1/(g s^2)] ranges; None = unbounded.

    ``empty`` when an n/alpha minimum of this Level is not met.
    """

    level: int
    zeta: tuple
    cap: tuple
    empty: bool = False


def mil_rules(rules: dict | None = None) -> dict:
    """The rule options the charts use: ``rules`` (a Config's) or the shipped profile ``mil-f-8785c``."""
    from stabcheck.config import default_config

    shipped = default_config("mil-f-8785c").rules
    rules = rules or {}
    return {
        r: rules.get(r) or shipped[r]
        for r in ("mil-short-period-damping", "mil-short-period-frequency", "mil-dutch-roll")
    }


def cap_regions(category: str, aircraft_class: str, n_alpha: float | None = None, rules: dict | None = None) -> list:
    """The Level 1, 2, 3 rectangles of the CAP chart for a Category and Class (see the module docstring).

    n_alpha [g/rad]: when given, the frequency floors and n/alpha minimums of the Category
    (Figure 3 for Category C) are applied; without it they are not drawn.
    """
    options = mil_rules(rules)
    damping, frequency = options["mil-short-period-damping"], options["mil-short-period-frequency"]
    out = []
    for k in LEVELS:
        i = k - 1
        zeta = (damping["min-damping-ratio"][category][i], damping["max-damping-ratio"][category][i])
        cap_low = frequency["min-cap"][category][i]
        empty = False
        if n_alpha is not None:
            floor = frequency["min-frequency"][category][aircraft_class][i]
            cap_low = max(cap_low, floor**2 / n_alpha)
            empty = n_alpha < frequency["min-n-alpha"][category][aircraft_class][i]
        out.append(Region(k, zeta, (cap_low, frequency["max-cap"][category][i]), empty))
    return out


def draw_cap_chart(
    ax,
    category: str,
    aircraft_class: str,
    points=(),
    n_alpha: float | None = None,
    rules: dict | None = None,
    zeta_range=(0.0, 2.5),
    cap_range=(0.01, 100.0),
) -> dict:
    """CAP [1/(g s^2)] (log scale) against zeta_sp [-], the Level regions shaded and labelled, the points marked.

    points: [(zeta_sp, CAP, label)], one per condition or grid point. Returns {"regions": [Region],
    "patches": {level: patch}, "points": number marked}.
    """
    from matplotlib.patches import Rectangle

    regions = cap_regions(category, aircraft_class, n_alpha, rules)
    patches = {}
    for r in reversed(regions):  # Level 3 first, Level 1 on top
        if r.empty:
            continue
        z_low, z_high = r.zeta[0], zeta_range[1] if r.zeta[1] is None else r.zeta[1]
        c_low, c_high = r.cap[0], cap_range[1] if r.cap[1] is None else r.cap[1]
        patch = Rectangle(
            (z_low, c_low),
            z_high - z_low,
            c_high - c_low,
            facecolor=LEVEL_COLOURS[r.level],
            edgecolor="0.25",
            hatch=LEVEL_HATCHES[r.level],
            linewidth=1.0,
            zorder=r.level * -1 + 4,
            label=f"Level {r.level}",
        )
        ax.add_patch(patch)
        patches[r.level] = patch
        ax.text(z_low + 0.02, c_high / 1.12, f"Level {r.level}", fontsize=8, va="top", zorder=6)
    _mark_points(ax, points)
    ax.set_xlim(*zeta_range)
    ax.set_yscale("log")
    ax.set_ylim(*cap_range)
    ax.set_xlabel("short-period damping ratio ζsp [-]")
    ax.set_ylabel("CAP = ωnsp² / (n/α) [1/(g s²)]")
    where = f"Category {category}, Class {aircraft_class}" + ("" if n_alpha is None else f", n/α {n_alpha:.3g} g/rad")
    ax.text(
        0.99,
        0.01,
        f"MIL-F-8785C Table IV, Figures 1–3; {where}",
        transform=ax.transAxes,
        ha="right",
        va="bottom",
        fontsize=6,
        color="0.3",
    )
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return {"regions": regions, "patches": patches, "points": len(points)}


def dutch_roll_boundary(
    category: str, aircraft_class: str, level: int, omega, phi_over_beta: float = 0.0, rules: dict | None = None
) -> np.ndarray:
    """The least zeta_d [-] of ``level`` at each omega_nd [rad/s], from the rule's ``required_damping``.

    ``phi_over_beta``: |phi/beta|_d [rad/rad] for the roll-coupling increment (0: none).
    """
    options = mil_rules(rules)["mil-dutch-roll"]
    grading = Grading(aircraft_class, category)
    omega = np.asarray(omega, float)
    return np.array(
        [mil_dutch_roll.required_damping(options, grading, level, w, w * w * phi_over_beta) for w in omega.reshape(-1)]
    ).reshape(omega.shape)


def dutch_roll_min_frequency(category: str, aircraft_class: str, rules: dict | None = None) -> list:
    """omega_nd minimums [rad/s] of Levels 1, 2, 3 (Table VI)."""
    return list(mil_rules(rules)["mil-dutch-roll"]["min-frequency"][category][aircraft_class])


def draw_dutch_roll_chart(
    ax,
    category: str,
    aircraft_class: str,
    points=(),
    phi_over_beta: float = 0.0,
    rules: dict | None = None,
    omega_range=(0.0, 4.0),
    zeta_range=(0.0, 0.8),
) -> dict:
    """zeta_d [-] against omega_nd [rad/s] with the Table VI Level lines, regions shaded, the points marked.

    points: [(omega_nd, zeta_d, label)]. Returns {"lines": {level: (omega, zeta) arrays},
    "min_frequency": [rad/s per Level], "points": number marked}.
    """
    omega = np.linspace(max(omega_range[0], 1e-3), omega_range[1], 400)
    lines = {}
    floors = dutch_roll_min_frequency(category, aircraft_class, rules)
    for k in reversed(LEVELS):
        zeta = dutch_roll_boundary(category, aircraft_class, k, omega, phi_over_beta, rules)
        zeta = np.where(omega >= floors[k - 1], zeta, np.nan)
        lines[k] = (omega, zeta)
        ax.fill_between(
            omega,
            np.clip(zeta, None, zeta_range[1]),
            zeta_range[1],
            where=np.isfinite(zeta),
            facecolor=LEVEL_COLOURS[k],
            edgecolor="0.5",
            hatch=LEVEL_HATCHES[k],
            linewidth=0,
            label=f"Level {k}",
            zorder=1,
        )
        ax.plot(omega, zeta, color="0.2", linewidth=1.0, zorder=2)
        ax.axvline(floors[k - 1], color="0.2", linewidth=0.8, linestyle="--", zorder=2)
        finite = np.isfinite(zeta)
        if finite.any():
            i = int(np.argmax(finite))
            ax.text(omega[i] + 0.03, min(zeta[i] + 0.02, zeta_range[1] * 0.95), f"Level {k}", fontsize=8, zorder=6)
    _mark_points(ax, points)
    ax.set_xlim(*omega_range)
    ax.set_ylim(*zeta_range)
    ax.set_xlabel("Dutch-roll natural frequency ωnd [rad/s]")
    ax.set_ylabel("Dutch-roll damping ratio ζd [-]")
    where = f"Category {category}, Class {aircraft_class}, |φ/β|d {phi_over_beta:.3g}"
    ax.text(
        0.99,
        0.01,
        f"MIL-F-8785C Table VI; {where}",
        transform=ax.transAxes,
        ha="right",
        va="bottom",
        fontsize=6,
        color="0.3",
    )
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return {"lines": lines, "min_frequency": floors, "points": len(points)}


def _mark_points(ax, points) -> None:
    for i, (x, y, label) in enumerate(points):
        ax.plot(
            [x],
            [y],
            marker="o",
            markersize=6,
            color="black",
            markerfacecolor="white",
            linestyle="none",
            zorder=7,
            label="conditions" if i == 0 else None,
        )
        if label and len(points) <= 12:
            ax.annotate(label, (x, y), xytext=(5, 4), textcoords="offset points", fontsize=7, zorder=7)
