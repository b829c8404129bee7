#include <terraplan/maps/DistanceTransform.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** Where the parabolas of sites p < q meet: t with scale (t - p)^2 + f[p] = scale (t - q)^2 +
        f[q], given 1 / scale. */
    double intersection(const double *f, double inverseScale, int p, int q)
    {
        return ((f[q] - f[p]) * inverseScale + (double(q) * q - double(p) * p)) / (2.0 * (double(q) - p));
    }
}  // namespace

void terraplan::maps::LowerEnvelope::build(const double *f, int n, double scale)
{
    f_ = f;
    scale_ = scale;
    const double inverseScale = 1.0 / scale;
    v_.resize(static_cast<std::size_t>(std::max(n, 1)));
    z_.resize(static_cast<std::size_t>(std::max(n, 1)) + 1);
    count_ = 0;
    k_ = 0;
    for (int q = 0; q < n; ++q)
    {
        if (!(f[q] < INF))
            continue;
        if (count_ == 0)
        {
            v_[0] = q;
            z_[0] = -INF;
            z_[1] = INF;
            count_ = 1;
            continue;
        }
        // Where parabola q meets the rightmost one left in the envelope; pop those it hides
        // (z_[0] = -inf stops the loop).
        int k = count_ - 1;
        double s = intersection(f, inverseScale, v_[k], q);
        while (s <= z_[k])
        {
            --k;
            s = intersection(f, inverseScale, v_[k], q);
        }
        ++k;
        v_[k] = q;
        z_[k] = s;
        z_[k + 1] = INF;
        count_ = k + 1;
    }
}

std::vector<float> terraplan::maps::distanceToBlocked(int width, int height, const std::vector<std::uint8_t> &blocked,
                                                      CellSize cell)
{
    if (width <= 0 || height <= 0 || blocked.size() != static_cast<std::size_t>(width) * height)
        throw std::invalid_argument("distanceToBlocked: the flags do not match width x height");
    if (!cell.isValid())
        throw std::invalid_argument("distanceToBlocked: cell size must be finite and > 0 [m]");
    const std::size_t w = static_cast<std::size_t>(width);
    // 1. Per column, rows to the nearest blocked cell above (rows -1 and height are outside, so
    //    blocked): first downwards into `rows`, then upwards, keeping the nearer.
    std::vector<std::uint32_t> rows(blocked.size());
    std::vector<std::uint32_t> run(w, 1);  // rows from the last blocked row, per column
    for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y)
        for (std::size_t x = 0; x < w; ++x)
        {
            const std::size_t i = y * w + x;
            run[x] = blocked[i] ? 0 : run[x];
            rows[i] = run[x];
            ++run[x];
        }
    std::fill(run.begin(), run.end(), 1);
    // 2. Per row, from the bottom up: finish the column counts, then the row's envelope. Sites are
    //    x' = -1 .. width (index x' + 1): the outside columns are blocked (gy = 0).
    std::vector<float> out(blocked.size());
    std::vector<double> f(w + 2, 0.0);  // gy(x')^2 [m^2]
    std::vector<double> e(w + 1);       // the envelope at t = x + 1/2, x = 0 .. width [m^2]
    LowerEnvelope envelope;
    const double dx2 = cell.dx * cell.dx;
    for (std::size_t y = static_cast<std::size_t>(height); y-- > 0;)
    {
        for (std::size_t x = 0; x < w; ++x)
        {
            const std::size_t i = y * w + x;
            run[x] = blocked[i] ? 0 : run[x];
            const std::uint32_t n = std::min(rows[i], run[x]);
            ++run[x];
            // The nearest point of a blocked cell n rows away is n - 1/2 rows away (0 if n = 0).
            const double gy = n == 0 ? 0.0 : (double(n) - 0.5) * cell.dy;
            f[x + 1] = gy * gy;
        }
        envelope.build(f.data(), static_cast<int>(w + 2), dx2);
        // Site x' (index x' + 1) seen from column x (index x + 1): along x the nearest point is
        // x - x' - 1/2 cells away for x' < x, x' - x - 1/2 for x' > x. Evaluating the envelope at
        // t = x + 1 -/+ 1/2 gives the first exactly for sites left (resp. right) of x and more than
        // the truth for the others; the column's own site (0 along x) is f itself. Column x's
        // right point x + 3/2 is column x + 1's left one: one pass of width + 1 evaluations.
        for (std::size_t x = 0; x <= w; ++x)
            e[x] = envelope.at(double(x) + 0.5);
        for (std::size_t x = 0; x < w; ++x)
            out[y * w + x] = static_cast<float>(std::sqrt(std::min({e[x], e[x + 1], f[x + 1]})));
    }
    return out;
}
