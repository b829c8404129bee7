#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_BINARY_HEAP_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_BINARY_HEAP_QUEUE_H

#include <terraplan/ompl_ext/src/search/CellFlags.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** The general queue of the lattice search: a binary heap on the key f (member of
                Item), ties to the larger exact cost g() (closer to the goal). It needs neither
                monotone keys nor a bound on the edge costs, so it serves weighted A* and kernels
                without a positive minEdgeCost() (the OMPL-call fallback); DijkstraQueue and
                AStarQueue serve the rest, 2-3x faster per expansion. Each cell's bound is its
                best queued cost rounded up to a float (FloatBound); a duplicate it lets through
                pops after the cheaper entry and is skipped as stale. */
            template <class Item>
            class BinaryHeapQueue
            {
            public:
                /** Before a search: the cells' bounds (search/CellFlags.h), kept by this queue. */
                void setCells(std::uint32_t *bound) { bound_ = FloatBound{bound}; }
                /** Empty the queue, then queue the start entries. */
                void seed(const std::vector<Item> &starts)
                {
                    v_.clear();
                    for (const Item &s : starts)
                        push(s);
                }
                bool empty() const { return v_.empty(); }
                /** Whether cost \e g improves on what is queued for \e cell (SEEN, open). */
                bool improves(CellIndex cell, double g) const { return bound_.improves(cell, g); }
                /** \e popped: a heap pops the cheapest goal first. */
                const Item &cheapestGoal(const Item &popped) const { return popped; }
                void push(const Item &e)
                {
                    bound_.set(e.cell, e.g());
                    v_.push_back(e);
                    std::push_heap(v_.begin(), v_.end(), Later());
                }
                Item pop()
                {
                    std::pop_heap(v_.begin(), v_.end(), Later());
                    const Item e = v_.back();
                    v_.pop_back();
                    return e;
                }
                void clear() { v_.clear(); }
                std::size_t bytes() const { return v_.capacity() * sizeof(Item); }

            private:
                /** Lower f first; on equal f, larger g first. */
                struct Later
                {
                    bool operator()(const Item &a, const Item &b) const
                    {
                        return a.f > b.f || (a.f == b.f && a.g() < b.g());
                    }
                };

                std::vector<Item> v_;
                FloatBound bound_{nullptr};
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
