"""The study report's statistics (study/stats.py) against values worked out by hand and
against a second method (scipy.stats, brute-force enumeration) on small fixed inputs; a
power run on a tiny table; plots.py on a fixed trial table twice (byte-identical
figures.json and statistics); report.html with every image inline.
Usage: test_stats.py STUDY_DIR TRIALS.csv (run by ctest as study.stats)."""
import html.parser
import itertools
import json
import os
import subprocess
import sys
import tempfile
import unittest

STUDY_DIR, TRIALS = sys.argv[1], sys.argv[2]
sys.path.insert(0, STUDY_DIR)

import numpy as np  # noqa: E402
from scipy import stats as scipy_stats  # noqa: E402

import stats  # noqa: E402


def brute_force_p(d):
    """Two-sided signed-rank p by listing every sign flip of the midranks."""
    d = np.asarray(d, dtype=float)
    nonzero = d[d != 0]
    ranks = scipy_stats.rankdata(np.abs(nonzero))
    t = ranks[nonzero > 0].sum()
    sums = [sum(r for r, s in zip(ranks, signs) if s) for signs in itertools.product([0, 1], repeat=len(ranks))]
    lower = np.mean([x <= t + 1e-9 for x in sums])
    upper = np.mean([x >= t - 1e-9 for x in sums])
    return min(1.0, 2 * min(lower, upper))


class SignedRank(unittest.TestCase):
    def test_smallest_p_by_hand(self):
        self.assertEqual(stats.signed_rank_exact_p([-3, -1, -2, -4])[0], 0.125)  # 2/16
        self.assertEqual(stats.signed_rank_exact_p([5, 1, 2, 4, 3, 6])[0], 0.03125)  # 2/64
        self.assertEqual(stats.smallest_exact_p(4), 0.125)
        self.assertEqual(stats.signed_rank_exact_p([0, 0, 0])[0], 1.0)

    def test_hand_worked_case(self):
        # d = 1, -2, 3, 4: T+ = 1 + 3 + 4 = 8 of 10; sign flips with T+ >= 8: {8, 9, 10} -> 3 of 16
        # (T+ = 8: ranks 1,3,4; 9: 2,3,4; 10: all), two-sided 6/16.
        self.assertAlmostEqual(stats.signed_rank_exact_p([1, -2, 3, 4])[0], 6 / 16)

    def test_against_scipy_exact_without_ties(self):
        rng = np.random.default_rng(4)
        for n in [5, 8, 13, 20, 25]:
            d = rng.normal(0.7, 2.0, n)
            self.assertAlmostEqual(stats.signed_rank_exact_p(d)[0], scipy_stats.wilcoxon(d, method="exact").pvalue,
                                   places=12)

    def test_ties_and_zeros_against_enumeration(self):
        for d in [[1, -2, 2, 0, 3, 3, -1, 5], [2, 2, 2, -2, 0, 0, 4], [-1, -1, -1, -1, -1, 3]]:
            self.assertAlmostEqual(stats.signed_rank_exact_p(d)[0], brute_force_p(d), places=12)

    def test_batch_equals_one_at_a_time(self):
        rows = np.array([[1, -2, 3, 4, 0], [3, 3, -1, 2, 2], [-5, -4, -3, -2, -1]], dtype=float)
        batch = stats.signed_rank_exact_p(rows)
        for row, p in zip(rows, batch):
            self.assertEqual(stats.signed_rank_exact_p(row)[0], p)

    def test_normal_approximation_against_scipy(self):
        d = np.round(np.random.default_rng(9).normal(1, 3, 40))
        expected = scipy_stats.wilcoxon(d, method="approx", correction=True).pvalue
        self.assertAlmostEqual(stats.signed_rank_normal_p(d)[0], expected, places=12)
        self.assertIn("normal approximation", stats.signed_rank_method(40))
        self.assertIn("exact", stats.signed_rank_method(25))

    def test_rank_biserial_by_hand(self):
        # ranks 1..4, T+ = 8, T- = 2 -> (8 - 2) / 10
        self.assertAlmostEqual(stats.rank_biserial([1, -2, 3, 4]), 0.6)
        self.assertEqual(stats.rank_biserial([-1, -2, -3]), -1.0)


