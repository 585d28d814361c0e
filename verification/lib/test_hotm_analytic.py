#!/usr/bin/env python3
"""Self-test of hotm_analytic: reference numbers of verification_formulas.md sec. 3 (asserted to
their printed digits) plus independent consistency checks.  Run:  python3 test_hotm_analytic.py
"""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hotm_analytic as ha  # noqa: E402

# reference property set of sec. 3 (steel-like)
K, RHO, C = 20.0, 8000.0, 500.0
ALPHA = K / (RHO * C)  # 5e-6


def gl(a, b, n):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (a + b) + 0.5 * (b - a) * x, 0.5 * (b - a) * w


def composite_gl(f, a, b, npanel, n=20):
    """Independent plain composite Gauss-Legendre (no adaptivity)."""
    edges = np.linspace(a, b, npanel + 1)
    tot = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        x, w = gl(lo, hi, n)
        tot = tot + f(x) @ w
    return tot


class Printed(unittest.TestCase):
    """assertPrinted(value, '398.942'): value rounds to the printed digits."""

    def assertPrinted(self, value, printed, msg=None):
        s = printed.replace(" ", "")
        dec = len(s.split(".")[1]) if "." in s else 0
        ref = float(s)
        self.assertLessEqual(abs(value - ref), 0.5 * 10.0 ** (-dec) * (1 + 1e-9),
                             msg or "%r does not round to %s" % (value, printed))


# ---------------------------------------------------------------------------
class TestSemiInfinite(Printed):
    def test_ierfc(self):
        self.assertAlmostEqual(ha.ierfc(0.0), 1.0 / math.sqrt(math.pi), places=15)
        # ierfc(z) = int_z^inf erfc(s) ds, checked by quadrature of math.erfc
        erfc = np.vectorize(math.erfc)
        for z in (0.3, 1.0, 1.9, 2.1, 3.5, 6.0):
            ref = composite_gl(erfc, z, z + 12.0, 60)
            self.assertLess(abs(ha.ierfc(z) - ref) / ref, 1e-12, z)
        # continued-fraction branch vs direct formula where the latter is still accurate
        for z in (2.0, 2.5, 3.0):
            direct = math.exp(-z * z) / math.sqrt(math.pi) - z * math.erfc(z)
            self.assertLess(abs(ha.ierfc(z) / direct - 1), 1e-12)
        # deep tail keeps relative accuracy: ierfc(z) ~ e^{-z^2}/(2 sqrt(pi) z^2)(1 - 3/(2z^2) + 15/(4z^4))
        z = 20.0
        asym = math.exp(-z * z) / (2 * math.sqrt(math.pi) * z * z) * (1 - 1.5 / z**2 + 3.75 / z**4 - 13.125 / z**6
                                                                      + 59.0625 / z**8 - 324.84375 / z**10)
        self.assertLess(abs(ha.ierfc(z) / asym - 1), 2e-12)
        self.assertEqual(np.shape(ha.ierfc(np.zeros((3, 2)))), (3, 2))

    def test_flux_reference_numbers(self):
        x = np.array([0.0, 10e-6, 50e-6, 100e-6])
        dT = ha.semi_infinite_flux(x, 1e-3, 1e8, K, ALPHA)
        for v, p in zip(dT, ["398.942", "350.935", "197.797"]):
            self.assertPrinted(v, p)
        # the reference prints 83.316; the exact value is 83.3154706 (mpmath, 30 digits), i.e. 83.315:
        # the reference's last digit is off by one unit
        self.assertPrinted(dT[3], "83.3154706")
        self.assertLessEqual(abs(dT[3] - 83.316), 1e-3)
        self.assertAlmostEqual(dT[0], 2 * 1e8 * math.sqrt(ALPHA * 1e-3 / math.pi) / K, places=9)
        th = ha.semi_infinite_step(np.array([10e-6, 50e-6]), 1e-3, ALPHA)
        self.assertPrinted(th[0], "0.920344")
        self.assertPrinted(th[1], "0.617075")

    def test_finite_depth(self):
        q, D = 1e8, 60e-6
        xg, wg = gl(0.0, D, 40)
        for t in (1e-5, 3e-4, 7e-4, 1e-3, 5e-3):
            dT = ha.semi_infinite_flux(xg, t, q, K, ALPHA, depth=D)
            energy = RHO * C * dT @ wg
            self.assertLess(abs(energy / (q * t) - 1), 1e-10, t)
            # image sum and cosine series agree
            a = ha.semi_infinite_flux(xg, t, q, K, ALPHA, depth=D, method="images")
            b = ha.semi_infinite_flux(xg, t, q, K, ALPHA, depth=D, method="fourier")
            self.assertLess(np.max(np.abs(a - b)) / np.max(b), 1e-12, t)   # series: abs. accuracy
        # adiabatic back face: zero gradient at x = D
        t, hx = 4e-4, 1e-9
        g = (ha.semi_infinite_flux(D, t, q, K, ALPHA, depth=D)
             - ha.semi_infinite_flux(D - hx, t, q, K, ALPHA, depth=D)) / hx
        g0 = (ha.semi_infinite_flux(hx, t, q, K, ALPHA, depth=D)
              - ha.semi_infinite_flux(0.0, t, q, K, ALPHA, depth=D)) / hx
        self.assertLess(abs(g), 1e-5 * abs(g0))
        self.assertAlmostEqual(-K * g0 / q, 1.0, places=4)   # surface flux = q
        # thick slab = semi-infinite
        x = np.array([0.0, 20e-6, 80e-6])
        np.testing.assert_allclose(ha.semi_infinite_flux(x, 1e-3, q, K, ALPHA, depth=5e-3),
                                   ha.semi_infinite_flux(x, 1e-3, q, K, ALPHA), rtol=1e-13)


