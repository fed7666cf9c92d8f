"""Trajectories: the top view, and height against distance travelled. With ground truth the runs are
drawn as the APE aligns them (SE(3), or at the first pose on a straight drive)."""
from figure_style import GROUND_TRUTH_STYLE, new_figure, run_color, run_label


def trajectory_top(sequence, runs):
    fig, (ax,) = new_figure(sequence, "trajectories, top view")
    if sequence["ground_truth"]:
        ax.plot(sequence["per_frame"]["x"], sequence["per_frame"]["y"], **GROUND_TRUTH_STYLE)
    for i, run in enumerate(runs):
        ax.plot(run["per_frame"]["x"], run["per_frame"]["y"], color=run_color(i), linewidth=1, label=run_label(run))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3)
    return fig


def trajectory_height(sequence, runs):
    fig, (ax,) = new_figure(sequence, "height against distance travelled")
    if sequence["ground_truth"]:
        ax.plot(sequence["per_frame"]["distance_m"], sequence["per_frame"]["z"], **GROUND_TRUTH_STYLE)
    for i, run in enumerate(runs):
        ax.plot(run["per_frame"]["distance_m"], run["per_frame"]["z"], color=run_color(i), linewidth=1,
                label=run_label(run))
    along = "the ground truth" if sequence["ground_truth"] else "each trajectory"
    ax.set_xlabel(f"distance along {along} [m]")
    ax.set_ylabel("z [m]")
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3)
    return fig
