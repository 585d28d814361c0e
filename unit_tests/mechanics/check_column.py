#!/usr/bin/env python3
"""Runs gravity_column.xml on 1 and 2 ranks and checks:
 - each run.log reports the requested rank count;
 - the mechanical energy balance KE + W + potential + dissipated - work stays within 5% of the energy exchanged
   (the largest change of the gravity potential): central differences conserve a shadow energy that differs from
   the true one by about (omega dt)^2 / 8 of the energy in a mode; with the CFL factor 0.3 the highest mode has
   omega dt <= 0.6, i.e. 4.5% (measured: 1.4%);
 - the two rank counts agree: the kinetic energy and the potential at every row to 1e-6 relative (the sums into
   owners add in another order, a round-off difference of 1e-16 that the explicit dynamics of this stable linear
   system amplifies at most linearly over ~1e3 steps);
 - mass is constant to 1e-12.
usage: check_column.py <hotm> <mpiexec and its flags...>"""
import csv, os, re, subprocess, sys, tempfile

hotm, mpiexec = sys.argv[1], sys.argv[2:]
here = os.path.dirname(os.path.abspath(__file__))
failures = []
rows = {}
with tempfile.TemporaryDirectory() as work:
    for np_ in (1, 2):
        run = os.path.join(work, f"np{np_}")
        cmd = ([hotm] if np_ == 1 else mpiexec + ["-np", "2", hotm]) + ["--run-directory", run, os.path.join(here, "gravity_column.xml")]
        p = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        if p.returncode != 0:
            print(p.stdout[-3000:], p.stderr[-3000:])
            sys.exit(f"FAIL: np{np_} exited {p.returncode}")
        log = open(os.path.join(run, "run.log")).read()
        m = re.search(r"on (\d+) MPI rank\(s\)", log)
        if not m or int(m.group(1)) != np_:
            failures.append(f"np{np_}: run.log reports {m.group(1) if m else 'no'} ranks")
        rows[np_] = list(csv.DictReader(open(os.path.join(run, "time_history.csv"))))
for np_, r in rows.items():
    bal = [float(x["mechanical_energy_balance_J"]) for x in r]
    pot = [float(x["gravity_potential_J"]) for x in r]
    exchanged = max(abs(v - pot[0]) for v in pot)
    drift = max(abs(v - bal[0]) for v in bal)
    mass = [float(x["mass_kg"]) for x in r]
    print(f"np{np_}: {len(r) - 1} steps, energy exchanged {exchanged:.3e} J, balance drift {drift:.3e} J ({drift / exchanged:.2%})")
    if not exchanged > 0:
        failures.append(f"np{np_}: nothing moved")
    elif drift > 0.05 * exchanged:
        failures.append(f"np{np_}: balance drift {drift / exchanged:.2%} > 5%")
    if max(abs(v - mass[0]) for v in mass) > 1e-12 * mass[0]:
        failures.append(f"np{np_}: mass changed")
if len(rows[1]) != len(rows[2]):
    failures.append(f"np1 has {len(rows[1])} rows, np2 {len(rows[2])}")
else:
    worst = 0.0
    for a, b in zip(rows[1], rows[2]):
        for k in ("kinetic_energy_J", "gravity_potential_J"):
            va, vb = float(a[k]), float(b[k])
            worst = max(worst, abs(va - vb) / max(abs(va), abs(vb), 1e-300) if k != "kinetic_energy_J" or max(abs(va), abs(vb)) > 0 else 0.0)
    print(f"np1 vs np2: largest relative difference {worst:.2e}")
    if worst > 1e-6:
        failures.append(f"np1 and np2 differ by {worst:.2e} > 1e-6")
if failures:
    print("FAIL:", "; ".join(failures))
    sys.exit(1)
print("gravity column: 1 passed, 0 failed")
