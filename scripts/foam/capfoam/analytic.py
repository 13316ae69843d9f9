"""The analytic answers the cases are checked against (SI units, angles in degrees).

Jurin (2-D slot of width w, exact for the mean column height by a force balance on the
column: weight per unit depth rho g h w = the wall tension 2 sigma cos theta):
    h = 2 sigma cos(theta) / (rho g w)
Spherical cap of volume V and contact angle theta (gravity off):
    V = pi R^3 (2 + cos theta)(1 - cos theta)^2 / 3,  base a = R sin theta,
    height H = R (1 - cos theta),  centroid height
    z_c = pi R^4 (1 - cos theta)^3 (3 + cos theta) / (12 V) ... measured from the plane
    through the sphere's centre shifted to the wall (see cap_centroid_height).
Laplace pressure of a sphere:  dp = 2 sigma / R.
Rayleigh–Lamb drop oscillation (mode l, inner rho_i, outer rho_o, inviscid):
    omega^2 = l (l-1)(l+1)(l+2) sigma / (R^3 ((l+1) rho_i + l rho_o)),  T = 2 pi / omega;
    viscous decay time (Lamb) tau = R^2 / ((l-1)(2l+1) nu), the small-Ohnesorge limit of
    the exact normal mode (viscous_drop_mode; tests/physics/viscous_drop_modes.h derives it).
"""
import cmath
import math


def jurin_height(sigma, theta, rho, g, gap):
    return 2.0 * sigma * math.cos(math.radians(theta)) / (rho * g * gap)


def cap_from_volume(volume, theta):
    """dict(R, base, height, centroid_height) of a spherical cap with the given volume."""
    c = math.cos(math.radians(theta))
    R = (3.0 * volume / (math.pi * (2.0 + c) * (1.0 - c) ** 2)) ** (1.0 / 3.0)
    return dict(R=R, base=R * math.sin(math.radians(theta)), height=R * (1.0 - c),
                centroid_height=cap_centroid_height(R, theta))


def cap_centroid_height(R, theta):
    """Height above the wall of a cap's centroid: integrate z over slices of the sphere."""
    c = math.cos(math.radians(theta))
    z0 = -R * c                      # sphere centre height above the wall
    # slices at height z in [0, H]: area pi (R^2 - (z - z0)^2)
    H = R * (1 - c)
    n = 2000
    num = den = 0.0
    for i in range(n):
        z = (i + 0.5) * H / n
        a = math.pi * (R * R - (z - z0) ** 2)
        num += a * z
        den += a
    return num / den


def laplace_pressure(sigma, R):
    return 2.0 * sigma / R


def rayleigh_period(sigma, R, rho_in, rho_out=0.0, mode=2):
    l = mode
    omega2 = l * (l - 1) * (l + 1) * (l + 2) * sigma / (R ** 3 * ((l + 1) * rho_in + l * rho_out))
    return 2.0 * math.pi / math.sqrt(omega2)


def lamb_decay_time(R, nu, mode=2):
    return R * R / ((mode - 1) * (2 * mode + 1) * nu)


def viscous_drop_mode(R, rho, mu, sigma, mode=2):
    """(decay rate 1/s, angular frequency rad/s) of a free viscous drop's mode l: the root s
    of the characteristic equation of the linear problem (Chandrasekhar 1959), found by the
    secant method from Lamb's approximation. The same equation and closed forms as
    tests/physics/viscous_drop_modes.h, which states the derivation."""
    l, L = mode, mode * (mode + 1)

    def bessel(z):  # j_l, j_l', j_l'' by upward recurrence
        jm, j = cmath.sin(z) / z, cmath.sin(z) / z ** 2 - cmath.cos(z) / z
        for n in range(1, l):
            jm, j = j, (2 * n + 1) / z * j - jm
        dj = jm - (l + 1) / z * j
        return j, dj, -2 / z * dj - (1 - L / z ** 2) * j

    def det(s):
        z = cmath.sqrt(-s * rho / mu) * R
        f, df, ddf = bessel(z)
        a00, a01, a02 = l * R ** (l - 1), L * f / R, -s
        a10 = rho * s * R ** l + 2 * mu * l * (l - 1) * R ** (l - 2)
        a11, a12 = 2 * mu * L * (z * df - f) / R ** 2, sigma * (l - 1) * (l + 2) / R ** 2
        a20, a21 = (2 * l - 2) * R ** (l - 2), (z * z * ddf + (L - 2) * f) / R ** 2
        return -a00 * a12 * a21 + a01 * a12 * a20 + a02 * (a10 * a21 - a11 * a20)

    w0 = math.sqrt(l * (l - 1) * (l + 2) * sigma / (rho * R ** 3))
    lamb = (l - 1) * (2 * l + 1) * mu / (rho * R * R)
    s0, s1 = complex(-lamb, w0), complex(-0.9 * lamb, 0.99 * w0)
    f0, f1 = det(s0), det(s1)
    for _ in range(100):
        if abs(s1 - s0) <= 1e-12 * abs(s1):
            break
        s0, s1, f0 = s1, s1 - f1 * (s1 - s0) / (f1 - f0), f1
        f1 = det(s1)
    return -s1.real, s1.imag


def poiseuille(x, x0, x1, rho, g, mu):
    """Plane Poiseuille flow driven by gravity between no-slip walls at x0 and x1 (m/s,
    along g): v(x) = rho g (x - x0)(x1 - x) / (2 mu); its peak rho g H^2 / (8 mu)."""
    return rho * g * (x - x0) * (x1 - x) / (2 * mu)


def expected(case):
    """{metric: analytic value} for a Case (cases.Case), from its physics block."""
    ph = case.physics
    if case.kind == "rise":
        return {"mean_height": jurin_height(ph["sigma"], ph["theta"], ph["rho"], ph["g"], ph["gap"])}
    if case.kind == "drop" and not ph.get("tilt_degrees"):
        V = ph.get("volume") or 2.0 / 3.0 * math.pi * ph["R0"] ** 3      # the initial hemisphere
        cap = cap_from_volume(V, ph["theta"])
        return {"theta_cap": ph["theta"], "theta_wall": ph["theta"], "base_cap": cap["base"],
                "base_wall": cap["base"], "height": cap["height"], "height_cap": cap["height"],
                "centroid_height": cap["centroid_height"], "volume": V}
    if case.kind == "sphere":
        out = {"laplace_pressure": laplace_pressure(ph["sigma"], ph["R0"]),
               "volume": 4.0 / 3.0 * math.pi * ph["R0"] ** 3, "R": ph["R0"]}
        if ph.get("epsilon"):
            out["period"] = rayleigh_period(ph["sigma"], ph["R0"], ph["rho"], ph.get("rho_out", 0.0))
            if ph.get("mu"):                             # the exact viscous normal mode
                out["decay_rate"], omega = viscous_drop_mode(ph["R0"], ph["rho"], ph["mu"], ph["sigma"])
                out["damped_period"] = 2 * math.pi / omega
        else:
            out["max_speed"] = 0.0
        return out
    if case.kind == "channel":
        H = ph["x1"] - ph["x0"]
        return {"poiseuille_peak": ph["rho"] * ph["g"] * H * H / (8 * ph["mu"])}
    return {}
