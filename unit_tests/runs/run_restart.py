#!/usr/bin/env python3
"""Checkpoint/restart and signal tests (docs/restart.md). Each case compares a run that was stopped and continued
with `hotm --restart` against the same run done in one go:
  same     stopped by Maximum Steps (an allowed change), continued with the full input on the same ranks
           (mechanics: a coarse melting_block_slump, thermo-mechanical):
           every restart field of the final checkpoint (nodes, material points, surface nodes), the final
           snapshot and time_history.csv must be bit-identical;
  sigkill  (np 1) checkpoints every 5 steps, SIGKILL once one exists: the restart from it is bit-identical too;
  sigterm  SIGTERM to the hotm processes (what a batch system sends; with np 2 the ranks of mpirun): exit 7 (of
           mpirun too), the "interrupted at step N" line in run.log and on the screen, a checkpoint of step N, and
           a bit-identical continuation;
  mpirun   (np 2) SIGTERM to mpirun (Open MPI passes it on after odls_base_sigkill_timeout and exits 1 itself) and SIGUSR2
           to mpirun (forwarded at once: exit 7), each with the log line and the checkpoint (the restart from a
           checkpoint written on a signal is shown by the first);
  refuse   a changed solver tolerance and a directory without checkpoints: exit 2, the entry named, nothing written;
  ranks    (np 2) stopped on 1 rank, continued on 2: every temperature within the tolerance of docs/restart.md of
           the 2-rank run done in one go.
usage: run_restart.py <thermal|mechanics|contact> <np> <cases,...> <hotm> <source dir> [mpiexec and flags...]"""
import csv, os, re, shutil, signal, subprocess, struct, sys, tempfile, time

kind, np_, cases, hotm, src = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(","), sys.argv[4], sys.argv[5]
mpiexec = sys.argv[6:]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def cmd(n, args):
    return (mpiexec + ["-np", str(n)] if n > 1 else []) + [hotm] + args


if kind == "thermal":
    text = open(os.path.join(src, "unit_tests/runs/restart/laser_powder_coarse.xml")).read()
    text = text.replace("MATERIAL_FILE", os.path.join(src, "xml_inputs/materials/Ti-6Al-4V.xml"))
    stop_after = 12
elif kind == "contact":
    # Seizing contact (docs/contact.md): a hot block hits a cold one and sticks, 188 explicit steps with a
    # thermal step every 1 us; stopped after the first seizures, so the restart replays seized supports from the
    # saved contact_bodies.
    text = open(os.path.join(src, "unit_tests/runs/restart/contact_blocks.xml")).read()
    stop_after = 140  # the first seizure is at step 114
else:
    # xml_inputs/examples/melting_block_slump.xml, coarse (4 x 4 x 4 elements) and 20 us long: about 105 explicit
    # steps with the phase-aware stress model (internal variables with t_n copies), the corrected gradients and a
    # thermal step every 1 us; stopped at step 51, between two thermal steps.
    text = open(os.path.join(src, "xml_inputs/examples/melting_block_slump.xml")).read()
    text = text.replace('value="../materials/', 'value="' + os.path.join(src, "xml_inputs/materials") + "/")
    text = text.replace('name="Element Size" type="double" value="2.5e-5"', 'name="Element Size" type="double" value="5e-5"')
    text = text.replace('name="Final Time" type="double" value="8e-5"', 'name="Final Time" type="double" value="2e-5"')
    stop_after = 51


def variant(path, run_dir, max_steps=None, checkpoint_every=None):
    t = re.sub(r'(name="Run Directory" type="string" value=")[^"]*', r"\g<1>" + run_dir, text)
    if max_steps:
        t = t.replace('<Parameter name="Time Step"', f'<Parameter name="Maximum Steps" type="int" value="{max_steps}"/>'
                      '<Parameter name="Time Step"', 1)
    if checkpoint_every:
        t = t.replace("</ParameterList>\n</ParameterList>", "</ParameterList>\n<ParameterList name=\"Checkpoint\">"
                      f"<Parameter name=\"Step Interval\" type=\"int\" value=\"{checkpoint_every}\"/></ParameterList>\n</ParameterList>")
    open(path, "w").write(t)
    return path


def run(n, args, cwd, what):
    p = subprocess.run(cmd(n, args), cwd=cwd, capture_output=True, text=True, env=env)
    check(p.returncode == 0, f"{what}: exit code {p.returncode}")
    if p.returncode != 0:
        print(p.stdout[-2000:], p.stderr[-2000:])
    return p


def last_checkpoint(d):
    steps = [int(m.group(1)) for f in os.listdir(os.path.join(d, "checkpoints"))
             for m in [re.fullmatch(r"checkpoint_(\d+)\.h5", f)] if m]
    return max(steps) if steps else None


def xmf_groups(d):
    return re.findall(r'<Grid Name="(step_\d+)" GridType="Collection" CollectionType="Spatial">\s*<Time Value="([^"]+)"',
                      open(os.path.join(d, "fields.xmf")).read())


