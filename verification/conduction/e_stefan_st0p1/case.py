"""Case e, St = 0.1: one-phase Stefan melting with latent heat through the apparent heat capacity."""

import hotm_stefan

ST = 0.1
NAME = "e_stefan_st0p1"
DESCRIPTION, PARAMETERS = hotm_stefan.texts(ST)
JUSTIFICATION = hotm_stefan.JUSTIFICATION
resolutions = hotm_stefan.resolutions


def write_input(h, run_dir, path):
    hotm_stefan.write_input(ST, h, run_dir, path)


def evaluate(run_dir, h):
    return hotm_stefan.evaluate(ST, run_dir, h)
