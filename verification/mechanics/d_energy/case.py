"""Case d: the total energy of an undamped elastic vibration stays within 1% over 10,000 steps."""

import math

import numpy as np

import hotm_mechanics as hm

NAME = "d_energy"
LO, UP = [0.0, 0.0, 0.0], [4.0e-4, 3.0e-4, 2.0e-4]
ALPHA, T_REF, DT_HEAT = 1.0e-5, 293.15, 100.0
N_STEPS = 10000

DESCRIPTION = f"""\
The free block of case c at rest, vibrating from the uniform thermal pressure of T_ref + {DT_HEAT:g} K, for
{N_STEPS} steps (CFL 0.3) with no artificial viscosity (Thermo Elastic: no dissipation). The total energy
E_n = KE_n + W_n is constant. time_history.csv holds KE at the half steps (row n: v_n+1/2), so KE_n is taken as
the mean of rows n-1 and n (second order in dt); W_n is stored_energy_J.

- `energy_drift`: rel_error = max over steps |E_n - E_0| divided by the largest kinetic energy of the run (the
  energy that the vibration exchanges; E_0 = 0 since W = 0 at F = I). value and reference are both that largest
  kinetic energy (J): the scale, compared between rank counts."""

PARAMETERS = {"material": f"rho {hm.RHO:g}, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}, alpha {ALPHA:g} 1/K",
              "steps": f"{N_STEPS}", "h": "200, 141, 100 um (long: 70.7, 50 um)"}

JUSTIFICATION = """\
Tolerance 1% at the finest resolution: the issue's requirement. Central differences on a linear(ised) system
conserve a modified energy exactly; KE_n + W_n differs from it by O((omega dt)^2) per mode, bounded in time, so
the error should not grow with the number of steps, and, for the smooth low modes that a uniform eigenstress
excites (omega fixed, dt proportional to h), it falls like h^2. Asserted minimum order 1.5 (2 less 0.5 for the
high modes, whose omega dt does not fall with h). The CI resolutions are coarse so that 10,000 steps fit the CI
budget; the long level adds two finer ones."""


def resolutions(level):
    hs = [2.0e-4, 2.0e-4 / math.sqrt(2.0), 1.0e-4]
    return hs + ([1.0e-4 / math.sqrt(2.0), 5.0e-5] if level == "long" else [])


def write_input(h, run_dir, path):
    hm.box_input(path, run_dir, lower=LO, upper=UP, h=h, rho=hm.RHO, model=hm.elastic_model(ALPHA, T_REF),
                 initial_temperature=T_REF + DT_HEAT, final_time=1.0, max_steps=N_STEPS, comment="case d_energy")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    if int(th["step"][-1]) != N_STEPS:
        raise RuntimeError(f"the run took {int(th['step'][-1])} steps, {N_STEPS} were asked for")
    ke = hm.midpoint_kinetic_energy(th["kinetic_energy_J"])
    E = ke + th["stored_energy_J"]
    scale = float(np.max(th["kinetic_energy_J"]))
    err = float(np.max(np.abs(E - E[0]))) / scale
    profile = dict(x=th["step"], y=(E - E[0]) / scale, x_ref=th["step"], y_ref=np.zeros_like(E),
                   xlabel="step", ylabel="(E - E0) / max KE", title="energy balance", label="HOTM",
                   label_ref="exact: 0")
    return [dict(quantity="energy_drift", value=scale, reference=scale, rel_error=err,
                 tolerance=0.01, min_order=1.5, profile=profile)]
