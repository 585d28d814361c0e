#!/usr/bin/env python3
"""Runs hotm on every bad input of the corpus and checks that each one
  - exits with the expected non-zero code,
  - prints exactly one error message (one 'hotm:' line) and the whole message, that line and the indented
    lines after it (nothing else may follow but an MPI launcher's report), matches the .expect file's pattern
    line by line (each line a regular expression matching its whole
    line; @INPUT@, @DIR@, @DATA@, @WORK@ stand for the input, its directory, unit_tests/data, the run's cwd),
  - shows no crash, uncaught exception, stack trace or MPI abort,
  - writes nothing: the directory it runs in and the input's directory have the same entries with the same
    contents before and after (a pre-existing run directory and the user's file in it included).
usage: run_bad_inputs.py <hotm executable> <corpus dir> [launcher words...]   (e.g. mpirun -np 2)"""
import hashlib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

FORBIDDEN = ["terminate called", "Aborted", "Segmentation fault", "what():", "Traceback", "MPI_ABORT",
             "Stack trace", "core dumped", "Throw number", ".cpp:"]


def snapshot(dirs):
    """Every entry under the directories: (directory, relative path, kind, SHA-256 of a file's contents)."""
    out = []
    for d in dirs:
        for root, subdirs, files in os.walk(d):
            for n in subdirs + files:
                p = os.path.join(root, n)
                if os.path.islink(p):
                    kind, digest = "link", os.readlink(p)
                elif os.path.isfile(p):
                    with open(p, "rb") as f:
                        kind, digest = "file", hashlib.sha256(f.read()).hexdigest()
                else:
                    kind, digest = "dir", ""
                out.append((d, os.path.relpath(p, d), kind, digest))
    return sorted(out)


def message_problems(stderr, pattern, places, launched):
    """What is wrong with hotm's message (its 'hotm:' line and the indented lines after it) against the pattern,
    or []. Nothing may follow the message, except, under an MPI launcher, the launcher's own report (Open MPI
    prints a box of dashes about the non-zero exit)."""
    lines = stderr.rstrip("\n").splitlines()
    start = next((i for i, line in enumerate(lines) if line.startswith("hotm:")), None)
    if start is None:
        return ["no 'hotm:' message"]
    end = start + 1
    while end < len(lines) and lines[end].startswith("  "):
        end += 1
    got, rest = lines[start:end], lines[end:]
    if rest and not (launched and rest[0].startswith("-----")):
        return [f"text after the message: '{rest[0]}'"]
    want = pattern.split("\n")
    for key, value in places.items():
        want = [w.replace(f"@{key}@", re.escape(value)) for w in want]
    if len(got) != len(want):
        return [f"the message has {len(got)} lines, the pattern {len(want)}"]
    return [f"message line {k + 1} '{g}' does not match '{w}'" for k, (g, w) in enumerate(zip(got, want))
            if not re.fullmatch(w, g)]


def run_case(hotm, launcher, args, work, code, pattern, label, places, watched):
    dirs = [work] + [d for d in watched if d != work]
    before = snapshot(dirs)
    proc = subprocess.Popen(launcher + [hotm] + args, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)  # the launcher and every rank
        out, err = proc.communicate()
        print(f"FAIL {label}: hung (killed after 300 s)")
        return False
    r = subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
    text = r.stdout + r.stderr
    problems = []
    if r.stdout.strip():
        problems.append("printed to stdout before failing (an error must come before any work is reported)")
    if r.returncode != code:
        problems.append(f"exit code {r.returncode}, expected {code}")
    n_msgs = sum(1 for line in r.stderr.splitlines() if line.startswith("hotm:"))
    if n_msgs != 1:
        problems.append(f"{n_msgs} 'hotm:' error messages, expected exactly 1")
    problems += message_problems(r.stderr, pattern, dict(places, WORK=work), bool(launcher))
    for f in FORBIDDEN:
        if f in text:
            problems.append(f"output contains '{f}'")
    after = snapshot(dirs)
    if after != before:
        changed = sorted(set(after) ^ set(before))
        problems.append("something was written or changed: " + "; ".join(f"{d}/{p} ({k})" for d, p, k, _ in changed))
    status = "ok  " if not problems else "FAIL"
    print(f"{status} {label}: exit {r.returncode}")
    if problems:
        print("     " + "; ".join(problems))
        print("     output was:\n" + "\n".join("       | " + l for l in text.splitlines()))
    return not problems


def main():
    hotm, corpus = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    launcher = sys.argv[3:]
    data = os.path.normpath(os.path.join(corpus, "..", "data"))
    cases = sorted(f[:-4] for f in os.listdir(corpus) if f.endswith(".xml"))
    ok = fail = 0
    for name in cases:
        with open(os.path.join(corpus, name + ".expect")) as f:
            code = int(f.readline())
            pattern = f.read().rstrip("\n")
        work = tempfile.mkdtemp(prefix="hotm_bad_")
        try:
            os.mkdir(os.path.join(work, "existing_run"))
            with open(os.path.join(work, "existing_run", "user_notes.txt"), "w") as f:
                f.write("a user's file\n")
            with open(os.path.join(work, "make_corpus.py"), "w") as f:
                f.write("a file, not a directory\n")
            places = {"INPUT": os.path.join(corpus, name + ".xml"), "DIR": corpus, "DATA": data}
            good = run_case(hotm, launcher, [places["INPUT"]], work, code, pattern, name, places, [corpus])
        finally:
            shutil.rmtree(work)
        ok, fail = (ok + 1, fail) if good else (ok, fail + 1)
    # Command-line mistakes.
    for label, args, code, pattern in [
            ("missing_input_file", ["no_such_input.xml"], 2,
             "hotm: input error in 'no_such_input\\.xml'\n"
             "  problem:   cannot open the file \\(it does not exist or is not readable\\)\n"
             "  allowed:   the path of a readable XML input file"),
            ("unknown_option", ["--bogus"], 1, r"hotm: unknown option '--bogus' \(see hotm --help\)"),
            ("two_inputs", ["a.xml", "b.xml"], 1, r"hotm: more than one input file given \('a\.xml' and 'b\.xml'\)"),
            ("unknown_list_kind", ["--list-types", "Solvers"], 1,
             r"hotm: unknown module kind 'Solvers' for --list-types; the kinds are 'Geometry' \(list \"Geometry\"\), "
             r"'Material' \(list \"Materials\"\), .*, 'Output' \(list \"Output\"\)")]:
        work = tempfile.mkdtemp(prefix="hotm_bad_")
        try:
            good = run_case(hotm, launcher, args, work, code, pattern, label, {}, [])
        finally:
            shutil.rmtree(work)
        ok, fail = (ok + 1, fail) if good else (ok, fail + 1)
    print(f"{ok} passed, {fail} failed")
    return 0 if fail == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
