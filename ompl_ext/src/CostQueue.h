#ifndef TERRAPLAN_OMPL_EXT_SRC_COST_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_COST_QUEUE_H

#include <terraplan/ompl_ext/src/BucketQueue.h>
#include <terraplan/ompl_ext/src/CellFlags.h>
#include <terraplan/ompl_ext/src/RadixHeap.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** FIFO of items over a power-of-two ring buffer: a std::deque without its per-block
                allocations. Grows by doubling (amortised); clear() keeps the buffer. */
            template <class Item>
            class RingFifo
            {
            public:
                bool empty() const { return head_ == tail_; }
                std::size_t size() const { return tail_ - head_; }
                const Item &front() const { return buf_[head_ & mask_]; }
                void clear() { head_ = tail_ = 0; }
                [[gnu::always_inline]] void push(const Item &item)
                {
                    if (tail_ - head_ == buf_.size())
                        grow();
                    buf_[tail_++ & mask_] = item;
                }
                Item pop() { return buf_[head_++ & mask_]; }
                std::size_t bytes() const { return buf_.capacity() * sizeof(Item); }

            private:
                [[gnu::noinline]] void grow()
                {
                    // Small at first: a search that meets many costs sets up all FIFOs, then
                    // leaves them for another queue (memory budgets count every buffer).
                    std::vector<Item> b(buf_.empty() ? 16 : 2 * buf_.size());
                    const std::size_t n = size();
                    for (std::size_t i = 0; i < n; ++i)
                        b[i] = buf_[(head_ + i) & mask_];
                    buf_.swap(b);
                    head_ = 0;
                    tail_ = n;
                    mask_ = buf_.size() - 1;
                }

                std::vector<Item> buf_;
                std::size_t head_{0};  ///< index of the front, modulo the size (counters only grow)
                std::size_t tail_{0};
                std::size_t mask_{0};
            };

            /** The distinct edge costs a search has met, up to \e MAX, numbered in the order first
                seen. Exact equality is right: kernels return the same double for the same inputs. */
            template <int MAX>
            class DistinctCosts
            {
            public:
                int size() const { return count_; }
                void clear() { count_ = 0; }
                /** The number of \e cost, added when new; -1 when it is new and MAX are known. */
                [[gnu::always_inline]] int indexOf(double cost)
                {
                    int i = 0;
                    while (i < count_ && !(cost_[i] == cost))
                        ++i;
                    if (i == count_)
                    {
                        if (count_ == MAX)
                            return -1;
                        cost_[count_++] = cost;
                    }
                    return i;
                }

            private:
                double cost_[MAX];
                int count_{0};
            };

            /** The exact monotone queue of Dijkstra (keys are costs, member \e f of Item): one FIFO
                per distinct edge cost while the lattice has at most MAX_COSTS of them; beyond, a
                BucketQueue when the edge costs have a positive lower bound, else a RadixHeap. The caller passes with
               every item the edge cost c it added to the popped key to make the item's key. Popped keys never decrease,
               so the keys pushed with the same c never decrease either (rounding is monotone too): every FIFO is sorted
               by construction, and the smallest of the FIFO fronts is the smallest key. Push and pop are O(MAX_COSTS)
               scans over a few cache-resident doubles, no sifting.

                This is the "multiple FIFO" (K-queue) variant of Dijkstra's algorithm for few
                distinct arc lengths: J. B. Orlin, K. Madduri, K. Subramani, M. Williamson, A faster
                algorithm for the single source shortest path problem with few distinct positive
                lengths, J. Discrete Algorithms 8(2), 189-198, 2010 (there the K fronts sit in a
                heap; for K <= 16 a linear scan is faster). A relative of Dial's buckets (R. B. Dial,
                Algorithm 360, Comm. ACM 12(11), 632-633, 1969), which need integer costs.

                Ties pop from the lowest FIFO first (FIFOs are numbered in the order their cost was
                first seen), in insertion order within one: deterministic. Start items, pushed with
                cost 0, share the FIFO of cost 0 (both hold keys >= 0 in push order, so it stays
                sorted). When a search meets more distinct costs (continuous weight rasters,
                terrain), the queued items move to the BucketQueue (or RadixHeap), which serves
                the rest of that search: the same costs. */
            template <class Item>
            class CostQueue
            {
            public:
                /** Distinct edge costs served by FIFOs; more switch the search to another queue. */
                static constexpr int MAX_COSTS = 16;

                CostQueue() { clear(); }

                /** Before a search: its least edge cost bound (0: none known) and the cells' flags
                    and bounds (CellFlags.h), whose bounds this queue keeps. Empties the queue. */
                void setCells(double minEdgeCost, std::uint8_t *flags, std::uint32_t *bound)
                {
                    clear();
                    minEdge_ = minEdgeCost;
                    flags_ = flags;
                    bound_ = FloatBound{bound};
                }
                /** Whether cost \e g improves on what is queued for \e cell (SEEN, open). */
                [[gnu::always_inline]] bool improves(std::uint32_t cell, double g) const
                {
                    return mode_ == Mode::BUCKETS ? buckets_.improves(cell, g) : bound_.improves(cell, g);
                }
                /** Not const: the BucketQueue opens its next bucket here. */
                [[gnu::always_inline]] bool empty()
                {
                    switch (mode_)
                    {
                        case Mode::FIFOS:
                            return size_ == 0;
                        case Mode::BUCKETS:
                            return buckets_.empty();
                        default:
                            return heap_.empty();
                    }
                }
                void clear()
                {
                    for (int i = 0; i < costs_.size(); ++i)
                        fifo_[i].clear();
                    costs_.clear();
                    std::fill(front_, front_ + MAX_COSTS, INF);
                    size_ = 0;
                    lastKey_ = 0.0;
                    mode_ = Mode::FIFOS;
                    heap_.clear();
                    buckets_.clear();
                }
                /** Queue \e item, whose key is the last key popped (0 before the first pop) plus
                    \e cost, a non-negative edge cost; its cell's bound follows. */
                [[gnu::always_inline]] void push(const Item &item, double cost)
                {
                    if (mode_ == Mode::BUCKETS)
                    {
                        buckets_.push(item);
                        return;
                    }
                    if (mode_ == Mode::RADIX)
                    {
                        bound_.set(item.cell, item.g());
                        heap_.push(item);
                        return;
                    }
                    const int i = costs_.indexOf(cost);
                    if (i < 0)
                    {
                        leaveFifos(item);
                        return;
                    }
                    bound_.set(item.cell, item.g());
                    if (fifo_[i].empty())
                        front_[i] = item.f;
                    fifo_[i].push(item);
                    ++size_;
                }
                /** The cheapest goal entry: \e popped (just popped, its cell flagged GOAL), or one
                    the buckets hold in the bucket served (see BucketQueue::cheapestGoal). */
                Item cheapestGoal(const Item &popped) const
                {
                    return mode_ == Mode::BUCKETS ? buckets_.cheapestGoal(popped) : popped;
                }
                /** The item of smallest key (the queue must not be empty). */
                [[gnu::always_inline]] Item pop()
                {
                    if (mode_ == Mode::BUCKETS)
                        return buckets_.pop();
                    if (mode_ == Mode::RADIX)
                        return heap_.pop();
                    // Fronts of empty FIFOs are +inf, so one scan over a few doubles finds the least
                    // (strict <: ties go to the lowest index).
                    int best = 0;
                    for (int i = 1; i < costs_.size(); ++i)
                        if (front_[i] < front_[best])
                            best = i;
                    if (fifo_[best].empty())  // only when every front is +inf: items of infinite cost
                        while (fifo_[best].empty())
                            ++best;
                    RingFifo<Item> &f = fifo_[best];
                    const Item top = f.pop();
                    front_[best] = f.empty() ? INF : f.front().f;
                    --size_;
                    lastKey_ = top.f;
                    return top;
                }
                std::size_t bytes() const
                {
                    std::size_t n = heap_.bytes() + buckets_.bytes();
                    for (const auto &f : fifo_)
                        n += f.bytes();
                    return n;
                }

            private:
                static constexpr double INF = std::numeric_limits<double>::infinity();

                /** Move every queued item, and then \e item, to the BucketQueue, or to the
                    RadixHeap when no positive edge cost bound is known (once per search, at most).
                    The BucketQueue serves keys from the last one popped on, keeping the least of
                    each cell's entries (the float bounds could not tell equal costs apart); the
                    RadixHeap's last popped key starts at 0, below every key. */
                [[gnu::noinline]] void leaveFifos(const Item &item)
                {
                    const bool buckets = minEdge_ > 0.0 && minEdge_ < INF;
                    if (buckets)
                        buckets_.start(minEdge_, lastKey_, flags_, bound_.bound);
                    else
                        heap_.clear();
                    mode_ = buckets ? Mode::BUCKETS : Mode::RADIX;
                    for (int i = 0; i < costs_.size(); ++i)
                    {
                        while (!fifo_[i].empty())
                        {
                            if (buckets)
                                buckets_.adopt(fifo_[i].pop());
                            else
                                heap_.push(fifo_[i].pop());
                        }
                    }
                    size_ = 0;
                    if (buckets)
                    {
                        buckets_.adopt(item);
                        buckets_.adopted();
                    }
                    else
                    {
                        bound_.set(item.cell, item.g());
                        heap_.push(item);
                    }
                }

                enum class Mode
                {
                    FIFOS,    ///< few distinct costs so far
                    BUCKETS,  ///< many, with a positive lower bound
                    RADIX     ///< many, no bound known
                };

                double front_[MAX_COSTS];         ///< key at the front of each FIFO, +inf when empty
                DistinctCosts<MAX_COSTS> costs_;  ///< FIFO i holds the items pushed with cost i
                RingFifo<Item> fifo_[MAX_COSTS];
                std::size_t size_{0};
                double lastKey_{0.0};  ///< the last key the FIFOs popped
                Mode mode_{Mode::FIFOS};
                double minEdge_{0.0};  ///< lower bound of every edge cost (0: unknown)
                std::uint8_t *flags_{nullptr};
                FloatBound bound_{nullptr};  ///< the cells' bounds while FIFOs or the RadixHeap serve
                RadixHeap<Item> heap_;
                BucketQueue<Item, 32> buckets_;
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