# ---------------------------------------------------------------------------
class TestSlab(Printed):
    def test_dirichlet_centre(self):
        for Fo, p in ((0.05, "0.996869"), (0.1, "0.949305"), (0.5, "0.370777")):
            self.assertPrinted(ha.slab_dirichlet(0.0, Fo * 1e-4 / ALPHA, 1e-2, ALPHA), p)

    def test_dirichlet_forms_agree(self):
        x = np.linspace(-1, 1, 21)
        for Fo in (0.02, 0.1, 0.24, 0.3, 1.0):
            a = ha._slab_dirichlet_fourier(x, Fo, 1.0)
            b = ha._slab_dirichlet_images(x, Fo, 1.0, 1.0)
            self.assertLess(np.max(np.abs(a - b)), 1e-14, Fo)
        # very small Fo: the surface layer is the semi-infinite erfc solution
        Fo = 1e-6
        xs = 1.0 - np.array([0.0, 1e-3, 3e-3])
        np.testing.assert_allclose(ha.slab_dirichlet(xs, Fo, 1.0, 1.0),
                                   1.0 - ha.semi_infinite_step(1.0 - xs, Fo, 1.0), atol=1e-15)
        self.assertEqual(float(ha.slab_dirichlet(0.0, Fo, 1.0, 1.0)), 1.0)

    def test_roots_table(self):
        table = {0.01: ("0.09983", "1.00166", "3.14477", "-0.00202"),
                 0.1: ("0.31105", "1.01609", "3.17310", "-0.01966"),
                 1.0: ("0.86033", "1.11913", "3.42562", "-0.15169"),
                 10.0: ("1.42887", "1.26196", "4.30580", "-0.39343"),
                 100.0: ("1.55525", "1.27309", "4.66577", "-0.42396")}
        for Bi, (z1, c1, z2, c2) in table.items():
            z, Cn = ha.slab_convection_coefficients(Bi, 2)
            self.assertPrinted(z[0], z1)
            self.assertPrinted(Cn[0], c1)
            self.assertPrinted(z[1], z2)
            self.assertPrinted(Cn[1], c2)
        # Incropera Table 5.1 values quoted in the reference
        for Bi, zz, cc in ((0.1, 0.3111, 1.0161), (1.0, 0.8603, 1.1191), (10.0, 1.4289, 1.2620)):
            z, Cn = ha.slab_convection_coefficients(Bi, 1)
            self.assertPrinted(z[0], "%.4f" % zz)
            self.assertPrinted(Cn[0], "%.4f" % cc)

    def test_roots_properties(self):
        for Bi in (1e-6, 0.3, 7.0, 1e4):
            z = ha.slab_convection_roots(Bi, 500)
            n = np.arange(500)
            self.assertTrue(np.all((z > n * np.pi) & (z < (n + 0.5) * np.pi)))
            res = z * np.sin(z) - Bi * np.cos(z)
            dres = np.sin(z) + z * np.cos(z) + Bi * np.sin(z)
            # root error |f/f'| within a few ulp of zeta
            self.assertLess(np.max(np.abs(res / dres) / z), 8 * np.finfo(float).eps)
        np.testing.assert_allclose(ha.slab_convection_roots(0.0, 3), [0, np.pi, 2 * np.pi])

    def test_convection_limits(self):
        x = np.linspace(-1, 1, 11)
        # Bi -> inf reproduces the Dirichlet slab
        for Fo in (0.05, 0.5):
            np.testing.assert_allclose(ha.slab_convection(x, Fo, 1.0, 1.0, 1e9),
                                       ha.slab_dirichlet(x, Fo, 1.0, 1.0), atol=2e-8)
        # series sums to 1 inside at Fo -> 0 (initial condition) and decays like C1 exp(-z1^2 Fo)
        self.assertLess(abs(ha.slab_convection(0.3, 1e-7, 1.0, 1.0, 2.0) - 1.0), 1e-12)
        z, Cn = ha.slab_convection_coefficients(1.0, 1)
        self.assertLess(abs(ha.slab_convection(0.0, 5.0, 1.0, 1.0, 1.0) / (Cn[0] * np.exp(-z[0] ** 2 * 5.0)) - 1),
                        1e-12)
        # small Fo: surface layer = semi-infinite solid with convection (C&J sec. 2.7)
        Bi, Fo = 3.0, 1e-4
        X = np.array([0.0, 0.005, 0.02])                  # distance from the surface x = L = 1
        H = Bi
        s = math.sqrt(Fo)
        erfc = np.vectorize(math.erfc)
        semi = erfc(X / (2 * s)) - np.exp(H * X + H * H * Fo) * erfc(X / (2 * s) + H * s)
        np.testing.assert_allclose(ha.slab_convection(1.0 - X, Fo, 1.0, 1.0, Bi), 1.0 - semi, atol=1e-13)


