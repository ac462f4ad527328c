#!/usr/bin/env python3
"""How a study's wall time and its workers' peak memory grow with the number of subjects.

    study_scaling.py --bench build/default/bin/bench_study_throughput --out DIR [--counts 1,2,5,10,20,50,100]

Runs bench_study_throughput once per count (two workers, no split), writes DIR/scaling.csv
(subjects, wall_s, cpu_s, subjects_per_hour, peak_worker_mib) and DIR/scaling.png: the wall
time against the subjects with its least-squares line, and the peak memory of a worker.
Exits 1 when a run fails or prints no figures (docs/study.md#throughput).
"""
import argparse
import csv
import os
import re
import subprocess
import sys

RATE = re.compile(
    r"(\d+) subjects \(\d+ trials\) in \d+ workers: ([\d.]+) s wall, ([\d.]+) s of worker CPU .* "
    r"([\d.]+) subjects an hour; peak worker memory ([\d.]+) MiB")


def run(bench, subjects, jobs):
    done = subprocess.run([bench, "--subjects", str(subjects), "--jobs", str(jobs), "--split-subjects", "0"],
                          capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"study_scaling: {bench} --subjects {subjects} failed ({done.returncode}): {done.stderr.strip()}")
    found = RATE.search(done.stdout)
    if not found or int(found.group(1)) != subjects:
        sys.exit(f"study_scaling: no figures for {subjects} subjects in: {done.stdout.strip()}")
    print(done.stdout.strip(), flush=True)
    return [subjects] + [float(found.group(i)) for i in range(2, 6)]


def fit(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else 0.0
    return slope, my - slope * mx


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xs = [r[0] for r in rows]
    slope, intercept = fit(xs, [r[1] for r in rows])
    figure, (wall, memory) = plt.subplots(1, 2, figsize=(9, 3.6))
    wall.plot(xs, [r[1] for r in rows], "o", label="measured")
    wall.plot([0, max(xs)], [intercept, intercept + slope * max(xs)], "-",
              label=f"{slope:.2f} s a subject + {intercept:.1f} s")
    wall.set_xlabel("subjects")
    wall.set_ylabel("wall time (s), 2 workers")
    wall.legend()
    memory.plot(xs, [r[4] for r in rows], "o-")
    memory.set_ylim(0, max(r[4] for r in rows) * 1.3)
    memory.set_xlabel("subjects")
    memory.set_ylabel("peak memory of a worker (MiB)")
    figure.tight_layout()
    figure.savefig(path, dpi=80)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--counts", default="1,2,5,10,20,50,100")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    counts = [int(c) for c in args.counts.split(",")]
    if len(counts) < 2 or min(counts) < 1:
        sys.exit("study_scaling: --counts needs two or more counts of at least 1")
    os.makedirs(args.out, exist_ok=True)
    rows = [run(args.bench, n, args.jobs) for n in counts]
    with open(os.path.join(args.out, "scaling.csv"), "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(["subjects", "wall_s", "cpu_s", "subjects_per_hour", "peak_worker_mib"])
        writer.writerows(rows)
    plot(rows, os.path.join(args.out, "scaling.png"))
    slope, intercept = fit(counts, [r[1] for r in rows])
    print(f"wall time = {slope:.2f} s a subject + {intercept:.1f} s; peak worker memory "
          f"{min(r[4] for r in rows):.1f}..{max(r[4] for r in rows):.1f} MiB")


if __name__ == "__main__":
    main()
