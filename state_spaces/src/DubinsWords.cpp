#include "DubinsWords.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tss = terraplan::state_spaces;

namespace
{
    constexpr double TWO_PI = 2.0 * M_PI;

    double mod2pi(double a)
    {
        const double m = a - TWO_PI * std::floor(a / TWO_PI);
        return m >= TWO_PI ? 0.0 : m;
    }

    tss::detail::DubinsWord word(int t0, int t1, int t2, double a, double b, double c)
    {
        tss::detail::DubinsWord w;
        w.turn[0] = t0;
        w.turn[1] = t1;
        w.turn[2] = t2;
        w.length[0] = a;
        w.length[1] = b;
        w.length[2] = c;
        return w;
    }

    /** Where driving \e w forwards from \e a ends (lengths in radii, so radius 1 and a scaled). */
    tss::Pose drive(const tss::detail::DubinsWord &w, const tss::Pose &a, double radius)
    {
        tss::Pose at = a;
        for (int i = 0; i < 3; ++i)
        {
            tss::CurvePiece piece;
            piece.start = at;
            piece.turn = w.turn[i];
            piece.radius = radius;
            piece.length = w.length[i] * radius;
            at = piece.end();
        }
        return at;
    }
}  // namespace

tss::detail::DubinsWord tss::detail::shortestDubinsWord(const Pose &a, const Pose &b, double radius)
{
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double d = std::hypot(ex, ey) / radius;
    const double th = std::atan2(ey, ex);
    const double al = mod2pi(a.yaw - th), be = mod2pi(b.yaw - th);
    const double sa = std::sin(al), ca = std::cos(al), sb = std::sin(be), cb = std::cos(be);
    const double cab = std::cos(al - be);
    if (d < 1e-12 && std::abs(std::remainder(al - be, TWO_PI)) < 1e-12)
        return {};

    std::array<DubinsWord, 8> candidates;
    int n = 0;
    // LSL and RSR
    double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
    if (p2 >= 0.0)
    {
        const double phi = std::atan2(cb - ca, d + sa - sb);
        candidates[n++] = word(1, 0, 1, mod2pi(phi - al), std::sqrt(p2), mod2pi(be - phi));
    }
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
    if (p2 >= 0.0)
    {
        const double phi = std::atan2(ca - cb, d - sa + sb);
        candidates[n++] = word(-1, 0, -1, mod2pi(al - phi), std::sqrt(p2), mod2pi(phi - be));
    }
    // LSR and RSL
    p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
    if (p2 >= 0.0)
    {
        const double p = std::sqrt(p2);
        const double phi = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
        candidates[n++] = word(1, 0, -1, mod2pi(phi - al), p, mod2pi(phi - be));
    }
    p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb);
    if (p2 >= 0.0)
    {
        const double p = std::sqrt(p2);
        const double phi = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
        candidates[n++] = word(-1, 0, 1, mod2pi(al - phi), p, mod2pi(be - phi));
    }
    // RLR and LRL, both solutions of each (middle arc acos and 2 pi - acos)
    double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
    if (std::abs(c) <= 1.0)
    {
        const double phi = std::atan2(ca - cb, d - sa + sb);
        for (const double p : {std::acos(c), TWO_PI - std::acos(c)})
        {
            const double t = mod2pi(al - phi + 0.5 * p);
            candidates[n++] = word(-1, 1, -1, t, p, mod2pi(al - be - t + p));
        }
    }
    c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
    if (std::abs(c) <= 1.0)
    {
        const double phi = std::atan2(cb - ca, d + sa - sb);
        for (const double p : {std::acos(c), TWO_PI - std::acos(c)})
        {
            const double t = mod2pi(-al + phi + 0.5 * p);
            candidates[n++] = word(1, -1, 1, t, p, mod2pi(be - al - t + p));
        }
    }
    // Insertion sort of at most 8 words, shortest first (std::sort's unreachable n > 16 branch trips
    // g++ 12's -Warray-bounds under -O1 sanitizer builds).
    for (int i = 1; i < n; ++i)
        for (int j = i; j > 0 && candidates[j].total() < candidates[j - 1].total(); --j)
            std::swap(candidates[j], candidates[j - 1]);
    const double tolerance = 1e-6 * radius * (1.0 + d);
    for (int i = 0; i < n; ++i)
    {
        const Pose e = drive(candidates[i], a, radius);
        if (std::hypot(e.x - b.x, e.y - b.y) <= tolerance && std::abs(std::remainder(e.yaw - b.yaw, TWO_PI)) <= 1e-6)
            return candidates[i];
    }
    return n > 0 ? candidates[0] : DubinsWord{};
}
