#!/usr/bin/env python3
"""The plugin interface stamp (hotm --version) must be the SHA-256 of the headers listed in
packages/hotm/interface_headers.txt, as CMake computes it, and the list must hold every HOTM header that the
module base headers include (directly or not): a change to any header a plugin's modules compile against then
changes the stamp, and the loader refuses plugins built before it (exit 4).
usage: check_interface_stamp.py <hotm executable> <packages/hotm>"""
import hashlib
import os
import re
import subprocess
import sys

hotm, pkg = sys.argv[1], sys.argv[2]
src = os.path.join(pkg, "src")
listed = [l.strip() for l in open(os.path.join(pkg, "interface_headers.txt")) if l.strip() and not l.startswith("#")]
problems = []
# The include closure of the module base classes' headers.
roots = ["core/Hotm_Registry.hpp", "boundary/Hotm_HeatFlux.hpp", "boundary/Hotm_Traction.hpp",
         "materials/Hotm_Material.hpp", "materials/Hotm_StressModel.hpp", "mesh/Hotm_GeometrySource.hpp",
         "io/Hotm_Output.hpp"]
seen, todo = set(), list(roots)
while todo:
    h = todo.pop()
    if h in seen:
        continue
    seen.add(h)
    for inc in re.findall(r'#include "([^"]+)"', open(os.path.join(src, h)).read()):
        if os.path.exists(os.path.join(src, inc)):
            todo.append(inc)
for h in sorted(seen - set(listed)):
    problems.append(f"{h} is included by an interface header but is not in interface_headers.txt")
text = "".join(f"{h}:{open(os.path.join(src, h), 'rb').read().hex()};" for h in listed)
want = hashlib.sha256(text.encode()).hexdigest()[:16]
out = subprocess.run([hotm, "--version"], capture_output=True, text=True).stdout
m = re.search(r"plugin interface ([0-9a-f]{16})", out)
if not m:
    problems.append(f"hotm --version prints no interface stamp: {out!r}")
elif m.group(1) != want:
    problems.append(f"the built stamp {m.group(1)} is not the hash of the headers now ({want}): rebuild (cmake re-runs)")
print(f"{len(listed)} interface headers, closure {len(seen)}, stamp {want}")
for p in problems:
    print("FAIL", p)
sys.exit(1 if problems else 0)
