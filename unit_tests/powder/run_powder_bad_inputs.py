#!/usr/bin/env python3
"""Runs hotm-powder on every bad input in unit_tests/bad_inputs/powder/ (written by make_corpus.py) with the checks
of run_bad_inputs.py (exit code, the one whole message, no crash, nothing written), reusing its run_case.
usage: run_powder_bad_inputs.py <hotm-powder executable> <corpus dir>"""
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bad_inputs"))
from run_bad_inputs import run_case  # noqa: E402


def main():
    exe, corpus = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    ok = fail = 0
    for name in sorted(f[:-4] for f in os.listdir(corpus) if f.endswith(".xml")):
        with open(os.path.join(corpus, name + ".expect")) as f:
            code = int(f.readline())
            pattern = f.read().rstrip("\n")
        work = tempfile.mkdtemp(prefix="hotm_powder_bad_")
        try:
            places = {"INPUT": os.path.join(corpus, name + ".xml"), "DIR": corpus}
            good = run_case(exe, [], [places["INPUT"]], work, code, pattern, name, places, [corpus])
        finally:
            shutil.rmtree(work)
        ok, fail = (ok + 1, fail) if good else (ok, fail + 1)
    print(f"{ok} passed, {fail} failed")
    return 0 if fail == 0 and ok > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
