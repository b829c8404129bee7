#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_LANDMARKS_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_LANDMARKS_H

// ALT landmarks (A*, landmarks, triangle inequality) for the lattice search: per landmark L a
// cost field (search/CostField.h), and per query the heuristic
//   h(n) = max over the active landmarks of  d(n, L) - max_t d(t, L)   and  min_t d(L, t) - d(L, n),
// each a lower bound of d(n, T) by the triangle inequality, and consistent (a potential plus a
// constant). A. V. Goldberg, C. Harrelson, Computing the shortest path: A* search meets graph
// theory, SODA 2005.

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/src/search/CostField.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Landmark cost fields of one lattice and objective, kept across solves: \e stride
                fields of a float per cell, field k at field[k * cells]: d(c, L_i) in field i (the
                cost-to-go to L_i, TO_SOURCES) and, unless \e symmetric, d(L_i, c) in field
                count + i (FROM_SOURCES). With symmetric edge costs (symmetricEdges()) one field
                serves both ways. Every value is the largest float <= the exact double cost (+inf
                where unreached). Field by field, so that a cell's neighbours share cache lines. */
            struct LandmarkSet
            {
                int width{0}, height{0};
                std::vector<CellIndex> cells;  ///< the landmark cells, in the order chosen
                bool symmetric{false};
                int stride{0};
                std::vector<float> field;  ///< field k of cell c: field[k * cells + c]
                double maxFinite{0.0};     ///< the largest finite value of any field
                double seconds{0.0};       ///< time spent computing them [s]

                int count() const { return static_cast<int>(cells.size()); }
                std::size_t bytes() const
                {
                    return field.capacity() * sizeof(float) + cells.capacity() * sizeof(CellIndex);
                }
                std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
                /** The field d(., L_i). */
                const float *to(int i) const { return field.data() + static_cast<std::size_t>(i) * size(); }
                /** The field d(L_i, .). */
                const float *from(int i) const { return to(symmetric ? i : count() + i); }
            };

            /** Whether every edge a -> b of the kernel has its reverse b -> a, of the same cost
                (then d(a, b) = d(b, a) and one landmark field serves both ways). */
            template <class Kernel>
            bool symmetricEdges(const Kernel &k, int width, int height)
            {
                const long w = width;
                const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
                for (std::size_t c = 0; c < n; ++c)
                    for (unsigned m = k.edges(static_cast<CellIndex>(c)); m; m &= m - 1)
                    {
                        const int d = __builtin_ctz(m);
                        const int o = oppositeDirection(d);
                        const CellIndex a = static_cast<CellIndex>(c);
                        const CellIndex b =
                            static_cast<CellIndex>(long(c) + objectives::LATTICE_DY[d] * w + objectives::LATTICE_DX[d]);
                        if (!((k.edges(b) >> o) & 1u) || k.edge(a, b, d) != k.edge(b, a, o))
                            return false;
                    }
                return true;
            }

            /** The default first cell of the landmark choice: the cell with an edge nearest the
                lattice's centre (ties: the lowest index); the lattice size when none has one. */
            template <class Kernel>
            CellIndex centreSeed(const Kernel &k, int width, int height)
            {
                const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
                CellIndex best = static_cast<CellIndex>(n);
                double bestD = std::numeric_limits<double>::infinity();
                const double cx = 0.5 * (width - 1), cy = 0.5 * (height - 1);
                for (std::size_t c = 0; c < n; ++c)
                    if (k.edges(static_cast<CellIndex>(c)))
                    {
                        const double dx = double(c % width) - cx, dy = double(c / width) - cy;
                        const double d2 = dx * dx + dy * dy;
                        if (d2 < bestD)
                        {
                            bestD = d2;
                            best = static_cast<CellIndex>(c);
                        }
                    }
                return best;
            }

            /** Fields of the landmark \e cell into slot \e slot of \e set (and its maxFinite). */
            template <class Kernel>
            bool addLandmarkFields(const Kernel &k, LandmarkSet &set, int slot, CellIndex cell, std::vector<float> &tmp,
                                   const ompl::base::PlannerTerminationCondition &ptc)
            {
                const std::size_t n = tmp.size();
                const int count = static_cast<int>(set.cells.size());
                for (int way = 0; way < (set.symmetric ? 1 : 2); ++way)
                {
                    const FieldDirection dir = way == 0 ? FieldDirection::TO_SOURCES : FieldDirection::FROM_SOURCES;
                    if (!costField(k, set.width, set.height, {cell}, dir, tmp.data(), nullptr, ptc))
                        return false;
                    float *out = set.field.data() + static_cast<std::size_t>(slot + way * count) * n;
                    for (std::size_t c = 0; c < n; ++c)
                    {
                        out[c] = tmp[c];
                        if (std::isfinite(tmp[c]))
                            set.maxFinite = std::max(set.maxFinite, double(tmp[c]));
                    }
                }
                return true;
            }

            /** Landmarks by farthest-point selection, deterministic: the first is the cell
                farthest (largest finite d(c, s)) from the seed s = centreSeed(); each next one the
                cell whose least finite d(c, L_i) over the landmarks so far is largest (ties: the
                lowest index). So they spread over the seed's connected part of the lattice, on
                its rim; cells that reach none of them are never chosen. Stops early, with fewer
                landmarks, when no cell is farther than 0 from the chosen ones. \e given non-empty:
                those cells instead (in tests: blocked cells, other parts). False if \e ptc
                stopped it (\e set is then empty). */
            template <class Kernel>
            bool buildLandmarks(const Kernel &k, int width, int height, int count, LandmarkSet &set,
                                const ompl::base::PlannerTerminationCondition &ptc,
                                const std::vector<CellIndex> &given = {})
            {
                set = LandmarkSet();
                set.width = width;
                set.height = height;
                const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
                if (!given.empty())
                    count = static_cast<int>(given.size());
                if (count <= 0 || n == 0)
                    return true;
                set.symmetric = symmetricEdges(k, width, height);
                set.stride = set.symmetric ? count : 2 * count;
                set.field.assign(n * static_cast<std::size_t>(set.stride), std::numeric_limits<float>::infinity());
                set.cells.assign(static_cast<std::size_t>(count), 0);
                std::vector<float> tmp(n);
                std::vector<float> nearest;  // per cell, the least finite d(c, L_i) so far
                CellIndex next = 0;
                if (given.empty())
                {
                    const CellIndex seed = centreSeed(k, width, height);
                    if (seed >= n)
                    {
                        set = LandmarkSet();
                        return true;
                    }
                    if (!costField(k, width, height, {seed}, FieldDirection::TO_SOURCES, tmp.data(), nullptr, ptc))
                    {
                        set = LandmarkSet();
                        return false;
                    }
                    nearest = tmp;
                }
                int made = 0;
                for (; made < count; ++made)
                {
                    if (given.empty())
                    {
                        // The farthest cell from everything chosen (the seed for the first).
                        float far = 0.0f;
                        bool any = false;
                        for (std::size_t c = 0; c < n; ++c)
                            if (std::isfinite(nearest[c]) && nearest[c] > far)
                            {
                                far = nearest[c];
                                next = static_cast<CellIndex>(c);
                                any = true;
                            }
                        if (!any)
                            break;
                    }
                    else
                        next = given[static_cast<std::size_t>(made)];
                    set.cells[static_cast<std::size_t>(made)] = next;
                    if (!addLandmarkFields(k, set, made, next, tmp, ptc))
                    {
                        set = LandmarkSet();
                        return false;
                    }
                    if (given.empty())
                        for (std::size_t c = 0; c < n; ++c)
                            nearest[c] = made == 0 ? tmp[c] : std::min(nearest[c], tmp[c]);
                }
                if (made < count)
                {
                    // Fewer than asked: repack the fields to the new stride.
                    LandmarkSet packed;
                    packed.width = width;
                    packed.height = height;
                    packed.symmetric = set.symmetric;
                    packed.cells.assign(set.cells.begin(), set.cells.begin() + made);
                    packed.stride = set.symmetric ? made : 2 * made;
                    packed.maxFinite = set.maxFinite;
                    packed.field.resize(n * static_cast<std::size_t>(packed.stride));
                    for (int i = 0; i < made; ++i)
                    {
                        std::copy(set.to(i), set.to(i) + n, packed.field.data() + static_cast<std::size_t>(i) * n);
                        if (!set.symmetric)
                            std::copy(set.from(i), set.from(i) + n,
                                      packed.field.data() + static_cast<std::size_t>(made + i) * n);
                    }
                    set = std::move(packed);
                }
                return true;
            }

            /** The landmarks used per query at most (those with the largest bound at the start):
                fewer loads per relaxation, most of the bound. */
            constexpr int MAX_ACTIVE_LANDMARKS = 2;

            /** The ALT heuristic of one query over a LandmarkSet: terms with constant parts from
                the goal cells. Exact arithmetic would make it consistent; the floats stored
                undercut the exact costs by less than U = maxFinite x 2^-23 each, so a term's
                difference over an edge may exceed the edge's cost by U at most: landmarkExcess(),
                which the search makes up for (SearchRequest::heuristicExcess). */
            struct LandmarkHeuristic
            {
                int active{0};
                const float *to[MAX_ACTIVE_LANDMARKS]{};    ///< the field d(., L)
                double toGoal[MAX_ACTIVE_LANDMARKS]{};      ///< max_t d(t, L)
                const float *from[MAX_ACTIVE_LANDMARKS]{};  ///< the field d(L, .), or null: term unused
                double fromGoal[MAX_ACTIVE_LANDMARKS]{};    ///< min_t d(L, t)

                /** The bound at cell \e c (+inf: no goal cell is reachable from c). */
                [[gnu::always_inline]] double operator()(CellIndex c) const
                {
                    double h = 0.0;
                    for (int i = 0; i < active; ++i)
                    {
                        const double t = double(to[i][c]) - toGoal[i];  // inf - finite = inf: prune
                        h = std::max(h, t);
                        if (from[i])
                            h = std::max(h, fromGoal[i] - double(from[i][c]));  // -inf when unreached
                    }
                    return h;
                }
            };

            /** The most a landmark term's difference over an edge exceeds the edge's cost: each
                stored float undercuts its exact cost by less than the float spacing at
                maxFinite, <= maxFinite x 2^-23 (the search's heuristicExcess, search/GridSearch.h). */
            inline double landmarkExcess(const LandmarkSet &set)
            {
                return set.maxFinite * std::ldexp(1.0, -23);
            }

            /** The query's heuristic over \e set from \e starts to \e goals: terms whose goal part
                is finite, the MAX_ACTIVE_LANDMARKS with the largest bound at the first start. */
            inline LandmarkHeuristic landmarkHeuristic(const LandmarkSet &set, const std::vector<CellIndex> &starts,
                                                       const std::vector<CellIndex> &goals)
            {
                LandmarkHeuristic h;
                const int count = set.count();
                const double inf = std::numeric_limits<double>::infinity();
                struct Term
                {
                    double atStart;
                    int i;
                    double toGoal, fromGoal;
                };
                std::vector<Term> terms;
                for (int i = 0; i < count; ++i)
                {
                    double toGoal = -inf, fromGoal = inf;
                    for (CellIndex t : goals)
                    {
                        toGoal = std::max(toGoal, double(set.to(i)[t]));
                        fromGoal = std::min(fromGoal, double(set.from(i)[t]));
                    }
                    const bool useTo = std::isfinite(toGoal), useFrom = std::isfinite(fromGoal);
                    if (!useTo && !useFrom)
                        continue;
                    double atStart = 0.0;
                    if (!starts.empty())
                    {
                        const CellIndex s = starts.front();
                        if (useTo)
                            atStart = std::max(atStart, double(set.to(i)[s]) - toGoal);
                        if (useFrom)
                            atStart = std::max(atStart, fromGoal - double(set.from(i)[s]));
                    }
                    terms.push_back({atStart, i, useTo ? toGoal : inf, useFrom ? fromGoal : -inf});
                }
                // Largest first; ties: the earlier landmark.
                std::stable_sort(terms.begin(), terms.end(),
                                 [](const Term &a, const Term &b) { return a.atStart > b.atStart; });
                h.active = std::min<int>(MAX_ACTIVE_LANDMARKS, static_cast<int>(terms.size()));
                for (int j = 0; j < h.active; ++j)
                {
                    const Term &t = terms[static_cast<std::size_t>(j)];
                    // An unusable "to" term: toGoal = +inf gives f - inf = -inf (or NaN for an
                    // unreached cell: max(h, NaN) keeps h).
                    h.to[j] = set.to(t.i);
                    h.toGoal[j] = t.toGoal;
                    h.from[j] = std::isfinite(t.fromGoal) ? set.from(t.i) : nullptr;
                    h.fromGoal[j] = t.fromGoal;
                }
                return h;
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