# ---------------------------------------------------------------------------
P_G, A_G = 100.0, 50e-6


class TestStationaryGaussian(Printed):
    def test_centre_closed_form(self):
        for t, p in ((1e-5, "4950.19"), (1e-4, "13104.97"), (1e-3, "22106.45")):
            v = ha.gaussian_centre_semi_infinite(t, P_G, A_G, K, ALPHA)
            self.assertPrinted(v, p)
            q = ha.gaussian_stationary(0.0, 0.0, t, P_G, A_G, K, RHO, C)
            self.assertLess(abs(q / v - 1), 1e-10)      # quadrature = closed form
        self.assertPrinted(ha.gaussian_centre_semi_infinite(np.inf, P_G, A_G, K, ALPHA), "28209.48")
        self.assertPrinted(ha.gaussian_stationary(0.0, 0.0, np.inf, P_G, A_G, K, RHO, C), "28209.48")
        self.assertAlmostEqual(ha.gaussian_centre_semi_infinite(np.inf, P_G, A_G, K, ALPHA) * K * A_G / P_G,
                               1 / (2 * math.sqrt(math.pi)), places=14)

    def test_off_centre(self):
        v = ha.gaussian_stationary(np.array([A_G, 0.0]), np.array([0.0, A_G]), 1e-3, P_G, A_G, K, RHO, C)
        self.assertPrinted(v[0], "12315.15")
        self.assertPrinted(v[1], "6196.36")
        # independent: plain composite GL of the tau integral in s = sqrt(4 alpha tau)
        q0 = P_G / (math.pi * A_G ** 2)
        S = math.sqrt(4 * ALPHA * 1e-3)
        for r, z, ref in ((A_G, 0.0, v[0]), (0.0, A_G, v[1]), (2 * A_G, 0.5 * A_G, None)):
            f = lambda s: np.exp(-r * r / (A_G ** 2 + s * s) - z * z / np.maximum(s * s, 1e-300)) / (A_G ** 2 + s * s)
            ind = q0 * A_G ** 2 / (K * math.sqrt(math.pi)) * composite_gl(f, 0.0, S, 200)
            val = ha.gaussian_stationary(r, z, 1e-3, P_G, A_G, K, RHO, C)
            self.assertLess(abs(val / ind - 1), 1e-10)

    def test_box_large_equals_semi_infinite(self):
        big = (1e-2, 1e-2, 1e-2)
        x = np.array([0.0, A_G, 0.0, 30e-6])
        y = np.array([0.0, 0.0, 0.0, 40e-6])
        z = np.array([0.0, 0.0, -A_G, -20e-6])
        vb = ha.gaussian_stationary_box(x, y, z, 1e-3, P_G, A_G, K, RHO, C, big)
        vs = ha.gaussian_stationary(np.hypot(x, y), z, 1e-3, P_G, A_G, K, RHO, C)
        np.testing.assert_allclose(vb, vs, rtol=1e-9)
        self.assertPrinted(vb[1], "12315.15")
        self.assertPrinted(vb[2], "6196.36")
        # dict form and None = unbounded
        vd = ha.gaussian_stationary_box(x, y, z, 1e-3, P_G, A_G, K, RHO, C, {"Lx": None, "Ly": 1e-2, "Lz": None})
        np.testing.assert_allclose(vd, vs, rtol=1e-9)

    def test_box_energy_and_images(self):
        box = (200e-6, 100e-6, 100e-6)
        t = 2e-3
        X, WX = gl(0, box[0], 16)
        Y, WY = gl(0, box[1], 10)
        Z, WZ = gl(-box[2], 0, 10)
        XX, YY, ZZ = np.meshgrid(X, Y, Z, indexing="ij")
        W = WX[:, None, None] * WY[None, :, None] * WZ[None, None, :]
        T = ha.gaussian_stationary_box(XX, YY, ZZ, t, P_G, A_G, K, RHO, C, box)
        E = RHO * C * np.sum(T * W)
        self.assertLess(abs(E / (P_G * t / 4) - 1), 1e-9)   # quarter domain receives P/4
        # adiabatic faces: zero normal gradient at x = Lx, y = Ly, z = -Lz
        h = 1e-8
        for p, dp in (((box[0], 30e-6, -20e-6), (-h, 0, 0)), ((50e-6, box[1], -20e-6), (0, -h, 0)),
                      ((50e-6, 30e-6, -box[2]), (0, 0, h))):
            a = ha.gaussian_stationary_box(*p, t, P_G, A_G, K, RHO, C, box)
            b = ha.gaussian_stationary_box(*(np.add(p, dp)), t, P_G, A_G, K, RHO, C, box)
            b2 = ha.gaussian_stationary_box(*(np.add(p, 2 * np.array(dp))), t, P_G, A_G, K, RHO, C, box)
            grad0 = (-3 * a + 4 * b - b2) / (2 * h)          # one-sided 2nd order
            gscale = (a - ha.gaussian_stationary_box(*(np.add(p, 1000 * np.array(dp))), t, P_G, A_G, K,
                                                     RHO, C, box)) / (1000 * h)
            self.assertLess(abs(grad0), 1e-4 * abs(gscale) + 1e-3)


