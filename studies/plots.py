"""Figures of the transition-Mach study (matplotlib, no display needed): the two
constraints versus transition Mach with their limits drawn, and time and fuel to Mach 4."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

from .missions import THRUST_DEVIATION_LIMIT  # noqa: E402


def _by_climb(assessed):
    climbs = {}
    for a in assessed:
        if a["status"] == "ok":
            climbs.setdefault(a["q"], []).append(a)
    return sorted(climbs.items())


def _finish(fig, axes, title, path):
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def constraints_figure(assessed, tt2_limit, path):
    """Largest thrust deviation through the transition and largest fan-face temperature
    before it, versus the scheduled transition Mach; hollow markers where the transition
    started early at the temperature limit."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True)
    for q, rows in _by_climb(assessed):
        machs = [a["mach"] for a in rows]
        line, = top.plot(machs, [100 * a["deviation"] for a in rows], "-o", ms=4,
                         label=f"{q / 1000:g} kPa climb")
        bottom.plot(machs, [a["tt2"] for a in rows], "-o", ms=4, color=line.get_color(),
                    label=f"{q / 1000:g} kPa climb")
        early = [a for a in rows if a["early"]]
        for ax, value in ((top, lambda a: 100 * a["deviation"]), (bottom, lambda a: a["tt2"])):
            ax.plot([a["mach"] for a in early], [value(a) for a in early], "o", ms=9,
                    mfc="none", color=line.get_color())
    top.axhline(100 * THRUST_DEVIATION_LIMIT, color="red", ls="--",
                label=f"limit {THRUST_DEVIATION_LIMIT:.0%}")
    top.set_ylabel("largest installed-thrust deviation\nthrough the transition [%]")
    bottom.axhline(tt2_limit, color="red", ls="--", label=f"limits.Tt2Max {tt2_limit:g} K")
    bottom.set_ylabel("largest fan-face Tt2\nbefore the transition [K]")
    bottom.set_xlabel("transition.Mach (scheduled)  -  ring: started early at the Tt2 limit")
    _finish(fig, (top, bottom), "Transition-Mach study: the two constraints", path)


def time_fuel_figure(assessed, path):
    """Time and fuel from take-off to Mach 4 versus transition Mach, per climb."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True)
    for q, rows in _by_climb(assessed):
        machs = [a["mach"] for a in rows]
        label = f"{q / 1000:g} kPa climb"
        if not any(a["reached"] for a in rows):
            label += ": Mach 4 not reached"
        top.plot(machs, [a["time"] for a in rows], "-o", ms=4, label=label)
        bottom.plot(machs, [a["fuel"] / 1000 for a in rows], "-o", ms=4, label=label)
    top.set_ylabel("time to Mach 4 [s]")
    bottom.set_ylabel("fuel to Mach 4 [t]")
    bottom.set_xlabel("transition.Mach (scheduled)")
    _finish(fig, (top, bottom), "Transition-Mach study: time and fuel to Mach 4", path)


def transition_figures(assessed, tt2_limit, folder):
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    constraints = folder / "study_transition_constraints.png"
    time_fuel = folder / "study_transition_time_fuel.png"
    constraints_figure(assessed, tt2_limit, constraints)
    time_fuel_figure(assessed, time_fuel)
    return [constraints, time_fuel]
