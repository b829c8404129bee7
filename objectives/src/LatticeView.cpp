#include <terraplan/objectives/LatticeView.h>

#include <terraplan/maps/GridTraversal.h>

#include <algorithm>
#include <exception>
#include <numeric>
#include <system_error>
#include <thread>
#include <type_traits>

std::vector<std::uint8_t> terraplan::objectives::latticeEdges(int width, int height,
                                                              const std::vector<std::uint8_t> &free)
{
    std::vector<std::uint8_t> edges(free.size(), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            const std::size_t c = static_cast<std::size_t>(y) * width + x;
            if (!free[c])
                continue;
            std::uint8_t m = 0;
            for (int d = 0; d < 8; ++d)
            {
                const int nx = x + LATTICE_DX[d];
                const int ny = y + LATTICE_DY[d];
                if (nx >= 0 && ny >= 0 && nx < width && ny < height && free[static_cast<std::size_t>(ny) * width + nx])
                    m |= static_cast<std::uint8_t>(1u << d);
            }
            edges[c] = m;
        }
    return edges;
}

std::vector<int> terraplan::objectives::detail::latticeRowSplits(int width, int height, int parts)
{
    std::vector<int> splits{0};
    if (parts > 1 && width > 0 && height > 0)
    {
        // Row y starts on cell y x width; it is a multiple of 64 when y is a multiple of
        // 64 / gcd(width, 64).
        const int step = 64 / std::gcd(width, 64);
        for (int k = 1; k < parts; ++k)
        {
            const int y = static_cast<int>(static_cast<long long>(height) * k / parts) / step * step;
            if (y > splits.back() && y < height)
                splits.push_back(y);
        }
    }
    splits.push_back(height);
    return splits;
}

void terraplan::objectives::detail::runParts(int n, const std::function<void(int)> &job)
{
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(std::max(n, 0)));
    auto guarded = [&](int k)
    {
        try
        {
            job(k);
        }
        catch (...)
        {
            errors[static_cast<std::size_t>(k)] = std::current_exception();
        }
    };
    std::vector<std::thread> workers;
    for (int k = 1; k < n; ++k)
    {
        try
        {
            workers.emplace_back(guarded, k);
        }
        catch (const std::system_error &)
        {
            guarded(k);  // no thread to be had: this part runs here (parts write disjoint data)
        }
    }
    if (n > 0)
        guarded(0);
    for (auto &t : workers)
        t.join();
    for (const auto &e : errors)
        if (e)
            std::rethrow_exception(e);
}

int terraplan::objectives::latticeEdgeThreads(std::size_t cells)
{
    if (cells < LATTICE_THREAD_MIN_CELLS)
        return 1;
    return std::thread::hardware_concurrency() >= 2 ? 2 : 1;
}

std::vector<terraplan::objectives::LongEdge> terraplan::objectives::longEdges(const maps::CellSize &cell)
{
    std::vector<LongEdge> out(MAX_DIRECTIONS - 8);
    for (int d = 8; d < MAX_DIRECTIONS; ++d)
    {
        LongEdge &e = out[static_cast<std::size_t>(d - 8)];
        const double ex = WIDE_DX[d], ey = WIDE_DY[d];
        // The very traversal exactSegmentCost and the motion validator make, from a centre.
        maps::traverseSegment(0.5, 0.5, 0.5 + ex, 0.5 + ey,
                              [&](int cx, int cy, double tIn, double tOut, maps::Step)
                              {
                                  e.ox[e.count] = cx;
                                  e.oy[e.count] = cy;
                                  e.frac[e.count] = tOut - tIn;
                                  ++e.count;
                                  return e.count < MAX_LONG_EDGE_CELLS;
                              });
        // CellSize::scaledLength(sum, ex, ey) as (sum x A) x B.
        e.lengthA = cell.isSquare() ? std::hypot(ex, ey) : std::hypot(ex * cell.dx, ey * cell.dy);
        e.lengthB = cell.isSquare() ? cell.dx : 1.0;
    }
    return out;
}

namespace
{
    /** The wide kernel over line-integral kernel \e base of a width x height lattice. */
    template <class Weights>
    terraplan::objectives::WideLineIntegralKernelT<Weights> wideOf(
        const terraplan::objectives::LineIntegralKernelT<Weights> &base, int width, int height, int connectivity)
    {
        namespace to = terraplan::objectives;
        to::WideLineIntegralKernelT<Weights> k{};
        k.base = base;
        k.width = width;
        k.height = height;
        for (int d = 8; d < connectivity; ++d)
            k.longMask |= 1u << d;
        // halfStep holds dx / 2 (E-W) and dy / 2 (N-S) exactly.
        const terraplan::maps::CellSize cell{2.0 * base.halfStep[0], 2.0 * base.halfStep[2]};
        const auto table = to::longEdges(cell);
        unsigned needs[to::MAX_DIRECTIONS] = {};  // per long direction, the 8-neighbours it crosses
        for (int d = 8; d < to::MAX_DIRECTIONS; ++d)
        {
            const to::LongEdge &e = table[static_cast<std::size_t>(d - 8)];
            for (int i = 0; i < e.count; ++i)
                for (int j = 0; j < 8; ++j)
                    if (e.ox[i] == to::LATTICE_DX[j] && e.oy[i] == to::LATTICE_DY[j])
                        needs[d] |= 1u << j;
            k.count[d] = e.count;
            for (int i = 0; i < e.count; ++i)
            {
                k.offset[d][i] = static_cast<long>(e.oy[i]) * width + e.ox[i];
                k.frac[d][i] = e.frac[i];
            }
            k.lengthA[d] = e.lengthA;
            k.lengthB[d] = e.lengthB;
        }
        for (unsigned m = 0; m < 256; ++m)
            for (int d = 8; d < connectivity; ++d)
                if ((m & needs[d]) == needs[d])
                    k.longByMask[m] |= 1u << d;
        // hx = w_min dx, hy = w_min dy.
        const double shrink = 1.0 - 1e-12;
        k.hdx = base.hx * shrink;
        k.hdy = base.hy * shrink;
        return k;
    }
}  // namespace

terraplan::objectives::WideKernel terraplan::objectives::wideKernel(const LatticeView &view, int connectivity)
{
    if (!isConnectivity(connectivity) || connectivity == 8)
        return std::monostate{};
    return std::visit(
        [&](const auto &base) -> WideKernel
        {
            using K = std::decay_t<decltype(base)>;
            if constexpr (std::is_same_v<K, LineIntegralKernel> || std::is_same_v<K, LineIntegralKernelT<ClassWeights>>)
                return wideOf(base, view.width(), view.height(), connectivity);
            else
                return std::monostate{};
        },
        view.kernel());
}
