#!/usr/bin/env python3
"""The main job's input, shortened to its first 40 us, on 1 and on 2 ranks: it must run, close its energy balance
(backward Euler: heat input = enthalpy change), stay below 5000 K (evaporation bounds the surface temperature),
write the melt-pool metrics, and give the same metrics on both rank counts.
For a thermo-mechanical input (xml_inputs/examples/laser_track_melt.xml, the main job's successor), --thermal-only
takes out its Mechanics, Tractions and Stress Models lists, so that this checks its thermal part and metrics in
seconds: with the mechanics, 40 us are ~1,300 explicit steps per run, minutes each on 2 cores (docs/main_job.md).
--final-time T and --ranks N shorten differently and run on N ranks only (the melt track with its mechanics: a
few hundred explicit steps on 2 ranks check that the main job runs, melts and closes its heat balance).
usage: run_laser_example.py [--thermal-only] [--final-time T] [--ranks N] <example.xml> <hotm> <mpiexec> [mpi flags...]"""
import csv, os, re, subprocess, sys, tempfile

args = sys.argv[1:]
thermal_only, final_time, rank_counts = False, "4e-5", (1, 2)
while args and args[0].startswith("--"):
    if args[0] == "--thermal-only":
        thermal_only, args = True, args[1:]
    elif args[0] == "--final-time":
        final_time, args = args[1], args[2:]
    elif args[0] == "--ranks":
        rank_counts, args = (int(args[1]),), args[2:]
    else:
        sys.exit(f"run_laser_example.py: unknown option {args[0]}")
example, hotm, mpiexec, flags = args[0], args[1], args[2], args[3:]
text = open(example).read()
text, n = re.subn(r'(<Parameter name="Final Time" type="double" value=")[^"]*', r'\g<1>' + final_time, text)
assert n == 1, "the example has no Final Time to shorten"
if thermal_only:
    for name in ("Mechanics", "Tractions", "Stress Models"):
        text, n = re.subn(r'\n *<ParameterList name="' + name + r'">.*?\n  </ParameterList>', "", text, count=1, flags=re.S)
        assert n == 1, f"the example has no top-level {name} list to take out"
    text = re.sub(r'<Parameter name="Stress Model" type="string" value="[^"]*"/>', "", text)
# The copy runs elsewhere: relative file names (the material file) are resolved against the example's directory.
here = os.path.dirname(os.path.abspath(example))
text = re.sub(r'(<Parameter name="File" type="string" value=")([^"/][^"]*)',
              lambda m: m.group(1) + os.path.normpath(os.path.join(here, m.group(2))), text)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
    print(("ok   " if cond else "FAIL ") + what)


results = {}
with tempfile.TemporaryDirectory() as work:
    for np_ in rank_counts:
        xml = os.path.join(work, f"laser_np{np_}.xml")
        open(xml, "w").write(re.sub(r'(<Parameter name="Run Directory" type="string" value=")[^"]*', rf'\g<1>laser_np{np_}', text))
        cmd = [mpiexec, *flags, "-np", str(np_), hotm, xml]
        run = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        check(run.returncode == 0, f"np{np_}: exit code {run.returncode}")
        if run.returncode != 0:
            print(run.stdout[-3000:], run.stderr[-3000:])
            continue
        log = run.stdout
        m = re.search(r"melt pool: track of (\d+) sections \((\d+) in the mean\): width mean ([\d.]+) um, max ([\d.]+) um; "
                      r"depth .* mean ([\d.]+) um, max ([\d.]+) um", log)
        check(m is not None, f"np{np_}: the log has the melt-pool summary")
        r = re.search(r"melted-particle ratio ([\d.]+)", log)
        check(r is not None, f"np{np_}: the log has the melted-particle ratio")
        rows = list(csv.DictReader(open(os.path.join(work, f"laser_np{np_}", "time_history.csv"))))
        last = rows[-1]
        H0 = float(rows[0]["enthalpy_J"])
        dH, Q = float(last["enthalpy_J"]) - H0, float(last["heat_input_integral_J"])
        check(abs(dH - Q) <= 1e-9 * abs(Q), f"np{np_}: enthalpy change {dH:.9e} J = heat input {Q:.9e} J (1e-9)")
        Tmax = max(float(x["max_temperature_K"]) for x in rows)
        check(1883 < Tmax < 5000, f"np{np_}: hottest node {Tmax:.0f} K melts and stays below 5000 K")
        check(float(last["melt_pool_width_m"]) > 20e-6, f"np{np_}: a melt pool of width {float(last['melt_pool_width_m'])*1e6:.1f} um at the end")
        track = list(csv.DictReader(open(os.path.join(work, f"laser_np{np_}", "melt_pool_track.csv"))))
        check(len(track) >= 2, f"np{np_}: melt_pool_track.csv has {len(track)} sections")
        if m and r:
            results[np_] = [float(g) for g in m.groups()] + [float(r.group(1)), float(last["melt_pool_width_m"]), Tmax]
if 1 in results and 2 in results:
    a, b = results[1], results[2]
    same = all(abs(x - y) <= 1e-6 * max(abs(x), abs(y), 1e-30) for x, y in zip(a, b))
    check(same, f"1 and 2 ranks give the same metrics: {a} vs {b}")
print(f"laser example: {'0 failed' if not failures else str(len(failures)) + ' failed'}")
sys.exit(1 if failures else 0)