# ---------------------------------------------------------------------------
SIG = 25e-6


def brute_moving(x, y, z, t, P, sig, v, xs, box, t_on, nimg=12, npanel=300):
    """Independent oracle: explicit image sums and plain composite GL in u = sqrt(tau)."""
    x0, x1, Ly, Lz = box
    T = t - t_on
    xc_now = xs + v * T
    Px = 2 * (x1 - x0)

    def N(u, var):
        return np.exp(-u * u / (2 * var)) / np.sqrt(2 * np.pi * var)

    def f(u):
        tau = u * u
        var = sig ** 2 + 2 * ALPHA * tau
        xc = xc_now - v * tau
        ms = np.arange(-nimg, nimg + 1)[:, None]
        Sx = (N(x - xc - ms * Px, var) + N(x - (2 * x0 - xc) - ms * Px, var)).sum(0)
        Sy = N(y - 2 * ms * Ly, var).sum(0)
        Sz = 2 * N(z - 2 * ms * Lz, 2 * ALPHA * tau).sum(0)
        return Sx * Sy * Sz * 2 * u
    return P / (RHO * C) * composite_gl(f, 0.0, math.sqrt(T), npanel)


class TestMovingGaussian(Printed):
    def test_box_vs_explicit_images(self):
        box = (0.0, 300e-6, 80e-6, 60e-6)
        v, xs, t, ton = 0.3, 40e-6, 1.2e-3, 0.2e-3
        pts = np.array([[xs + v * (t - ton), 0, 0], [100e-6, 20e-6, -10e-6], [290e-6, 70e-6, -55e-6],
                        [0.0, 0.0, 0.0], [200e-6, 0.0, -30e-6]])
        m = ha.moving_gaussian_box(pts[:, 0], pts[:, 1], pts[:, 2], t, 100.0, SIG, v, xs, K, RHO, C, box, t_on=ton)
        b = np.array([brute_moving(*p, t, 100.0, SIG, v, xs, box, ton) for p in pts])
        np.testing.assert_allclose(m, b, rtol=1e-8)
        # dict box form gives the same
        md = ha.moving_gaussian_box(pts[:, 0], pts[:, 1], pts[:, 2], t, 100.0, SIG, v, xs, K, RHO, C,
                                    {"x0": 0.0, "x1": 300e-6, "Ly": 80e-6, "Lz": 60e-6}, t_on=ton)
        np.testing.assert_allclose(md, m, rtol=1e-13)
        # before switch-on: zero
        self.assertEqual(float(ha.moving_gaussian_box(0.0, 0.0, 0.0, 0.1e-3, 100.0, SIG, v, xs, K, RHO, C,
                                                      box, t_on=ton)), 0.0)

    def test_box_energy(self):
        box = (0.0, 200e-6, 100e-6, 100e-6)
        t = 2e-3
        X, WX = gl(box[0], box[1], 16)
        Y, WY = gl(0, box[2], 10)
        Z, WZ = gl(-box[3], 0, 10)
        XX, YY, ZZ = np.meshgrid(X, Y, Z, indexing="ij")
        W = WX[:, None, None] * WY[None, :, None] * WZ[None, None, :]
        T = ha.moving_gaussian_box(XX, YY, ZZ, t, 100.0, SIG, 0.05, 50e-6, K, RHO, C, box)
        E = RHO * C * np.sum(T * W)
        self.assertLess(abs(E / (100.0 * t / 2) - 1), 1e-9)  # half domain y >= 0 receives P/2

    def test_stationary_limit(self):
        # v = 0 in a huge box is the stationary semi-infinite Gaussian (a = sqrt(2) sigma)
        a = math.sqrt(2) * SIG
        r = np.array([0.0, 30e-6, 0.0])
        z = np.array([0.0, 0.0, -40e-6])
        m = ha.moving_gaussian_box(r, 0 * r, z, 1e-3, 100.0, SIG, 0.0, 0.0, K, RHO, C, (-1.0, 1.0, 1.0, 1.0))
        s = ha.gaussian_stationary(r, z, 1e-3, 100.0, a, K, RHO, C)
        np.testing.assert_allclose(m, s, rtol=1e-9)

    def test_quasi_steady_limit(self):
        # long box, long time: the transient box solution near the source is Eagar-Tsai
        v, xs, t = 0.5, 0.2e-3, 6e-3
        box = (0.0, 4e-3, 0.3e-3, 0.25e-3)
        xc = xs + v * t
        xi = np.array([0.0, -40e-6, 40e-6, -150e-6, 0.0, 0.0])
        y = np.array([0.0, 0.0, 0.0, 30e-6, 50e-6, 0.0])
        z = np.array([0.0, 0.0, 0.0, 0.0, 0.0, -40e-6])
        mb = ha.moving_gaussian_box(xc + xi, y, z, t, 100.0, SIG, v, xs, K, RHO, C, box)
        et = ha.eagar_tsai(xi, y, z, 100.0, SIG, v, K, RHO, C)
        self.assertLess(np.max(np.abs(mb / et - 1)), 1e-2)
        self.assertTrue(np.all(mb > et))                      # adiabatic walls only add heat
        # unbounded box reproduces it exactly
        mi = ha.moving_gaussian_box(xc + xi, y, z, t, 100.0, SIG, v, xs, K, RHO, C, (None, None, None, None))
        np.testing.assert_allclose(mi, et, rtol=1e-8)
        # eagar_tsai against an independent composite GL of the printed formula
        for i in (0, 3, 5):
            f = lambda u: (2 * u * (u * u) ** -0.5 / (2 * ALPHA * u * u + SIG ** 2)
                           * np.exp(-((xi[i] + v * u * u) ** 2 + y[i] ** 2) / (4 * ALPHA * u * u + 2 * SIG ** 2)
                                    - z[i] ** 2 / (4 * ALPHA * u * u)))
            ind = 100.0 / (math.pi * RHO * C * math.sqrt(4 * math.pi * ALPHA)) * composite_gl(f, 0.0, 0.05, 300)
            self.assertLess(abs(et[i] / ind - 1), 1e-9)

    def test_eagar_tsai_to_rosenthal(self):
        v = 1.0
        xi = np.array([-300e-6, -100e-6, 0.0, -100e-6, 60e-6])
        y = np.array([0.0, 50e-6, 80e-6, 0.0, 0.0])
        z = np.array([0.0, 0.0, 0.0, -60e-6, 0.0])
        ros = ha.rosenthal(xi, y, z, 100.0, v, K, ALPHA)
        et = ha.eagar_tsai(xi, y, z, 100.0, 1e-7, v, K, RHO, C)
        self.assertLess(np.max(np.abs(et / ros - 1)), 1e-3)
        et6 = ha.eagar_tsai(xi, y, z, 100.0, 1e-6, v, K, RHO, C)
        # difference shrinks like sigma^2
        ratio = np.abs(et6 / ros - 1) / np.abs(et / ros - 1)
        self.assertTrue(np.all((ratio > 50) & (ratio < 200)), ratio)


