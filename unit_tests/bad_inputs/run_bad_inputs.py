#!/usr/bin/env python3
"""Runs hotm on every bad input of the corpus and checks that each one
  - exits with the expected non-zero code,
  - prints exactly one error message (one 'hotm:' line) and the whole message, that line and the indented
    lines after it (nothing else may follow but an MPI launcher's report), matches the .expect file's pattern
    line by line (each line a regular expression matching its whole
    line; @INPUT@, @DIR@, @DATA@, @WORK@ stand for the input, its directory, unit_tests/data, the run's cwd),
  - shows no crash, uncaught exception, stack trace or MPI abort,
  - writes nothing: the directory it runs in and the input's directory have the same entries with the same
    contents before and after: the user's directory existing_run/, a previous HOTM run previous_run/ (marker,
    fields, log), a HOTM run locked_run/ whose marker this script holds locked (a run in progress), a symlink
    link_run -> previous_run and a user's directory .blocked_run.hotm_new/, all placed beside it, are untouched;
  - a case whose .expect says "<code> writes <dir>" (a run that started and then stopped, exit 6) may create
    <dir> only, which must hold run.log ending in the message and the last good output (fields.xmf); stdout is
    then allowed (the run's status lines).
Cases run HOTM_BAD_INPUT_JOBS (default 3) at a time, each in its own scratch directory; the report is in order.
The plugin cases need HOTM_TEST_PLUGIN_DIR (the test plugins) and HOTM_LIBRARY (libhotm, copied for the
second-copy case); without them those cases fail.
usage: run_bad_inputs.py <hotm executable> <corpus dir> [launcher words...]   (e.g. mpirun -np 2)"""
import concurrent.futures
import fcntl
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


def prepare_work():
    """A scratch directory with what a bad input must leave alone; returns it and the open, locked marker of
    locked_run (closed, so unlocked, by the caller after the case)."""
    work = tempfile.mkdtemp(prefix="hotm_bad_")
    os.mkdir(os.path.join(work, "existing_run"))
    with open(os.path.join(work, "existing_run", "user_notes.txt"), "w") as f:
        f.write("a user's file\n")
    with open(os.path.join(work, "make_corpus.py"), "w") as f:
        f.write("a file, not a directory\n")
    for run in ("previous_run", "locked_run"):
        os.mkdir(os.path.join(work, run))
        for name, text in ((".hotm_run", "This directory was written by HOTM.\n"), ("run.log", "a previous run\n"),
                           ("fields.xmf", "<Xdmf/>\n")):
            with open(os.path.join(work, run, name), "w") as f:
                f.write(text)
    os.symlink("previous_run", os.path.join(work, "link_run"))
    os.makedirs(os.path.join(work, ".blocked_run.hotm_new", "user_data"))  # a user's directory where HOTM stages
    lock = open(os.path.join(work, "locked_run", ".hotm_run"))
    fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    return work, lock


def run_case(hotm, launcher, args, work, code, pattern, label, places, watched, writes=None):
    """Returns (passed, report text)."""
    dirs = [work] + [d for d in watched if d != work]
    before = snapshot(dirs)
    proc = subprocess.Popen(launcher + [hotm] + args, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)  # the launcher and every rank
        out, err = proc.communicate()
        return False, f"FAIL {label}: hung (killed after 300 s)"
    r = subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
    text = r.stdout + r.stderr
    problems = []
    if r.stdout.strip() and not writes:
        problems.append("printed to stdout before failing (an error must come before any work is reported)")
    if r.returncode != code:
        problems.append(f"exit code {r.returncode}, expected {code}")
    n_msgs = sum(1 for line in r.stderr.splitlines() if line.startswith("hotm:"))
    if n_msgs != 1:
        problems.append(f"{n_msgs} 'hotm:' error messages, expected exactly 1")
    problems += message_problems(r.stderr, pattern, dict(places, WORK=work, PARENT=os.path.dirname(work)), bool(launcher))
    for f in FORBIDDEN:
        if f in text:
            problems.append(f"output contains '{f}'")
    after = snapshot(dirs)
    if writes:
        # The run's own directory: the log ends in the message, the last good output is there.
        rd = os.path.join(work, writes)
        log = os.path.join(rd, "run.log")
        first = next((l for l in r.stderr.splitlines() if l.startswith("hotm:")), None)
        if not os.path.isfile(log) or first is None or first not in open(log).read():
            problems.append(f"{writes}/run.log is missing or does not hold the message")
        if not os.path.isfile(os.path.join(rd, "fields.xmf")):
            problems.append(f"{writes}/fields.xmf (the last good output) is missing")
        after = [e for e in after if not (e[0] == work and (e[1] == writes or e[1].startswith(writes + os.sep)))]
    if after != before:
        changed = sorted(set(after) ^ set(before))
        problems.append("something was written or changed: " + "; ".join(f"{d}/{p} ({k})" for d, p, k, _ in changed))
    status = "ok  " if not problems else "FAIL"
    lines = [f"{status} {label}: exit {r.returncode}"]
    if problems:
        lines.append("     " + "; ".join(problems))
        lines.append("     output was:\n" + "\n".join("       | " + l for l in text.splitlines()))
    return not problems, "\n".join(lines)


