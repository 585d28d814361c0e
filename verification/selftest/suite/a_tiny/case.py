"""A tiny conduction run whose quantities are made up from h, so that the driver's self-test
(verification/selftest/test_hotm_verify.py) can give it every kind of result. HOTM_VERIFY_SELFTEST_MODE says which:

  good              err = 0.01 (h / h0)^2 (below the tolerance 0.02 everywhere; order 2 >= 1.8)
  missing_quantity  as good, but the finest resolution does not return 'second'
  every_fails       'every' asserted at every resolution; the coarsest exceeds its tolerance, the finest meets it
  zero_error        the finest error is exactly 0 (it cannot enter the order fit)
  sign_change       signed errors +2%, -0.5%: |error| falls fast, but through zero
  asserts_nothing   only informational quantities
The run itself is real (hotm on a 2 x 2 x 4 element column, 2 steps), so the rank count comes from hotm's run.log."""

import os

from hotm_column import column_input, material_xml, top_dirichlet_xml

H0 = 20.0e-6
MODE = os.environ.get("HOTM_VERIFY_SELFTEST_MODE", "good")
DESCRIPTION = f"driver self-test, mode {MODE}"
JUSTIFICATION = "made-up errors; see verification/selftest/test_hotm_verify.py"


def resolutions(level):
    return [H0, H0 / 1.5]


def write_input(h, run_dir, path):
    column_input(path, h=h, width=2 * h, depth=4 * h, material=material_xml(8000.0, 500.0, 20.0), loads=top_dirichlet_xml(400.0, h),
                 T0=300.0, final_time=2e-6, steps=2, run_dir=run_dir, probe_depths=[h], integrator="Backward Euler")


def evaluate(run_dir, h):
    finest = h < H0
    err = 0.01 * (h / H0) ** 2
    first = dict(quantity="first", value=1.0 + err, reference=1.0, tolerance=0.02, min_order=1.8)
    second = dict(quantity="second", value=2.0 * (1.0 + err), reference=2.0, tolerance=0.02, min_order=1.8)
    if MODE == "missing_quantity" and finest:
        return [first]
    if MODE == "every_fails":
        e = 0.03 if not finest else 0.001
        first.update(value=1.0 + e, asserted_at="every")
    if MODE == "zero_error" and finest:
        first.update(value=1.0)
    if MODE == "sign_change":
        first.update(value=1.0 + (-0.005 if finest else 0.02))
    if MODE == "asserts_nothing":
        first.update(tolerance=None, min_order=None)
        second.update(tolerance=None, min_order=None)
    return [first, second]
