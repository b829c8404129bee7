#include <terraplan/objectives/LatticeView.h>

#include <algorithm>
#include <exception>
#include <numeric>
#include <system_error>
#include <thread>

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
