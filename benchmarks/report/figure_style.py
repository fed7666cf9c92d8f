"""What every figure of the report shares: how a run is named and coloured, and a titled figure."""
import matplotlib.pyplot as plt

GROUND_TRUTH_STYLE = {"color": "black", "linestyle": "--", "linewidth": 1.2, "label": "ground truth"}


def run_label(run):
    return f"{run['method']}/{run['backend']}"


def run_color(index):
    return plt.get_cmap("tab10")(index % 10)


def new_figure(sequence, what, columns=1, width=6.4):
    fig, axes = plt.subplots(1, columns, figsize=(width * columns, 4.8), squeeze=False, layout="constrained")
    fig.suptitle(f"{sequence['label']}: {what}")
    return fig, axes[0]


def error_name(sequence):
    """The per-frame error a sequence is scored by: RPE with ground truth, the consistency score without."""
    if sequence["ground_truth"]:
        return "rpe_translation_m", "RPE translation per frame [m]"
    return "consistency_m", "consistency per frame [m]"
