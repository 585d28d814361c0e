"""The HOTM verification driver (run it as verification/hotm-verify; see verification/README.md).

For each case of a suite and each rank count it writes the inputs of every resolution, runs hotm, lets the case
evaluate the results against its analytic solution, and writes summary.csv, report.md and plots/ into the
output directory. Exit status: 0 if every asserted row passed, 1 if some did not (or a run failed), 2 for a
usage error.

A case is a directory <suite>/<letter>_<name>/ holding case.py with:
    DESCRIPTION      markdown: what is solved
    PARAMETERS       dict name -> value (text) for the report (optional)
    JUSTIFICATION    markdown: why the tolerances are what they are (optional but expected)
    RANK_AGREEMENT_TOLERANCE  optional: the case's own rank-agreement tolerance (default 1e-10), which its
                     JUSTIFICATION must derive (a long explicit run accumulates the rank counts' round-off)
    resolutions(level) -> [h, ...]      element sizes in m, coarse to fine ('long' adds finer ones)
    write_input(h, run_dir, path)       writes the XML input to path; hotm must write into run_dir
    evaluate(run_dir, h) -> [dict]      one dict per quantity:
        quantity   name (no commas)
        value      the simulated value
        reference  the analytic value
        rel_error  optional; default |value - reference| / |reference|
        signed_error  optional; the error with its sign (default (value - reference) / |reference| when rel_error
                   is not given). An asserted order fails where the signs differ between resolutions: errors
                   heading through zero are cancellation, not convergence.
        tolerance  largest rel_error allowed, or None (informational quantity)
        asserted_at  'finest' (default): the tolerance is asserted at the finest resolution; 'every': at every
                   resolution (what a case claims for every resolution must be asserted at every resolution)
        min_order  smallest least-squares order of rel_error over the resolutions, or None. Every resolution
                   enters the fit: a zero or non-finite error fails the order row, naming the dropped point
        profile    optional dict for the profile plot (see _plot_profiles): x, y (simulated), x_ref, y_ref
                   (analytic curve), xlabel, ylabel, title, label, label_ref; quantities may share one profile
"""

import argparse
import csv
import datetime
import importlib.util
import math
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time
import traceback

import numpy as np

LIB_DIR = os.path.dirname(os.path.abspath(__file__))
VERIFICATION_DIR = os.path.dirname(LIB_DIR)
REPO_DIR = os.path.dirname(VERIFICATION_DIR)
if LIB_DIR not in sys.path:
    sys.path.insert(0, LIB_DIR)

import hotm_results  # noqa: E402

SUMMARY_COLUMNS = ["case", "quantity", "resolution", "value", "reference", "rel_error", "observed_order",
                   "tolerance", "passed"]
RANK_AGREEMENT_TOLERANCE = 1e-10
QUANTITY_KEYS = {"quantity", "value", "reference", "rel_error", "signed_error", "tolerance", "asserted_at",
                 "min_order", "profile"}
MARKER = ".hotm_verify"
OUR_ENTRIES = ("runs", "plots", "summary.csv", "report.md", MARKER)


class UsageError(Exception):
    """A mistake on the command line or in the output directory: reported, exit status 2."""


def log(msg):
    print(msg, flush=True)


# ----------------------------------------------------------------------------------------------------------
# cases
# ----------------------------------------------------------------------------------------------------------

class Case:
    def __init__(self, path):
        self.dir = path
        self.name = os.path.basename(path)
        spec = importlib.util.spec_from_file_location(f"hotm_case_{self.name}", os.path.join(path, "case.py"))
        self.module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(self.module)
        for attr in ("resolutions", "write_input", "evaluate"):
            if not callable(getattr(self.module, attr, None)):
                raise RuntimeError(f"{path}/case.py does not define {attr}()")
        self.name = getattr(self.module, "NAME", self.name)
        self.description = getattr(self.module, "DESCRIPTION", "").strip()
        self.parameters = getattr(self.module, "PARAMETERS", {})
        self.justification = getattr(self.module, "JUSTIFICATION", "").strip()
        self.rank_tolerance = float(getattr(self.module, "RANK_AGREEMENT_TOLERANCE", RANK_AGREEMENT_TOLERANCE))
        if not (0 < self.rank_tolerance < 1e-3) or "RANK_AGREEMENT_TOLERANCE" in vars(self.module) and \
                "rank" not in self.justification.lower():
            raise RuntimeError(f"{self.name}: RANK_AGREEMENT_TOLERANCE must lie in (0, 1e-3) and be derived in "
                               "JUSTIFICATION")

    def resolutions(self, level):
        hs = [float(h) for h in self.module.resolutions(level)]
        if not hs or any(not (h > 0) for h in hs) or any(b >= a for a, b in zip(hs, hs[1:])):
            raise RuntimeError(f"{self.name}: resolutions({level!r}) must be positive and decreasing, got {hs}")
        return hs


def discover_cases(suite_dir):
    cases = []
    for entry in sorted(os.listdir(suite_dir)):
        path = os.path.join(suite_dir, entry)
        if re.match(r"^[a-z]_\w+$", entry) and os.path.isfile(os.path.join(path, "case.py")):
            cases.append(path)
    return cases


def select_cases(paths, wanted):
    if not wanted:
        return paths
    chosen = []
    for w in wanted:
        hits = [p for p in paths if os.path.basename(p) == w or os.path.basename(p).split("_", 1)[0] == w
                or os.path.basename(p).split("_", 1)[-1] == w]
        if not hits:
            names = ", ".join(os.path.basename(p) for p in paths)
            raise UsageError(f"hotm-verify: no case '{w}' in the suite (cases: {names})")
        chosen.extend(h for h in hits if h not in chosen)
    return [p for p in paths if p in chosen]