def corpus_case(hotm, launcher, corpus, data, name):
    with open(os.path.join(corpus, name + ".expect")) as f:
        head = f.readline().split()
        pattern = f.read().rstrip("\n")
    code = int(head[0])
    writes = head[2] if len(head) >= 3 and head[1] == "writes" else None
    work, lock = prepare_work()
    try:
        places = {"INPUT": os.path.join(corpus, name + ".xml"), "DIR": corpus, "DATA": data}
        return run_case(hotm, launcher, [places["INPUT"]], work, code, pattern, name, places, [corpus], writes)
    finally:
        lock.close()
        shutil.rmtree(work)


def cli_case(hotm, launcher, label, args, code, pattern, places, watched):
    work, lock = prepare_work()
    try:
        args = [a.replace("@WORK@", work) for a in args]
        return run_case(hotm, launcher, args, work, code, pattern, label, places, watched)
    finally:
        lock.close()
        shutil.rmtree(work)


def main():
    hotm, corpus = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    launcher = sys.argv[3:]
    data = os.path.normpath(os.path.join(corpus, "..", "data"))
    jobs = max(1, int(os.environ.get("HOTM_BAD_INPUT_JOBS", "3")))
    cases = sorted(f[:-4] for f in os.listdir(corpus) if f.endswith(".xml"))
    plugins = os.environ.get("HOTM_TEST_PLUGIN_DIR", "")
    libhotm = os.environ.get("HOTM_LIBRARY", "")
    scratch = tempfile.mkdtemp(prefix="hotm_bad_lib_")  # the copy of libhotm, outside the watched directories
    copy = os.path.join(scratch, os.path.basename(libhotm) if libhotm else "libhotm.so")
    if libhotm:
        shutil.copy(libhotm, copy)
    good_plugin = os.path.join(plugins, "libhotm_test_plugin.so")
    other_plugin = os.path.join(plugins, "libhotm_test_plugin_other_stamp.so")
    valid = os.path.join(corpus, "valid", "base.xml")  # valid up to the run directory (make_corpus.py writes it)
    one = os.path.join(corpus, "unknown_parameter.xml")  # a bad input: the plugin cases must reach its message
    unknown = ("hotm: input error in '@INPUT@'\n  list:      HOTM -> Time\n  parameter: Final Tme\n"
               "  problem:   unknown parameter \\(did you mean 'Final Time'\\?\\)\n  allowed:   the parameters 'Final Time', "
               "'Time Step', 'Maximum Steps', 'Adaptive', 'Maximum Temperature Change', 'Minimum Time Step', "
               "'Maximum Time Step', 'Growth Factor'")
    stamp = "[0-9a-f]{16}"
    # Command-line mistakes: (label, arguments, exit code, pattern, places, watched directories).
    cli = [
        ("missing_input_file", ["no_such_input.xml"], 2,
         "hotm: input error in 'no_such_input\\.xml'\n"
         "  problem:   cannot open the file \\(it does not exist or is not readable\\)\n"
         "  allowed:   the path of a readable XML input file", {}, []),
        ("unknown_option", ["--bogus"], 1, r"hotm: unknown option '--bogus' \(see hotm --help\)", {}, []),
        ("two_inputs", ["a.xml", "b.xml"], 1, r"hotm: more than one input file given \('a\.xml' and 'b\.xml'\)", {}, []),
        ("unknown_list_kind", ["--list-types", "Solvers"], 1,
         r"hotm: unknown module kind 'Solvers' for --list-types; the kinds are 'Geometry' \(list \"Geometry\"\), "
         r"'Material' \(list \"Materials\"\), .*, 'Output' \(list \"Output\"\)", {}, []),
        # Run directories named on the command line, with a valid input (valid/base.xml): the working directory,
        # one holding the input, an existing one spelt with a trailing '/', a previous run's symlink.
        ("cli_run_directory_dot", [valid, "--run-directory", "."], 5,
         "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n"
         "  problem:   the run directory '\\.' \\(@WORK@\\) is, or contains, the directory hotm runs in \\(@WORK@\\): "
         "replacing it would delete the files there\n"
         "  allowed:   a new directory below or beside the current directory, e\\.g\\. 'hotm_run'",
         {"INPUT": valid}, [corpus]),
        ("cli_run_directory_holds_input", [valid, "--run-directory", corpus], 5,
         "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n"
         "  problem:   the run directory '@DIR@' contains the input file \\(@INPUT@\\): replacing it would delete the input\n"
         "  allowed:   a directory that does not hold the input file, e\\.g\\. 'hotm_run' beside it",
         {"INPUT": valid, "DIR": corpus}, [corpus]),
        ("cli_run_directory_trailing_slash_exists", [valid, "--run-directory", "existing_run/"], 5,
         "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n"
         "  problem:   the run directory '@WORK@/existing_run' already exists\n"
         "  allowed:   a new directory, or set <Parameter name=\"Overwrite\" type=\"bool\" value=\"true\"/> in "
         "\"Output\" to replace a previous HOTM run", {"INPUT": valid}, [corpus]),
        ("cli_run_directory_symlink", [valid, "--run-directory", "link_run"], 5,
         "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n"
         "  problem:   '@WORK@/link_run' is a symbolic link\n"
         "  allowed:   the path of a directory itself, not of a link to one", {"INPUT": valid}, [corpus]),
        ("cli_run_directory_parent_of_cwd", [valid, "--run-directory", ".."], 5,
         "hotm: output error in '@INPUT@'\n  list:      HOTM -> Output\n  parameter: Run Directory\n"
         "  problem:   the run directory '\\.\\.' \\(@PARENT@\\) is, or contains, the directory hotm runs in \\(@WORK@\\): "
         "replacing it would delete the files there\n"
         "  allowed:   a new directory below or beside the current directory, e\\.g\\. 'hotm_run'",
         {"INPUT": valid}, [corpus]),
        # Plugins: another interface stamp, not a plugin, named twice (loaded once: the input's own error follows),
        # a second copy of libhotm.
        ("cli_plugin_other_stamp", ["--plugin", other_plugin, one], 4,
         "hotm: plugin error in 'command line'\n  list:      --plugin\n  parameter: @PLUGIN@\n"
         f"  problem:   plugin library '@PLUGIN@' was built against another HOTM interface \\(stamp 0123456789abcdef; "
         f"this HOTM has {stamp}\\): its modules would crash or compute with another data layout\n"
         f"  allowed:   a plugin built against this HOTM's installed headers \\(find_package\\(HOTM\\), interface stamp "
         f"{stamp}\\): rebuild it", {"PLUGIN": other_plugin}, [corpus]),
        ("cli_plugin_named_twice", ["--plugin", good_plugin, "--plugin", good_plugin, one], 2, unknown,
         {"INPUT": one}, [corpus]),
        ("cli_plugin_two_spellings", ["--plugin", good_plugin, "--plugin", os.path.join(plugins, ".", "libhotm_test_plugin.so"), one],
         2, unknown, {"INPUT": one}, [corpus]),
        ("cli_plugin_second_libhotm", ["--plugin", copy, one], 4,
         "hotm: plugin error in 'command line'\n  list:      --plugin\n  parameter: @COPY@\n"
         "  problem:   loading plugin library '@COPY@' brought a second copy of libhotm into the process "
         "\\(@COPY@, beside .+\\)\n"
         "  allowed:   a plugin linked against the libhotm of this hotm \\(the same installation\\)", {"COPY": copy}, [corpus]),
        ("cli_plugin_not_hotm", ["--plugin", "libz.so.1", one], 4,
         "hotm: plugin error in 'command line'\n  list:      --plugin\n  parameter: libz\\.so\\.1\n"
         "  problem:   '.+libz\\.so\\.1[.0-9]*' is not an HOTM plugin: it carries no HOTM interface stamp \\(HOTM_REGISTER records one\\)\n"
         "  allowed:   a library whose sources use HOTM_REGISTER\\(\\.\\.\\.\\) \\(docs/writing_a_plugin\\.md\\)", {}, [corpus]),
    ]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {}
        for name in cases:
            futures[name] = pool.submit(corpus_case, hotm, launcher, corpus, data, name)
        for label, args, code, pattern, places, watched in cli:
            if label.startswith("cli_plugin") and label != "cli_plugin_not_hotm" and not (plugins and libhotm):
                futures[label] = pool.submit(lambda l=label: (False, f"FAIL {l}: HOTM_TEST_PLUGIN_DIR / HOTM_LIBRARY not set"))
                continue
            futures[label] = pool.submit(cli_case, hotm, launcher, label, args, code, pattern, places, watched)
        for label, fut in futures.items():
            results[label] = fut.result()
            print(results[label][1], flush=True)
    shutil.rmtree(scratch)
    ok = sum(1 for g, _ in results.values() if g)
    fail = len(results) - ok
    print(f"{ok} passed, {fail} failed ({len(cases)} inputs, {len(cli)} command lines, {jobs} at a time)")
    return 0 if fail == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
