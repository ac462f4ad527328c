"""The statistics of klopfdog's study report (docs/study.md#statistics), with SciPy and NumPy.

Everything here is a pure function of its inputs and a seed, so a report is the same from
run to run, from one worker or many, and from merged shards. plots.py reads the trial CSV,
calls these and draws the figures; test/study/test_stats.py checks them against values
computed by hand or by a second method.
"""
import numpy as np
from scipy import special

# scipy.stats is not imported here: its import alone costs about half a second, more than
# these few formulas. test/study/test_stats.py checks each against scipy.stats.

ALPHA = 0.05
BOOTSTRAP_RESAMPLES = 9999
POWER_RESAMPLES = 1000
POWER_SIZES = range(2, 41)
PAPER_SUBJECTS = 4
EXACT_UP_TO = 25  # pairs; the exact distribution costs n^3 per study beyond


def rng_for(seed, *tags):
    """One generator per statistic, keyed by the study seed and the statistic's name, so
    the draws of one statistic never depend on which others were computed before it."""
    key = [int.from_bytes(str(t).encode(), "little") % (2**63) for t in tags]
    return np.random.default_rng(np.random.SeedSequence(entropy=int(seed), spawn_key=key))


def doubled_signed_ranks(differences):
    """Rows of paired differences -> (doubled midranks of |d| among the nonzero d, with 0
    for a zero d; the doubled sum of the ranks of the positive d). Doubling keeps
    midranks of ties whole numbers, so the exact null distribution is a count table."""
    d = np.atleast_2d(np.asarray(differences, dtype=float))
    absd = np.abs(d)
    zeros = (absd == 0).sum(axis=1, keepdims=True)
    if d.size * d.shape[1] <= 20_000_000:
        # Twice a midrank is (values below) + (values at or below) + 1: one comparison, every row at once.
        below = (absd[:, :, None] > absd[:, None, :]).sum(axis=2)
        at_or_below = (absd[:, :, None] >= absd[:, None, :]).sum(axis=2)
        doubled = below + at_or_below + 1 - 2 * zeros
    else:
        from scipy.stats import rankdata

        doubled = np.rint(2 * (rankdata(absd, axis=1) - zeros)).astype(np.int64)
    doubled = np.where(absd == 0, 0, doubled).astype(np.int64)
    t_plus = np.where(d > 0, doubled, 0).sum(axis=1)
    return doubled, t_plus


def signed_rank_exact_p(differences):
    """Two-sided p of Wilcoxon's signed-rank test, exact: the statistic's distribution over
    all 2^n equally likely sign flips of the observed (mid)ranks, zeros dropped (Wilcoxon's
    zero method), counted by dynamic programming. Works on a batch (one study per row)."""
    doubled, t_plus = doubled_signed_ranks(differences)
    rows, n = doubled.shape
    top = int(doubled.sum(axis=1).max()) if n else 0
    counts = np.zeros((rows, top + 1))
    counts[:, 0] = 1.0
    grid = np.arange(top + 1)[None, :]
    for j in range(n):
        source = grid - doubled[:, j : j + 1]
        counts += np.take_along_axis(counts, np.clip(source, 0, None), axis=1) * (source >= 0)
    # The null distribution is symmetric about half the rank sum, so both tails are the lower one.
    lower = np.minimum(t_plus, doubled.sum(axis=1) - t_plus)
    tail = np.take_along_axis(np.cumsum(counts, axis=1), lower[:, None], axis=1)[:, 0]
    return np.minimum(1.0, 2.0 * tail / 2.0**n)


def signed_rank_normal_p(differences):
    """Two-sided p of the signed-rank test from its normal approximation: mean and variance
    of T+ over the sign flips of the observed midranks (so corrected for ties and zeros),
    with a continuity correction of half a rank."""
    doubled, t_plus = doubled_signed_ranks(differences)
    mean = doubled.sum(axis=1) / 4.0
    sd = np.sqrt((doubled.astype(float) ** 2).sum(axis=1) / 16.0)
    distance = np.maximum(np.abs(t_plus / 2.0 - mean) - 0.5, 0.0)
    return np.where(sd > 0, np.minimum(1.0, 2.0 * special.ndtr(-distance / np.where(sd > 0, sd, 1.0))), 1.0)


def signed_rank_p(differences):
    """Exact up to EXACT_UP_TO pairs (nonzero or not), the normal approximation beyond."""
    d = np.atleast_2d(np.asarray(differences, dtype=float))
    return signed_rank_exact_p(d) if d.shape[1] <= EXACT_UP_TO else signed_rank_normal_p(d)


def signed_rank_method(pairs):
    if pairs <= EXACT_UP_TO:
        return "Wilcoxon signed-rank, exact, two-sided"
    return "Wilcoxon signed-rank, normal approximation (tie- and continuity-corrected), two-sided"


def smallest_exact_p(n):
    """The smallest two-sided p the exact signed-rank test can give with n pairs: every
    difference of one sign, 2 / 2^n."""
    return min(1.0, 2.0 / 2**n)


