// The exact linear normal mode of a free viscous drop (no outer fluid): the reference of
// ViscousDrop tests.
//
// Lamb's decay rate (l − 1)(2l + 1)ν/R² is the leading term for small Ohnesorge number
// Oh = μ/√(ρσR); the full linear problem (Chandrasekhar 1959, "The oscillations of a
// viscous liquid globe"; Reid 1960) lowers it by a relative amount that grows as √Oh: for
// l = 2, R = 2 mm water-like drops, −3.4% at Oh = 0.004, −11.7% at 0.045 and −24% at
// 0.18. Solved here directly. With time dependence e^{st}, the velocity inside is a
// potential part ∇(A r^l P_l) plus a poloidal part ∇×∇×(r⃗ B j_l(qr) P_l) with q² = −s/ν
// (it solves s u = ν∇²u without pressure); the pressure is −ρ s A r^l P_l. At r = R,
// with the surface at R + Z P_l e^{st}:
//   kinematic:          s Z = u_r
//   normal stress:      −p + 2μ ∂u_r/∂r = −σ (l − 1)(l + 2) Z / R²
//   tangential stress:  r ∂(u_θ/r)/∂r + (1/r) ∂u_r/∂θ = 0
// Linear in (A, B, Z); s is a root of its determinant. With z = qR and f = j_l(z) (j_l
// spherical Bessel; f', f'' its derivatives in z), the B column reads
//   u_r: l(l+1) f/R,  normal: 2μ l(l+1)(z f' − f)/R²,  tangential: (z² f'' + (l(l+1) − 2) f)/R².
// μ = 0 gives Rayleigh's s² = −l(l − 1)(l + 2)σ/(ρR³). Checked against an independent
// mpmath evaluation with numerical derivatives (12 digits), and the l = 2 root followed
// up in μ loses its oscillation near Oh ≈ 0.77, Chandrasekhar's critical value.
#pragma once

#include <cmath>
#include <complex>

namespace capillary::test {

struct DropMode {
    double decayRate;    // −Re s (1/s): the amplitude falls as exp(−decayRate t)
    double angularFreq;  // Im s (rad/s)
    double period() const { return 2 * M_PI / angularFreq; }
};

namespace detail {
using cd = std::complex<double>;

// j_l(z), j_l'(z), j_l''(z) for complex z and l ≥ 1 by upward recurrence (fine for the
// |z| ~ 1–30 of these modes and l ≤ 6).
inline void sphericalBessel(int l, cd z, cd& f, cd& df, cd& ddf) {
    cd jm = std::sin(z) / z;                         // j_0
    cd j = std::sin(z) / (z * z) - std::cos(z) / z;  // j_1
    for (int n = 1; n < l; ++n) {
        const cd next = double(2 * n + 1) / z * j - jm;
        jm = j;
        j = next;
    }
    f = j;
    df = jm - double(l + 1) / z * j;  // j_l' = j_{l−1} − (l+1)/z j_l
    ddf = -2.0 / z * df - (1.0 - double(l * (l + 1)) / (z * z)) * j;  // the Bessel equation
}

inline cd characteristicDeterminant(cd s, int l, double R, double rho, double mu, double sigma) {
    const double L = l * (l + 1);
    const cd q = std::sqrt(-s * rho / mu), z = q * R;
    cd f, df, ddf;
    sphericalBessel(l, z, f, df, ddf);
    const cd a00 = l * std::pow(R, l - 1), a01 = L * f / R, a02 = -s;
    const cd a10 = rho * s * std::pow(R, l) + 2 * mu * l * (l - 1) * std::pow(R, l - 2);
    const cd a11 = 2 * mu * L * (z * df - f) / (R * R), a12 = sigma * (l - 1) * (l + 2) / (R * R);
    const cd a20 = (2.0 * l - 2) * std::pow(R, l - 2);
    const cd a21 = (z * z * ddf + (L - 2) * f) / (R * R);
    // the 3×3 determinant, expanded along the first row with a22 = 0
    return -a00 * a12 * a21 + a01 * a12 * a20 + a02 * (a10 * a21 - a11 * a20);
}
}  // namespace detail

// The least-damped oscillating mode l ≥ 2 of a drop of radius R (m), density ρ, viscosity
// μ > 0, surface tension σ: Newton–secant iteration from Lamb's approximation.
inline DropMode viscousDropMode(int l, double R, double rho, double mu, double sigma) {
    using detail::cd;
    const double w0 = std::sqrt(l * (l - 1) * (l + 2) * sigma / (rho * R * R * R));
    const double lamb = (l - 1) * (2 * l + 1) * mu / (rho * R * R);
    auto F = [&](cd s) { return detail::characteristicDeterminant(s, l, R, rho, mu, sigma); };
    cd s0(-lamb, w0), s1(-0.9 * lamb, 0.99 * w0);
    cd f0 = F(s0), f1 = F(s1);
    for (int it = 0; it < 100 && std::abs(s1 - s0) > 1e-12 * std::abs(s1); ++it) {
        const cd s2 = s1 - f1 * (s1 - s0) / (f1 - f0);
        s0 = s1, f0 = f1;
        s1 = s2, f1 = F(s1);
    }
    return {-s1.real(), s1.imag()};
}

}  // namespace capillary::test