def identical(ref, d, what):
    """Every restart field of the final checkpoints, the final snapshot and the time history, bit for bit."""
    a, b = last_checkpoint(ref), last_checkpoint(d)
    check(a == b and a is not None, f"{what}: final checkpoint at step {b} (uninterrupted: {a})")
    if a != b or a is None:
        return
    for g in ("nodes", "material_points", "surface_nodes"):
        r = subprocess.run(["h5diff", f"{ref}/checkpoints/checkpoint_{a}.h5", f"{d}/checkpoints/checkpoint_{b}.h5",
                            "/" + g, "/" + g], capture_output=True, text=True)
        check(r.returncode == 0, f"{what}: checkpoint /{g}: every field bit-identical" + ("" if r.returncode == 0 else ": " + r.stdout[-400:]))
    ga, gb = xmf_groups(ref)[-1], xmf_groups(d)[-1]
    check(ga[1] == gb[1], f"{what}: final snapshot at t = {gb[1]} (uninterrupted {ga[1]})")
    r = subprocess.run(["h5diff", f"{ref}/fields.h5", f"{d}/fields.h5", "/" + ga[0], "/" + gb[0]], capture_output=True, text=True)
    check(r.returncode == 0, f"{what}: final snapshot /{gb[0]} bit-identical to /{ga[0]}")
    # Every snapshot of the uninterrupted run is there (the restarted run has the one written when it stopped too).
    times_b = [t for _, t in xmf_groups(d)]
    check(all(t in times_b for _, t in xmf_groups(ref)), f"{what}: every snapshot time of the uninterrupted run is in fields.xmf")
    same = open(f"{ref}/time_history.csv").read() == open(f"{d}/time_history.csv").read()
    check(same, f"{what}: time_history.csv identical")
    if os.path.exists(f"{ref}/probes.csv"):
        pa = [l for l in open(f"{ref}/probes.csv")]
        pb = [l for l in open(f"{d}/probes.csv")]
        check(all(l in pb for l in pa), f"{what}: every probe row of the uninterrupted run is in probes.csv")


def dataset(path, name):
    with tempfile.NamedTemporaryFile() as f:
        subprocess.run(["h5dump", "-d", name, "-b", "LE", "-o", f.name, path], check=True, capture_output=True)
        raw = open(f.name, "rb").read()
    return raw


def by_gid(path, group, field):
    gid = struct.unpack(f"<{len(dataset(path, group + '/global_id')) // 8}q", dataset(path, group + "/global_id"))
    raw = dataset(path, group + "/" + field)
    vals = struct.unpack(f"<{len(raw) // 8}d", raw)
    c = len(vals) // len(gid)
    return {g: vals[c * i:c * i + c] for i, g in enumerate(gid)}


def start(n, args, cwd, extra_env=None):
    return subprocess.Popen(cmd(n, args), cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=dict(env, **(extra_env or {})))


def wait_rows(d, rows, proc, limit=120):
    t0 = time.time()
    while time.time() - t0 < limit and proc.poll() is None:
        try:
            if sum(1 for _ in open(os.path.join(d, "time_history.csv"))) >= rows:
                return True
        except OSError:
            pass
        time.sleep(0.02)
    return False


def interrupted(d, out, what):
    m = re.search(r"interrupted at step (\d+), t = \S+ s \((SIG\w+)\): snapshot and checkpoint written; restart with: "
                  r"hotm --restart \S+", open(os.path.join(d, "run.log")).read())
    check(m is not None, f"{what}: run.log has the 'interrupted at step N ... restart with' line")
    check(m is not None and m.group(0) in out, f"{what}: the screen has it too")
    if m:
        check(last_checkpoint(d) == int(m.group(1)), f"{what}: checkpoint of step {m.group(1)} written")


