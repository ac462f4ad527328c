"""The study's figures (docs/study.md#the-report): every subject as a point over the
summary, n under each group, the paper's figures beside ours, and the statistics from
study_data. study() is `plots.py study`."""
import json
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stats  # noqa: E402
import study_data  # noqa: E402
import study_markdown  # noqa: E402
from study_data import ACTIONS, PAPER_TABLE2, SETS  # noqa: E402

COLOURS = {"natural": "tab:blue", "unnatural": "tab:orange"}
MOST_POINTS = 300  # per group; beyond, a violin shows the distribution
PNG = {"dpi": 100, "metadata": {"Software": None}}


def offsets_of(study, width=0.22):
    """Each subject's fixed horizontal offset, the same in every group, so a plot is the
    same from run to run and a subject's lines join its own points."""
    return {i: ((k * 0.618034) % 1.0 - 0.5) * width for k, i in enumerate(study.subjects)}


def draw_group(ax, x, cell, offsets, colour):
    """cell: subject -> (value, found or passed); the others are drawn hollow."""
    who = sorted(cell)
    values = np.array([cell[i][0] for i in who])
    if len(values) > MOST_POINTS:
        parts = ax.violinplot([values], positions=[x], widths=0.5, showextrema=False)
        for body in parts["bodies"]:
            body.set_facecolor(colour)
    elif len(values):
        xs = x + np.array([offsets[i] for i in who])
        found = np.array([bool(cell[i][1]) for i in who])
        ax.scatter(xs[found], values[found], s=18, color=colour, alpha=0.75, zorder=3)
        ax.scatter(xs[~found], values[~found], s=26, facecolors="none", edgecolors=colour, marker="^", zorder=3)


def draw_quartiles(ax, x, values):
    if len(values):
        q1, median, q3 = np.percentile(values, [25, 50, 75])
        ax.plot([x + 0.2, x + 0.2], [q1, q3], color="black", lw=2.5, zorder=4)
        ax.plot([x + 0.12, x + 0.28], [median, median], color="black", lw=2.5, zorder=4)


def draw_pairs(ax, study, cells, xs):
    who = [i for i in study.subjects if i in cells[0] and i in cells[1]]
    if len(who) > 60:
        return
    offsets = offsets_of(study)
    for i in who:
        ax.plot([xs[0] + offsets[i], xs[1] + offsets[i]], [cells[0][i][0], cells[1][i][0]], color="0.8", lw=0.8,
                zorder=1)


def fig8(study, f, out_dir):
    fig, axes = plt.subplots(1, 3, figsize=(10, 4.4), sharey=True)
    for ax, a in zip(axes, ACTIONS):
        cells = [study.finding[s][a] for s in SETS]
        draw_pairs(ax, study, cells, [0, 1])
        for k, s in enumerate(SETS):
            draw_group(ax, k, cells[k], offsets_of(study), COLOURS[s])
            draw_quartiles(ax, k, [v for v, _ in cells[k].values()])
        ax.axhline(study.give_up_s, color="0.5", ls="--", lw=0.8)
        ax.set_xticks([0, 1], [f"{s}\nn = {len(cells[k])}" for k, s in enumerate(SETS)])
        ax.set_xlim(-0.5, 1.6)
        paired = f["paired"][a]
        ax.set_title(f"{'sit down' if a == 'sit' else 'go ' + a}\n{study_markdown.p_text(paired['p'])}, "
                     f"r = {study_markdown.number(paired['r'], 2)}", fontsize=10)
    axes[0].set_ylabel("time to find the US (s)")
    values = [v for s in SETS for a in ACTIONS for v, _ in study.finding[s][a].values()]
    censored = any(not e for s in SETS for a in ACTIONS for _, e in study.finding[s][a].values())
    axes[0].set_ylim(0, study.give_up_s * 1.06 if censored or not values else max(values) * 1.1)
    if censored:
        axes[0].text(-0.45, study.give_up_s * 1.01, f"gave up ({study.give_up_s:g} s): ▵", fontsize=8, color="0.3")
    fig.suptitle("Finding the US (cf. paper Fig. 8, which prints no values: natural faster for all three)\n"
                 "dots: subjects, grey lines join a subject's two searches; bar: median and quartiles; "
                 "p: Wilcoxon signed-rank, paired", fontsize=9)
    fig.subplots_adjust(left=0.07, right=0.99, top=0.78, bottom=0.14, wspace=0.08)
    fig.savefig(f"{out_dir}/fig8.png", **PNG)
    plt.close(fig)


def km_steps(cell):
    times = [v for v, _ in cell.values()]
    events = [e for _, e in cell.values()]
    return times, events, stats.kaplan_meier(times, events)


