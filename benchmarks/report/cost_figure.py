"""Error against cost (the paper's Fig. 13): each run's RPE translation RMSE (or consistency score) against
its mean total time per frame."""
from figure_style import new_figure, run_color, run_label


def error_vs_time(sequence, runs):
    fig, (ax,) = new_figure(sequence, "error against time per frame")
    for i, run in enumerate(runs):
        time = run["time_ms"]["total"]["mean"]
        if sequence["ground_truth"]:
            error = run["accuracy"]["rpe_translation_m"]["rmse"]
        else:
            error = run["consistency"]["mean_m"]
        ax.scatter([time], [error], color=run_color(i), s=50, label=run_label(run))
        ax.annotate(run_label(run), (time, error), textcoords="offset points", xytext=(5, 5), fontsize="small")
    ax.set_xlabel("mean total time per frame [ms]")
    ax.set_ylabel("RPE translation RMSE [m]" if sequence["ground_truth"] else "consistency score [m]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3)
    return fig