def rank_biserial(differences):
    """Matched-pairs rank-biserial correlation (T+ - T-) / (T+ + T-), from -1 (every pair
    negative) to +1; 0 when every difference is zero."""
    doubled, t_plus = doubled_signed_ranks(differences)
    total = doubled.sum(axis=1)
    r = np.where(total > 0, (2 * t_plus - total) / np.maximum(total, 1), 0.0)
    return float(r[0])


def bootstrap_interval(values, statistic, seed, *tags):
    """Percentile bootstrap 95 % interval of `statistic` (np.median, np.mean; taking
    axis=-1) over the values: BOOTSTRAP_RESAMPLES resamples drawn at once, as
    scipy.stats.bootstrap(method="percentile") draws them. None for fewer than two values
    or no spread."""
    values = np.asarray(values, dtype=float)
    if len(values) < 2 or np.all(values == values[0]):
        return None
    rng = rng_for(seed, *tags)
    resampled = statistic(values[rng.integers(0, len(values), (BOOTSTRAP_RESAMPLES, len(values)))], axis=-1)
    low, high = np.percentile(resampled, [2.5, 97.5])
    return [float(low), float(high)]


def paired_comparison(natural, unnatural, seed, name):
    """Natural against unnatural, paired by subject: the exact signed-rank test, the
    rank-biserial effect size and the median paired difference (natural - unnatural) with
    its bootstrap interval."""
    d = np.asarray(natural, dtype=float) - np.asarray(unnatural, dtype=float)
    out = {"test": signed_rank_method(len(d)), "pairs": int(len(d)),
           "effect_size": "matched-pairs rank-biserial r", "interval": "percentile bootstrap 95 %",
           "min_p_possible": smallest_exact_p(int(np.count_nonzero(d)))}
    if len(d) == 0:
        return out | {"p": None, "r": None, "median_difference": None, "mean_difference": None, "ci": None}
    return out | {
        "p": float(signed_rank_p(d)[0]),
        "r": rank_biserial(d),
        "median_difference": float(np.median(d)),
        "mean_difference": float(np.mean(d)),
        "ci": bootstrap_interval(d, np.median, seed, name, "median difference"),
        "natural_faster": int(np.count_nonzero(d < 0)),
        "unnatural_faster": int(np.count_nonzero(d > 0)),
        "ties": int(np.count_nonzero(d == 0)),
    }


def clopper_pearson(passed, runs, confidence=0.95):
    """The exact binomial interval: beta quantiles (SciPy's inverse incomplete beta)."""
    tail = (1.0 - confidence) / 2.0
    low = 0.0 if passed == 0 else float(special.betaincinv(passed, runs - passed + 1, tail))
    high = 1.0 if passed == runs else float(special.betaincinv(passed + 1, runs - passed, 1.0 - tail))
    return [low, high]


def pass_rate(passed, runs):
    """The proportion with its Clopper-Pearson (exact binomial) 95 % interval."""
    out = {"passed": int(passed), "runs": int(runs), "interval": "Clopper-Pearson 95 %"}
    if runs == 0:
        return out | {"rate": None, "ci": None}
    return out | {"rate": passed / runs, "ci": clopper_pearson(passed, runs)}


def kaplan_meier(times, events):
    """Kaplan-Meier estimate of the fraction still searching: (step times, survival after
    each step) starting at (0, 1), and the median time (None while above one half).
    events[i] is 1 for a found US, 0 for a search censored at times[i]."""
    times = np.asarray(times, dtype=float)
    events = np.asarray(events, dtype=int)
    steps_t, steps_s, s = [0.0], [1.0], 1.0
    median = None
    for t in np.unique(times[events == 1]):
        at_risk = np.count_nonzero(times >= t)
        found = np.count_nonzero((times == t) & (events == 1))
        s *= 1.0 - found / at_risk
        steps_t.append(float(t))
        steps_s.append(s)
        if median is None and s <= 0.5:
            median = float(t)
    return steps_t, steps_s, median


def censored_values(times, found, give_up_s):
    """A search is observed when found by give_up_s, otherwise censored there: the value
    enters at give_up_s, the least it can be."""
    times = np.asarray(times, dtype=float)
    found = np.asarray(found, dtype=bool) & (times <= give_up_s)
    return np.where(found, times, give_up_s), found.astype(int)


def power_curve(differences, seed, name, sizes=POWER_SIZES, resamples=POWER_RESAMPLES):
    """The probability that a study of n people, drawn with replacement from these paired
    differences, gives exact p < ALPHA with the difference in the pool's direction (the
    sign of its rank-biserial r; two-sided test)."""
    d = np.asarray(differences, dtype=float)
    direction = np.sign(rank_biserial(d)) if len(d) else 0.0
    rng = rng_for(seed, name, "power")
    curve = []
    for n in sizes:
        sample = d[rng.integers(0, len(d), size=(resamples, n))] if len(d) else np.zeros((resamples, n))
        p = signed_rank_p(sample)
        doubled, t_plus = doubled_signed_ranks(sample)
        side = np.sign(2 * t_plus - doubled.sum(axis=1))
        hits = (p < ALPHA) & (side == direction) & (direction != 0)
        curve.append(float(np.count_nonzero(hits)) / resamples)
    return curve


def first_reaching(curve, sizes, level=0.8):
    for n, p in zip(sizes, curve):
        if p >= level:
            return n
    return None
