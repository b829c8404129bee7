#include <terraplan/ompl_ext/src/lattice/LowerBoundField.h>

#include <terraplan/maps/DistanceTransform.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                namespace
                {
                    constexpr double INF = std::numeric_limits<double>::infinity();
                    constexpr float FINF = std::numeric_limits<float>::infinity();

                    /** Heap order: the smallest value on top. */
                    struct Later
                    {
                        bool operator()(const std::pair<double, std::uint32_t> &a,
                                        const std::pair<double, std::uint32_t> &b) const
                        {
                            return a.first > b.first;
                        }
                    };
                }  // namespace

                LowerBoundField::LowerBoundField(unsigned width, unsigned height,
                                                 std::function<float(std::uint32_t)> weight,
                                                 std::vector<RelaxedMove> moves)
                    : width_(width), height_(height)
                {
                    if (width == 0 || height == 0)
                        throw std::invalid_argument("LowerBoundField: empty map");
                    // The border: as wide as any cell or end offset reaches, so that from a cell
                    // inside the map every offset stays inside the padded arrays.
                    int reach = 0;
                    for (const RelaxedMove &m : moves)
                    {
                        if (!(m.weightedMetres >= 0.0) || !std::isfinite(m.weightedMetres) || m.cells.empty())
                            throw std::invalid_argument(
                                "LowerBoundField: a move needs a finite weightedMetres >= 0 and its cells");
                        reach = std::max({reach, std::abs(m.dx), std::abs(m.dy)});
                        for (const auto &c : m.cells)
                            reach = std::max({reach, std::abs(c[0]), std::abs(c[1])});
                    }
                    pad_ = static_cast<unsigned>(reach);
                    stride_ = static_cast<std::size_t>(width_) + 2 * pad_;
                    const std::size_t rows = static_cast<std::size_t>(height_) + 2 * pad_;
                    if (stride_ * rows > std::numeric_limits<std::uint32_t>::max())
                        throw std::invalid_argument("LowerBoundField: " + std::to_string(width_) + " x " +
                                                    std::to_string(height_) + " cells and a border of " +
                                                    std::to_string(pad_) + " exceed 2^32 cells");
                    weight_.assign(stride_ * rows, FINF);
                    double least = INF;
                    for (std::uint32_t y = 0; y < height_; ++y)
                        for (std::uint32_t x = 0; x < width_; ++x)
                        {
                            const std::uint32_t c = y * width_ + x;
                            float w = weight(c);
                            if (std::isnan(w) || w < 0.f)
                                throw std::invalid_argument("LowerBoundField: weight of cell " + std::to_string(c) +
                                                            " is negative or NaN");
                            weight_[padded(c)] = w;
                            if (w < FINF)
                                least = std::min(least, static_cast<double>(w));
                        }
                    minWeight_ = std::isfinite(least) ? least : 0.0;
                    value_.assign(weight_.size(), INF);

                    // Group by displacement; within a group, one move per distinct set of cells
                    // (the least weightedMetres), by increasing weightedMetres.
                    std::map<std::pair<int, int>, std::map<std::vector<std::array<int, 2>>, double>> byEnd;
                    for (RelaxedMove &m : moves)
                    {
                        std::sort(m.cells.begin(), m.cells.end());
                        m.cells.erase(std::unique(m.cells.begin(), m.cells.end()), m.cells.end());
                        auto &sets = byEnd[{m.dx, m.dy}];
                        auto it = sets.find(m.cells);
                        if (it == sets.end())
                            sets.emplace(m.cells, m.weightedMetres);
                        else
                            it->second = std::min(it->second, m.weightedMetres);
                    }
                    const auto linear = [this](int dx, int dy)
                    { return static_cast<std::int64_t>(dy) * static_cast<std::int64_t>(stride_) + dx; };
                    for (const auto &[end, sets] : byEnd)
                    {
                        std::vector<std::pair<double, const std::vector<std::array<int, 2>> *>> order;
                        for (const auto &[cells, metres] : sets)
                            order.emplace_back(metres, &cells);
                        std::stable_sort(order.begin(), order.end(),
                                         [](const auto &a, const auto &b) { return a.first < b.first; });
                        Group g{linear(end.first, end.second), order.front().first,
                                static_cast<std::uint32_t>(moves_.size()), static_cast<std::uint32_t>(order.size())};
                        for (const auto &[metres, cells] : order)
                        {
                            // Cells far from both ends first: there a narrow road is blocked soonest
                            // (both end cells are usually free), so blocked moves stop early.
                            std::vector<std::array<int, 2>> c = *cells;
                            // A copy: C++17 lambdas cannot capture a structured binding (clang refuses).
                            const auto to = end;
                            const auto away = [to](const std::array<int, 2> &o)
                            {
                                const int a = std::max(std::abs(o[0]), std::abs(o[1]));
                                const int b = std::max(std::abs(o[0] - to.first), std::abs(o[1] - to.second));
                                return std::min(a, b);
                            };
                            std::stable_sort(c.begin(), c.end(),
                                             [&](const auto &a, const auto &b) { return away(a) > away(b); });
                            moves_.push_back({metres, static_cast<std::uint32_t>(offsets_.size()),
                                              static_cast<std::uint32_t>(c.size())});
                            for (const auto &o : c)
                                offsets_.push_back(linear(o[0], o[1]));
                        }
                        groups_.push_back(g);
                    }
                    // By linear offset: the loop over a cell's groups then walks memory in one direction.
                    std::sort(groups_.begin(), groups_.end(),
                              [](const Group &a, const Group &b) { return a.delta < b.delta; });
                }

                void LowerBoundField::blockTightCells(maps::CellSize cell, double radius, unsigned subdivisions)
                {
                    if (!(radius > 0.0))
                        return;
                    if (subdivisions == 0)
                        throw std::invalid_argument("LowerBoundField::blockTightCells: subdivisions must be >= 1");
                    const int w = static_cast<int>(width_), h = static_cast<int>(height_);
                    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * h);
                    for (std::uint32_t c = 0; c < blocked.size(); ++c)
                        blocked[c] = !(weight_[padded(c)] < FINF);
                    // The distance from each centre (exact, in float), then per cell: kept when its
                    // centre is far enough; blocked when even its farthest point may not be (the
                    // distance is 1-Lipschitz: no point is farther than the centre's distance plus the
                    // half diagonal); otherwise decided on s x s sub-cells, each by the exact distance
                    // of its centre (the blocked cells near it, the map's edges) plus its own half
                    // diagonal. The margin covers the float rounding of the transform.
                    const std::vector<float> d = maps::distanceToBlocked(w, h, blocked, cell);
                    const double half = 0.5 * std::hypot(cell.dx, cell.dy);
                    const double margin = 1e-6 * (radius + half) + 1e-9;
                    const unsigned s = subdivisions;
                    const double subHalf = half / s;
                    const int reachX = static_cast<int>(std::ceil(radius / cell.dx)) + 1;
                    const int reachY = static_cast<int>(std::ceil(radius / cell.dy)) + 1;
                    const auto exact = [&](double px, double py)  // [m], the map's corner at (0, 0), y down
                    {
                        double best = std::min({px, py, w * cell.dx - px, h * cell.dy - py});
                        const int cx = static_cast<int>(px / cell.dx), cy = static_cast<int>(py / cell.dy);
                        for (int y = std::max(0, cy - reachY); y <= std::min(h - 1, cy + reachY); ++y)
                            for (int x = std::max(0, cx - reachX); x <= std::min(w - 1, cx + reachX); ++x)
                                if (blocked[static_cast<std::size_t>(y) * w + x])
                                {
                                    const double ex = std::max({x * cell.dx - px, 0.0, px - (x + 1) * cell.dx});
                                    const double ey = std::max({y * cell.dy - py, 0.0, py - (y + 1) * cell.dy});
                                    best = std::min(best, std::hypot(ex, ey));
                                }
                        return best;
                    };
                    std::vector<std::uint32_t> tight;
                    for (int y = 0; y < h; ++y)
                        for (int x = 0; x < w; ++x)
                        {
                            const std::uint32_t c = static_cast<std::uint32_t>(y * w + x);
                            if (blocked[c] || d[c] >= radius)
                                continue;
                            bool holds = false;
                            if (d[c] + half + margin >= radius)
                                for (unsigned j = 0; j < s && !holds; ++j)
                                    for (unsigned i = 0; i < s && !holds; ++i)
                                        holds = exact((x + (i + 0.5) / s) * cell.dx, (y + (j + 0.5) / s) * cell.dy) +
                                                    subHalf + margin >=
                                                radius;
                            if (!holds)
                                tight.push_back(c);
                        }
                    // Blocked only now: the distances above are to the map's own blocked cells.
                    for (const std::uint32_t c : tight)
                        weight_[padded(c)] = FINF;
                }

                double LowerBoundField::edgeCost(const Group &g, std::size_t v) const
                {
                    const float *w = weight_.data() + v;
                    double best = INF;
                    const Move *m = moves_.data() + g.firstMove;
                    const Move *end = m + g.moveCount;
                    for (; m != end; ++m)
                    {
                        // Moves by increasing weightedMetres: none after this one can do better.
                        if (m->weightedMetres * minWeight_ >= best)
                            break;
                        float least = FINF;
                        const std::int64_t *o = offsets_.data() + m->first;
                        const std::int64_t *oEnd = o + m->count;
                        for (; o != oEnd; ++o)
                        {
                            const float x = w[*o];
                            if (!(x < FINF))
                                break;
                            least = x < least ? x : least;
                        }
                        if (o == oEnd)
                            best = std::min(best, m->weightedMetres * static_cast<double>(least));
                    }
                    return best;
                }

                void LowerBoundField::compute(const std::vector<std::uint32_t> &seeds, double bound)
                {
                    std::vector<std::pair<std::uint32_t, double>> valued;
                    valued.reserve(seeds.size());
                    for (const std::uint32_t s : seeds)
                        valued.emplace_back(s, 0.0);
                    computeFrom(valued, bound);
                }

                void LowerBoundField::computeFrom(const std::vector<std::pair<std::uint32_t, double>> &seeds,
                                                  double bound)
                {
                    if (std::isnan(bound))
                        throw std::invalid_argument("LowerBoundField::compute: NaN bound");
                    bound_ = bound;
                    std::fill(value_.begin(), value_.end(), INF);
                    heap_.clear();
                    settled_ = 0;
                    const std::size_t cells = static_cast<std::size_t>(width_) * height_;
                    for (const auto &[s, v] : seeds)
                    {
                        if (s >= cells)
                            throw std::invalid_argument("LowerBoundField::compute: seed cell " + std::to_string(s) +
                                                        " outside the " + std::to_string(width_) + " x " +
                                                        std::to_string(height_) + " map");
                        if (!(v >= 0.0))
                            throw std::invalid_argument("LowerBoundField::compute: seed cell " + std::to_string(s) +
                                                        " has a negative or NaN value");
                        const std::size_t p = padded(s);
                        if (v < value_[p])
                        {
                            value_[p] = v;
                            if (v <= bound)
                                heap_.emplace_back(v, static_cast<std::uint32_t>(p));
                        }
                    }
                    std::make_heap(heap_.begin(), heap_.end(), Later());
                    double *value = value_.data();
                    const float *weight = weight_.data();
                    const Group *gBegin = groups_.data();
                    const Group *gEnd = gBegin + groups_.size();
                    while (!heap_.empty())
                    {
                        std::pop_heap(heap_.begin(), heap_.end(), Later());
                        const auto [f, u] = heap_.back();
                        heap_.pop_back();
                        if (f > value[u])
                            continue;  // stale: the cell was settled cheaper
                        if (f > bound)
                            break;
                        ++settled_;
                        // Backwards: the predecessors v = u - d of the moves of displacement d.
                        for (const Group *g = gBegin; g != gEnd; ++g)
                        {
                            const std::size_t v = static_cast<std::size_t>(static_cast<std::int64_t>(u) - g->delta);
                            // Blocked first: most cells of a road map are, and the weights are
                            // the smaller array.
                            if (!(weight[v] < FINF))
                                continue;  // blocked, or outside the map
                            if (value[v] <= f + g->leastMetres * minWeight_)
                                continue;  // no edge of this group can improve it
                            const double c = edgeCost(*g, v);
                            const double nf = f + c;
                            if (nf < value[v])
                            {
                                value[v] = nf;
                                if (nf <= bound)
                                {
                                    heap_.emplace_back(nf, static_cast<std::uint32_t>(v));
                                    std::push_heap(heap_.begin(), heap_.end(), Later());
                                }
                            }
                        }
                    }
                }

                std::size_t LowerBoundField::bytes() const
                {
                    return weight_.capacity() * sizeof(float) + value_.capacity() * sizeof(double) +
                           groups_.capacity() * sizeof(Group) + moves_.capacity() * sizeof(Move) +
                           offsets_.capacity() * sizeof(std::int64_t) +
                           heap_.capacity() * sizeof(std::pair<double, std::uint32_t>);
                }

                std::vector<double> radialLowerBounds(const LowerBoundField &field, unsigned width, maps::CellSize cell,
                                                      double gx, double gy, const std::vector<std::uint32_t> &cells)
                {
                    // Metric coordinates [m] with y down (distances only).
                    const double px = gx * cell.dx, py = gy * cell.dy;
                    const auto centreDistance = [&](std::uint32_t c)
                    { return std::hypot((c % width + 0.5) * cell.dx - px, (c / width + 0.5) * cell.dy - py); };
                    double reach = 0.0;
                    for (const std::uint32_t c : cells)
                        reach = std::max(reach, centreDistance(c));
                    if (cells.empty())
                        return {};
                    const int height = static_cast<int>(field.height());
                    const int x0 = std::max(0, static_cast<int>(std::floor((px - reach) / cell.dx)) - 1);
                    const int x1 = std::min(static_cast<int>(width) - 1, static_cast<int>((px + reach) / cell.dx) + 1);
                    const int y0 = std::max(0, static_cast<int>(std::floor((py - reach) / cell.dy)) - 1);
                    const int y1 = std::min(height - 1, static_cast<int>((py + reach) / cell.dy) + 1);
                    // Each usable cell meets the circles of radii [near, far]: events at both ends.
                    struct Event
                    {
                        double r;
                        bool start;
                        float w;
                    };
                    std::vector<Event> events;
                    for (int y = y0; y <= y1; ++y)
                        for (int x = x0; x <= x1; ++x)
                        {
                            const float w = field.weight(static_cast<std::uint32_t>(y) * width + x);
                            if (!(w < FINF))
                                continue;
                            const double ax = x * cell.dx, bx = (x + 1) * cell.dx, ay = y * cell.dy,
                                         by = (y + 1) * cell.dy;
                            const double near =
                                std::hypot(std::max({ax - px, 0.0, px - bx}), std::max({ay - py, 0.0, py - by}));
                            if (near > reach)
                                continue;
                            const double far = std::hypot(std::max(px - ax, bx - px), std::max(py - ay, by - py));
                            events.push_back({near, true, w});
                            events.push_back({far, false, w});
                        }
                    std::sort(events.begin(), events.end(), [](const Event &a, const Event &b) { return a.r < b.r; });
                    // Breakpoints and the integral up to each: on (r_i, r_i+1) the usable cells are
                    // those started at or before r_i and not ended at or before it.
                    std::vector<double> at{0.0}, integral{0.0}, slope;
                    std::multiset<float> active;
                    std::size_t e = 0;
                    double r = 0.0, sum = 0.0;
                    while (r < reach)
                    {
                        for (; e < events.size() && events[e].r <= r; ++e)
                            if (events[e].start)
                                active.insert(events[e].w);
                            else
                                active.erase(active.find(events[e].w));
                        const double next = e < events.size() ? std::min(events[e].r, reach) : reach;
                        const double w = active.empty() ? INF : static_cast<double>(*active.begin());
                        if (next > r)
                        {
                            slope.push_back(w);
                            sum = std::isinf(w) ? INF : sum + w * (next - r);
                            at.push_back(next);
                            integral.push_back(sum);
                        }
                        r = next;
                    }
                    std::vector<double> out;
                    out.reserve(cells.size());
                    for (const std::uint32_t c : cells)
                    {
                        const double d = centreDistance(c);
                        const std::size_t i =
                            static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), d) - at.begin()) - 1;
                        if (i + 1 >= at.size())
                            out.push_back(integral[i]);
                        else
                            out.push_back(std::isinf(slope[i]) ? (d > at[i] ? INF : integral[i])
                                                               : integral[i] + slope[i] * (d - at[i]));
                    }
                    return out;
                }

                double referenceRadius(const state_spaces::VehicleModel &vehicle)
                {
                    const auto &p = vehicle.footprint;
                    if (p.size() < 3)
                        return 0.0;
                    double r = INF;
                    for (std::size_t i = 0; i < p.size(); ++i)
                    {
                        const auto &a = p[i];
                        const auto &b = p[(i + 1) % p.size()];
                        const double ex = b[0] - a[0], ey = b[1] - a[1];
                        const double len = std::hypot(ex, ey);
                        if (!(len > 0.0))
                            continue;
                        // Counter-clockwise: the inside is on the left of each edge.
                        const double left = (ex * (0.0 - a[1]) - ey * (0.0 - a[0])) / len;
                        r = std::min(r, left);
                    }
                    return std::isfinite(r) && r > 0.0 ? r : 0.0;
                }
            }  // namespace lattice
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan
