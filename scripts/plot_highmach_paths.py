"""Draws docs/img/tbcc_turbofan_paths.png from the CSV of
`cargo run --release --example turbofan_highmach_paths`: net thrust, TSFC, fan-face
temperature Tt2 and N1 over Mach along the 30, 50 and 70 kPa paths, maximum dry (solid)
and maximum reheat (dashed). Usage: plot_highmach_paths.py CSV PNG."""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    with open(csv_path) as handle:
        rows = list(csv.DictReader(handle))
    panels = [
        ("net_thrust_n", "net thrust [kN]", 1e-3),
        ("tsfc_kg_n_s", "TSFC [g/(kN s)]", 1e6),
        ("tt2_k", "fan-face Tt2 [K]", 1.0),
        ("n1_percent", "N1 [% of design]", 1.0),
    ]
    figure, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    colors = {"30": "tab:blue", "50": "tab:green", "70": "tab:red"}
    for axis, (column, label, scale) in zip(axes.flat, panels):
        for q, color in colors.items():
            for afterburner, style in (("0", "-"), ("1", "--")):
                points = [
                    r for r in rows
                    if r["q_kpa"] == q and r["afterburner"] == afterburner
                ]
                axis.plot(
                    [float(r["mach"]) for r in points],
                    [float(r[column]) * scale for r in points],
                    style,
                    color=color,
                    label=f"{q} kPa, {'max reheat' if afterburner == '1' else 'max dry'}",
                )
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    for axis in axes[1]:
        axis.set_xlabel("flight Mach number")
    axes[0][0].legend(fontsize=7)
    figure.suptitle("tbcc_turbofan.json on the constant-q paths (N1, N2, Tt4 held)")
    figure.tight_layout()
    figure.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
