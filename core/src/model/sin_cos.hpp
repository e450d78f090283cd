#pragma once
// sin and cos of one angle together, inline: joint angles are small, so a three-constant
// Cody-Waite reduction to [-pi/4, pi/4] and Taylor polynomials (truncation error < 5e-17 there)
// give double precision at a fraction of the libm call's cost, which dominated the chain update.
// Angles beyond 1e5 rad take the libm path.

#include <cmath>

namespace simox::model::detail
{

inline void sinCos(double x, double& s, double& c)
{
    if (!(std::abs(x) < 1e5))
    {
        s = std::sin(x);
        c = std::cos(x);
        return;
    }
    // pi/2 = kHi + kMid + kLo, kHi and kMid with 33 significant bits: k * kHi and k * kMid are
    // exact for |k| < 2^20, so the reduced angle keeps full precision.
    constexpr double kTwoOverPi = 0.63661977236758134308;
    constexpr double kHi = 0x1.921fb54400000p+0;
    constexpr double kMid = 0x1.0b4611a600000p-34;
    constexpr double kLo = 2.0222662487959506e-21;
    // Round to nearest by the 1.5 * 2^52 trick (std::nearbyint is a library call on baseline
    // x86-64).
    constexpr double kRound = 0x1.8p52;
    const double k = (x * kTwoOverPi + kRound) - kRound;
    const double r = ((x - k * kHi) - k * kMid) - k * kLo;
    const double r2 = r * r;
    // Horner forms of the Taylor series to r^15 (sin) and r^16 (cos).
    const double sr =
        r + r * r2 *
                (-1.0 / 6 +
                 r2 * (1.0 / 120 +
                       r2 * (-1.0 / 5040 +
                             r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
                                                        r2 * (1.0 / 6227020800 +
                                                              r2 * (-1.0 / 1307674368000.0)))))));
    const double cr =
        1.0 + r2 * (-0.5 + r2 * (1.0 / 24 +
                                 r2 * (-1.0 / 720 +
                                       r2 * (1.0 / 40320 +
                                             r2 * (-1.0 / 3628800 +
                                                   r2 * (1.0 / 479001600 +
                                                         r2 * (-1.0 / 87178291200.0 +
                                                               r2 * (1.0 / 20922789888000.0))))))));
    // Quadrant without branches (random angles would mispredict them).
    const long quadrant = static_cast<long>(k);
    const bool odd = (quadrant & 1) != 0;
    const double sinSign = (quadrant & 2) ? -1.0 : 1.0;
    const double cosSign = ((quadrant + 1) & 2) ? -1.0 : 1.0;
    s = sinSign * (odd ? cr : sr);
    c = cosSign * (odd ? sr : cr);
}

} // namespace simox::model::detail