class Intervals(unittest.TestCase):
    def test_clopper_pearson_by_hand_and_scipy(self):
        # 0 of 4: upper = 1 - 0.025^(1/4); 4 of 4: lower = 0.025^(1/4)
        self.assertAlmostEqual(stats.clopper_pearson(0, 4)[1], 1 - 0.025 ** 0.25, places=12)
        self.assertAlmostEqual(stats.clopper_pearson(4, 4)[0], 0.025 ** 0.25, places=12)
        for k, n in [(0, 4), (3, 4), (7, 12), (40, 40)]:
            ci = scipy_stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="exact")
            self.assertAlmostEqual(stats.clopper_pearson(k, n)[0], ci.low, places=10)
            self.assertAlmostEqual(stats.clopper_pearson(k, n)[1], ci.high, places=10)

    def test_bootstrap_equals_scipys_with_the_same_generator(self):
        values = [3.0, 7.5, 1.0, 9.0, 4.0, 6.5]
        ours = stats.bootstrap_interval(values, np.median, 17, "x")
        theirs = scipy_stats.bootstrap((np.array(values),), np.median, n_resamples=stats.BOOTSTRAP_RESAMPLES,
                                       method="percentile", vectorized=True, random_state=stats.rng_for(17, "x"))
        self.assertAlmostEqual(ours[0], theirs.confidence_interval.low, places=12)
        self.assertAlmostEqual(ours[1], theirs.confidence_interval.high, places=12)
        self.assertTrue(min(values) <= ours[0] <= ours[1] <= max(values))
        self.assertEqual(ours, stats.bootstrap_interval(values, np.median, 17, "x"))
        means = stats.bootstrap_interval(values, np.mean, 17, "x")
        self.assertNotEqual(means, stats.bootstrap_interval(values, np.mean, 18, "x"))
        self.assertIsNone(stats.bootstrap_interval([2.0, 2.0], np.mean, 1, "x"))


class Censoring(unittest.TestCase):
    def test_kaplan_meier_by_hand(self):
        # times 1, 2, 2+, 3, 4+: S(1) = 4/5, S(2) = 4/5 * 3/4 = 3/5 (the censored 2 still at risk),
        # S(3) = 3/5 * 1/2 = 3/10; the median is 3.
        t, s, median = stats.kaplan_meier([1, 2, 2, 3, 4], [1, 1, 0, 1, 0])
        self.assertEqual(t, [0.0, 1.0, 2.0, 3.0])
        np.testing.assert_allclose(s, [1.0, 0.8, 0.6, 0.3])
        self.assertEqual(median, 3.0)
        self.assertIsNone(stats.kaplan_meier([5, 6], [0, 0])[2])

    def test_censored_at_give_up(self):
        values, events = stats.censored_values([12.0, 612.5, 605.0], [True, False, True], 600.0)
        self.assertEqual(list(values), [12.0, 600.0, 600.0])
        self.assertEqual(list(events), [1, 0, 0])


class Power(unittest.TestCase):
    def test_four_people_never_detect_six_always_do(self):
        # Every subject of the pool finds the natural US 30 s sooner: any study of n people
        # has all n differences negative, p = 2/2^n: 0.125 at 4 (never < 0.05), 0.031 at 6.
        curve = stats.power_curve([-30.0] * 5, seed=1, name="x", sizes=range(2, 9), resamples=200)
        self.assertEqual(curve, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0])

    def test_tiny_mixed_table(self):
        pool = [-50.0, -40.0, -35.0, -20.0, 10.0]
        sizes = [2, 3, 4, 5, 6, 12, 30]  # 30: past EXACT_UP_TO, the normal approximation
        curve = stats.power_curve(pool, seed=3, name="y", sizes=sizes, resamples=200)
        self.assertEqual(curve[:4], [0.0] * 4)
        self.assertTrue(0.0 < curve[4] < curve[-1] <= 1.0)
        self.assertEqual(curve, stats.power_curve(pool, seed=3, name="y", sizes=sizes, resamples=200))
        self.assertEqual(stats.first_reaching([0.1, 0.5, 0.8, 0.9], [2, 3, 4, 5]), 4)
        # no effect in the pool's direction: nothing is detected
        self.assertEqual(max(stats.power_curve([0.0, 0.0], seed=3, name="z", sizes=range(2, 8))), 0.0)


