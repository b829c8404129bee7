#include <terraplan/ompl_ext/src/lattice/SureCells.h>

#include <cmath>
#include <map>

std::vector<terraplan::state_spaces::BodyPoint> terraplan::ompl_ext::detail::lattice::shrunkFootprint(
    const std::vector<state_spaces::BodyPoint> &footprint, double margin)
{
    const std::size_t n = footprint.size();
    if (n < 3)
        return {};
    // Each edge's line moved inwards (to its left: the polygon is counter-clockwise).
    struct Line
    {
        double px, py, ex, ey;
    };
    std::vector<Line> lines(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto &a = footprint[i];
        const auto &b = footprint[(i + 1) % n];
        const double ex = b[0] - a[0], ey = b[1] - a[1];
        const double len = std::hypot(ex, ey);
        if (!(len > 0.0))
            return {};
        lines[i] = {a[0] - ey / len * margin, a[1] + ex / len * margin, ex, ey};
    }
    std::vector<state_spaces::BodyPoint> out(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        // Vertex i: where the lines of edges i - 1 and i meet.
        const Line &p = lines[(i + n - 1) % n];
        const Line &q = lines[i];
        const double det = p.ex * q.ey - p.ey * q.ex;
        if (std::abs(det) < 1e-15)
            return {};
        const double t = ((q.px - p.px) * q.ey - (q.py - p.py) * q.ex) / det;
        out[i] = {p.px + t * p.ex, p.py + t * p.ey};
    }
    // Still counter-clockwise and convex (it vanishes when the margin is too large).
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto &a = out[i], &b = out[(i + 1) % n], &c = out[(i + 2) % n];
        if ((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) <= 0.0)
            return {};
    }
    return out;
}

terraplan::ompl_ext::detail::lattice::SureCells::SureCells(const state_spaces::MotionPrimitives &primitives)
    : primitives_(primitives), shrunk_(primitives.vehicle())
{
    constexpr double MARGIN = 0.05;  // [m]
    shrunk_.footprint = shrunkFootprint(shrunk_.footprint, MARGIN);
    // The sweep inflates each sample by (1 + |k| R) x step / 2 (k <= 1 / turning radius): a
    // tenth of the margin.
    const double rate = 1.0 + shrunk_.bodyRadius() / std::max(shrunk_.turningRadius, 1e-6);
    step_ = std::min(0.005, 0.2 * MARGIN / rate);
    cells_.resize(primitives.headings());
    done_.resize(primitives.headings());
    for (unsigned h = 0; h < primitives.headings(); ++h)
    {
        cells_[h].resize(primitives.from(h).size());
        done_[h].assign(primitives.from(h).size(), 0);
    }
}

const std::vector<terraplan::state_spaces::CellOffset> &terraplan::ompl_ext::detail::lattice::SureCells::of(unsigned h,
                                                                                                            unsigned k)
{
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!done_[h][k])
    {
        if (!shrunk_.footprint.empty())
            cells_[h][k] = state_spaces::sweptCells(shrunk_, primitives_.cell(), primitives_.from(h)[k].curve, step_);
        done_[h][k] = 1;
    }
    return cells_[h][k];
}

std::size_t terraplan::ompl_ext::detail::lattice::SureCells::bytes() const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    std::size_t b = 0;
    for (const auto &list : cells_)
        for (const auto &c : list)
            b += c.capacity() * sizeof(state_spaces::CellOffset);
    return b;
}

std::shared_ptr<terraplan::ompl_ext::detail::lattice::SureCells> terraplan::ompl_ext::detail::lattice::sureCellsOf(
    const state_spaces::MotionPrimitives &primitives)
{
    static std::mutex mutex;
    static std::map<const void *, std::shared_ptr<SureCells>> cache;  // by the primitives' shared data
    const void *key = primitives.from(0).data();
    const std::lock_guard<std::mutex> lock(mutex);
    auto &entry = cache[key];
    if (!entry)
        entry = std::make_shared<SureCells>(primitives);
    return entry;
}
