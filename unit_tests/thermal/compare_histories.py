"""Two runs of the same problem with different matrix-free operators inside the Krylov solver (the residual is the
same): their time histories must agree to the Newton tolerance. Each Newton iteration stops at a relative residual of
1e-8, so temperatures and enthalpies may differ by about 1e-8 of the step's change; 1e-6 (relative to each column's
largest magnitude) leaves room for that. This checks the solver's use of the operator (its copy, ranks); an
operator that is wrong but still lets Newton converge would pass: the operators themselves are checked against the
double kernels in the unit tests (ut_ConductionKernels).
usage: compare_histories.py <run dir a> <run dir b> [tolerance]"""
import csv
import sys

a = list(csv.DictReader(open(sys.argv[1] + "/time_history.csv")))
b = list(csv.DictReader(open(sys.argv[2] + "/time_history.csv")))
tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-6
ok = len(a) == len(b) and len(a) > 2 and list(a[0]) == list(b[0])
worst, where = 0.0, ""
for col in (a[0] if ok else []):
    scale = max(abs(float(r[col])) for r in a)
    if scale == 0:
        continue
    for ra, rb in zip(a, b):
        d = abs(float(ra[col]) - float(rb[col])) / scale
        if d > worst:
            worst, where = d, f"{col} at step {ra['step']}"
print(f"{len(a)} and {len(b)} rows; largest difference {worst:.3e} of the column's scale ({where}), tolerance {tol:g}")
ok = ok and worst <= tol
print("histories agree:", "1 passed, 0 failed" if ok else "0 passed, 1 failed")
sys.exit(0 if ok else 1)