# ---------------------------------------------------------------------------
class TestRosenthal(Printed):
    KR, RHOR, CR = 25.0, 8440.0, 650.0
    DT = 1563.0 - 293.0
    ROWS = [(78.0, 0.8, "112.37", "114.50", "56.18", "408.64", "390.99", "17.65"),
            (60.0, 0.4, "135.71", "142.02", "67.86", "328.09", "300.77", "27.33"),
            (78.0, 1.2, "92.31", "93.49", "46.15", "403.94", "390.99", "12.94")]

    def test_table(self):
        al = self.KR / (self.RHOR * self.CR)
        for Q, v, w, wa, d, ln, tl, fl in self.ROWS:
            W = ha.rosenthal_width(Q, v, self.KR, al, self.DT)
            tail = ha.rosenthal_tail_length(Q, self.KR, self.DT)
            front = ha.rosenthal_front_length(Q, v, self.KR, al, self.DT)
            self.assertPrinted(W * 1e6, w)
            self.assertPrinted(ha.rosenthal_width_asymptotic(Q, v, self.RHOR, self.CR, self.DT) * 1e6, wa)
            self.assertPrinted(W / 2 * 1e6, d)
            self.assertPrinted((tail + front) * 1e6, ln)
            self.assertPrinted(tail * 1e6, tl)
            self.assertPrinted(front * 1e6, fl)
            # the isotherm passes through the computed points
            f = lambda x, y, z: ha.rosenthal(x, y, z, Q, v, self.KR, al)
            self.assertAlmostEqual(f(-tail, 0.0, 0.0) / self.DT, 1.0, places=12)
            self.assertAlmostEqual(f(front, 0.0, 0.0) / self.DT, 1.0, places=12)
            Wm, xim = ha.rosenthal_width(Q, v, self.KR, al, self.DT, full_output=True)
            self.assertAlmostEqual(f(xim, Wm / 2, 0.0) / self.DT, 1.0, places=12)

    def test_isotherm_helpers(self):
        al = self.KR / (self.RHOR * self.CR)
        for Q, v, *_ in self.ROWS:
            f = lambda x, y, z: ha.rosenthal(x, y, z, Q, v, self.KR, al)
            W, xim = ha.rosenthal_width(Q, v, self.KR, al, self.DT, full_output=True)
            tail = ha.rosenthal_tail_length(Q, self.KR, self.DT)
            front = ha.rosenthal_front_length(Q, v, self.KR, al, self.DT)
            Wn, xn = ha.isotherm_width(f, self.DT, (-1.2 * tail, 1.2 * front), y_max=1e-3, full_output=True)
            self.assertLess(abs(Wn / W - 1), 1e-9)
            self.assertLess(abs(xn - xim), 1e-3 * W)
            Dn = ha.isotherm_depth(f, self.DT, (-1.2 * tail, 1.2 * front), z_max=1e-3)
            self.assertLess(abs(Dn / (W / 2) - 1), 1e-9)     # depth = half width
            rear, fr = ha.isotherm_extent_x(f, self.DT, (-1e-3, 1e-3))
            self.assertLess(abs(rear + tail), 1e-12)
            self.assertLess(abs(fr - front), 1e-12)
        # a region reaching the scan boundary is reported as nan
        rear, fr = ha.isotherm_extent_x(f, self.DT, (-1e-4, 1e-3))
        self.assertTrue(math.isnan(rear) and not math.isnan(fr))


