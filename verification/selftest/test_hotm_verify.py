#!/usr/bin/env python3
"""Self-test of the verification driver (ctest verify_driver_selftest): hotm-verify must fail what it is meant to
fail. It runs the one-case suite verification/selftest/suite (a real, tiny hotm run whose quantities are made up
from h; HOTM_VERIFY_SELFTEST_MODE chooses them) on 1 and 2 ranks and checks the exit status and the failing rows:

  good              passes (exit 0): the harness can pass, so the failures below are the driver's checks
  ignore_np         the same with a launcher that ignores -np (ignore_np.sh): the np2 runs report 1 rank
  missing_quantity  the finest resolution lacks a quantity
  every_fails       a tolerance claimed at every resolution, missed at the coarsest only
  zero_error        an error of exactly 0 would drop out of an asserted order fit
  sign_change       signed errors of both signs: the order of |error| is cancellation
  asserts_nothing   a case without any asserted quantity
usage: test_hotm_verify.py <hotm> <mpiexec command>"""

import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
DRIVER = os.path.join(os.path.dirname(HERE), "hotm-verify")
HOTM, MPIEXEC = (sys.argv[1], sys.argv[2]) if len(sys.argv) > 2 else ("", "")


def run(mode, launcher=None):
    out = tempfile.mkdtemp(prefix=f"hotm_verify_selftest_{mode}_")
    cmd = [sys.executable, DRIVER, "--suite", os.path.join(HERE, "suite"), "--ranks", "1,2", "--hotm", HOTM,
           "--mpiexec", launcher or MPIEXEC, "--output", out, "--force"]
    env = dict(os.environ, HOTM_VERIFY_SELFTEST_MODE=mode)
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "report.md")) as f:
        report = f.read()
    shutil.rmtree(out)
    return p.returncode, rows, report, p.stdout + p.stderr


def failed(rows):
    return {(r["case"], r["quantity"], r["resolution"]) for r in rows if r["passed"] == "false"}


class DriverFailsWhatItShould(unittest.TestCase):
    def test_good_passes(self):
        rc, rows, _, log = run("good")
        self.assertEqual(rc, 0, log)
        self.assertFalse(failed(rows))
        self.assertEqual(sum(r["quantity"] == "mpi_ranks" and r["passed"] == "true" for r in rows), 4)

    def test_launcher_ignoring_np_fails(self):
        rc, rows, report, log = run("good", os.path.join(HERE, "ignore_np.sh"))
        self.assertEqual(rc, 1, log)
        bad = failed(rows)
        self.assertIn(("a_tiny/np2", "mpi_ranks", "2e-05"), bad)
        self.assertIn(("a_tiny/np2", "all_quantities", "rank_agreement"), bad)
        self.assertFalse({b for b in bad if b[0] == "a_tiny/np1"})
        self.assertIn("asked for 2 MPI rank(s), run.log reports 1", report)

    def test_missing_quantity_fails(self):
        rc, rows, report, log = run("missing_quantity")
        self.assertEqual(rc, 1, log)
        bad = failed(rows)
        for np in (1, 2):
            self.assertIn((f"a_tiny/np{np}", "quantity_set", "1.33333e-05"), bad)
            self.assertIn((f"a_tiny/np{np}", "second", "all"), bad)
        self.assertIn("lacks second", report)
        self.assertIn("no value at h = 1.333e-05", report)

    def test_every_resolution_is_asserted(self):
        rc, rows, _, log = run("every_fails")
        self.assertEqual(rc, 1, log)
        self.assertEqual({b for b in failed(rows)}, {("a_tiny/np1", "first", "2e-05"), ("a_tiny/np2", "first", "2e-05")})

    def test_zero_error_is_not_dropped_silently(self):
        rc, rows, report, log = run("zero_error")
        self.assertEqual(rc, 1, log)
        self.assertIn(("a_tiny/np1", "first", "all"), failed(rows))
        self.assertIn("left out of the fit (zero or non-finite error): h = 1.333e-05 (0)", report)

    def test_sign_change_is_not_convergence(self):
        rc, rows, report, log = run("sign_change")
        self.assertEqual(rc, 1, log)
        self.assertIn(("a_tiny/np1", "first", "all"), failed(rows))
        self.assertIn("the signed errors change sign", report)

    def test_case_asserting_nothing_fails(self):
        rc, rows, _, log = run("asserts_nothing")
        self.assertEqual(rc, 1, log)
        self.assertIn(("a_tiny/np1", "asserts_something", "all"), failed(rows))


if __name__ == "__main__":
    if not HOTM:
        sys.exit(__doc__)
    unittest.main(argv=[sys.argv[0], "-v"])
