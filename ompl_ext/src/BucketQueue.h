#ifndef TERRAPLAN_OMPL_EXT_SRC_BUCKET_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_BUCKET_QUEUE_H

#include "objectives/LatticeView.h"
#include "ompl_ext/src/CellFlags.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** The queue of Dijkstra for continuous edge costs (terrain slopes, float weight
                rasters), given a positive lower bound c_min on every edge cost: Dinitz's buckets.
                Keys (member \e f of Item: exact costs) are filed into buckets of width just under
                c_min, bucket floor(f / width), and a bucket is served in the order its items came.
                No sorting and no sifting: each item is written once, into its bucket, and read
                once or twice.

                Why that is exact: when bucket k is served, every queued key is >= k width, so a
                path through any other queued cell costs at least k width + c_min > (k + 1) width,
                more than any key in bucket k. Each cell's least entry in bucket k is therefore its
                final cost, whatever the order inside the bucket, and no push while bucket k is
                served lands in it. (E. A. Dinic, Economical algorithms for finding shortest paths
                in a network, Transportation Modeling Systems, 36-44, 1978; see also B. V.
                Cherkassky, A. V. Goldberg, T. Radzik, Shortest paths algorithms: theory and
                experimental evaluation, Math. Programming 73, 129-174, 1996.)

                What the order inside a bucket would decide, the cost of a cell queued twice in
                one bucket, is settled when the bucket opens: entries of closed cells are dropped
                and of an open cell's entries only the least (exact double comparison; the first
                of equal ones) is kept, MARK and the cell's gUpper storage noting, during that one
                pass, where its kept entry sits (gUpper is restored after). So every cell pops
                once, with its exact cost, and
                GridDijkstra finds the same costs as with an exact heap; only the order of cells
                inside one bucket (ties in the heap's terms) differs.

                The caller (CostQueue) starts it at the last key popped, so items queued before
                keep their meaning, and pushes keys >= that key + c_min only (edge costs >= c_min).
                Keys beyond MAX_RING buckets wait in a side vector until the ring reaches them. */
            template <class Item>
            class BucketQueue
            {
            public:
                /** Ring slots at most (a far larger key range waits in the side vector). */
                static constexpr std::size_t MAX_RING = std::size_t(1) << 16;

                /** Serve keys after \e lastKey (every key queued later is >= it), over the
                    search's cell \e flags and bounds \e gUpper, with edge costs >= \e minEdge
                    (> 0, finite). Empties the queue. */
                void start(double minEdge, double lastKey, std::uint8_t *flags, float *gUpper)
                {
                    clear();
                    // Just under c_min: a key plus an edge cost then lands in a later bucket
                    // despite the rounding of keys and of the product below.
                    inverse_ = 1.0 / (minEdge * (1.0 - 1e-6));
                    current_ = bucketOf(lastKey) - 1;  // served, empty: bucketOf(lastKey) comes next
                    if (ring_.empty())
                        grow(64);
                    flags_ = flags;
                    gUpper_ = gUpper;
                }
                /** Whether no entry remains; opens the next bucket when the served one is done
                    (which drops stale entries, so this is not const). */
                [[gnu::always_inline]] bool empty() { return pos_ == served_.size() && !openNonEmpty(); }
                void clear()
                {
                    for (auto &b : ring_)
                        b.clear();
                    std::fill(filled_.begin(), filled_.end(), 0);
                    served_.clear();
                    far_.clear();
                    pos_ = 0;
                    farMin_ = NONE;
                    current_ = 0;
                    ringCount_ = 0;
                }
                [[gnu::always_inline]] void push(const Item &item) { file(item, bucketOf(item.f)); }
                /** The next entry (call only after empty() returned false). */
                Item pop() { return served_[pos_++]; }
                std::size_t bytes() const
                {
                    std::size_t n = (served_.capacity() + far_.capacity()) * sizeof(Item) +
                                    requeued_.capacity() * sizeof(std::uint32_t) +
                                    ring_.capacity() * sizeof(std::vector<Item>) +
                                    filled_.capacity() * sizeof(std::uint64_t);
                    for (const auto &b : ring_)
                        n += b.capacity() * sizeof(Item);
                    return n;
                }

            private:
                static constexpr std::uint64_t NONE = std::numeric_limits<std::uint64_t>::max();

                /** Bucket index of a key, from 1 (0 is "before every key"); huge and infinite keys
                    share the last index below NONE. */
                std::uint64_t bucketOf(double f) const
                {
                    const double b = f * inverse_;
                    return b < 9.0e18 ? static_cast<std::uint64_t>(b > 0.0 ? b : 0.0) + 1 : NONE - 1;
                }

                [[gnu::always_inline]] void file(const Item &item, std::uint64_t b)
                {
                    // The common case inline: a bucket the ring holds (current_ + 1 .. + size - 1).
                    if (b - current_ - 1 < ring_.size() - 1)
                    {
                        const std::size_t slot = b & (ring_.size() - 1);
                        ring_[slot].push_back(item);
                        filled_[slot >> 6] |= std::uint64_t(1) << (slot & 63);
                        ++ringCount_;
                        return;
                    }
                    fileElsewhere(item, b);
                }

                [[gnu::noinline]] void fileElsewhere(const Item &item, std::uint64_t b)
                {
                    if (b <= current_)
                    {
                        // Only if an edge cost undercut c_min: served with the current bucket,
                        // after the entries there.
                        served_.push_back(item);
                        return;
                    }
                    grow(b - current_ + 1);
                    if (b - current_ < ring_.size())
                        file(item, b);
                    else
                    {
                        far_.push_back(item);
                        farMin_ = std::min(farMin_, b);
                    }
                }

                /** Ring of at least \e span slots (a power of two, at most MAX_RING); queued items
                    keep their buckets. */
                [[gnu::noinline]] void grow(std::uint64_t span)
                {
                    std::size_t n = ring_.empty() ? 64 : ring_.size();
                    while (n < span && n < MAX_RING)
                        n *= 2;
                    if (n == ring_.size())
                        return;
                    std::vector<std::vector<Item>> old(n);
                    old.swap(ring_);
                    filled_.assign(n / 64, 0);
                    ringCount_ = 0;
                    for (auto &bucket : old)
                        for (const Item &it : bucket)
                            file(it, bucketOf(it.f));
                }

                /** Open buckets until one keeps an entry; false when none is left. */
                [[gnu::noinline]] bool openNonEmpty()
                {
                    while (pos_ == served_.size())
                    {
                        if (ringCount_ == 0 && far_.empty())
                            return false;
                        openNext();
                    }
                    return true;
                }

                /** Serve the next non-empty bucket, after moving in the side items that come no
                    later. */
                void openNext()
                {
                    const std::uint64_t next = ringCount_ ? nextFilled() : NONE;
                    if (farMin_ != NONE && farMin_ <= next)
                    {
                        if (ringCount_ == 0)
                            current_ = farMin_ - 1;  // nothing queued before them: jump
                        refileFar();
                        return;
                    }
                    current_ = next;
                    const std::size_t slot = next & (ring_.size() - 1);
                    filled_[slot >> 6] &= ~(std::uint64_t(1) << (slot & 63));
                    ringCount_ -= ring_[slot].size();
                    served_.clear();
                    served_.swap(ring_[slot]);  // the slot keeps the old buffer's capacity
                    pos_ = 0;
                    keepLeast();
                }

                /** Of each open cell's entries in the served bucket keep the least, in place.
                    A cell's least entry overall is in this bucket or an earlier one (keys order
                    buckets), and in an earlier one the cell is closed by now: so the least entry
                    kept here is the cell's least, and gUpper, restored from it, is unchanged.
                    Cells queued once (no REQUEUED flag) have one entry: kept without a look. */
                void keepLeast()
                {
                    std::size_t kept = 0;
                    const std::size_t n = served_.size();
                    Item *const items = served_.data();
                    requeued_.clear();
                    constexpr std::size_t AHEAD = 8;  // flags of random cells: fetch them early
                    for (std::size_t i = 0; i < std::min(n, AHEAD); ++i)
                        __builtin_prefetch(flags_ + items[i].cell);
                    for (std::size_t i = 0; i < n; ++i)
                    {
                        if (i + AHEAD < n)
                            __builtin_prefetch(flags_ + items[i + AHEAD].cell);
                        const Item e = items[i];
                        const std::uint8_t fl = flags_[e.cell];
                        if (fl & CLOSED)
                            continue;
                        if (!(fl & REQUEUED))
                        {
                            items[kept++] = e;
                            continue;
                        }
                        float *const slot = &gUpper_[e.cell];
                        std::uint32_t at;
                        if (fl & MARK)
                        {
                            // The cell's kept entry sits at the index gUpper holds for now.
                            std::memcpy(&at, slot, sizeof at);
                            if (e.g() < items[at].g())
                                items[at] = e;
                            continue;
                        }
                        flags_[e.cell] = static_cast<std::uint8_t>(fl | MARK);
                        at = static_cast<std::uint32_t>(kept);
                        std::memcpy(slot, &at, sizeof at);
                        requeued_.push_back(at);
                        items[kept++] = e;
                    }
                    served_.resize(kept);
                    for (const std::uint32_t at : requeued_)
                    {
                        const Item &e = items[at];
                        flags_[e.cell] = static_cast<std::uint8_t>(flags_[e.cell] & ~MARK);
                        gUpper_[e.cell] = roundUp(e.g());
                    }
                }

                /** Move the side items that fit in the ring now (all lie above current_). */
                [[gnu::noinline]] void refileFar()
                {
                    farMin_ = NONE;
                    std::vector<Item> far;
                    far.swap(far_);
                    for (const Item &it : far)
                        file(it, bucketOf(it.f));
                    if (far_.empty())
                    {
                        far.clear();
                        far_.swap(far);  // keep the larger buffer
                    }
                }

                /** The bucket index of the first filled slot after current_ (the ring holds only
                    buckets current_ + 1 .. current_ + size - 1, so slots map back uniquely). */
                std::uint64_t nextFilled() const
                {
                    const std::size_t mask = ring_.size() - 1;
                    const std::size_t words = filled_.size();
                    const std::size_t first = (current_ + 1) & mask;
                    std::size_t w = first >> 6;
                    std::uint64_t bits = filled_[w] & (~std::uint64_t(0) << (first & 63));
                    for (std::size_t k = 0; k <= words; ++k)
                    {
                        if (bits)
                        {
                            const std::size_t slot = (w << 6) + static_cast<std::size_t>(__builtin_ctzll(bits));
                            return current_ + 1 + ((slot - first) & mask);
                        }
                        w = w + 1 == words ? 0 : w + 1;
                        bits = filled_[w];
                    }
                    return NONE;  // not reached while ringCount_ > 0
                }

                std::vector<std::vector<Item>> ring_;  ///< bucket b in slot b mod size
                std::vector<std::uint64_t> filled_;    ///< bit per ring slot: non-empty
                std::vector<Item> served_;             ///< the kept entries of bucket current_
                std::size_t pos_{0};                   ///< next entry of served_
                std::vector<std::uint32_t> requeued_;  ///< keepLeast: kept entries of REQUEUED cells
                std::vector<Item> far_;                ///< buckets beyond the ring
                std::uint64_t farMin_{NONE};           ///< least bucket in far_
                std::uint64_t current_{0};             ///< the bucket served
                std::size_t ringCount_{0};             ///< items in the ring
                double inverse_{1.0};                  ///< 1 / width
                std::uint8_t *flags_{nullptr};
                float *gUpper_{nullptr};
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
