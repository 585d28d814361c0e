#!/usr/bin/env python3
"""xml_inputs/examples/powder_bed_paper_4_2.xml through hotm-powder (the paper's sec. 4.2 bed, issue 18): exit 0;
particles.csv, particles.h5, particles.xmf and statistics.txt written; 312 particles; their mean diameter within
4 standard errors (4 x 4.8 um / sqrt(312) = 1.1 um) of the truncated Gaussian's mean 30 um (symmetric about it);
no pair overlapping by 1 % of the smaller radius; the XDMF view holding 312 points.
usage: run_paper_bed_example.py <hotm-powder executable> <input.xml>"""
import os
import re
import shutil
import subprocess
import sys
import tempfile


def main():
    exe, xml = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    work = tempfile.mkdtemp(prefix="hotm_paper_bed_")
    try:
        run = os.path.join(work, "run")
        r = subprocess.run([exe, "--run-directory", run, xml], cwd=work, capture_output=True, text=True, timeout=600)
        out = r.stdout + r.stderr
        problems = []
        if r.returncode != 0:
            problems.append(f"exit code {r.returncode}")
        for f in ("particles.csv", "particles.h5", "particles.xmf", "statistics.txt"):
            if not os.path.isfile(os.path.join(run, f)):
                problems.append(f"{f} not written")
        stats = open(os.path.join(run, "statistics.txt")).read() if os.path.isfile(os.path.join(run, "statistics.txt")) else ""
        m = re.search(r"^particles (\d+) ", stats, re.M)
        if not m or int(m.group(1)) != 312:
            problems.append("not 312 particles")
        d = re.search(r"mean ([0-9.]+) um", stats)
        if not d or abs(float(d.group(1)) - 30.0) > 1.1:
            problems.append("mean diameter not within 1.1 um of 30 um")
        o = re.search(r"largest overlap between particles: ([0-9.]+)%", stats)
        if not o or float(o.group(1)) >= 1.0:
            problems.append("an overlap of 1 % or more")
        xmf = open(os.path.join(run, "particles.xmf")).read() if os.path.isfile(os.path.join(run, "particles.xmf")) else ""
        if 'NumberOfElements="312"' not in xmf or "particles.h5:/spheres/center" not in xmf:
            problems.append("the XDMF view does not show the 312 spheres of particles.h5")
        if problems:
            print(out + stats)
            print("FAILED: " + "; ".join(problems))
            return 1
        print(f"paper sec. 4.2 bed: 312 particles, mean diameter {d.group(1)} um, largest overlap {o.group(1)}%")
        return 0
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    sys.exit(main())