# ---------------------------------------------------------------------------
class TestStefan(Printed):
    def test_lambda(self):
        for St, p in ((0.01, "0.070593"), (0.1, "0.220016"), (0.5, "0.464786"), (1.0, "0.620063"),
                      (2.0, "0.800601")):
            lam = ha.neumann_lambda(St)
            self.assertPrinted(lam, p)
            self.assertLess(abs(lam * math.exp(lam * lam) * math.erf(lam) - St / math.sqrt(math.pi)),
                            1e-14 * St)
        self.assertLess(abs(ha.neumann_lambda(1e-6) / math.sqrt(0.5e-6) - 1), 1e-6)

    def test_profile_and_stefan_condition(self):
        St, al, Tw, Tm, t = 0.5, 1e-5, 2000.0, 1700.0, 1e-3
        s = ha.stefan_front(t, St, al)
        self.assertAlmostEqual(s, 2 * ha.neumann_lambda(St) * math.sqrt(al * t), places=15)
        self.assertAlmostEqual(ha.stefan_liquid_temperature(0.0, t, Tw, Tm, al, St), Tw, places=10)
        self.assertAlmostEqual(ha.stefan_liquid_temperature(s * (1 - 1e-12), t, Tw, Tm, al, St), Tm, places=6)
        self.assertEqual(ha.stefan_liquid_temperature(2 * s, t, Tw, Tm, al, St), Tm)
        # energy balance at the front: -k dT/dx = rho L ds/dt  <=>  -alpha dT/dx = (Tw - Tm)/St ds/dt
        h = 1e-6 * s
        dTdx = (ha.stefan_liquid_temperature(s - h, t, Tw, Tm, al, St)
                - ha.stefan_liquid_temperature(s - 3 * h, t, Tw, Tm, al, St)) / (2 * h)
        dsdt = ha.neumann_lambda(St) * math.sqrt(al / t)
        self.assertLess(abs(-al * dTdx / ((Tw - Tm) / St * dsdt) - 1), 1e-4)

    def test_two_phase(self):
        k, c, rho = 30.0, 700.0, 7000.0
        al = k / (rho * c)
        lam = ha.neumann_two_phase_lambda(300.0, 1700.0, 1800.0, 2.7e5, k, k, c, al, al)
        self.assertPrinted(lam, "0.880938")
        self.assertPrinted(2 * lam * math.sqrt(al * 1e-3) * 1e6, "137.86")
        self.assertPrinted(ha.neumann_two_phase_lambda(300.0, 1700.0, 1700.0, 2.7e5, k, k, c, al, al), "0.967947")

    def test_apparent_heat_capacity(self):
        for n, p in ((2, "0.954500"), (3, "0.997300"), (4, "0.999937"), (5, "0.9999994")):
            self.assertPrinted(ha.latent_fraction_within(n), p)
            # c_app integrated over the window recovers that fraction of L
            L, sT = 2.7e5, 20.0
            Tg, wg = gl(1700 - n * sT, 1700 + n * sT, 60)
            frac = ((ha.apparent_heat_capacity(Tg, 700.0, L, 1700.0, sT) - 700.0) @ wg) / L
            self.assertPrinted(frac, p)
        for Rt, p in ((1.0, "0.864665"), (1.5, "0.988891"), (2.0, "0.999665"), (3.0, "0.99999998")):
            self.assertPrinted(ha.gaussian_truncated_fraction(Rt * 40e-6, 40e-6), p)