# ----------------------------------------------------------------------------------------------------------
# running hotm
# ----------------------------------------------------------------------------------------------------------

def find_hotm(arg):
    candidates = [arg] if arg else [os.environ.get("HOTM"), shutil.which("hotm"),
                                    os.path.join(REPO_DIR, "build", "drivers", "hotm")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return os.path.abspath(c)
        if c and arg and shutil.which(c):
            return shutil.which(c)
    raise UsageError(f"hotm-verify: no hotm executable found ({'--hotm ' + arg if arg else 'give --hotm PATH'})")


def mpi_launcher(arg):
    """The launcher as an argument list, with Open MPI's --allow-run-as-root --oversubscribe added."""
    cmd = shlex.split(arg) if arg else [shutil.which("mpiexec") or shutil.which("mpirun") or "mpiexec"]
    if os.sep in cmd[0] and os.path.exists(cmd[0]):
        cmd[0] = os.path.abspath(cmd[0])  # hotm runs in its work directory
    try:
        ver = subprocess.run([cmd[0], "--version"], capture_output=True, text=True, timeout=30)
        text = ver.stdout + ver.stderr
    except (OSError, subprocess.SubprocessError):
        text = ""
    if "Open MPI" in text or "OpenRTE" in text:
        for flag in ("--allow-run-as-root", "--oversubscribe"):
            if flag not in cmd:
                cmd.append(flag)
    return cmd


_CHILD = None  # the hotm (or launcher) process running now, killed with its process group if we are stopped


def _stop(signum, frame):
    if _CHILD is not None and _CHILD.poll() is None:
        try:
            os.killpg(_CHILD.pid, signal.SIGKILL)  # our own child's group (it runs in its own session)
        except OSError:
            pass
    print(f"hotm-verify: stopped by signal {signum}", file=sys.stderr, flush=True)
    os._exit(128 + signum)


def run_hotm(hotm, launcher, ranks, work, timeout):
    """Runs hotm on input.xml in work; returns (exit code, wall seconds); output goes to hotm.out/hotm.err."""
    global _CHILD
    cmd = [hotm, "--quiet", "input.xml"]
    if ranks > 1:
        cmd = launcher + ["-np", str(ranks)] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1", HOTM_VERIFY_HOTM=hotm)
    with open(os.path.join(work, "command.txt"), "w") as f:
        f.write(" ".join(shlex.quote(c) for c in cmd) + "\n")
    t0 = time.monotonic()
    with open(os.path.join(work, "hotm.out"), "w") as out, open(os.path.join(work, "hotm.err"), "w") as err:
        try:
            proc = _CHILD = subprocess.Popen(cmd, cwd=work, stdout=out, stderr=err, env=env, start_new_session=True)
        except OSError as e:
            err.write(f"hotm-verify: cannot start {cmd[0]}: {e}\n")
            return -1, time.monotonic() - t0
        try:
            rc = proc.wait(timeout=timeout if timeout > 0 else None)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)  # the process group of the launcher we started
            proc.wait()
            err.write(f"\nhotm-verify: run stopped after the timeout of {timeout} s\n")
            rc = -9
        finally:
            _CHILD = None
    return rc, time.monotonic() - t0


def _drop_run_dir(run):
    """Removes hotm's run directory but keeps its small files (run.log, time_history.csv) in the work dir."""
    for name in ("run.log", "time_history.csv"):
        src = os.path.join(run.run_dir, name)
        if os.path.isfile(src):
            shutil.copy2(src, os.path.join(run.work, name))
    shutil.rmtree(run.run_dir, ignore_errors=True)


def error_excerpt(path, lines=8):
    """hotm's own message (from its first 'hotm:' line) if there is one, else the last lines."""
    text = tail(path, 200).splitlines()
    start = next((i for i, line in enumerate(text) if line.startswith("hotm:")), None)
    return "\n".join(text[start:start + lines]) if start is not None else "\n".join(text[-lines:])


def tail(path, lines=25):
    try:
        with open(path, errors="replace") as f:
            text = f.read().rstrip().splitlines()
    except OSError:
        return ""
    return "\n".join(text[-lines:])


# ----------------------------------------------------------------------------------------------------------
# one case on one rank count
# ----------------------------------------------------------------------------------------------------------

class Run:
    """One hotm run: a case at one resolution on one rank count."""

    def __init__(self, case, ranks, index, h, work):
        self.case, self.ranks, self.index, self.h, self.work = case, ranks, index, h, work
        self.run_dir = os.path.join(work, "run")
        self.rc = None
        self.wall = float("nan")
        self.quantities = []
        self.facts = {}
        self.error = ""        # what went wrong (run or evaluation), for the report
        self.notes = []        # what the driver found wrong in the results (e.g. a missing quantity)
        self.field = None      # (global_id, T_final - T_initial, T_final) at material points, finest only

    @property
    def ok(self):
        return self.rc == 0 and not self.error