def fig8_km(study, out_dir):
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.6), sharey=True)
    for ax, a in zip(axes, ACTIONS):
        for s in SETS:
            times, events, (t, surv, median) = km_steps(study.finding[s][a])
            if not times:
                continue
            ax.step(t + [study.give_up_s], surv + [surv[-1]], where="post", color=COLOURS[s],
                    label=f"{s}, n = {len(times)}, median {study_markdown.number(median)} s")
            censored = [x for x, e in zip(times, events) if not e]
            at = [surv[max(k for k, step in enumerate(t) if step <= x)] for x in censored]
            ax.plot(censored, at, "+", color=COLOURS[s], ms=9)
        ax.set_title("sit down" if a == "sit" else f"go {a}", fontsize=10)
        ax.set_xlim(0, study.give_up_s * 1.02)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("time searching (s)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="upper right")
    axes[0].set_ylabel("still searching (Kaplan–Meier)")
    fig.suptitle("Finding the US: Kaplan–Meier curves; + a search censored at give_up_s", fontsize=9)
    fig.subplots_adjust(left=0.07, right=0.99, top=0.86, bottom=0.15, wspace=0.08)
    fig.savefig(f"{out_dir}/fig8_km.png", **PNG)
    plt.close(fig)


def table2(study, f, out_dir):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    cells = [study.training[s] for s in SETS]
    draw_pairs(ax, study, cells, [0.15, 1.15])
    failed_shown = False
    for k, s in enumerate(SETS):
        paper_mean, paper_sd = PAPER_TABLE2[s]
        ax.errorbar(k - 0.25, paper_mean, yerr=paper_sd, fmt="s", color="0.45", capsize=5,
                    label="paper: mean ± sd, n = 4" if k == 0 else None)
        draw_group(ax, k + 0.15, {i: c for i, c in cells[k].items() if c[1]}, offsets_of(study), COLOURS[s])
        failed = [(i, t) for i, (t, ok) in sorted(cells[k].items()) if not ok]
        if failed:
            ax.scatter([k + 0.15 + offsets_of(study)[i] for i, _ in failed], [t for _, t in failed], s=30,
                       color="tab:red", marker="x", zorder=3, label=None if failed_shown else "judge failed the task")
            failed_shown = True
        cell = f["table2"][s]
        if cell["mean"] is not None and cell["mean_ci"] is not None:
            low, high = cell["mean_ci"]
            ax.errorbar(k + 0.4, cell["mean"], yerr=[[cell["mean"] - low], [high - cell["mean"]]], fmt="o",
                        color="black", capsize=5, label="ours: mean, bootstrap 95 % CI" if k == 0 else None)
    ax.set_xticks([0, 1], [f"{s}\npaper n = 4, ours n = {f['table2'][s]['n']}/{f['table2'][s]['runs']}"
                           for s in SETS])
    ax.set_xlim(-0.6, 1.7)
    ax.set_ylim(bottom=0)
    ax.set_ylabel("time to finish training (s)")
    paired = f["paired"]["training"]
    ax.set_title(f"Classical conditioning (cf. paper Table 2)\npaired: {study_markdown.p_text(paired['p'])}, "
                 f"r = {study_markdown.number(paired['r'], 2)} (Wilcoxon signed-rank)", fontsize=10)
    ax.legend(fontsize=8, loc="lower right")
    fig.subplots_adjust(left=0.12, right=0.98, top=0.87, bottom=0.14)
    fig.savefig(f"{out_dir}/table2.png", **PNG)
    plt.close(fig)


def power_plot(f, out_dir):
    p = f["power"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.axvspan(1.5, 5.5, color="0.92", label="exact test cannot reach p < 0.05")
    for name, curve in p["curves"].items():
        ax.plot(p["sizes"], curve, marker=".", label=study_markdown.label_of(name))
    ax.axhline(0.8, color="0.4", ls="--", lw=0.8)
    ax.axvline(p["paper_n"], color="black", ls=":", lw=1.2)
    ax.text(p["paper_n"] + 0.2, 0.95, "the paper:\nn = 4", fontsize=8, va="top")
    ax.set_xlim(1.5, p["sizes"][-1] + 0.5)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("people in the study (n)")
    ax.set_ylabel(f"power (p < {p['alpha']}, signed-rank, two-sided)")
    ax.set_title(f"Power to detect the effects, from the virtual subjects ({p['resamples']} resamples per n)",
                 fontsize=9)
    ax.legend(fontsize=7, loc="center right")
    fig.subplots_adjust(left=0.12, right=0.98, top=0.92, bottom=0.12)
    fig.savefig(f"{out_dir}/power.png", **PNG)
    plt.close(fig)


def study(trials_csv, out_dir, power=False, resamples=None):
    warnings.simplefilter("ignore")
    data = study_data.Study(study_data.read_rows(trials_csv))
    f = study_data.figures(data, power, resamples or stats.POWER_RESAMPLES)
    fig8(data, f, out_dir)
    fig8_km(data, out_dir)
    table2(data, f, out_dir)
    if power:
        power_plot(f, out_dir)
    with open(f"{out_dir}/figures.json", "w") as out:
        json.dump(f, out, indent=1, sort_keys=True)
    for name, text in study_markdown.sections(f).items():
        print(f"@@ {name}\n{text}", end="")
