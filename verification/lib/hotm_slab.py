"""Case b (transient slab, Fourier series), shared by the fixed-surface-temperature and convection (Bi = 1) cases.
The half slab 0 < x < L is a column [0, W]^2 x [-L, 0] (W = {WIDTH * 1e6:g} um): its adiabatic bottom z = -L is the slab's mid-plane
x = 0 (symmetry), its top z = 0 the surface x = L."""

import math

import numpy as np

import hotm_analytic as A
from hotm_inputs import refinement_series
from hotm_column import column_input, material_xml, read_probes, top_convection_xml, top_dirichlet_xml

K, RHO, C = 20.0, 8000.0, 500.0
ALPHA = K / (RHO * C)
L = 100.0e-6                 # m, half thickness
T0, TS = 1000.0, 300.0       # K: initial, and surface (Dirichlet) or ambient (convection)
FO = (0.1, 0.5)              # Fourier numbers alpha t / L^2 compared
T_END = FO[-1] * L * L / ALPHA
H_COARSE = 10.0e-6
STEPS_COARSE = 50            # BDF2 steps to Fo = 0.5 at H_COARSE, proportional to 1 / h (Fo 0.1 = step / 5)
WIDTH = 40.0e-6              # m: fixed, so that the cross-section is refined too (a 4h-wide column keeps
                             # its lateral discretization error at every h: an error floor of 0.4% was measured)
PROBES = 21                  # on the axis, from just inside the mid-plane to just inside the surface


def resolutions(level):
    return refinement_series(H_COARSE, level)


def _steps(h):
    return 5 * int(round(STEPS_COARSE * H_COARSE / h / 5))  # a multiple of 5: Fo = 0.1 is a step


def _depths(h):
    e = 0.02 * h
    return np.linspace(e, L - e, PROBES)


def write_input(bc, bi, h, run_dir, path):
    loads = top_dirichlet_xml(TS, h) if bc == "dirichlet" else top_convection_xml(bi * K / L, TS)
    column_input(path, h=h, width=WIDTH, depth=L, material=material_xml(RHO, C, K), loads=loads, T0=T0,
                 final_time=T_END, steps=_steps(h), run_dir=run_dir, probe_depths=_depths(h))


def evaluate(bc, bi, run_dir, h):
    times, depth, vals = read_probes(run_dir)
    if not np.all(np.isfinite(vals)):
        raise RuntimeError("a probe has no value (NaN)")
    x = L - depth  # from the mid-plane
    theta = (vals - TS) / (T0 - TS)

    def exact(xx, t):
        return A.slab_dirichlet(xx, t, L, ALPHA) if bc == "dirichlet" else A.slab_convection(xx, t, L, ALPHA, bi)

    out = []
    for fo in FO:
        t = fo * L * L / ALPHA
        i = int(np.argmin(np.abs(times - t)))
        if abs(times[i] - t) > 1e-6 * t:
            raise RuntimeError(f"no probe output at Fo = {fo} (t = {t} s)")
        centre = int(np.argmin(x))
        ref_profile = np.asarray(exact(x, times[i]), dtype=float)
        # The order of the profile norm is asserted at Fo = 0.1; the centre point value's and, at Fo = 0.5 (errors
        # 0.01-0.1%, at the level of the mesh-to-mesh scatter of the unstructured meshes), both are only reported.
        order = 1.8 if fo == FO[0] else None
        q = dict(quantity=f"centre_theta_Fo{fo:g}", value=float(theta[i, centre]), reference=float(ref_profile[centre]),
                 tolerance=0.01, min_order=None)
        err = math.sqrt(float(np.mean((theta[i] - ref_profile) ** 2)) / float(np.mean(ref_profile ** 2)))
        q2 = dict(quantity=f"profile_l2_Fo{fo:g}", value=math.sqrt(float(np.mean(theta[i] ** 2))),
                  reference=math.sqrt(float(np.mean(ref_profile ** 2))), rel_error=err, tolerance=0.01, min_order=order)
        if fo == FO[-1]:
            xs = np.linspace(0.0, L, 200)
            q["profile"] = dict(x=x * 1e6, y=theta[i], x_ref=xs * 1e6, y_ref=np.asarray(exact(xs, times[i]), float),
                                xlabel="distance from the mid-plane (um)", ylabel="theta = (T - Ts) / (T0 - Ts)",
                                title=f"slab profile at Fo = {fo:g}", label="HOTM probes (LME field)",
                                label_ref="Fourier series")
        out += [q, q2]
    return out


def texts(bc, bi):
    how = ("its surface is held at Ts = %g K (\"Prescribed Temperature\")" % TS if bc == "dirichlet" else
           "its surface exchanges heat by convection with gas at %g K, h = Bi k / L (Bi = %g; \"Convection\" on the "
           "top face only)" % (TS, bi))
    d = f"""\
A slab -L < x < L (L = {L * 1e6:g} um) at T0 = {T0:g} K; from t = 0 {how}. By symmetry the half slab is simulated as
a column [0, W]^2 x [-L, 0] (W = {WIDTH * 1e6:g} um) (adiabatic mid-plane at the bottom). theta = (T - Ts) / (T0 - Ts) on the column's
axis (HOTM probes: the LME field) is compared with the Fourier series (`hotm_analytic.slab_{bc}`) at Fo =
{", ".join(f"{f:g}" for f in FO)}: at the mid-plane, and as an RMS over {PROBES} points across the half slab."""
    p = {"k, rho, c": f"{K:g} W/(m K), {RHO:g} kg/m^3, {C:g} J/(kg K) (alpha = {ALPHA:g} m^2/s)",
         "boundary": how, "time": f"to Fo = {FO[-1]:g} ({T_END * 1e3:g} ms), BDF2, {STEPS_COARSE} steps at h = "
         f"{H_COARSE * 1e6:g} um, proportional to 1 / h"}
    return d, p


JUSTIFICATION = """\
Tolerance 1% at the finest CI resolution h = 5 um (L / h = 20): measured errors there are 0.01-0.27% (both
boundary conditions, both Fourier numbers; the variationally consistent correction, the default). The order is
asserted (>= 1.8) on the RMS profile error at Fo = 0.1, measured 1.96 (Dirichlet) and 1.88 (convection) least
squares over 10/7.1/5 um. It is reported, not asserted, for the mid-plane point value at Fo = 0.1 (pairwise 2.04
then 1.34 (Dirichlet), 1.99 then 1.40 (convection): 1.69 and 1.70 least squares), and for both quantities at
Fo = 0.5, where the errors are 0.02-0.21% already at h = 10 um and move by the mesh-to-mesh scatter of the
unstructured Gmsh meshes (pairwise orders between -7.7 and 7.8). Before the integration correction the mid-plane value converged at 1.84
and the Fo = 0.5 errors were 10-50 times larger (0.2-0.5% at 5 um, stagnating); the correction removed that floor
but not the scatter of a single point value. The column's width is fixed (40 um): with a 4h-wide column (similar
meshes) the lateral LME discretization is never refined and an error floor of 0.4% at Fo = 0.5 was measured.
Before the top-face selection used a box (Dirichlet) and the projected area (convection), the edge nodes of the
top face, whose averaged normals are 45 degrees off, were left out: errors of 6-12% that did not converge."""
