#!/usr/bin/env python3
"""Signals through the MPI launcher and two runs into one directory (docs/restart.md, docs/exit_codes.md).
  stop   SIGINT (np 1) and SIGTERM (np 2) to `hotm-mpirun` running a coarse laser-on-powder run: exit 7,
         the "interrupted at step N ... restart with" line last in run.log and on the screen, a checkpoint of
         step N, and output that reads back (fields.xmf well-formed, every HDF5 dataset it names present with
         the shape it states, the checkpoint readable). Plain mpirun exits 1 on a SIGTERM of its own (Open MPI);
         the wrapper turns it into the SIGUSR2 mpirun forwards at once.
  lock   run A is stopped (SIGSTOP) as soon as its staging directory appears, so during its set-up (no run.log
         yet); run B into the same Run Directory must then stop with exit 5 and the "another HOTM run" message
         before it meshes (no mesh line on its screen), and A, continued, must end with exit 0 and a readable run.
usage: run_stop_and_lock.py <stop|lock> <hotm> <hotm-mpirun> <source dir> [mpiexec and flags...]"""
import os, re, signal, subprocess, sys, tempfile, time
import xml.etree.ElementTree as ET

case, hotm, wrapper, src = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
mpiexec = sys.argv[5:]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", HOTM_MPIRUN=mpiexec[0])
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


text = open(os.path.join(src, "unit_tests/runs/restart/laser_powder_coarse.xml")).read()
text = text.replace("MATERIAL_FILE", os.path.join(src, "xml_inputs/materials/Ti-6Al-4V.xml"))


def variant(path, run_dir, final_factor=1.0):
    t = re.sub(r'(name="Run Directory" type="string" value=")[^"]*', r"\g<1>" + run_dir, text)
    t = re.sub(r'(name="Final Time" type="double" value=")([^"]*)', lambda m: m.group(1) + repr(final_factor * float(m.group(2))), t)
    open(path, "w").write(t)
    return path


def rows(d):
    try:
        return sum(1 for _ in open(os.path.join(d, "time_history.csv")))
    except OSError:
        return 0


def h5_datasets(path):
    """{dataset path: shape} of an HDF5 file, from h5ls (HDF5's own tool: no Python module needed)."""
    p = subprocess.run(["h5ls", "-r", path], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"h5ls {path}: {p.stderr.strip() or p.stdout.strip()}")
    out = {}
    for line in p.stdout.splitlines():
        m = re.match(r"(\S+)\s+Dataset \{([^}]*)\}", line)
        if m:
            out[m.group(1)] = tuple(int(x.split("/")[0]) for x in m.group(2).split(","))
    return out


def readable(d, what):
    """fields.xmf parses, every HDF5 item it names exists with the stated shape; the checkpoints open."""
    try:
        root = ET.parse(os.path.join(d, "fields.xmf")).getroot()
        items = [i for i in root.iter("DataItem") if i.get("Format") == "HDF"]
        have = h5_datasets(os.path.join(d, "fields.h5"))
        bad = []
        for i in items:
            name = i.text.strip().split(":", 1)[1]
            dims = tuple(int(x) for x in i.get("Dimensions").split())
            if have.get(name) != dims:
                bad.append(name)
        check(items and not bad, f"{what}: fields.xmf names {len(items)} HDF5 datasets, all present with their shapes"
              + (f" (bad: {bad[:3]})" if bad else ""))
    except Exception as e:  # a parse or HDF5 error is the failure reported
        check(False, f"{what}: output readable ({e})")
    cdir = os.path.join(d, "checkpoints")
    for c in sorted(os.listdir(cdir)) if os.path.isdir(cdir) else []:
        try:
            names = h5_datasets(os.path.join(cdir, c))
            check(any(n.startswith("/nodes/") for n in names) and any(n.startswith("/state/") for n in names),
                  f"{what}: checkpoint {c} opens with /nodes and /state")
        except Exception as e:
            check(False, f"{what}: checkpoint {c} readable ({e})")


with tempfile.TemporaryDirectory() as work:
    if case == "stop":
        for np_, sig in ((1, signal.SIGINT), (2, signal.SIGTERM)):
            name = f"stop_np{np_}_{sig.name}"
            d = os.path.join(work, name)
            xml = variant(os.path.join(work, name + ".xml"), name, final_factor=100.0)
            p = subprocess.Popen([wrapper] + mpiexec[1:] + ["-np", str(np_), hotm, xml], cwd=work, env=env,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            t0 = time.time()
            while p.poll() is None and rows(d) < 6 and time.time() - t0 < 180:
                time.sleep(0.02)
            check(p.poll() is None, f"{name}: the run was going when signalled (after {rows(d) - 1} history rows)")
            p.send_signal(sig)
            t1 = time.time()
            out = p.communicate(timeout=300)[0]
            print(f"     stopped {time.time() - t1:.1f} s after the signal")
            check(p.returncode == 7, f"{name}: hotm-mpirun exit code {p.returncode} (expected 7)")
            if p.returncode != 7:
                print(out[-3000:])
            log = open(os.path.join(d, "run.log")).read() if os.path.exists(os.path.join(d, "run.log")) else ""
            m = re.search(r"interrupted at step (\d+), t = \S+ s \((SIG\w+)\): snapshot and checkpoint written; "
                          r"restart with: hotm --restart \S+.*$", log.strip())
            check(m is not None, f"{name}: run.log ends in the 'interrupted at step N ... restart with' line")
            check(m is not None and m.group(0).split(" (under")[0] in out, f"{name}: the screen has it too")
            if m:
                check(os.path.exists(os.path.join(d, "checkpoints", f"checkpoint_{m.group(1)}.h5")),
                      f"{name}: checkpoint of step {m.group(1)} written")
            readable(d, name)
    elif case == "lock":
        a_xml = variant(os.path.join(work, "a.xml"), "shared")
        b_xml = variant(os.path.join(work, "b.xml"), "shared")
        staging = os.path.join(work, ".shared.hotm_new")
        a = subprocess.Popen([hotm, a_xml], cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        t0 = time.time()
        while a.poll() is None and not os.path.exists(os.path.join(staging, ".hotm_run")) and time.time() - t0 < 120:
            time.sleep(0.002)
        a.send_signal(signal.SIGSTOP)
        in_setup = a.poll() is None and not os.path.exists(os.path.join(staging, "run.log"))
        check(in_setup, "A holds its staged, locked run directory during its set-up (before run.log)")
        t1 = time.time()
        b = subprocess.run([hotm, b_xml], cwd=work, env=env, capture_output=True, text=True, timeout=120)
        tb = time.time() - t1
        check(b.returncode == 5, f"B into the same directory: exit code {b.returncode} (expected 5), after {tb:.2f} s")
        check(re.search(r"hotm: output error in '.*b\.xml'\n(  .*\n)*  problem: +'.*shared': another HOTM run is starting in it",
                        b.stderr) is not None, "B's message: output error, 'another HOTM run is starting in it'")
        check("mesh" not in b.stdout, "B stopped before meshing (no mesh line on its screen)")
        if b.returncode != 5:
            print(b.stdout[-2000:], b.stderr[-2000:])
        a.send_signal(signal.SIGCONT)
        out = a.communicate(timeout=300)[0]
        check(a.returncode == 0, f"A continued: exit code {a.returncode}")
        if a.returncode != 0:
            print(out[-2000:])
        check(not os.path.exists(staging), "A's staging directory is gone after its run")
        readable(os.path.join(work, "shared"), "A")

print("FAILED: " + "; ".join(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
