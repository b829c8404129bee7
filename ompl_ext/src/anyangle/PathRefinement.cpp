#include <terraplan/ompl_ext/src/anyangle/PathRefinement.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    using terraplan::ompl_ext::detail::anyangle::Point;
    using terraplan::ompl_ext::detail::anyangle::RefineParams;
    using terraplan::ompl_ext::detail::anyangle::SegmentOracle;

    /** A relaxation pass that saves less than this share of the path's cost ends its step (on
        the paper's 2D queries: 40% fewer segment costs than 1e-12 for 0.03% more cost). */
    constexpr double PASS_TOLERANCE = 1e-4;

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
        const double dx = b.x - a.x, dy = b.y - a.y;
        return std::sqrt(dx * dx + dy * dy);  // not std::hypot: glibc's is slow, no overflow here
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
        same cost up to rounding: the line integral is additive). A segment whose pieces would not
        all be valid (a split point on a corner the whole segment passes, a cell side of a blocked
        cell) is kept whole. */
    std::vector<Point> split(const std::vector<Point> &p, double length, SegmentOracle &oracle, bool chebyshev = false)
    {
        if (p.size() < 2 || !(length > 0.0))
            return p;
        std::vector<Point> out{p.front()}, pieces;
        for (std::size_t k = 0; k + 1 < p.size(); ++k)
        {
            const Point a = p[k], b = p[k + 1];
            const double span = chebyshev ? std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) : distance(a, b);
            const int n = std::max(1, static_cast<int>(std::ceil(span / length - 1e-9)));
            pieces.clear();
            bool ok = true;
            Point prev = a;
            for (int j = 1; j < n && ok; ++j)
            {
                const double t = double(j) / n;
                const Point q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
                ok = oracle.validPoint(q) && oracle.valid(prev, q);
                pieces.push_back(q);
                prev = q;
            }
            if (ok && n > 1)
                ok = oracle.valid(prev, b);
            if (ok)
                out.insert(out.end(), pieces.begin(), pieces.end());
            out.push_back(b);
        }
        return out;
    }

    /** One pass of relaxation with step \e h over the inner vertices of \e p that are \e dirty
        (not yet tried at this step since they or a neighbour last changed); segment costs \e seg
        and the flags kept in step with \e p. Returns the cost it saved. */
    double relaxPass(std::vector<Point> &p, std::vector<double> &seg, std::vector<char> &dirty, double h,
                     double maxJoin, Counted &c)
    {
        double saved = 0.0;
        std::size_t i = 1;
        while (i + 1 < p.size())
        {
            if (!dirty[i])
            {
                ++i;
                continue;
            }
            if (c.halt())
                return saved;
            dirty[i] = 0;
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
                    dirty.erase(dirty.begin() + static_cast<long>(i));
                    seg[i - 1] = d;
                    dirty[i - 1] = dirty[i] = 1;
                    saved += cur - d;
                    continue;
                }
            }
            double best = cur, best1 = 0.0, best2 = 0.0;
            Point q{};
            bool found = false;
            // Moves along the axes and the diagonals (h sqrt 2 long).
            static const double moves[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
            for (const auto &u : moves)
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
                dirty[i - 1] = dirty[i] = dirty[i + 1] = 1;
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

terraplan::ompl_ext::detail::anyangle::RefineResult terraplan::ompl_ext::detail::anyangle::refine(
    const std::vector<Point> &poly, SegmentOracle &oracle, const RefineParams &params,
    const std::function<bool()> &stop)
{
    Counted c{oracle, stop};
    // Back to unit steps (a lattice path's collinear runs to their cell centres).
    std::vector<Point> p = split(poly, 1.0, oracle, true);
    std::size_t peak = p.size();
    const double maxJoin = std::max(1.0, params.segmentLength);
    for (unsigned round = 0; round < params.rounds && !c.halt(); ++round)
    {
        p = pull(p, params.span, c);
        p = split(p, params.segmentLength, oracle);
        peak = std::max(peak, p.size());
        std::vector<double> seg = segmentCosts(p, c);
        double h = params.firstStep;
        for (unsigned level = 0; level < params.stepLevels && !c.halt(); ++level, h *= 0.5)
        {
            std::vector<char> dirty(p.size(), 1);  // a new step: every vertex is tried again
            for (unsigned pass = 0; pass < params.passes && !c.halt(); ++pass)
                if (!(relaxPass(p, seg, dirty, h, maxJoin, c) > PASS_TOLERANCE * sum(seg)))
                    break;
        }
    }
    p = pull(p, params.span, c);  // collinear vertices out
    RefineResult r;
    r.cost = sum(segmentCosts(p, c));
    r.points = std::move(p);
    r.evaluations = c.evaluations;
    r.stopped = c.stopped;
    r.peakVertices = peak;
    return r;
}
