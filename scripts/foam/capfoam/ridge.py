"""A 2-D ridge of liquid at rest on a plate under gravity (a puddle's cross-section).

With capillary length l_c = sqrt(sigma / (rho g)), contact angle theta and apex
curvature k0, Young-Laplace sigma kappa = rho g (H - y) + sigma k0 along the surface
from the apex (x = 0, y = H; tangent angle phi, d phi / ds = k0 + (H - y) / l_c^2) has the
first integral
    cos phi = 1 - k0 u - u^2 / (2 l_c^2),      u = H - y,
so u(phi) = l_c^2 (-k0 + sqrt(k0^2 + 2 (1 - cos phi) / l_c^2)) and phi = theta at the
plate: H = u(theta). Then ds = d phi / (k0 + u / l_c^2), x = int cos phi ds and the half
cross-section A = int y dx.  A wide ridge (k0 -> 0) has the flat top
    H = 2 l_c sin(theta / 2)
whatever its width (de Gennes, Brochard-Wyart & Quere, Capillarity and Wetting Phenomena,
ch. 2, "gravity puddles"); a ridge of finite half-width has a curved top, its apex below
that.  ridge_of_area finds k0 for a given A by bisection on log k0 (A falls as k0
grows); angle_under_load inverts the mean height over a set of columns for theta.
Valid for 0 < theta <= 90 deg (x(phi) increasing).
"""
import math

import numpy as np


def flat_top_height(theta_deg, lc):
    return 2 * lc * math.sin(math.radians(theta_deg) / 2)


def ridge(theta_deg, k0, lc, n=20000):
    """(x, y, half_area) of the ridge from the apex to the plate."""
    theta = math.radians(theta_deg)
    phi = theta * np.linspace(0.0, 1.0, n) ** 2          # graded: the flat top needs phi ~ 0
    u = lc * lc * (-k0 + np.sqrt(k0 * k0 + 2 * (1 - np.cos(phi)) / (lc * lc)))
    ds = 1.0 / (k0 + u / (lc * lc))
    H = u[-1]
    y = H - u
    dphi = np.diff(phi)
    cx = np.cos(phi) * ds
    x = np.concatenate([[0.0], np.cumsum(0.5 * (cx[1:] + cx[:-1]) * dphi)])
    yx = y * cx
    area = float(np.sum(0.5 * (yx[1:] + yx[:-1]) * dphi))
    return x, y, area


def ridge_of_area(theta_deg, half_area, lc):
    lo, hi = math.log(1e-9 / lc), math.log(1e3 / lc)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if ridge(theta_deg, math.exp(mid), lc)[2] > half_area:
            lo = mid
        else:
            hi = mid
    return ridge(theta_deg, math.exp(0.5 * (lo + hi)), lc)


def mean_height_over(x, y, columns):
    return float(np.mean(np.interp(columns, x, y, right=0.0)))


def angle_under_load(theta_deg, half_area, columns, height, lc):
    """The angle whose ridge of this half cross-section stands, over `columns`, at `height`."""
    lo, hi = max(1.0, theta_deg - 30), min(90.0, theta_deg + 30)
    for _ in range(24):
        mid = 0.5 * (lo + hi)
        x, y, _ = ridge_of_area(mid, half_area, lc)
        if mean_height_over(x, y, columns) < height:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
