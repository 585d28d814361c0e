"""Case d: the total energy of an undamped elastic vibration stays within 1% over 10,000 steps."""

import math

import numpy as np

import hotm_mechanics as hm

NAME = "d_energy"
L = 1.0e-3
G = 1500.0
N_STEPS = 10000

DESCRIPTION = f"""\
The column of case f, 2h wide (rollers on the sides, fixed base, free top, Thermo Elastic), under gravity {G:g}
m/s^2 switched on at t = 0, for {N_STEPS} steps at CFL 0.3 with no artificial viscosity: it vibrates about its
static state (mostly in its fundamental mode, about 53 L/h steps per period; the suddenly applied uniform load gives
mode n an energy falling like (2n - 1)^-4). Nothing dissipates, so E = KE + W + gravity potential is constant.
time_history.csv holds KE at the half steps (row n: v_n+1/2), so KE_n is the mean of rows n-1 and n (KE_0 = 0: the
column starts at rest); W_n is stored_energy_J and the potential gravity_potential_J (-sum_p m_p g . x_p).

- `energy_drift`: rel_error = max over the steps of |E_n - E_0| divided by the largest kinetic energy of the run
  (the energy the vibration exchanges). value and reference are both that largest kinetic energy (J), the scale,
  compared between rank counts."""

PARAMETERS = {"material": f"rho {hm.RHO:g}, K {hm.K_BULK:g} Pa, nu {hm.POISSON:g}", "gravity": f"{G:g} m/s^2",
              "steps": f"{N_STEPS}", "h": "L/2.83, L/4, L/5.66 (long: L/8, L/11.3)"}

JUSTIFICATION = """\
Tolerance 1% at the finest resolution: the issue's requirement. Central differences on a linear system conserve a
modified energy exactly; the measured KE_n + W_n differs from it by about (omega dt)^2 / 4 of the mode's energy,
bounded in time (it does not grow with the number of steps). For the fundamental, omega_1 dt = 2 pi x 0.3 h / (4 L)
= 0.167, 0.118, 0.083 at L/2.83, L/4, L/5.66, i.e. 0.70%, 0.35%, 0.17%; the higher modes carry (2n - 1)^-4 of the
energy. So 1% holds for a conservative scheme at every CI resolution, with the error falling like h^2; asserted
minimum order 1.5 (2 less 0.5 for the high modes, whose omega dt does not fall with h). The CI resolutions are coarse
because 10,000 steps dominate the suite's budget; the long level adds L/8 and L/11.3.

Rank agreement: tolerance N_steps x 5e-13 = 5e-9 relative, not the suite's 1e-10. On 1 and 2 ranks the gradient
correction's CG sums in different orders; its round-off, amplified by the condition of its operator, makes the
kinetic energy of the first step differ by 5e-13 relative between the rank counts (measured: 5.0e-13 at step 1 at
the finest CI resolution). Nothing damps an undamped vibration, so these differences are kept and add up, at most
linearly in the number of steps: N_steps x 5e-13. (Measured at the end: 1.0e-10 for the largest kinetic energy.)"""

RANK_AGREEMENT_TOLERANCE = N_STEPS * 5.0e-13


def resolutions(level):
    hs = [L / (2.0 * math.sqrt(2.0)), L / 4.0, L / (4.0 * math.sqrt(2.0))]
    return hs + ([L / 8.0, L / (8.0 * math.sqrt(2.0))] if level == "long" else [])


def write_input(h, run_dir, path):
    w = 2.0 * h
    lo, up = [0.0, 0.0, 0.0], [w, w, L]
    bcs = hm.roller_sides(lo, up, h) + [hm.face_bc("Base", lo, up, h, "-z", "xyz")]
    hm.box_input(path, run_dir, lower=lo, upper=up, h=h, rho=hm.RHO, model=hm.elastic_model(), bcs=bcs,
                 gravity=[0.0, 0.0, -G], final_time=1.0, max_steps=N_STEPS, comment="case d_energy")


def evaluate(run_dir, h):
    hm.check_ranks(run_dir)
    th = hm.history(run_dir)
    if int(th["step"][-1]) != N_STEPS:
        raise RuntimeError(f"the run took {int(th['step'][-1])} steps, {N_STEPS} were asked for")
    ke = hm.midpoint_kinetic_energy(th["kinetic_energy_J"])
    ke[0] = 0.0  # v_0 = 0 (row 0 holds v_1/2)
    E = ke + th["stored_energy_J"] + th["gravity_potential_J"]
    scale = float(np.max(th["kinetic_energy_J"]))
    err = float(np.max(np.abs(E - E[0]))) / scale
    profile = dict(x=th["step"], y=(E - E[0]) / scale, x_ref=th["step"], y_ref=np.zeros_like(E),
                   xlabel="step", ylabel="(E - E0) / max KE", title="energy balance", label="HOTM",
                   label_ref="exact: 0")
    return [dict(quantity="energy_drift", value=scale, reference=scale, rel_error=err,
                 tolerance=0.01, min_order=1.5, profile=profile)]
