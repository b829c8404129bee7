#include <terraplan/ompl_ext/src/anyangle/PathRefinement.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    using terraplan::ompl_ext::detail::anyangle::Point;
    using terraplan::ompl_ext::detail::anyangle::RefineParams;
    using terraplan::ompl_ext::detail::anyangle::SegmentOracle;

    /** The oracle with its cost calls counted, and a stop flag latched once \e stop fired. */
    struct Counted
    {
        SegmentOracle &oracle;
        const std::function<bool()> &stop;
        std::uint64_t evaluations{0};
        bool stopped{false};

        double cost(const Point &a, const Point &b)
        {
            ++evaluations;
            return oracle.cost(a, b);
        }
        bool halt()
        {
            if (!stopped && stop && stop())
                stopped = true;
            return stopped;
        }
    };

    double distance(const Point &a, const Point &b)
    {
        return std::hypot(b.x - a.x, b.y - a.y);
    }

    /** The exact cost of each segment of \e p. */
    std::vector<double> segmentCosts(const std::vector<Point> &p, Counted &c)
    {
        std::vector<double> seg(p.size() > 1 ? p.size() - 1 : 0);
        for (std::size_t k = 0; k + 1 < p.size(); ++k)
            seg[k] = c.cost(p[k], p[k + 1]);
        return seg;
    }

    /** Greedy string pulling: from each kept vertex, the farthest vertex within \e span whose
        segment costs no more than the path between them and is valid. Never dearer. */
    std::vector<Point> pull(const std::vector<Point> &p, unsigned span, Counted &c)
    {
        const std::size_t n = p.size();
        if (n < 3)
            return p;
        const std::vector<double> seg = segmentCosts(p, c);
        std::vector<double> prefix(n, 0.0);
        for (std::size_t k = 1; k < n; ++k)
            prefix[k] = prefix[k - 1] + seg[k - 1];
        std::vector<Point> out{p.front()};
        std::vector<std::size_t> candidates;
        std::size_t i = 0;
        while (i + 1 < n)
        {
            std::size_t best = i + 1;
            if (!c.halt())
            {
                candidates.clear();
                const std::size_t last = std::min<std::size_t>(n - 1, i + std::max(2u, span));
                for (std::size_t j = i + 2; j <= last; ++j)
                    if (c.cost(p[i], p[j]) <= prefix[j] - prefix[i])
                        candidates.push_back(j);
                // The farthest valid one (the cost is infinite on blocked cells, so nearly always
                // the first tried).
                for (auto it = candidates.rbegin(); it != candidates.rend(); ++it)
                    if (c.oracle.valid(p[i], p[*it]))
                    {
                        best = *it;
                        break;
                    }
            }
            out.push_back(p[best]);
            i = best;
        }
        return out;
    }

    /** Every segment split into equal pieces of at most \e length (the same cells crossed, the
        same cost up to rounding: the line integral is additive). */
    std::vector<Point> split(const std::vector<Point> &p, double length)
    {
        if (p.size() < 2 || !(length > 0.0))
            return p;
        std::vector<Point> out{p.front()};
        for (std::size_t k = 0; k + 1 < p.size(); ++k)
        {
            const Point a = p[k], b = p[k + 1];
            const int pieces = std::max(1, static_cast<int>(std::ceil(distance(a, b) / length - 1e-9)));
            for (int j = 1; j < pieces; ++j)
            {
                const double t = double(j) / pieces;
                out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
            }
            out.push_back(b);
        }
        return out;
    }

    /** One pass of relaxation with step \e h over the inner vertices of \e p (segment costs
        \e seg kept in step). Returns the cost it saved. */
    double relaxPass(std::vector<Point> &p, std::vector<double> &seg, double h, double maxJoin, Counted &c)
    {
        static const double DIRS[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
        double saved = 0.0;
        std::size_t i = 1;
        while (i + 1 < p.size())
        {
            if (c.halt())
                return saved;
            const Point a = p[i - 1], v = p[i], b = p[i + 1];
            const double cur = seg[i - 1] + seg[i];
            // Removal: when not dearer (short joins only, so that later steps can still bend them).
            if (distance(a, b) <= maxJoin)
            {
                const double d = c.cost(a, b);
                if (d <= cur && c.oracle.valid(a, b))
                {
                    p.erase(p.begin() + static_cast<long>(i));
                    seg.erase(seg.begin() + static_cast<long>(i));
                    seg[i - 1] = d;
                    saved += cur - d;
                    continue;
                }
            }
            double best = cur, best1 = 0.0, best2 = 0.0;
            Point q{};
            bool found = false;
            for (const auto &u : DIRS)
            {
                const Point w{v.x + h * u[0], v.y + h * u[1]};
                const double c1 = c.cost(a, w);
                if (!(c1 < best))
                    continue;
                const double c2 = c.cost(w, b);
                if (c1 + c2 < best)
                {
                    best = c1 + c2;
                    best1 = c1;
                    best2 = c2;
                    q = w;
                    found = true;
                }
            }
            if (found && best < cur && c.oracle.validPoint(q) && c.oracle.valid(a, q) && c.oracle.valid(q, b))
            {
                p[i] = q;
                seg[i - 1] = best1;
                seg[i] = best2;
                saved += cur - best;
            }
            ++i;
        }
        return saved;
    }

    double sum(const std::vector<double> &v)
    {
        double s = 0.0;
        for (double x : v)
            s += x;
        return s;
    }
}  // namespace

std::vector<Point> terraplan::ompl_ext::detail::anyangle::densify(const std::vector<Point> &poly)
{
    std::vector<Point> out;
    if (poly.empty())
        return out;
    out.push_back(poly.front());
    for (std::size_t k = 0; k + 1 < poly.size(); ++k)
    {
        const Point a = poly[k], b = poly[k + 1];
        const double steps = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
        const int pieces = std::max(1, static_cast<int>(std::ceil(steps - 1e-9)));
        for (int j = 1; j < pieces; ++j)
        {
            const double t = double(j) / pieces;
            out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
        out.push_back(b);
    }
    return out;
}

terraplan::ompl_ext::detail::anyangle::RefineResult terraplan::ompl_ext::detail::anyangle::refine(
    const std::vector<Point> &poly, SegmentOracle &oracle, const RefineParams &params,
    const std::function<bool()> &stop)
{
    Counted c{oracle, stop};
    std::vector<Point> p = densify(poly);
    const double maxJoin = std::max(1.0, params.segmentLength);
    for (unsigned round = 0; round < params.rounds && !c.halt(); ++round)
    {
        p = pull(p, params.span, c);
        p = split(p, params.segmentLength);
        std::vector<double> seg = segmentCosts(p, c);
        double h = 0.5;
        for (unsigned level = 0; level < params.stepLevels && !c.halt(); ++level, h *= 0.5)
            for (unsigned pass = 0; pass < params.passes && !c.halt(); ++pass)
                if (!(relaxPass(p, seg, h, maxJoin, c) > 1e-12 * sum(seg)))
                    break;
    }
    p = pull(p, params.span, c);  // collinear vertices out
    RefineResult r;
    r.cost = sum(segmentCosts(p, c));
    r.points = std::move(p);
    r.evaluations = c.evaluations;
    r.stopped = c.stopped;
    return r;
}
