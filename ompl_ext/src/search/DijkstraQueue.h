#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_DIJKSTRA_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_DIJKSTRA_QUEUE_H

#include <terraplan/ompl_ext/src/search/BucketQueue.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>

#include <cstdint>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** The queue of Dijkstra when the kernel states a positive least edge cost c_min:
                Dinitz's buckets of width just under c_min (BucketQueue), keyed by the exact cost,
                from the first expansion on. Exact for any edge costs >= c_min, integer or not;
                cells of one bucket pop in arrival order. Without such a bound the search uses a
                BinaryHeapQueue instead (see search/GridSearch.h). */
            class DijkstraQueue
            {
            public:
                /** Before a search: the kernel's least edge cost (> 0, finite) and the cells'
                    flags and bounds (search/CellFlags.h), whose bounds this queue keeps. */
                void setCells(double minEdgeCost, std::uint8_t *flags, std::uint32_t *bound)
                {
                    minEdge_ = minEdgeCost;
                    flags_ = flags;
                    bound_ = bound;
                }
                /** Empty the queue, then queue the start entries (all of cost 0). */
                void seed(const std::vector<DijkstraEntry> &starts)
                {
                    buckets_.start(minEdge_, 0.0, flags_, bound_);
                    for (const DijkstraEntry &s : starts)
                        buckets_.push(s);
                }
                /** Whether cost \e g improves on the live entry of \e cell (SEEN, open). */
                [[gnu::always_inline]] bool improves(CellIndex cell, double g) const
                {
                    return buckets_.improves(cell, g);
                }
                /** The exact cost queued for \e cell (SEEN, open). */
                [[gnu::always_inline]] double liveCost(CellIndex cell) const { return buckets_.liveCost(cell); }
                /** Not const: the buckets skip stale entries and open the next bucket here. */
                [[gnu::always_inline]] bool empty() { return buckets_.empty(); }
                /** Queue \e item, whose key is the cost of a popped entry plus an edge cost. */
                [[gnu::always_inline]] void push(const DijkstraEntry &item) { buckets_.push(item); }
                /** A lower bound of every key queued (after empty() returned false). */
                double keyFloor() const { return buckets_.keyFloor(); }
                /** The next entry (call only after empty() returned false). */
                [[gnu::always_inline]] DijkstraEntry pop() { return buckets_.pop(); }
                /** The cheapest goal entry (see BucketQueue::cheapestGoal). */
                DijkstraEntry cheapestGoal(const DijkstraEntry &popped) const { return buckets_.cheapestGoal(popped); }
                void clear() { buckets_.clear(); }
                std::size_t bytes() const { return buckets_.bytes(); }

            private:
                BucketQueue<DijkstraEntry, 32> buckets_;
                double minEdge_{1.0};
                std::uint8_t *flags_{nullptr};
                std::uint32_t *bound_{nullptr};
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
