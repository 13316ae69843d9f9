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
    viscous decay time (Lamb) tau = R^2 / ((l-1)(2l+1) nu).
"""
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
        else:
            out["max_speed"] = 0.0
        return out
    return {}