with tempfile.TemporaryDirectory() as work:
    full = variant(os.path.join(work, "full.xml"), "ref")
    run(np_, [full], work, f"np{np_} uninterrupted")
    ref = os.path.join(work, "ref")
    if "same" in cases:
        run(np_, [variant(os.path.join(work, "part.xml"), "same", max_steps=stop_after)], work, f"np{np_} first part")
        run(np_, ["--restart", "same", full], work, f"np{np_} restart")
        identical(ref, os.path.join(work, "same"), f"np{np_} restart after Maximum Steps")
    if "sigkill" in cases:
        p = start(np_, [variant(os.path.join(work, "kill.xml"), "kill", checkpoint_every=5)], work)
        t0 = time.time()
        while p.poll() is None and (not os.path.isdir(f"{work}/kill/checkpoints") or (last_checkpoint(f"{work}/kill") or 0) < 10) \
                and time.time() - t0 < 120:
            time.sleep(0.01)
        killed = p.poll() is None
        p.kill()  # SIGKILL to the process this script started
        p.wait()
        check(killed, "SIGKILL: the run was still going when killed")
        print(f"     killed after checkpoint {last_checkpoint(f'{work}/kill')}")
        run(np_, ["--restart", "kill", full], work, f"np{np_} restart after SIGKILL")
        identical(ref, os.path.join(work, "kill"), f"np{np_} restart after SIGKILL")
    if "sigterm" in cases or "mpirun" in cases:
        targets = (["ranks"] if "sigterm" in cases else []) + (["mpirun-usr2", "mpirun-term"] if "mpirun" in cases else [])
        for target in targets:
            d = "term_" + target.replace("-", "_")
            # mpirun passes SIGTERM on after odls_base_sigkill_timeout and kills as long after: time for a step
            # and the checkpoint (docs/restart.md); that run is made long enough to be still going then.
            extra = {"OMPI_MCA_odls_base_sigkill_timeout": "3"} if target == "mpirun-term" else None
            xml = variant(os.path.join(work, d + ".xml"), d)
            if target != "ranks":
                t = open(xml).read()
                open(xml, "w").write(re.sub(r'(name="Final Time" type="double" value=")([^"]*)',
                                            lambda m: m.group(1) + repr(100 * float(m.group(2))), t))
            p = start(np_, [xml], work, extra)
            ok = wait_rows(os.path.join(work, d), 6, p)
            check(ok, f"{target}: the run was going when signalled")
            if np_ > 1 and target == "ranks":
                # What a batch system does: SIGTERM to every rank (the children of mpirun).
                for k in subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split():
                    os.kill(int(k), signal.SIGTERM)
            else:
                p.send_signal(signal.SIGUSR2 if target == "mpirun-usr2" else signal.SIGTERM)
            out = p.communicate()[0]
            expect = 1 if target == "mpirun-term" else 7  # Open MPI's mpirun exits 1 after a SIGTERM of its own
            check(p.returncode == expect, f"np{np_} {target}: exit code {p.returncode} (expected {expect})")
            if p.returncode != expect:
                print(out[-2000:])
            interrupted(os.path.join(work, d), out, f"np{np_} {target}")
            if target == "ranks":
                run(np_, ["--restart", d, full], work, f"np{np_} restart after {target}")
                identical(ref, os.path.join(work, d), f"np{np_} restart after {target}")
    if "refuse" in cases:
        # What a restart may not change is refused before anything is written (exit 2, the entry named).
        before = {f: open(os.path.join(ref, f), "rb").read() for f in ("time_history.csv", "run.log", "fields.xmf")}
        bad = os.path.join(work, "bad.xml")
        open(bad, "w").write(open(full).read().replace('<ParameterList name="Thermal Solver">',
                             '<ParameterList name="Thermal Solver"><Parameter name="Newton Tolerance" type="double" value="1e-9"/>', 1))
        p = subprocess.run(cmd(1, ["--restart", "ref", bad]), cwd=work, capture_output=True, text=True, env=env)
        check(p.returncode == 2 and "differs from the run being continued: HOTM -> Thermal Solver -> Newton Tolerance is 1e-09"
              in p.stderr, f"a changed Newton Tolerance is refused (exit {p.returncode}): {p.stderr.strip()[:160]}")
        os.makedirs(os.path.join(work, "empty"))
        p = subprocess.run(cmd(1, ["--restart", "empty", full]), cwd=work, capture_output=True, text=True, env=env)
        check(p.returncode == 2 and "no checkpoint in" in p.stderr, f"a directory without checkpoints is refused (exit {p.returncode})")
        check(all(open(os.path.join(ref, f), "rb").read() == b for f, b in before.items()), "the refused restarts wrote nothing")
    if "ranks" in cases:
        run(1, [variant(os.path.join(work, "r1.xml"), "ranks", max_steps=stop_after)], work, "np1 first part")
        run(np_, ["--restart", "ranks", full], work, f"np{np_} restart of the np1 run")
        a = last_checkpoint(ref)
        b = last_checkpoint(os.path.join(work, "ranks"))
        check(a == b, f"1 -> {np_} ranks: the same number of steps ({b}, uninterrupted {a})")
        if a == b:
            Ta = by_gid(f"{ref}/checkpoints/checkpoint_{a}.h5", "/nodes", "temperature")
            Tb = by_gid(f"{work}/ranks/checkpoints/checkpoint_{b}.h5", "/nodes", "temperature")
            diff = max(abs(Ta[g][0] - Tb[g][0]) for g in Ta)
            # docs/restart.md: accepted thermal steps x Newton Tolerance x Maximum Temperature Change (1e-8, 500 K).
            m = re.search(r"thermal: \S+, (\d+) steps", open(f"{ref}/run.log").read())
            tol = int(m.group(1)) * 1e-8 * 500
            check(diff <= tol, f"1 -> {np_} ranks: max |T - T_uninterrupted| = {diff:.3e} K <= {tol:.1e} K")
    if failures:
        keep = os.path.join(tempfile.gettempdir(), f"hotm_restart_{kind}_np{np_}_failed")
        shutil.rmtree(keep, ignore_errors=True)
        shutil.copytree(work, keep)
        print("runs kept in", keep)

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("all restart checks passed")
