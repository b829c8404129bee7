#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_ASTAR_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_ASTAR_QUEUE_H

#include <terraplan/ompl_ext/src/search/BucketQueue.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** The queue of A* (heuristic weight 1) when the kernel states a positive least edge
                cost c_min: Dinitz's buckets (BucketQueue), from the first expansion on, keyed by
                the weakened heuristic h' = (1 - s) h, i.e. g + h' = g + (1 - s)(f - g) for an
                entry of key f = g + h. h' is consistent too (h is), and its reduced edge costs
                c - h'(a) + h'(b) are >= s c >= s c_min, so buckets of width s c_min serve it
                exactly, as for Dijkstra: the same costs as an exact heap on f. The price is a
                slightly weaker heuristic (a few per cent more expansions on the paper's queries,
                see docs/benchmarks.md); the gain, no sifting. A* works with any consistent heuristic,
                so closed cells keep their exact costs. Weighted A* (keys not monotone) and
                kernels without a bound use a BinaryHeapQueue instead. */
            class AStarQueue
            {
            public:
                /** Before a search: the kernel's least edge cost (> 0, finite), the share
                    \e slack (0 < s < 1) of the heuristic given up for the buckets, and the cells'
                    flags and bounds (search/CellFlags.h), whose bounds this queue keeps. */
                void setCells(double minEdgeCost, double slack, std::uint8_t *flags, std::uint32_t *bound)
                {
                    minEdge_ = minEdgeCost;
                    slack_ = slack;
                    flags_ = flags;
                    bound_ = bound;
                }
                /** Empty the queue, then queue the start entries; the buckets begin at the least
                    of their weakened keys, at or below every key to come (h' is consistent). */
                void seed(const std::vector<AStarEntry> &starts)
                {
                    double least = std::numeric_limits<double>::infinity();
                    for (const AStarEntry &s : starts)
                        least = std::min(least, weakened(s).f);
                    buckets_.start(slack_ * minEdge_, starts.empty() ? 0.0 : std::max(0.0, least), flags_, bound_);
                    for (const AStarEntry &s : starts)
                        buckets_.push(weakened(s));
                }
                /** Whether cost \e g improves on the live entry of \e cell (SEEN, open). */
                [[gnu::always_inline]] bool improves(CellIndex cell, double g) const
                {
                    return buckets_.improves(cell, g);
                }
                /** Not const: the buckets skip stale entries and open the next bucket here. */
                [[gnu::always_inline]] bool empty() { return buckets_.empty(); }
                /** Queue \e item (key f = g + h), filed under its weakened key. */
                [[gnu::always_inline]] void push(const AStarEntry &item) { buckets_.push(weakened(item)); }
                /** The next entry, its key weakened (call only after empty() returned false). */
                [[gnu::always_inline]] AStarEntry pop() { return buckets_.pop(); }
                /** The cheapest goal entry (see BucketQueue::cheapestGoal). */
                AStarEntry cheapestGoal(const AStarEntry &popped) const { return buckets_.cheapestGoal(popped); }
                void clear() { buckets_.clear(); }
                std::size_t bytes() const { return buckets_.bytes(); }

            private:
                /** \e item keyed by g + (1 - s) h, h = f - g. */
                [[gnu::always_inline]] AStarEntry weakened(AStarEntry item) const
                {
                    const double g = item.g();
                    item.f = g + (1.0 - slack_) * (item.f - g);
                    return item;
                }

                BucketQueue<AStarEntry, 16> buckets_;
                double minEdge_{1.0};
                double slack_{0.5};
                std::uint8_t *flags_{nullptr};
                std::uint32_t *bound_{nullptr};
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
