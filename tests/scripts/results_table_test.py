#!/usr/bin/env python3
"""scripts/results_table.py on fixture campaigns: the figures it prints are the ones in
campaign.json / summary.json, missing campaigns say so, and the README block between the
markers (and nothing else) is replaced.

usage: results_table_test.py PATH/TO/results_table.py
"""
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = None


def rate(count, n):
    return {"count": count, "n": n, "rate": count / n if n else 0, "ci95": [0.01, 0.2]}


def campaign(runs):
    return {
        "runs": runs, "analysed": runs,
        "collision": rate(0, runs), "grounding": rate(0, runs),
        "below_half_dsafe": rate(1, runs), "below_dsafe": rate(2, runs),
        "wrong_side": rate(1, 3), "stand_on_broken": rate(1, 2),
        "min_distance_ratio": {"p1": 0.41, "p5": 0.9, "p50": 2.5},
        "switches": {"p50": 3, "p95": 8, "max": 12},
        "colregs_score": {"mean": 0.71, "ci95": [0.6, 0.8]},
        "by_type": {"HO": {"runs": 2, "collision": rate(0, 2)}},
    }


def run(name, **kw):
    r = {"name": name, "min_distance_ratio": 1.5, "duration_s": 1800}
    r.update(kw)
    return r


class ResultsTable(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)
        d = self.root / "results" / "test-gt"
        d.mkdir(parents=True)
        (d / "campaign.json").write_text(json.dumps(campaign(5)))
        runs = [
            # give-way: starboard course change, speed-only change, port course change
            run("ho_1", situation_type="HO", first_manoeuvre_side="starboard",
                first_manoeuvre_course_offset_deg=30, first_manoeuvre_speed_factor=1),
            run("ho_2", situation_type="HO", first_manoeuvre_side="starboard",
                first_manoeuvre_course_offset_deg=0, first_manoeuvre_speed_factor=0.5),
            run("cr_1", situation_type="CR_GW", first_manoeuvre_side="port",
                first_manoeuvre_course_offset_deg=-15, first_manoeuvre_speed_factor=1,
                min_distance_ratio=0.37),
            run("so_1", situation_type="CR_SO", stand_on_broken=True, side_reversals=1),
            run("ot_1", situation_type="OT_ing", time_lost_s=90),
        ]
        (d / "summary.json").write_text(json.dumps(runs))
        (d / "meta.json").write_text(json.dumps(
            {"campaign": "test-gt", "command": "pelorus eval x", "jobs": 2, "wall_s": 600,
             "cores": 2, "commit": "abc1234"}))
        self.readme = self.root / "README.md"
        self.readme.write_text(
            "before\n<!-- results:begin (scripts/results_table.py) -->\nold\n<!-- results:end -->\nafter\n")
        self.out = self.root / "docs" / "results.md"
        self.out.parent.mkdir(parents=True)
        # A previous revision measured imazu-gt (kept) and test-gt (replaced).
        self.out.write_text(
            "# Measured results\n\n## Imazu 1-22 x 10 perturbed seeds, ground-truth obstacles\n\n"
            "`pelorus eval imazu` at commit old9999: kept body\n\n"
            "## Generated test suite, ground-truth obstacles (held out)\n\nstale test-gt body\n")
        self.readme.write_text(
            "before\n<!-- results:begin (scripts/results_table.py) -->\nold\n"
            "| Imazu 1-22 x 10 perturbed seeds, ground-truth obstacles | 220 | old row |\n"
            "<!-- results:end -->\nafter\n")
        p = subprocess.run([sys.executable, SCRIPT, str(self.root / "results"), str(self.out),
                            "--readme", str(self.readme)], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.md = self.out.read_text()

    def tearDown(self):
        self.tmp.cleanup()

    def test_figures_come_from_the_campaign(self):
        self.assertIn("at commit abc1234: 5 runs (5 analysed), 10.0 min wall with 2 jobs on 2 cores", self.md)
        self.assertIn("| all | 5 | 0/5 [1.0, 20.0 %] | 0/5 [1.0, 20.0 %] | 1/5 [1.0, 20.0 %] | 2/5 [1.0, 20.0 %]", self.md)
        self.assertIn("0.41 / 0.90 / 2.50 | 3 / 8 / 12 | 0.71 [0.60, 0.80] |", self.md)
        self.assertIn("| HO | 2 |", self.md)

    def test_decision_figures_follow_the_rules(self):
        # Only ho_1 starts with a starboard course change; ho_2 is speed only, cr_1 goes to port.
        self.assertIn("first action is a starboard course change: 1/3 (33.3 %", self.md)
        self.assertIn("stand-on (CR_SO, OT_en) kept to the Rule 17 point: 0/1", self.md)
        self.assertIn("overtaking (OT_ing) time lost: median 90 s", self.md)
        self.assertIn("single-vessel runs with a side reversal: 1/5", self.md)
        self.assertIn("closest: cr_1 0.37", self.md)

    def test_missing_campaigns_are_named(self):
        self.assertIn("not measured in this revision (`scripts/results.sh paper-radar`)", self.md)

    def test_campaigns_not_rerun_keep_their_previous_section(self):
        self.assertIn("## Imazu 1-22 x 10 perturbed seeds, ground-truth obstacles\n\n"
                      "`pelorus eval imazu` at commit old9999: kept body\n\n## ", self.md)
        self.assertNotIn("stale test-gt body", self.md)
        self.assertNotIn("not measured in this revision (`scripts/results.sh imazu-gt`)", self.md)
        self.assertIn("| Imazu 1-22 x 10 perturbed seeds, ground-truth obstacles | 220 | old row |",
                      self.readme.read_text())

    def test_readme_block_is_replaced_and_the_rest_kept(self):
        text = self.readme.read_text()
        self.assertTrue(text.startswith("before\n<!-- results:begin"))
        self.assertTrue(text.endswith("<!-- results:end -->\nafter\n"))
        self.assertNotIn("\nold\n", text)
        self.assertIn("| Generated test suite, ground-truth obstacles (held out) | 5 |", text)
        self.assertIn("| abc1234 |", text)


if __name__ == "__main__":
    SCRIPT = sys.argv.pop(1)
    unittest.main()