def _normalise_quantity(q, case, h):
    for key in ("quantity", "value", "reference"):
        if key not in q:
            raise RuntimeError(f"{case.name}: evaluate() returned a quantity without '{key}': {q}")
    if "," in q["quantity"]:
        raise RuntimeError(f"{case.name}: quantity names must not contain commas: {q['quantity']!r}")
    unknown = sorted(set(q) - QUANTITY_KEYS)
    if unknown:
        raise RuntimeError(f"{case.name}: evaluate() returned unknown keys {unknown} for {q['quantity']!r} "
                           f"(allowed: {', '.join(sorted(QUANTITY_KEYS))})")
    q = dict(q)
    q["value"] = float(q["value"])
    q["reference"] = float(q["reference"])
    ref = q["reference"]
    if q.get("rel_error") is None:
        q["rel_error"] = abs(q["value"] - ref) / abs(ref) if ref != 0 else abs(q["value"] - ref)
        if q.get("signed_error") is None:
            q["signed_error"] = (q["value"] - ref) / abs(ref) if ref != 0 else q["value"] - ref
    q["rel_error"] = float(q["rel_error"])
    q["signed_error"] = None if q.get("signed_error") is None else float(q["signed_error"])
    q.setdefault("tolerance", None)
    q.setdefault("min_order", None)
    q.setdefault("asserted_at", "finest")
    if q["asserted_at"] not in ("finest", "every"):
        raise RuntimeError(f"{case.name}: asserted_at of {q['quantity']!r} must be 'finest' or 'every', "
                           f"got {q['asserted_at']!r}")
    return q


def run_case_ranks(case, ranks, level, hotm, launcher, out_dir, keep_runs, timeout, clean):
    hs = case.resolutions(level)
    runs = []
    for i, h in enumerate(hs):
        work = os.path.join(out_dir, "runs", case.name, f"np{ranks}", f"h{i}_{h:.4g}")
        if os.path.exists(work):
            if not clean:
                raise UsageError(f"hotm-verify: {work} exists (use --force)")
            shutil.rmtree(work)
        os.makedirs(work)
        run = Run(case, ranks, i, h, work)
        runs.append(run)
        tag = f"[{case.name} np{ranks} h={h:.4g} m ({i + 1}/{len(hs)})]"
        try:
            case.module.write_input(h, run.run_dir, os.path.join(work, "input.xml"))
        except Exception:  # noqa: BLE001 - a broken case must not stop the suite
            run.rc = -1
            run.error = "write_input() failed:\n" + traceback.format_exc()
            log(f"{tag} write_input failed")
            break
        log(f"{tag} running ...")
        run.rc, run.wall = run_hotm(hotm, launcher, ranks, work, timeout)
        run.facts = hotm_results.run_facts(run.run_dir)
        if run.rc == 0 and run.facts.get("ranks") != ranks:
            # a launcher that ignored -np (or a run.log without the line) would give a bit-identical "agreement"
            run.error = (f"asked for {ranks} MPI rank(s), run.log reports "
                         f"{run.facts.get('ranks', 'no rank count')}")
            log(f"{tag} FAILED: {run.error}")
            break
        if run.rc != 0:
            run.error = f"hotm exited with code {run.rc}; end of its stderr:\n" + tail(os.path.join(work, "hotm.err"))
            log(f"{tag} FAILED: hotm exit code {run.rc} after {run.wall:.1f} s")
            log("    " + error_excerpt(os.path.join(work, "hotm.err")).replace("\n", "\n    "))
            break
        try:
            run.quantities = [_normalise_quantity(q, case, h) for q in case.module.evaluate(run.run_dir, h)]
            if i == len(hs) - 1:
                first = hotm_results.read_material_points(run.run_dir, 0, fields=["temperature"])
                last = hotm_results.read_material_points(run.run_dir, -1, fields=["temperature"])
                run.field = (last["global_id"], last["temperature"] - first["temperature"], last["temperature"])
        except Exception:  # noqa: BLE001
            run.error = "evaluate() failed:\n" + traceback.format_exc()
            log(f"{tag} evaluate FAILED:\n" + traceback.format_exc())
            break
        errs = ", ".join(f"{q['quantity']} {q['rel_error']:.3e}" for q in run.quantities)
        pts = run.facts.get("material_points", "?")
        log(f"{tag} done in {run.wall:.1f} s ({pts} material points, {run.facts.get('steps', '?')} steps): "
            f"rel. errors {errs}")
        if not keep_runs:
            _drop_run_dir(run)
    return hs, runs


# ----------------------------------------------------------------------------------------------------------
# rows of summary.csv
# ----------------------------------------------------------------------------------------------------------

def _num(x, fmt="%.17g"):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    return fmt % x


def _row(case, quantity, resolution, value=None, reference=None, rel_error=None, order=None, tolerance=None,
         passed=None):
    return {"case": case, "quantity": quantity,
            "resolution": resolution if isinstance(resolution, str) else _num(resolution, "%.6g"),
            "value": _num(value), "reference": _num(reference), "rel_error": _num(rel_error, "%.6e"),
            "observed_order": _num(order, "%.4f"), "tolerance": _num(tolerance, "%.6g"),
            "passed": "" if passed is None else ("true" if passed else "false")}


def observed_orders(hs, errs):
    """(least-squares order, [pairwise orders]) of errs against hs."""
    try:
        import hotm_analytic
        fit, pw = hotm_analytic.observed_order(hs, errs)
        return fit, list(pw)
    except ImportError:  # the analytic module is a sibling; keep the driver usable without it
        h, e = np.asarray(hs, float), np.asarray(errs, float)
        ok = (h > 0) & (e > 0) & np.isfinite(e)
        fit = float(np.polyfit(np.log(h[ok]), np.log(e[ok]), 1)[0]) if ok.sum() >= 2 else float("nan")
        pw = [math.log(e[i] / e[i + 1]) / math.log(h[i] / h[i + 1]) if ok[i] and ok[i + 1] else float("nan")
              for i in range(len(h) - 1)]
        return fit, pw


