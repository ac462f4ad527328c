"""A sensitivity sweep (docs/study.md#sensitivity): Fig. 8's paired effects and Table 2's
means against the value of one subject parameter, from each point's figures.json.
`plots.py sweep DIR NAME V1 V2 ...` -> DIR/sweep.png and DIR/sweep.md."""
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from study_data import ACTIONS, SETS  # noqa: E402
from study_markdown import interval, number, p_text  # noqa: E402

COLOURS = {"forward": "tab:green", "sit": "tab:purple", "backward": "tab:brown",
           "natural": "tab:blue", "unnatural": "tab:orange"}


def positions(values):
    """Numbers where every value is one, else evenly spaced labels."""
    try:
        return [float(v) for v in values], None
    except ValueError:
        return list(range(len(values))), values


def with_bars(ax, xs, centres, intervals, colour, label, shift):
    points = [(x + shift, c, i) for x, c, i in zip(xs, centres, intervals) if c is not None]
    if not points:
        return False
    x, c, i = zip(*points)
    low = [ci - (b[0] if b else ci) for ci, b in zip(c, i)]
    high = [(b[1] if b else ci) - ci for ci, b in zip(c, i)]
    ax.errorbar(x, c, yerr=[low, high], marker="o", capsize=3, color=colour, label=label)
    return True


def say_empty(ax, what):
    """A panel with nothing to draw says so, rather than showing empty axes."""
    ax.text(0.5, 0.5, f"no {what} in this sweep", ha="center", va="center", transform=ax.transAxes, color="0.4")
    ax.set_yticks([])


def draw(points, name, values, out_dir):
    xs, labels = positions(values)
    step = (max(xs) - min(xs)) / 80 if len(xs) > 1 else 0.02
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    drawn = False
    for k, a in enumerate(ACTIONS):
        paired = [p["paired"][a] for p in points]
        drawn |= with_bars(left, xs, [c["median_difference"] for c in paired], [c["ci"] for c in paired],
                           COLOURS[a], a, (k - 1) * step)
    if not drawn:
        say_empty(left, "searches for the US (--phases training)")
    left.axhline(0, color="0.5", lw=0.8)
    left.set_ylabel("finding the US: median natural − unnatural (s)\n< 0: natural faster; bars: bootstrap 95 %")
    drawn = False
    for k, s in enumerate(SETS):
        cells = [p["table2"][s] for p in points]
        drawn |= with_bars(right, xs, [c["mean"] for c in cells], [c["mean_ci"] for c in cells], COLOURS[s], s,
                           (k - 0.5) * step)
    if not drawn:
        say_empty(right, "training runs (--phases finding)")
    right.set_ylabel("time to finish training (s)\nmean, bootstrap 95 %")
    for ax in (left, right):
        ax.set_xlabel(name)
        if labels:
            ax.set_xticks(xs, labels)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    n = points[0]["subjects"] if points else 0
    fig.suptitle(f"Sensitivity to {name} ({n} subjects per value; Fig. 8's effects, Table 2's means)", fontsize=10)
    fig.subplots_adjust(left=0.1, right=0.98, top=0.9, bottom=0.13, wspace=0.3)
    fig.savefig(f"{out_dir}/sweep.png", dpi=100, metadata={"Software": None})
    plt.close(fig)


def table(points, name, values):
    out = (f"# klopfdog sensitivity sweep: {name}\n\nEach value is a study of its own in `{name}=VALUE/` (its "
           "report.md has every statistic). Finding the US: median natural − unnatural, s [bootstrap 95 %], "
           "exact signed-rank p; training: mean, s [bootstrap 95 %].\n\n![Sweep](sweep.png)\n\n")
    out += f"| {name} | " + " | ".join(ACTIONS) + " | " + " | ".join(f"training, {s}" for s in SETS) + " |\n"
    out += "| --- " * (1 + len(ACTIONS) + len(SETS)) + "|\n"
    for value, p in zip(values, points):
        cells = [f"{number(p['paired'][a]['median_difference'])} {interval(p['paired'][a]['ci'])}, "
                 f"{p_text(p['paired'][a]['p'])}" for a in ACTIONS]
        cells += [f"{number(p['table2'][s]['mean'])} {interval(p['table2'][s]['mean_ci'])}" for s in SETS]
        out += f"| {value} | " + " | ".join(cells) + " |\n"
    return out


def sweep(out_dir, name, values):
    points = []
    for value in values:
        with open(f"{out_dir}/{name}={value}/figures.json") as f:
            points.append(json.load(f))
    draw(points, name, values, out_dir)
    with open(f"{out_dir}/sweep.md", "w") as f:
        f.write(table(points, name, values))
