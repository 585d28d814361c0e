#!/usr/bin/env python3
"""The "Powder Bed" geometry's Generator path in one `hotm --check` (input powder_bed_generated_check.xml): the bed
is drawn, compacted by DEM and meshed. The output must show the 12 particles generated (with satellite and irregular
clumps), the DEM stopped at its target with the packing density in the layer within 0.01 of 0.35 (issue 18), every
particle its own body (bodies = particles + substrate), and nothing written.
usage: run_generated_bed_check.py <hotm executable> <input.xml>"""
import os
import re
import subprocess
import sys
import tempfile


def fail(msg, out):
    print(out)
    print("FAILED: " + msg)
    return 1


def main():
    exe, xml = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    work = tempfile.mkdtemp(prefix="hotm_generated_bed_")
    r = subprocess.run([exe, "--check", xml], cwd=work, capture_output=True, text=True, timeout=600)
    out = r.stdout + r.stderr
    if r.returncode != 0:
        return fail(f"exit code {r.returncode}", out)
    if "is valid; nothing written" not in out or os.listdir(work):
        return fail("--check did not say it wrote nothing, or wrote something", out)
    m = re.search(r"Powder Bed: (\d+) particles \((\d+) clumps, (\d+) hollow\) generated; (\d+) bodies expected \(particles \+ substrate\)"
                  r"(?:; of the clumps (\d+) satellite, (\d+) irregular)?", out)
    if not m:
        return fail("no Powder Bed line for a generated bed", out)
    particles, clumps = int(m.group(1)), int(m.group(2))
    satellites, irregular = int(m.group(5) or 0), int(m.group(6) or 0)
    if particles != 12:
        return fail(f"{particles} particles, not the 12 asked for", out)
    if satellites == 0 or irregular == 0 or satellites + irregular > clumps:
        return fail(f"satellites {satellites}, irregular {irregular} of {clumps} clumps", out)
    b = re.search(r"mesh: \d+ nodes, \d+ material points, (\d+) bodies", out)
    if not b or int(b.group(1)) != particles + 1:
        return fail("the mesh's bodies are not the particles + the substrate", out)
    g = re.search(r"generator: DEM target packing density reached after (\d+) steps .*?packing density ([0-9.]+) up "
                  r"to the bed top .*?, ([0-9.]+) in the layer of 4e-05 m", out)
    if not g:
        return fail("no generator line with the DEM stopping at its target", out)
    density = float(g.group(3))
    if abs(density - 0.35) > 0.01:
        return fail(f"packing density {density} in the layer, not within 0.01 of 0.35", out)
    print(f"generated bed: {particles} particles ({satellites} satellite, {irregular} irregular), {int(b.group(1))} "
          f"bodies, DEM {g.group(1)} steps, packing {density} in the 40 um layer")
    return 0


if __name__ == "__main__":
    sys.exit(main())