# ---------------------------------------------------------------------------
class TestSphere(Printed):
    R = 25e-6

    def test_convection(self):
        th = ha.sphere_convection_theta(np.array([0.01, 0.1]), 10.0, RHO, C, self.R)
        # the reference prints 0.997005; exact exp(-0.003) = 0.99700449550 -> 0.997004 (off by one unit)
        self.assertPrinted(th[0], "0.9970044955")
        self.assertLessEqual(abs(th[0] - 0.997005), 1e-6)
        self.assertPrinted(th[1], "0.970446")

    def test_radiation(self):
        ts = ha.sphere_radiation_time(np.array([1500.0, 1000.0, 500.0]), 2000.0, 300.0, 0.4, RHO, C, self.R)
        for v, p in zip(ts, ["0.084000", "0.430337", "4.095283"]):
            self.assertPrinted(v, p)
        # the printed reference formula, evaluated naively in floating point, agrees
        K_ = 3 * 0.4 * ha.SIGMA_SB / (RHO * C * self.R)
        F = lambda T, a: (math.log((T - a) / (T + a)) - 2 * math.atan(T / a)) / (4 * a ** 3)
        for T, v in zip((1500.0, 1000.0, 500.0), ts):
            self.assertLess(abs((F(2000.0, 300.0) - F(T, 300.0)) / K_ / v - 1), 1e-10)
        # inversion, accurate to 1e-12 relative
        tt = np.array([1e-4, 0.05, 0.5, 3.0, 30.0])
        T = ha.sphere_radiation_temperature(tt, 2000.0, 300.0, 0.4, RHO, C, self.R)
        back = ha.sphere_radiation_time(T, 2000.0, 300.0, 0.4, RHO, C, self.R)
        np.testing.assert_allclose(back, tt, rtol=1e-11)
        T1 = ha.sphere_radiation_temperature(ts, 2000.0, 300.0, 0.4, RHO, C, self.R)
        np.testing.assert_allclose(T1, [1500.0, 1000.0, 500.0], rtol=1e-12)
        # into 0 K
        T0k = ha.sphere_radiation_temperature(0.1, 2000.0, 0.0, 0.4, RHO, C, self.R)
        self.assertPrinted(T0k, "1448.358")
        self.assertLess(abs(T0k / (2000.0 * (1 + 3 * K_ * 2000.0 ** 3 * 0.1) ** (-1 / 3)) - 1), 1e-13)
        # Tinf -> 0 is continuous (series branch)
        self.assertLess(abs(ha.sphere_radiation_temperature(0.1, 2000.0, 1e-3, 0.4, RHO, C, self.R) / T0k - 1), 1e-12)

    def test_mixed(self):
        tt = np.array([0.01, 0.1, 1.0, 3.0])
        args = (2000.0, 300.0, 10.0, 0.4, RHO, C, self.R)
        a = ha.sphere_mixed_temperature(tt, *args)
        b = ha.sphere_mixed_temperature(tt, *args, method="rkf45")
        q = ha.sphere_mixed_temperature(tt, *args, method="quad")
        np.testing.assert_allclose(a, q, rtol=1e-11)
        np.testing.assert_allclose(b, q, rtol=1e-11)
        # convection speeds up cooling compared with radiation alone
        rad = ha.sphere_radiation_temperature(tt, 2000.0, 300.0, 0.4, RHO, C, self.R)
        self.assertTrue(np.all(a < rad))
        # limits: h = 0 -> radiation only, eps = 0 -> convection only
        np.testing.assert_allclose(ha.sphere_mixed_temperature(tt, 2000.0, 300.0, 0.0, 0.4, RHO, C, self.R),
                                   rad, rtol=1e-11)
        conv = 300.0 + 1700.0 * ha.sphere_convection_theta(tt, 100.0, RHO, C, self.R)
        np.testing.assert_allclose(ha.sphere_mixed_temperature(tt, 2000.0, 300.0, 100.0, 0.0, RHO, C, self.R),
                                   conv, rtol=1e-11)
        np.testing.assert_allclose(ha.sphere_mixed_temperature(tt, 2000.0, 300.0, 100.0, 0.0, RHO, C, self.R,
                                                               method="quad"), conv, rtol=1e-12)


