"""Tukey boxplots (the paper's Fig. 7) of per-frame error and time. The boxes, whiskers and fliers are the
ones canyon computed (summary.json "boxplots"): whiskers reach the furthest sample within 1.5 IQR of the
box; samples above Q3 + 1.5 IQR, the paper's outliers, are marked in red."""
from figure_style import error_name, new_figure, run_label


def _boxplot(sequence, runs, key, what, ylabel):
    fig, (ax,) = new_figure(sequence, what, width=max(6.4, 1.3 * len(runs) + 2))
    stats = []
    for run in runs:
        box = run["boxplots"][key]
        stats.append({"med": box["median"], "q1": box["q1"], "q3": box["q3"], "whislo": box["whisker_low"],
                      "whishi": box["whisker_high"], "fliers": [],
                      "label": f"{run_label(run)}\n{box['outliers']} outliers"})
    ax.bxp(stats, showfliers=False)
    for position, run in enumerate(runs, start=1):
        box = run["boxplots"][key]
        above = [v for v in box["fliers"] if v > box["threshold"]]
        below = [v for v in box["fliers"] if v <= box["threshold"]]
        ax.plot([position] * len(above), above, "+", color="tab:red", markersize=7)
        ax.plot([position] * len(below), below, "o", color="grey", markersize=4, fillstyle="none")
    ax.set_ylabel(ylabel)
    ax.grid(axis="y", alpha=0.3)
    return fig


def boxplot_error(sequence, runs):
    key, ylabel = error_name(sequence)
    return _boxplot(sequence, runs, key, "per-frame error", ylabel)


def boxplot_time(sequence, runs):
    return _boxplot(sequence, runs, "time_total_ms", "processing time per frame", "total time per frame [ms]")
