#!/usr/bin/python3
"""Plots and statistics for klopfdog's study (docs/study.md), with matplotlib and SciPy.

  plots.py study TRIALS.csv DIR [--power [--power-resamples N]]
      Fig. 8 and Table 2 analogues with their statistics -> DIR/fig8.png, DIR/fig8_km.png,
      DIR/table2.png (and DIR/power.png with --power), DIR/figures.json with every plotted
      and computed value; the report's statistics sections as Markdown on stdout, each
      after a line `@@ NAME` (fig8, table2, power, methods). --power-resamples (default
      1000) lets a test draw fewer studies per size
  plots.py html REPORT.md OUT.html   the report as one page, its images inline
  plots.py sweep DIR NAME V1 V2 ...  a sweep's points DIR/NAME=V/figures.json -> DIR/sweep.png, sweep.md
  plots.py brain TRACE.csv OUT.png   brain state over time: stimuli, activities, weights, actions
"""
import sys


def brain(trace_csv, out_png):
    import csv

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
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


def main(argv):
    if len(argv) >= 4 and argv[1] == "study":
        import argparse

        parser = argparse.ArgumentParser(prog="plots.py study", usage=__doc__)
        parser.add_argument("trials")
        parser.add_argument("dir")
        parser.add_argument("--power", action="store_true")
        parser.add_argument("--power-resamples", type=int, default=None)
        options = parser.parse_args(argv[2:])
        import study_figures

        study_figures.study(options.trials, options.dir, power=options.power, resamples=options.power_resamples)
    elif len(argv) >= 5 and argv[1] == "sweep":
        import study_sweep

        study_sweep.sweep(argv[2], argv[3], argv[4:])
    elif len(argv) == 4 and argv[1] == "html":
        import report_html

        report_html.convert(argv[2], argv[3])
    elif len(argv) == 4 and argv[1] == "brain":
        brain(argv[2], argv[3])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
