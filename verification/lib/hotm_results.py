"""Reading a HOTM run directory: the XDMF writer's HDF5 file and time_history.csv.

The XDMF writer (packages/hotm/src/io/Hotm_XdmfOutput.cpp) writes <run_dir>/<writer>.h5 with one group per
snapshot (/step_0, /step_1, ...), each holding the point sets `nodes` and `material_points` with the datasets
`global_id`, `position` (n x 3) and the fields (`temperature`, `volume`, `mass`, ...). The snapshot times are
only in <run_dir>/<writer>.xmf (`<Time Value=.../>`, in the order of the groups). Entries are written in rank
order, so every array is returned sorted by `global_id`: runs on different rank counts then compare entry by
entry.

Compare fields at MATERIAL POINTS: their temperature is the LME interpolation sum_a N_a(x_p) T_a; nodal values
are LME coefficients, not field values (except at convex-hull vertices).
"""

import csv
import os
import re
import xml.etree.ElementTree as ET

import numpy as np

__all__ = ["snapshots", "read_point_set", "read_material_points", "read_nodes", "read_time_history",
           "run_facts"]


def snapshots(run_dir, writer="fields"):
    """[(index, group, time)] of the writer's snapshots, in output order (from <writer>.xmf)."""
    path = os.path.join(run_dir, writer + ".xmf")
    root = ET.parse(path).getroot()
    out = []
    for grid in root.iter("Grid"):
        if grid.get("CollectionType") != "Spatial":
            continue
        time = grid.find("Time")
        out.append((len(out), grid.get("Name"), float(time.get("Value")) if time is not None else float("nan")))
    return out


def read_point_set(run_dir, point_set, snapshot=-1, writer="fields", fields=None):
    """The datasets of one point set ('nodes' or 'material_points') at one snapshot, sorted by global_id.

    snapshot: index into snapshots() (negative counts from the end). fields: names to read (default: all).
    Returns a dict name -> numpy array, plus 'time' (float, s) and 'snapshot' (the group name).
    """
    import h5py  # imported here so that the module loads without h5py for CSV-only use

    snaps = snapshots(run_dir, writer)
    if not snaps:
        raise RuntimeError(f"{run_dir}/{writer}.xmf lists no snapshot")
    idx, group, time = snaps[snapshot]
    with h5py.File(os.path.join(run_dir, writer + ".h5"), "r") as f:
        if group not in f or point_set not in f[group]:
            raise RuntimeError(f"{run_dir}/{writer}.h5 has no group /{group}/{point_set}")
        g = f[group][point_set]
        gid = np.asarray(g["global_id"][...], dtype=np.int64)
        order = np.argsort(gid, kind="stable")
        names = list(g.keys()) if fields is None else ["global_id", "position"] + [n for n in fields if n not in
                                                                                  ("global_id", "position")]
        out = {}
        for name in names:
            if name not in g:
                raise RuntimeError(f"{run_dir}/{writer}.h5:/{group}/{point_set} has no dataset '{name}' "
                                   f"(it has {', '.join(sorted(g.keys()))})")
            out[name] = np.asarray(g[name][...])[order]
    out["time"] = time
    out["snapshot"] = group
    return out


def read_material_points(run_dir, snapshot=-1, writer="fields", fields=None):
    """read_point_set(run_dir, 'material_points', ...)."""
    return read_point_set(run_dir, "material_points", snapshot, writer, fields)


def read_nodes(run_dir, snapshot=-1, writer="fields", fields=None):
    """read_point_set(run_dir, 'nodes', ...)."""
    return read_point_set(run_dir, "nodes", snapshot, writer, fields)


def read_time_history(run_dir):
    """time_history.csv as a dict column -> float array (step as int)."""
    with open(os.path.join(run_dir, "time_history.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise RuntimeError(f"{run_dir}/time_history.csv has no rows")
    out = {}
    for key in rows[0]:
        vals = [r[key] for r in rows]
        out[key] = np.array([int(v) for v in vals]) if key == "step" else np.array([float(v) for v in vals])
    return out


def run_facts(run_dir, writer="fields"):
    """Size of a finished run for the report: material points, nodes, steps, final time, MPI ranks."""
    facts = {}
    try:
        th = read_time_history(run_dir)
        facts["steps"] = int(th["step"][-1])
        facts["final_time"] = float(th["time_s"][-1])
    except Exception:  # noqa: BLE001 - facts are informative only
        pass
    try:
        with open(os.path.join(run_dir, "run.log")) as f:
            head = f.read(4000)
        m = re.search(r"on (\d+) MPI rank", head)
        if m:
            facts["ranks"] = int(m.group(1))
        m = re.search(r"mesh: (\d+) nodes, (\d+) material points", head)
        if m:
            facts["nodes"], facts["material_points"] = int(m.group(1)), int(m.group(2))
    except OSError:
        pass
    return facts