def _order_check(hs, pts, min_order):
    """(fit, pairwise, passed, notes) of one quantity's errors. pts: [(h, q)] in resolution order. Every
    resolution must enter the fit of an asserted order: a missing, zero or non-finite error fails it (and is
    named in notes), and so do signed errors that differ in sign (cancellation through zero, not convergence)."""
    hh = [h for h, _ in pts]
    ee = [q["rel_error"] for _, q in pts]
    fit, pw = observed_orders(hh, ee) if len(pts) >= 2 else (float("nan"), [])
    notes = []
    have = {h for h in hh}
    missing = [h for h in hs if h not in have]
    if missing:
        notes.append("no value at h = " + ", ".join(f"{h:.4g}" for h in missing))
    dropped = [h for h, e in zip(hh, ee) if not (math.isfinite(e) and e > 0)]
    if dropped:
        notes.append("left out of the fit (zero or non-finite error): h = " +
                     ", ".join(f"{h:.4g} ({e:.3g})" for h, e in zip(hh, ee) if h in dropped))
    signs = {math.copysign(1.0, q["signed_error"]) for _, q in pts
             if q["signed_error"] is not None and q["signed_error"] != 0 and math.isfinite(q["signed_error"])}
    if len(signs) > 1:
        notes.append("the signed errors change sign (" + ", ".join(f"{q['signed_error']:+.3g}" for _, q in pts) +
                     "): their order is cancellation through zero, not convergence")
    if min_order is None:
        return fit, pw, None, notes
    passed = not notes and len(pts) >= 2 and math.isfinite(fit) and fit >= min_order
    return fit, pw, passed, notes


def rows_for(case, ranks, hs, runs):
    """Rows of one case on one rank count, plus per quantity its order information (for the report).

    Asserted: each quantity's tolerance at the finest resolution (asserted_at 'finest') or at every resolution
    ('every'); its least-squares order (min_order; see _order_check); that every resolution returned the same
    quantities (row 'quantity_set'); that every run ran on the rank count asked for (row 'mpi_ranks')."""
    label = f"{case.name}/np{ranks}"
    rows = []
    good = [r for r in runs if r.ok]
    complete = len(good) == len(hs)
    names = []
    for r in good:
        for q in r.quantities:
            if q["quantity"] not in names:
                names.append(q["quantity"])
    orders = {}
    for r in good:
        have = [q["quantity"] for q in r.quantities]
        lacking = [n for n in names if n not in have]
        twice = sorted({n for n in have if have.count(n) > 1})
        if lacking or twice:
            what = (f"lacks {', '.join(lacking)}" if lacking else "") + ("; " if lacking and twice else "") + \
                   (f"repeats {', '.join(twice)}" if twice else "")
            rows.append(_row(label, "quantity_set", r.h, value=len(have), reference=len(names), passed=False))
            r.notes.append(f"h = {r.h:.4g} m {what}: every resolution must return the same quantities")
        elif good:
            rows.append(_row(label, "quantity_set", r.h, value=len(have), reference=len(names), passed=True))
    for name in names:
        pts = [(r.h, next((q for q in r.quantities if q["quantity"] == name), None)) for r in good]
        pts = [(h, q) for h, q in pts if q is not None]
        min_order = pts[-1][1]["min_order"] if pts else None
        fit, pw, passed_order, notes = _order_check(hs, pts, min_order)
        for j, (h, q) in enumerate(pts):
            at_every = q["asserted_at"] == "every"
            finest = complete and h == hs[-1]
            tol = q["tolerance"] if (finest or at_every) else None
            passed = (math.isfinite(q["rel_error"]) and q["rel_error"] <= tol) if tol is not None else None
            rows.append(_row(label, name, h, q["value"], q["reference"], q["rel_error"],
                             pw[j - 1] if j > 0 else None, tol, passed))
        rows.append(_row(label, name, "all", order=fit, tolerance=min_order,
                         passed=(passed_order and complete) if min_order is not None else None))
        orders[name] = (fit, min_order, pw, notes)
    for r in runs:
        if r.rc == 0 and r.facts.get("ranks") != ranks:
            rows.append(_row(label, "mpi_ranks", r.h, value=r.facts.get("ranks"), reference=ranks, passed=False))
        elif r.rc == 0:
            rows.append(_row(label, "mpi_ranks", r.h, value=r.facts["ranks"], reference=ranks, passed=True))
        if r.rc != 0 and r.rc is not None:
            rows.append(_row(label, "hotm_run", r.h, value=r.rc, reference=0, passed=False))
        elif r.error and r.rc == 0 and r.facts.get("ranks") == ranks:
            rows.append(_row(label, "evaluate", r.h, passed=False))
    if not complete and not any(not r.ok for r in runs):
        rows.append(_row(label, "hotm_run", "all", passed=False))
    if good and not any(q["tolerance"] is not None or q["min_order"] is not None for r in good for q in r.quantities):
        rows.append(_row(label, "asserts_something", "all", passed=False))  # a case that asserts nothing fails
    return rows, orders


