#!/usr/bin/python3
"""Plots for klopfdog's study (docs/study.md), drawn with matplotlib.

  plots.py study TRIALS.csv DIR   Fig. 8 and Table 2 analogues -> DIR/fig8.png, DIR/table2.png,
                                  and DIR/figures.json with every plotted value
  plots.py brain TRACE.csv OUT.png  brain state over time: stimuli, activities, weights, actions
"""
import csv
import json
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SETS = ["natural", "unnatural"]
ACTIONS = ["forward", "sit", "backward"]
PAPER_TABLE2 = {"natural": (198.5, 40.88), "unnatural": (177.75, 28.34)}


def mean_sd(values):
    if not values:
        return None, None
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def study(trials_csv, out_dir):
    with open(trials_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    figures = {"fig8": {}, "table2": {}}
    for s in SETS:
        figures["fig8"][s] = {}
        for a in ACTIONS:
            times = [float(r["time_s"]) for r in rows
                     if r["phase"] == "finding_us" and r["set"] == s and r["action"] == a and r["success"] == "1"]
            m, sd = mean_sd(times)
            figures["fig8"][s][a] = {"n": len(times), "mean": m, "sd": sd}
        times = [float(r["time_s"]) for r in rows if r["phase"] == "training" and r["set"] == s and r["success"] == "1"]
        m, sd = mean_sd(times)
        figures["table2"][s] = {"n": len(times), "mean": m, "sd": sd}

    fig, ax = plt.subplots(figsize=(6, 4))
    width = 0.38
    for k, s in enumerate(SETS):
        cells = [figures["fig8"][s][a] for a in ACTIONS]
        xs = [i + (k - 0.5) * width for i in range(len(ACTIONS))]
        ax.bar(xs, [c["mean"] or 0 for c in cells], width, yerr=[c["sd"] or 0 for c in cells], capsize=4,
               label=f"{s} behaviour", color=["tab:blue", "tab:orange"][k])
    ax.set_xticks(range(len(ACTIONS)), [f"go {a}" if a != "sit" else "sit down" for a in ACTIONS])
    ax.set_ylabel("time to find the US (s)")
    ax.set_title("Finding US (cf. paper Fig. 8): mean ± sd")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out_dir}/fig8.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    labels, means, sds, colours = [], [], [], []
    for s in SETS:
        ours = figures["table2"][s]
        labels += [f"{s}\npaper", f"{s}\nours"]
        means += [PAPER_TABLE2[s][0], ours["mean"] or 0]
        sds += [PAPER_TABLE2[s][1], ours["sd"] or 0]
        colours += ["lightgray", "tab:blue" if s == "natural" else "tab:orange"]
    ax.bar(range(len(labels)), means, yerr=sds, capsize=4, color=colours)
    ax.set_xticks(range(len(labels)), labels)
    ax.set_ylabel("time to finish training (s)")
    ax.set_title("Classical conditioning (cf. paper Table 2): mean ± sd")
    fig.tight_layout()
    fig.savefig(f"{out_dir}/table2.png", dpi=100)
    plt.close(fig)
    with open(f"{out_dir}/figures.json", "w") as f:
        json.dump(figures, f, indent=1, sort_keys=True)


def brain(trace_csv, out_png):
    with open(trace_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{trace_csv}: no brain steps")
    columns = list(rows[0].keys())
    t = [float(r["t_s"]) for r in rows]
    inputs = [c for c in columns if c.startswith("in:")]
    activities = [c for c in columns if c.startswith("m:")]
    actions = [c[2:] for c in activities]
    weights = [c for c in columns if c.startswith("w:") and any(float(r[c]) != 0.0 for r in rows)]
    fig, axes = plt.subplots(4, 1, figsize=(10, 9), sharex=True,
                             gridspec_kw={"height_ratios": [1.4, 1, 1.4, 0.6]})
    for k, c in enumerate(inputs):
        axes[0].fill_between(t, k, [k + 0.8 * float(r[c]) for r in rows], step="post")
    axes[0].set_yticks([k + 0.4 for k in range(len(inputs))], [c[3:] for c in inputs])
    axes[0].set_title("stimuli")
    for c in activities:
        axes[1].plot(t, [float(r[c]) for r in rows], label=c[2:], drawstyle="steps-post")
    axes[1].set_ylabel("activity")
    axes[1].legend(loc="upper right", fontsize=8)
    for c in weights:
        axes[2].plot(t, [float(r[c]) for r in rows], label=c[2:], drawstyle="steps-post")
    axes[2].set_ylabel("net weight")
    if weights:
        axes[2].legend(loc="upper left", fontsize=7, ncol=2)
    levels = {a: k + 1 for k, a in enumerate(actions)}
    axes[3].plot(t, [levels.get(r["selected"], 0) for r in rows], drawstyle="steps-post", label="selected")
    axes[3].plot(t, [levels.get(r["body_action"], 0) for r in rows], drawstyle="steps-post", alpha=0.6,
                 label="body")
    axes[3].set_yticks(range(len(actions) + 1), ["none"] + actions)
    axes[3].legend(loc="upper right", fontsize=8)
    axes[3].set_xlabel("time (s)")
    axes[0].set_xlim(t[0], t[-1])
    fig.tight_layout()
    fig.savefig(out_png, dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "study":
        study(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "brain":
        brain(sys.argv[2], sys.argv[3])
    else:
        raise SystemExit(__doc__)
