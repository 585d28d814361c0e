"""Case b, dirichlet surface: the transient slab against its Fourier series."""

import hotm_slab

BC, BI = "dirichlet", None
NAME = "b_slab_dirichlet"
DESCRIPTION, PARAMETERS = hotm_slab.texts(BC, BI)
JUSTIFICATION = hotm_slab.JUSTIFICATION
resolutions = hotm_slab.resolutions


def write_input(h, run_dir, path):
    hotm_slab.write_input(BC, BI, h, run_dir, path)


def evaluate(run_dir, h):
    return hotm_slab.evaluate(BC, BI, run_dir, h)