def rank_agreement_rows(case, base_ranks, base_runs, other_ranks, other_runs, hs):
    rows = []
    tol = case.rank_tolerance
    label = f"{case.name}/np{other_ranks}"
    b = base_runs[-1] if base_runs and base_runs[-1].ok and base_runs[-1].h == hs[-1] else None
    o = other_runs[-1] if other_runs and other_runs[-1].ok and other_runs[-1].h == hs[-1] else None
    if b is None or o is None:
        rows.append(_row(label, "all_quantities", "rank_agreement", tolerance=tol,
                         passed=False))
        return rows, []
    detail = []
    for qb in b.quantities:
        qo = next((q for q in o.quantities if q["quantity"] == qb["quantity"]), None)
        if qo is None:
            rows.append(_row(label, qb["quantity"], "rank_agreement", reference=qb["value"],
                             tolerance=tol, passed=False))
            continue
        diff = abs(qo["value"] - qb["value"])
        d = diff / abs(qb["value"]) if qb["value"] != 0 else diff
        rows.append(_row(label, qb["quantity"], "rank_agreement", qo["value"], qb["value"], d,
                         tolerance=tol, passed=d <= tol))
        detail.append((qb["quantity"], qo["value"], qb["value"], d))
    for qo in o.quantities:
        if not any(q["quantity"] == qo["quantity"] for q in b.quantities):
            rows.append(_row(label, qo["quantity"], "rank_agreement", value=qo["value"],
                             tolerance=tol, passed=False))
    if b.field is not None and o.field is not None:
        gb, db, tb = b.field
        go, do, _ = o.field
        if gb.shape == go.shape and np.array_equal(gb, go):
            scale = max(float(np.max(np.abs(db))), 1e-300)
            # A run without heat (mechanics only) changes T by re-interpolation round-off alone (~1e-13 K): compare
            # that with T itself, not with the round-off.
            if scale < 1e-9 * float(np.max(np.abs(tb))):
                scale = float(np.max(np.abs(tb)))
            d = float(np.max(np.abs(do - db))) / scale
            rows.append(_row(label, "temperature_change_field", "rank_agreement", float(np.max(np.abs(do - db))),
                             scale, d, tolerance=tol, passed=d <= tol))
            detail.append(("temperature_change_field (max abs difference of T - T(0) at the material points, K)",
                           float(np.max(np.abs(do - db))), scale, d))
        else:
            rows.append(_row(label, "temperature_change_field", "rank_agreement", tolerance=tol,
                             passed=False))
    return rows, detail


# ----------------------------------------------------------------------------------------------------------
# plots
# ----------------------------------------------------------------------------------------------------------

