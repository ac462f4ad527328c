"""The study's trial CSV as the statistics see it (docs/study.md#statistics): one value per
subject, set and action, censored searches marked, and every statistic of the report
computed from it (study/stats.py) into one dict that figures.json holds."""
import csv
import statistics as pystats

import numpy as np

import stats

SETS = ["natural", "unnatural"]
ACTIONS = ["forward", "sit", "backward"]
PAPER_TABLE2 = {"natural": (198.5, 40.88), "unnatural": (177.75, 28.34)}
DEFAULT_GIVE_UP_S = 600.0


def give_up_of(row):
    for item in row["parameters"].split(";"):
        name, _, value = item.partition("=")
        if name == "give_up_s":
            return float(value)
    return DEFAULT_GIVE_UP_S


def read_rows(trials_csv):
    with open(trials_csv, newline="") as f:
        return list(csv.DictReader(f))


class Study:
    """Per subject: finding[set][action] = (value, found), censored at give_up_s, and
    training[set] = (time, passed); a subject's first trial of a cell counts."""

    def __init__(self, rows):
        self.seed = int(rows[0]["study_seed"]) if rows else 0
        self.give_up_s = max([give_up_of(r) for r in rows], default=DEFAULT_GIVE_UP_S)
        self.subjects = sorted({int(r["subject"]) for r in rows})
        self.finding = {s: {a: {} for a in ACTIONS} for s in SETS}
        self.training = {s: {} for s in SETS}
        self.rows = rows
        for r in rows:
            subject, s = int(r["subject"]), r["set"]
            if s not in SETS:
                continue
            if r["phase"] == "finding_us" and r["action"] in ACTIONS:
                value, found = stats.censored_values([float(r["time_s"])], [r["success"] == "1"], give_up_of(r))
                self.finding[s][r["action"]].setdefault(subject, (float(value[0]), int(found[0])))
            elif r["phase"] == "training":
                self.training[s].setdefault(subject, (float(r["time_s"]), r["success"] == "1"))

    def pairs(self, cells, keep=lambda cell: True):
        both = [i for i in self.subjects if i in cells[0] and i in cells[1] and keep(cells[0][i]) and keep(cells[1][i])]
        return both, [cells[0][i][0] for i in both], [cells[1][i][0] for i in both]


def mean_sd(values):
    if not values:
        return None, None
    return pystats.fmean(values), (pystats.stdev(values) if len(values) > 1 else 0.0)


def quartiles(values):
    if not values:
        return None
    q1, median, q3 = np.percentile(values, [25, 50, 75])
    return [float(q1), float(median), float(q3)]


def finding_cell(cell):
    """The paper's mean (sd) over the found searches, and the median and quartiles over
    every search with the censored at give_up_s (they are the longest)."""
    values = [v for v, _ in cell.values()]
    found = [v for v, f in cell.values() if f]
    times, events = [v for v, _ in cell.values()], [f for _, f in cell.values()]
    m, sd = mean_sd(found)
    return {"n": len(found), "mean": m, "sd": sd, "trials": len(values), "censored": len(values) - len(found),
            "quartiles": quartiles(values), "km_median": stats.kaplan_meier(times, events)[2]}


def training_cell(cell, seed, s):
    passed = [t for t, ok in cell.values() if ok]
    m, sd = mean_sd(passed)
    return {"n": len(passed), "mean": m, "sd": sd, "runs": len(cell),
            "mean_ci": stats.bootstrap_interval(passed, np.mean, seed, "table2", s, "mean"),
            "quartiles": quartiles(passed), "pass_rate": stats.pass_rate(len(passed), len(cell))}


def figures(study, power=False, resamples=stats.POWER_RESAMPLES):
    out = {"fig8": {}, "table2": {}, "give_up_s": study.give_up_s, "study_seed": study.seed,
           "subjects": len(study.subjects), "paired": {}}
    for s in SETS:
        out["fig8"][s] = {a: finding_cell(study.finding[s][a]) for a in ACTIONS}
        out["table2"][s] = training_cell(study.training[s], study.seed, s)
    for a in ACTIONS:
        who, natural, unnatural = study.pairs([study.finding[s][a] for s in SETS])
        out["paired"][a] = stats.paired_comparison(natural, unnatural, study.seed, a) | {"subjects": who}
    who, natural, unnatural = study.pairs([study.training[s] for s in SETS], keep=lambda cell: cell[1])
    out["paired"]["training"] = stats.paired_comparison(natural, unnatural, study.seed, "training") | {"subjects": who}
    if power:
        out["power"] = power_figures(study, resamples)
    return out


def power_figures(study, resamples):
    sizes = list(stats.POWER_SIZES)
    curves, reaching = {}, {}
    effects = [(a, [study.finding[s][a] for s in SETS], lambda cell: True) for a in ACTIONS]
    effects.append(("training", [study.training[s] for s in SETS], lambda cell: cell[1]))
    for name, cells, keep in effects:
        _, natural, unnatural = study.pairs(cells, keep)
        if not natural:
            continue
        curves[name] = stats.power_curve(np.subtract(natural, unnatural), study.seed, name, sizes, resamples)
        reaching[name] = stats.first_reaching(curves[name], sizes)
    return {"sizes": sizes, "curves": curves, "n_for_80": reaching, "alpha": stats.ALPHA,
            "resamples": resamples, "paper_n": stats.PAPER_SUBJECTS,
            "at_paper_n": {k: c[sizes.index(stats.PAPER_SUBJECTS)] for k, c in curves.items()},
            "smallest_p": {n: stats.smallest_exact_p(n) for n in range(2, 8)}}