class ImageSources(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.sources, self.links = [], []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "src" in attrs:
            self.sources.append(attrs["src"])
        if tag == "link" and "href" in attrs:
            self.links.append(attrs["href"])


class Report(unittest.TestCase):
    def run_plots(self, out, *extra):
        command = [sys.executable, os.path.join(STUDY_DIR, "plots.py"), "study", TRIALS, out, *extra]
        return subprocess.run(command, check=True, capture_output=True, text=True).stdout

    def test_same_table_same_statistics_and_an_inline_page(self):
        with tempfile.TemporaryDirectory() as work:
            first, second = os.path.join(work, "a"), os.path.join(work, "b")
            os.mkdir(first)
            os.mkdir(second)
            # few power resamples: this checks the files, not the estimate
            text = self.run_plots(first, "--power", "--power-resamples", "40")
            self.assertEqual(text, self.run_plots(second, "--power", "--power-resamples", "40"))
            with open(f"{first}/figures.json") as a, open(f"{second}/figures.json") as b:
                self.assertEqual(a.read(), b.read())
            self.check_figures(json.load(open(f"{first}/figures.json")))
            for name in ["fig8.png", "fig8_km.png", "table2.png", "power.png"]:
                self.assertTrue(os.path.getsize(f"{first}/{name}") > 0, name)
            self.assertIn("@@ fig8\n", text)
            self.assertIn("p = 0.062", text)
            self.check_html(first, text)

    def check_figures(self, f):
        forward = f["paired"]["forward"]
        # the table: natural faster in 5 of 6 forward searches, one unnatural censored at 600 s
        self.assertEqual((forward["natural_faster"], forward["unnatural_faster"], forward["pairs"]), (5, 1, 6))
        self.assertEqual(forward["p"], brute_force_p([-50, -65, -570, 5, -105, -140]))
        self.assertEqual(f["fig8"]["unnatural"]["forward"]["censored"], 1)
        self.assertEqual(f["fig8"]["natural"]["backward"]["censored"], 1)
        self.assertEqual(f["table2"]["unnatural"]["pass_rate"]["passed"], 5)
        self.assertEqual(f["paired"]["training"]["pairs"], 5)
        self.assertEqual(f["power"]["at_paper_n"], {"forward": 0.0, "sit": 0.0, "backward": 0.0, "training": 0.0})

    def check_html(self, out, sections):
        with open(f"{out}/report.md", "w") as report:
            report.write("# a report\n\n| a | b |\n| --- | --- |\n| `x` | **y** |\n\n![Fig. 8](fig8.png)\n\n")
            report.write(sections.replace("@@ ", "## "))
        subprocess.run([sys.executable, os.path.join(STUDY_DIR, "plots.py"), "html", f"{out}/report.md",
                        f"{out}/report.html"], check=True)
        parser = ImageSources()
        parser.feed(open(f"{out}/report.html").read())
        self.assertEqual(len(parser.sources), 3)  # ours, the Kaplan-Meier curves, the power
        for source in parser.sources + parser.links:
            self.assertTrue(source.startswith("data:image/png;base64,"), source[:60])
        os.remove(f"{out}/power.png")
        missing = subprocess.run([sys.executable, os.path.join(STUDY_DIR, "plots.py"), "html", f"{out}/report.md",
                                  f"{out}/again.html"], capture_output=True)
        self.assertNotEqual(missing.returncode, 0, "a page with a missing image was written")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=1)
