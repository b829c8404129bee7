#ifndef TERRAPLAN_OMPL_EXT_SRC_ASTAR_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_ASTAR_QUEUE_H

#include <terraplan/ompl_ext/src/BucketQueue.h>
#include <terraplan/ompl_ext/src/CellFlags.h>
#include <terraplan/ompl_ext/src/CostQueue.h>
#include <terraplan/ompl_ext/src/RadixHeap.h>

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
            /** The queue of A* with a consistent heuristic h (keys f = g + h, member \e f; exact
                cost g()). While the search has met few distinct edge costs (at most CostQueue's
                MAX_COSTS) it is a RadixHeap: f then takes few values and ties, which the radix
                heap serves from its bucket 0 at little cost. Beyond (continuous costs, terrain)
                every key is distinct and the radix heap would move each item many times, so the
                items move to Dinitz's buckets (BucketQueue), keyed by the weakened heuristic
                h' = (1 - s) h: g + h' = g + (1 - s)(f - g). h' is consistent too and its reduced
                edge costs c - h'(a) + h'(b) are >= s c >= s c_min, so buckets of width s c_min
                serve it exactly, as for Dijkstra. Changing the heuristic of the open cells is
                sound: closed cells keep their exact costs, and A*'s argument (the first open cell
                on an optimal path pops first) holds for any consistent heuristic. The same costs
                either way; after the switch, slightly more cells may be expanded. */
            template <class Item>
            class AStarQueue
            {
            public:
                /** Before a search: a lower bound of every edge cost (0: none known, and the
                    radix heap serves the whole search), the share \e slack of the heuristic
                    (0 < s < 1) given up for the buckets, and the cells' flags and bounds
                    (CellFlags.h), whose bounds this queue keeps. Empties the queue. */
                void setCells(double minEdgeCost, double slack, std::uint8_t *flags, std::uint32_t *bound)
                {
                    clear();
                    minEdge_ = minEdgeCost;
                    mayMove_ = minEdgeCost > 0.0 && minEdgeCost < std::numeric_limits<double>::infinity();
                    slack_ = slack;
                    flags_ = flags;
                    bound_ = FloatBound{bound};
                }
                /** Whether cost \e g improves on what is queued for \e cell (SEEN, open). */
                [[gnu::always_inline]] bool improves(std::uint32_t cell, double g) const
                {
                    return many_ ? buckets_.improves(cell, g) : bound_.improves(cell, g);
                }
                /** Not const: the BucketQueue opens its next bucket here. */
                [[gnu::always_inline]] bool empty() { return many_ ? buckets_.empty() : radix_.empty(); }
                void clear()
                {
                    costs_.clear();
                    radix_.clear();
                    buckets_.clear();
                    many_ = false;
                    lastF_ = lastG_ = 0.0;
                }
                /** Queue \e item, reached over an edge of \e cost (0 for a start); its cell's
                    bound follows. */
                [[gnu::always_inline]] void push(const Item &item, double cost)
                {
                    if (many_)
                        buckets_.push(weakened(item));
                    else if (costs_.indexOf(cost) < 0 && mayMove_)
                        toBuckets(item);
                    else
                    {
                        bound_.set(item.cell, item.g());
                        radix_.push(item);
                    }
                }
                /** The cheapest goal entry: \e popped (just popped, its cell flagged GOAL), or one
                    the buckets hold in the bucket served (see BucketQueue::cheapestGoal). */
                Item cheapestGoal(const Item &popped) const { return many_ ? buckets_.cheapestGoal(popped) : popped; }
                /** The item of smallest key (call only after empty() returned false). */
                [[gnu::always_inline]] Item pop()
                {
                    if (many_)
                        return buckets_.pop();
                    const Item top = radix_.pop();
                    lastF_ = top.f;
                    lastG_ = top.g();
                    return top;
                }
                std::size_t bytes() const { return radix_.bytes() + buckets_.bytes(); }

            private:
                /** Move every queued item, and then \e item, to the buckets (once per search, at
                    most), keeping the least of each cell's entries. They start at or below every
                    weakened key to come: the queued ones, and those the cell being expanded (the
                    last popped, p) and later cells push, >= g_p + h'_p. */
                [[gnu::noinline]] void toBuckets(const Item &item)
                {
                    std::vector<Item> queued;
                    queued.reserve(radix_.size());
                    double least = lastG_ + (1.0 - slack_) * (lastF_ - lastG_);
                    while (!radix_.empty())
                    {
                        queued.push_back(weakened(radix_.pop()));
                        least = std::min(least, queued.back().f);
                    }
                    least = std::min(least, weakened(item).f);
                    buckets_.start(slack_ * minEdge_, std::max(0.0, least), flags_, bound_.bound);
                    for (const Item &it : queued)
                        buckets_.adopt(it);
                    buckets_.adopt(weakened(item));
                    buckets_.adopted();
                    many_ = true;
                }

                /** \e item keyed by g + (1 - s) h, h = f - g. */
                Item weakened(Item item) const
                {
                    const double g = item.g();
                    item.f = g + (1.0 - slack_) * (item.f - g);
                    return item;
                }

                DistinctCosts<CostQueue<Item>::MAX_COSTS> costs_;
                RadixHeap<Item> radix_;
                BucketQueue<Item, 16> buckets_;
                bool many_{false};                ///< many distinct costs met: buckets_ holds every item
                double lastF_{0.0}, lastG_{0.0};  ///< key and cost of the last item the radix heap popped
                double minEdge_{1.0};
                bool mayMove_{false};  ///< a positive least edge cost is known: buckets are exact
                double slack_{0.5};
                std::uint8_t *flags_{nullptr};
                FloatBound bound_{nullptr};  ///< the cells' bounds while the radix heap serves
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
