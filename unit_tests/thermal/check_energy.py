"""Energy balance of a thermal run from its time_history.csv: |H(t) - H(0) - sum dt Q| / sum dt Q must stay below
the tolerance at every recorded step. The step is backward Euler with Q taken at t_n+1 and the nodal enthalpy
lumped, so the balance is exact up to the Newton tolerance (1e-8 of the residual) and round-off; 1e-6 leaves room
for the Newton tolerance only. usage: check_energy.py <run dir> [tolerance]"""
import csv
import sys

rows = list(csv.DictReader(open(sys.argv[1] + "/time_history.csv")))
tol = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-6
H0 = float(rows[0]["enthalpy_J"])
worst = 0.0
for r in rows[1:]:
    Q = float(r["heat_input_integral_J"])
    err = abs(float(r["enthalpy_J"]) - H0 - Q) / max(abs(Q), 1e-300)
    worst = max(worst, err)
last = rows[-1]
# The per-module columns (and the prescribed temperatures') must add up to the total heat input.
parts = [k for k in last if k.startswith("heat_integral_J:") or k == "prescribed_temperature_heat_integral_J"]
split = abs(sum(float(last[k]) for k in parts) - float(last["heat_input_integral_J"])) / abs(float(last["heat_input_integral_J"]))
print(f"{len(parts)} per-module heat columns, their sum differs from the total by {split:.3e} (relative)")
print(f"steps {last['step']}, heat in {float(last['heat_input_integral_J']):.6e} J, "
      f"enthalpy change {float(last['enthalpy_J']) - H0:.6e} J, worst relative imbalance {worst:.3e} (tolerance {tol:g})")
ok = worst <= tol and split <= 1e-10 and len(parts) > 0 and len(rows) > 2 and abs(float(last["heat_input_integral_J"])) > 0
print("energy balance:", "1 passed, 0 failed" if ok else "0 passed, 1 failed")
sys.exit(0 if ok else 1)
