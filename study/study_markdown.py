"""The report's statistics sections (docs/study.md#statistics) as Markdown, from the dict
study_data.figures() returns; report.cpp places each after its table."""
import stats
from study_data import ACTIONS, SETS


def p_text(p):
    if p is None:
        return "–"
    return "p < 0.001" if p < 0.001 else f"p = {p:.3f}"


def number(value, digits=1):
    return "–" if value is None else f"{value:.{digits}f}"


def interval(ci, digits=1, scale=1.0):
    return "–" if ci is None else f"[{ci[0] * scale:.{digits}f}, {ci[1] * scale:.{digits}f}]"


def paired_row(label, c):
    counts = f"{c.get('natural_faster', 0)} / {c.get('unnatural_faster', 0)} / {c.get('ties', 0)}"
    return (f"| {label} | {c['pairs']} | {counts} | {number(c['median_difference'])} {interval(c['ci'])} | "
            f"{number(c['r'], 2)} | {p_text(c['p'])} | {c['test']} |\n")


PAIRED_HEADER = ("| | pairs | natural faster / unnatural faster / tied | median of natural − unnatural, s "
                 "[95 % CI] | r | p | test |\n| --- | --- | --- | --- | --- | --- | --- |\n")


def fig8_section(f):
    out = ("### Natural against unnatural, paired by subject\n\nEach subject searched under both sets, so each "
           "action's comparison is paired by subject.\n\n" + PAIRED_HEADER)
    for a in ACTIONS:
        out += paired_row(a, f["paired"][a])
    out += ("\n| action | natural: median [quartiles], s | unnatural: median [quartiles], s | censored "
            "(natural, unnatural) | Kaplan–Meier median (natural, unnatural), s |\n| --- | --- | --- | --- | --- |\n")
    for a in ACTIONS:
        n, u = f["fig8"]["natural"][a], f["fig8"]["unnatural"][a]
        out += (f"| {a} | {quartile_text(n['quartiles'])} | {quartile_text(u['quartiles'])} | "
                f"{n['censored']}/{n['trials']}, {u['censored']}/{u['trials']} | "
                f"{number(n['km_median'])}, {number(u['km_median'])} |\n")
    return out + f"\n![Kaplan–Meier curves of the searches](fig8_km.png)\n"


def quartile_text(q):
    return "–" if q is None else f"{q[1]:.1f} [{q[0]:.1f}, {q[2]:.1f}]"


def table2_section(f):
    out = "### With intervals\n\n| | mean, s [95 % CI] | median [quartiles], s | task passed [95 % CI] |\n"
    out += "| --- | --- | --- | --- |\n"
    for s in SETS:
        t = f["table2"][s]
        rate = t["pass_rate"]
        passed = "–" if rate["rate"] is None else (
            f"{rate['passed']}/{rate['runs']} = {100 * rate['rate']:.0f} % "
            f"[{100 * rate['ci'][0]:.0f} %, {100 * rate['ci'][1]:.0f} %]")
        out += f"| {s} | {number(t['mean'])} {interval(t['mean_ci'])} (n = {t['n']}) | "
        out += f"{quartile_text(t['quartiles'])} | {passed} |\n"
    out += ("\nMeans with percentile bootstrap 95 % intervals over the runs that passed; pass rates with "
            "Clopper–Pearson (exact binomial) 95 % intervals. Paired by subject (those who passed with both sets):"
            "\n\n" + PAIRED_HEADER + paired_row("time to finish", f["paired"]["training"]))
    return out


def power_section(f):
    p = f["power"]
    out = (f"Resampling the virtual subjects with replacement ({p['resamples']} studies per size, seeded from the "
           f"study seed), the share of studies of n people whose two-sided signed-rank test gives p < {p['alpha']} "
           "with the difference in the direction the whole pool shows:\n\n")
    out += "| effect | power with 4 people (the paper's n) | n for 80 % power |\n| --- | --- | --- |\n"
    for name, curve in p["curves"].items():
        reach = p["n_for_80"][name]
        out += (f"| {label_of(name)} | {p['at_paper_n'][name]:.2f} | "
                f"{reach if reach is not None else 'more than ' + str(p['sizes'][-1])} |\n")
    smallest = ", ".join(f"{n}: {v:.3f}" for n, v in p["smallest_p"].items())
    out += (f"\nWhat the exact distribution implies: with n pairs the smallest two-sided p the exact signed-rank "
            f"test can give is 2/2^n (n: p = {smallest}). **A study of 4 people, as the paper's, cannot reach p < 0.05 "
            "however large the effect**: its power is 0 whatever the data. Six people is the fewest that can "
            "(p = 0.031, when all six differ in the same direction).\n\n![Power against the number of people]"
            "(power.png)\n")
    return out


def label_of(name):
    return "time to finish training" if name == "training" else f"finding the US of {name}"


def methods_section(f):
    exact = stats.EXACT_UP_TO
    return (f"- Paired tests: Wilcoxon's signed-rank test on natural − unnatural, two-sided, exact (the "
            f"distribution of all 2^n sign flips of the observed midranks; zero differences dropped) up to {exact} "
            f"pairs, the normal approximation with tie and continuity corrections beyond. Effect size: the "
            "matched-pairs rank-biserial correlation r = (T+ − T−)/(T+ + T−), −1 when natural is faster in every "
            "pair. Interval: percentile bootstrap 95 % of the median paired difference "
            f"({stats.BOOTSTRAP_RESAMPLES} resamples of subjects).\n"
            f"- Censoring: a search that ends without the US is censored at give_up_s ({f['give_up_s']:g} s), not "
            "dropped; a search found after give_up_s is censored there too. The paired test takes a censored time "
            "at give_up_s, the least it can be, so it ranks above every found time: a pair censored on one side "
            "keeps its sign and enters with at most its true size (the test errs towards no difference), and a "
            "pair censored on both sides is a tie, dropped. Medians and quartiles count censored searches as the "
            "longest; the Kaplan–Meier curves (fraction still searching, + marks a censored search) and their "
            "medians treat them as censored. The mean (sd) in the table above is over the found searches only, as "
            "the paper reports.\n"
            "- Training (Table 2): a run the judge failed has no time to finish; it counts in the pass rate and is "
            "left out of the means and of the pairs.\n"
            f"- Every random draw (bootstrap, power resampling) is seeded from the study seed ({f['study_seed']}) "
            "and the statistic's name, so the report is the same from one worker or many and from merged shards.\n")


def sections(f):
    out = {"fig8": fig8_section(f), "table2": table2_section(f), "methods": methods_section(f)}
    if "power" in f:
        out["power"] = power_section(f)
    return out