def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _plot_profiles(case, run, path):
    """One column per distinct profile dict: x, y (simulated points), x_ref, y_ref (analytic curve), and
    optionally y_exact (the analytic value at each simulated point: a lower panel shows y - y_exact)."""
    profiles = []
    for q in run.quantities:
        p = q.get("profile")
        if p is not None and all(p is not other for other in profiles):
            profiles.append(p)
    if not profiles:
        return None
    plt = _plt()
    with_err = any(p.get("y_exact") is not None for p in profiles)
    fig, axes = plt.subplots(2 if with_err else 1, len(profiles), figsize=(6.4 * len(profiles), 7.0 if with_err
                             else 4.4), squeeze=False, sharex="col",
                             gridspec_kw={"height_ratios": [2, 1]} if with_err else None)
    for col, p in enumerate(profiles):
        ax = axes[0][col]
        if p.get("x_ref") is not None:
            ax.plot(p["x_ref"], p["y_ref"], "-", color="k", lw=1.5, label=p.get("label_ref", "analytic"), zorder=3)
        ax.plot(p["x"], p["y"], "o", ms=3, mfc="none", color="tab:red", alpha=0.7,
                label=p.get("label", "HOTM (material points)"), zorder=2)
        ax.set_ylabel(p.get("ylabel", "value"))
        ax.set_title(p.get("title", ""), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        if with_err:
            ax2 = axes[1][col]
            if p.get("y_exact") is not None:
                ax2.plot(p["x"], np.asarray(p["y"]) - np.asarray(p["y_exact"]), "o", ms=2.5, mfc="none",
                         color="tab:blue", alpha=0.7)
                ax2.axhline(0.0, color="k", lw=0.8)
            ax2.set_ylabel(p.get("error_label", "HOTM - exact"))
            ax2.grid(True, alpha=0.3)
            ax2.set_xlabel(p.get("xlabel", "x"))
        else:
            ax.set_xlabel(p.get("xlabel", "x"))
    fig.suptitle(f"{case.name}: h = {run.h:.4g} m, {run.ranks} rank(s)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _plot_convergence(case, by_ranks, path):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    all_h = [r.h for _, (hs, runs) in by_ranks.items() for r in runs]
    scale, unit = (1e6, "um") if all_h and max(all_h) < 1e-3 else (1.0, "m")
    names = []
    for ranks, (hs, runs) in by_ranks.items():
        for r in runs:
            for q in r.quantities if r.ok else []:
                if q["quantity"] not in names:
                    names.append(q["quantity"])
    anchor = None
    for k, (ranks, (hs, runs)) in enumerate(by_ranks.items()):
        for j, name in enumerate(names):
            pts = [(r.h * scale, q["rel_error"]) for r in runs if r.ok for q in r.quantities
                   if q["quantity"] == name]
            pts = [(h, e) for h, e in pts if e > 0]
            if not pts:
                continue
            h, e = zip(*pts)
            ax.loglog(h, e, "o-" if k == 0 else "s--", color=colours[j % len(colours)], mfc="none" if k else None,
                      label=f"{name} (np{ranks})", ms=6 if k == 0 else 8, lw=1.2)
            if anchor is None:
                anchor = (h[-1], e[-1], h[0])
    if anchor is not None:
        hf, ef, hc = anchor
        hh = np.array([hf, hc])
        ax.loglog(hh, ef * (hh / hf) ** 2, "k:", lw=1.5, label="slope 2")
    tols = sorted({q["tolerance"] for _, (hs, runs) in by_ranks.items() for r in runs if r.ok
                   for q in r.quantities if q["tolerance"] is not None})
    for t in tols:
        ax.axhline(t, color="grey", lw=0.8, ls="-.", label=f"tolerance {t:g} (finest h)")
    from matplotlib.ticker import FuncFormatter
    plain = FuncFormatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_major_formatter(plain)
    ax.xaxis.set_minor_formatter(plain)
    ax.tick_params(axis="x", which="minor", labelsize=7)
    ax.set_xlabel(f"element size h ({unit})")
    ax.set_ylabel("relative error")
    ax.set_title(case.name, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path


# ----------------------------------------------------------------------------------------------------------
# report
# ----------------------------------------------------------------------------------------------------------

_PASSED = {"true": "yes", "false": "**NO**", "": "-"}


def _fmt(x, spec=".4g"):
    if x is None or x == "":
        return ""
    if isinstance(x, float) and math.isnan(x):
        return "n/a"
    return format(x, spec)


def _case_report(case, results, rows, orders, agreement, plots, level):
    out = []
    case_rows = [r for r in rows if r["case"].split("/")[0] == case.name]
    asserted = [r for r in case_rows if r["passed"] != ""]
    ok = bool(asserted) and all(r["passed"] == "true" for r in asserted)
    out.append(f"## {case.name}: {'PASS' if ok else 'FAIL'}\n")
    if case.description:
        out.append(case.description + "\n")
    if case.parameters:
        out.append("| parameter | value |\n|---|---|")
        for k, v in case.parameters.items():
            out.append(f"| {k} | {v} |")
        out.append("")
    out.append(f"### Results ({level} level)\n")
    out.append("| ranks | quantity | h (m) | value | reference | rel. error | order (prev, this) | tolerance "
               "| passed |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    for ranks, (hs, runs) in results.items():
        names = []
        for r in runs:
            for q in r.quantities if r.ok else []:
                if q["quantity"] not in names:
                    names.append(q["quantity"])
        for r, q in [(r, q) for name in names for r in runs if r.ok for q in r.quantities if q["quantity"] == name]:
            row = next(x for x in case_rows if x["case"] == f"{case.name}/np{ranks}"
                       and x["quantity"] == q["quantity"] and x["resolution"] == f"{r.h:.6g}")
            order = float(row["observed_order"]) if row["observed_order"] else None
            tol = q["tolerance"] if row["tolerance"] else None
            out.append(f"| {ranks} | {q['quantity']} | {r.h:.4g} | {q['value']:.8g} | {q['reference']:.8g} | "
                       f"{q['rel_error']:.3e} | {_fmt(order, '.2f')} | {_fmt(tol, '.3g')} | "
                       f"{_PASSED[row['passed']]} |")
    out.append("")
    out.append("Least-squares order of the relative error over all resolutions:\n")
    out.append("| ranks | quantity | pairwise orders | least-squares order | asserted minimum | passed | notes |")
    out.append("|---|---|---|---|---|---|---|")
    for ranks, per in orders.items():
        for name, (fit, min_order, pw, notes) in per.items():
            row = next(x for x in case_rows if x["case"] == f"{case.name}/np{ranks}" and x["quantity"] == name
                       and x["resolution"] == "all")
            pws = ", ".join(_fmt(p, ".2f") for p in pw)
            out.append(f"| {ranks} | {name} | {pws} | {_fmt(fit, '.2f')} | {_fmt(min_order, '.2f') or '-'} | "
                       f"{_PASSED[row['passed']]} | {'; '.join(notes) or '-'} |")
    out.append("")
    if agreement:
        out.append(f"Rank agreement at the finest resolution (tolerance {case.rank_tolerance:g} relative):\n")
        out.append("| ranks vs | quantity | value | reference value | rel. difference |")
        out.append("|---|---|---|---|---|")
        for (ranks, base), detail in agreement.items():
            for name, v, ref, d in detail:
                out.append(f"| np{ranks} vs np{base} | {name} | {v:.17g} | {ref:.17g} | {d:.3e} |")
        out.append("")
    out.append("### Runs\n")
    out.append("| ranks | h (m) | material points | nodes | steps | wall time (s) | exit code |")
    out.append("|---|---|---|---|---|---|---|")
    for ranks, (hs, runs) in results.items():
        for r in runs:
            f = r.facts
            out.append(f"| {ranks} | {r.h:.4g} | {f.get('material_points', '')} | {f.get('nodes', '')} | "
                       f"{f.get('steps', '')} | {_fmt(r.wall, '.1f')} | {r.rc} |")
    out.append("")
    for ranks, (hs, runs) in results.items():
        for r in runs:
            for note in r.notes:
                out.append(f"**Failure** (np{ranks}): {note}\n")
            if r.error:
                out.append(f"**Failure** (np{ranks}, h = {r.h:.4g} m, inputs and logs in `{r.work}`):\n")
                out.append("```\n" + r.error.rstrip() + "\n```\n")
    for p in plots:
        out.append(f"![{os.path.basename(p)}](plots/{os.path.basename(p)})\n")
    if case.justification:
        out.append("### Tolerance justification\n")
        out.append(case.justification + "\n")
    return "\n".join(out), ok


def write_report(path, suite, level, hotm, launcher, ranks_list, cases, all_results, all_rows, all_orders,
                 agreements, plots, total_wall, overall_ok, pending=()):
    try:
        version = subprocess.run([hotm, "--version"], capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        version = "?"
    result = "PASS" if overall_ok else "FAIL"
    if pending:
        result = f"INCOMPLETE ({result} so far; still to run: {', '.join(c.name for c in pending)})"
    lines = [f"# HOTM verification: {suite} suite, level {level}\n",
             f"- result: **{result}**",
             f"- date: {datetime.datetime.now().isoformat(timespec='seconds')}",
             f"- hotm: `{hotm}` ({version})",
             f"- MPI launcher: `{' '.join(launcher)}`; rank counts: {', '.join(map(str, ranks_list))}",
             f"- total wall time: {total_wall:.1f} s",
             "- `summary.csv` holds every row; a row asserts something when its `passed` column is filled:",
             "  the finest resolution (rel. error <= tolerance), the `all` row (least-squares order >= minimum",
             "  in `tolerance`) and the `rank_agreement` rows.\n",
             "| case | result | finest-h rel. errors (first rank count) | least-squares orders |",
             "|---|---|---|---|"]
    bodies = []
    for case in [c for c in cases if c.name in all_results]:
        body, ok = _case_report(case, all_results[case.name], all_rows, all_orders[case.name],
                                agreements[case.name], plots[case.name], level)
        bodies.append(body)
        res = all_results[case.name]
        first = next(iter(res.values()))
        last = first[1][-1] if first[1] else None
        errs = ", ".join(f"{q['quantity']} {q['rel_error']:.2e}" for q in (last.quantities if last and last.ok
                                                                            else []))
        ords = ", ".join(f"{n} {_fmt(v[0], '.2f')}" for n, v in next(iter(all_orders[case.name].values()),
                                                                      {}).items())
        lines.append(f"| {case.name} | {'PASS' if ok else '**FAIL**'} | {errs} | {ords} |")
    lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n" + "\n\n".join(bodies) + "\n")


# ----------------------------------------------------------------------------------------------------------
# main
# ----------------------------------------------------------------------------------------------------------

def prepare_output(out_dir, force):
    """Refuses a non-empty directory that hotm-verify did not write (unless force); clears our own entries."""
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise UsageError(f"hotm-verify: {out_dir} exists and is not a directory")
    if os.path.isdir(out_dir) and os.listdir(out_dir):
        ours = os.path.isfile(os.path.join(out_dir, MARKER))
        if not ours and not force:
            raise UsageError(f"hotm-verify: {out_dir} exists and is not a hotm-verify output directory; "
                             "choose another --output or add --force")
        for entry in OUR_ENTRIES:
            p = os.path.join(out_dir, entry)
            if os.path.isdir(p):
                shutil.rmtree(p)
            elif os.path.exists(p):
                os.remove(p)
    os.makedirs(os.path.join(out_dir, "plots"), exist_ok=True)
    with open(os.path.join(out_dir, MARKER), "w") as f:
        f.write("written by verification/hotm-verify; the whole directory is replaced by the next run\n")


def parse_args(argv):
    p = argparse.ArgumentParser(prog="hotm-verify", description="Runs a HOTM verification suite against analytic "
                                "solutions and writes summary.csv, report.md and plots/.")
    p.add_argument("--suite", default="conduction", help="suite directory under verification/ (default conduction), "
                   "or a path to one")
    p.add_argument("--level", default="ci", choices=["ci", "long"], help="ci: three resolutions per case; long: "
                   "finer ones added")
    p.add_argument("--ranks", default="1,2", help="comma-separated MPI rank counts (default 1,2); the first is the "
                   "reference of the rank-agreement rows")
    p.add_argument("--cases", default="", help="comma-separated cases (full name, letter or name without letter)")
    p.add_argument("--hotm", default="", help="the hotm executable (default: $HOTM, hotm on PATH, build/drivers/hotm)")
    p.add_argument("--mpiexec", default="", help="MPI launcher command, e.g. 'mpirun --oversubscribe' (default: "
                   "mpiexec on PATH; Open MPI gets --allow-run-as-root --oversubscribe)")
    p.add_argument("--output", default="", help="output directory (default verification_results/<suite>)")
    p.add_argument("--keep-runs", action="store_true", help="keep hotm's run directories (fields.h5, ...); inputs "
                   "and logs are always kept under <output>/runs")
    p.add_argument("--force", action="store_true", help="write into an existing directory that is not a "
                   "hotm-verify output")
    p.add_argument("--timeout", type=float, default=1800.0, help="seconds per hotm run before it is killed "
                   "(default 1800; 0: none)")
    p.add_argument("--list", action="store_true", help="list the suite's cases and their resolutions, run nothing")
    return p.parse_args(argv)


def main(argv=None):
    try:
        return _main(argv)
    except UsageError as e:
        print(str(e), file=sys.stderr, flush=True)
        return 2


def _main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(sig, _stop)
    suite_dir = os.path.join(VERIFICATION_DIR, args.suite)
    if os.sep in args.suite and os.path.isdir(args.suite):  # a suite outside the tree (e.g. a scratch copy)
        suite_dir = os.path.abspath(args.suite)
        args.suite = os.path.basename(suite_dir.rstrip(os.sep))
    if not os.path.isdir(suite_dir):
        raise UsageError(f"hotm-verify: no suite '{args.suite}' ({suite_dir} does not exist)")
    try:
        ranks_list = [int(x) for x in args.ranks.split(",") if x.strip()]
    except ValueError:
        raise UsageError(f"hotm-verify: --ranks must be comma-separated integers, got '{args.ranks}'") from None
    if not ranks_list or any(r < 1 for r in ranks_list) or len(set(ranks_list)) != len(ranks_list):
        raise UsageError(f"hotm-verify: --ranks must be distinct positive integers, got '{args.ranks}'")
    paths = select_cases(discover_cases(suite_dir), [c.strip() for c in args.cases.split(",") if c.strip()])
    if not paths:
        raise UsageError(f"hotm-verify: the suite '{args.suite}' has no cases")
    cases = [Case(p) for p in paths]
    if args.list:
        for c in cases:
            log(f"{c.name}: ci {c.resolutions('ci')}, long {c.resolutions('long')}")
        return 0
    hotm = find_hotm(args.hotm)
    os.environ["HOTM_VERIFY_HOTM"] = hotm  # for cases that ask what the executable supports
    launcher = mpi_launcher(args.mpiexec) if any(r > 1 for r in ranks_list) else (shlex.split(args.mpiexec) or
                                                                                 ["(not used)"])
    out_dir = os.path.abspath(args.output or os.path.join("verification_results", args.suite))
    prepare_output(out_dir, args.force)
    log(f"hotm-verify: suite {args.suite}, level {args.level}, ranks {ranks_list}, cases "
        f"{', '.join(c.name for c in cases)}\n  hotm {hotm}\n  output {out_dir}")

    t_start = time.monotonic()
    all_rows, all_results, all_orders, agreements, plots = [], {}, {}, {}, {}

    def write_outputs(pending=()):
        """summary.csv and report.md of the cases done so far (rewritten after every case)."""
        with open(os.path.join(out_dir, "summary.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=SUMMARY_COLUMNS)
            w.writeheader()
            w.writerows(all_rows)
        asserted = [r for r in all_rows if r["passed"] != ""]
        overall_ok = bool(asserted) and all(r["passed"] == "true" for r in asserted)
        total = time.monotonic() - t_start
        write_report(os.path.join(out_dir, "report.md"), args.suite, args.level, hotm, launcher, ranks_list, cases,
                     all_results, all_rows, all_orders, agreements, plots, total, overall_ok, pending)
        return asserted, overall_ok, total

    for icase, case in enumerate(cases):
        results, orders, agreement = {}, {}, {}
        for ranks in ranks_list:
            hs, runs = run_case_ranks(case, ranks, args.level, hotm, launcher, out_dir, args.keep_runs,
                                      args.timeout, clean=True)
            results[ranks] = (hs, runs)
            rows, orders[ranks] = rows_for(case, ranks, hs, runs)
            all_rows.extend(rows)
        base = ranks_list[0]
        for ranks in ranks_list[1:]:
            rows, detail = rank_agreement_rows(case, base, results[base][1], ranks, results[ranks][1],
                                               results[base][0])
            all_rows.extend(rows)
            agreement[(ranks, base)] = detail
        case_plots = []
        try:
            hs, runs = results[base]
            finest = next((r for r in reversed(runs) if r.ok), None)
            if finest is not None:
                p = _plot_profiles(case, finest, os.path.join(out_dir, "plots", f"{case.name}_profile.png"))
                if p:
                    case_plots.append(p)
            if any(r.ok for _, rr in results.values() for r in rr):
                case_plots.append(_plot_convergence(case, results, os.path.join(out_dir, "plots",
                                                                                f"{case.name}_convergence.png")))
        except Exception:  # noqa: BLE001 - a plot problem must not lose the numbers
            log(f"[{case.name}] plotting failed:\n" + traceback.format_exc())
        all_results[case.name], all_orders[case.name], agreements[case.name] = results, orders, agreement
        plots[case.name] = case_plots
        case_rows = [r for r in all_rows if r["case"].split("/")[0] == case.name and r["passed"] != ""]
        bad = [r for r in case_rows if r["passed"] != "true"]
        log(f"[{case.name}] {'PASS' if not bad else 'FAIL'}: {len(case_rows) - len(bad)} of {len(case_rows)} "
            "asserted rows passed" + "".join(f"\n    failed: {r['case']} {r['quantity']} {r['resolution']} "
                                             f"(rel_error {r['rel_error'] or '-'}, order {r['observed_order'] or '-'}, "
                                             f"tolerance {r['tolerance'] or '-'})" for r in bad))
        for ranks, per in orders.items():
            for name, (_, _, _, notes) in per.items():
                for note in notes:
                    log(f"    note: {case.name}/np{ranks} {name}: {note}")
            for r in results[ranks][1]:
                for note in r.notes:
                    log(f"    note: {case.name}/np{ranks}: {note}")
        if icase + 1 < len(cases):
            write_outputs(pending=cases[icase + 1:])

    asserted, overall_ok, total = write_outputs()
    n_bad = sum(r["passed"] != "true" for r in asserted)
    log(f"hotm-verify: {'PASS' if overall_ok else 'FAIL'}: {len(asserted) - n_bad} of {len(asserted)} asserted rows "
        f"passed in {total:.1f} s; {out_dir}/report.md")
    return 0 if overall_ok else 1
