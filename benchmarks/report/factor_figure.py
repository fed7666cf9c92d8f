"""Per-frame translation error of two runs against the paper's three factors (Figs. 8-9): motion difference
(Eq. 33), the share of points on moving objects (Eq. 34) and the mean mask elevation of the buildings
(Eq. 35), one panel for each factor the sequence has. Entry k of each belongs to the frame pair (k, k+1)."""
from figure_style import new_figure, run_color, run_label

FACTORS = [
    ("motion_difference", "motion difference [m, rad]"),
    ("moving_share", "moving share"),
    ("mask_elevation_deg", "mask elevation [deg]"),
]
MARKERS = ["o", "^"]


def error_vs_factors(sequence, runs):
    factors = [(key, xlabel) for key, xlabel in FACTORS if sequence["factors"][key]]
    fig, axes = new_figure(sequence, "per-frame error against the factors", columns=len(factors), width=4.6)
    for ax, (key, xlabel) in zip(axes, factors):
        factor = sequence["factors"][key]
        for i, run in enumerate(runs):
            error = run["per_frame"]["rpe_translation_m"]
            n = min(len(factor), len(error))
            ax.scatter(factor[:n], error[:n], s=12, marker=MARKERS[i % len(MARKERS)], color=run_color(i), alpha=0.7,
                       label=run_label(run))
        ax.set_xlabel(xlabel)
        ax.ticklabel_format(axis="x", useOffset=False)  # a narrow range reads as values, not offsets
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("RPE translation per frame [m]")
    axes[0].legend(fontsize="small")
    return fig
