#include <terraplan/ompl_ext/src/niaco/Workspace.h>

#include <algorithm>

std::uint32_t terraplan::ompl_ext::detail::niaco::Worker::nextGeneration()
{
    std::uint32_t gen = ++generation;
    if (gen == 0)  // wrapped: the only time the stamps are cleared
    {
        std::fill(stamp.begin(), stamp.end(), 0u);
        gen = generation = 1;
    }
    return gen;
}

std::size_t terraplan::ompl_ext::detail::niaco::Workspace::bytes() const
{
    std::size_t b = tau.capacity() * sizeof(float) + flags.capacity() + hop.capacity() * sizeof(std::uint32_t) +
                    queue.capacity() * sizeof(CellIndex) + best.capacity() * sizeof(CellIndex) +
                    goals.capacity() * sizeof(CellIndex) + grid.bytes() + refined.capacity() * sizeof(CellIndex);
    for (const auto &w : workers)
        b += w.stamp.capacity() * sizeof(std::uint32_t);
    for (const auto &a : ants)
        b += (a.path.capacity() + a.dead.capacity()) * sizeof(CellIndex);
    return b;
}