# ---------------------------------------------------------------------------
class TestObservedOrder(unittest.TestCase):
    def test_orders(self):
        h = np.array([0.1, 0.05, 0.025, 0.0125])
        err = 3.0 * h ** 2 * (1 + 0.1 * h)
        fit, pw = ha.observed_order(h, err)
        self.assertAlmostEqual(fit, 2.0, delta=0.02)
        self.assertEqual(len(pw), 3)
        self.assertTrue(np.all(np.abs(pw - 2) < 0.02))
        exact = ha.observed_order([1.0, 0.5, 0.25], [1.0, 0.25, 0.0625])
        self.assertAlmostEqual(exact.fit, 2.0, places=12)
        np.testing.assert_allclose(exact.pairwise, [2.0, 2.0], rtol=1e-12)
        # mixed orders: pairwise shows them, the fit averages
        o = ha.observed_order([1.0, 0.5, 0.25], [1.0, 0.5, 0.0625])
        np.testing.assert_allclose(o.pairwise, [1.0, 3.0], rtol=1e-12)
        self.assertAlmostEqual(o.fit, 2.0, places=12)
        p, Cc = ha.convergence_fit([1.0, 0.5, 0.25], [3.0, 0.75, 0.1875])
        self.assertAlmostEqual(p, 2.0, places=12)
        self.assertAlmostEqual(Cc, 3.0, places=12)

    def test_zero_errors(self):
        o = ha.observed_order([1.0, 0.5, 0.25], [1.0, 0.0, 0.0625])
        self.assertTrue(math.isnan(o.pairwise[0]) and math.isnan(o.pairwise[1]))
        self.assertAlmostEqual(o.fit, 2.0, places=12)      # fit over the remaining points
        o = ha.observed_order([1.0, 0.5], [0.0, 0.0])
        self.assertTrue(math.isnan(o.fit) and np.all(np.isnan(o.pairwise)))
        o = ha.observed_order([1.0], [1.0])
        self.assertTrue(math.isnan(o.fit) and o.pairwise.size == 0)


if __name__ == "__main__":
    import time
    t0 = time.time()
    prog = unittest.main(exit=False, verbosity=2)
    print("self-test time %.1f s" % (time.time() - t0))
    sys.exit(0 if prog.result.wasSuccessful() else 1)
