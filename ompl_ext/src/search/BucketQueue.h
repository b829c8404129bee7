#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_BUCKET_QUEUE_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_BUCKET_QUEUE_H

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/src/search/CellFlags.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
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
                once.

                Why that is exact: when bucket k is served, every queued key is >= k width, so a
                path through any other queued cell costs at least k width + c_min > (k + 1) width,
                more than any key in bucket k. Each cell's least entry in bucket k is therefore its
                final cost, whatever the order inside the bucket, and no push while bucket k is
                served lands in it. (E. A. Dinic, Economical algorithms for finding shortest paths
                in a network, Transportation Modeling Systems, 36-44, 1978; see also B. V.
                Cherkassky, A. V. Goldberg, T. Radzik, Shortest paths algorithms: theory and
                experimental evaluation, Math. Programming 73, 129-174, 1996.)

                What the order inside a bucket would decide, which of a cell's entries is its
                least, never arises: the queue keeps the exact cost of each open cell's one live
                entry. Entries sit in a pool of fixed-size chunks, each bucket a chain of chunks,
                and the cell's 4-byte bound (CellFlags.h) holds the pool index of its live entry.
                A relaxation improves a cell only when its cost is below that entry's exact double
                (improves()), so equal-cost paths, common on quantised elevation, queue nothing
                more; a cell improved again gets a new entry and the old one, whose index no longer
                matches the cell's, is skipped when reached. So every cell pops once, with its
                exact cost, and GridDijkstra finds the same costs as with an exact heap; only the
                order of cells inside one bucket (ties in the heap's terms) differs. The cells'
                state stays 5 bytes each; the price is one more load per relaxation of an open
                cell.

                The caller (DijkstraQueue, AStarQueue) starts it at the least key of the starts,
                and then pushes keys >= a popped key + c_min only (edge costs >= c_min). Keys
                beyond MAX_RING buckets wait in a side chain until the ring reaches them.

                \e CHUNK entries per chunk (a power of two): longer chunks read faster, shorter
                ones waste less in the partly filled last chunk of each bucket. */
            template <class Item, std::uint32_t CHUNK>
            class BucketQueue
            {
                static_assert(CHUNK >= 2 && (CHUNK & (CHUNK - 1)) == 0, "CHUNK: a power of two");

            public:
                /** Ring slots at most (a far larger key range waits in the side chain). */
                static constexpr std::size_t MAX_RING = std::size_t(1) << 16;

                /** Serve keys from \e firstKey on (every key queued later is >= it), over the
                    search's cell \e flags and \e bound storage, with edge costs >= \e minEdge
                    (> 0, finite). Empties the queue. */
                void start(double minEdge, double firstKey, std::uint8_t *flags, std::uint32_t *bound)
                {
                    clear();
                    // Just under c_min: a key plus an edge cost then lands in a later bucket
                    // despite the rounding of keys and of the product below.
                    inverse_ = 1.0 / (minEdge * (1.0 - 1e-6));
                    current_ = bucketOf(firstKey) - 1;  // served, empty: bucketOf(firstKey) comes next
                    if (ring_.empty())
                        grow(64);
                    flags_ = flags;
                    bound_ = bound;
                }
                void clear()
                {
                    if (filledSlots_ != 0)  // else every slot is empty already (up to MAX_RING of them)
                    {
                        std::fill(ring_.begin(), ring_.end(), Chain());
                        std::fill(filled_.begin(), filled_.end(), 0);
                        filledSlots_ = 0;
                    }
                    far_ = Chain();
                    farMin_ = NONE;
                    pos_ = end_ = DONE;
                    tail_ = NO_CHUNK;
                    current_ = 0;
                    usedChunks_ = 0;
                    free_.clear();
                }

                /** Whether \e g is below the exact cost of the live entry of \e cell (an open cell
                    with an entry here). */
                [[gnu::always_inline]] bool improves(objectives::CellIndex cell, double g) const
                {
                    return g < pool_[bound_[cell]].g();
                }
                /** The exact cost of the live entry of \e cell (an open cell with an entry here). */
                [[gnu::always_inline]] double liveCost(objectives::CellIndex cell) const
                {
                    return pool_[bound_[cell]].g();
                }
                /** Queue \e item, the least entry of its cell from now on (after start()). */
                [[gnu::always_inline]] void push(const Item &item) { file(item, bucketOf(item.f)); }
                /** Whether no entry remains; skips stale entries and opens the next bucket when
                    the served one is done (so this is not const). */
                [[gnu::always_inline]] bool empty()
                {
                    // The served bucket's stale entries are skipped here, inline; openNonEmpty()
                    // does the same after each bucket it opens.
                    for (; pos_ != end_; advance())
                        if (live(pos_))
                            return false;
                    return !openNonEmpty();
                }
                /** The cheapest of \e popped, just popped (its cell flagged GOAL), and the live
                    entries of goal cells left in the bucket served. With several goal cells the
                    first goal popped need not be the cheapest, as a bucket is served in arrival
                    order; but none can be cheaper that is not in this bucket yet (it would reach
                    a later bucket). Equal costs keep \e popped. */
                Item cheapestGoal(const Item &popped) const
                {
                    Item best = popped;
                    for (std::uint32_t i = pos_; i != end_;)
                    {
                        const Item &e = pool_[i];
                        if (live(i) && (flags_[e.cell] & GOAL) && e.g() < best.g())
                            best = e;
                        if (!(++i & (CHUNK - 1)))
                            i = after(i / CHUNK - 1);
                    }
                    return best;
                }
                /** A lower bound of every key queued (after empty() returned false: of the
                    bucket served, which holds the least): the served bucket's first key, less a
                    margin for the rounding of bucketOf(). */
                double keyFloor() const
                {
                    return current_ <= 1 ? 0.0 : (static_cast<double>(current_ - 1) / inverse_) * (1.0 - 1e-9);
                }
                /** The next entry (call only after empty() returned false). */
                [[gnu::always_inline]] Item pop()
                {
                    const Item e = pool_[pos_];
                    advance();
                    return e;
                }
                std::size_t bytes() const
                {
                    return pool_.capacity() * sizeof(Item) +
                           (link_.capacity() + free_.capacity()) * sizeof(std::uint32_t) +
                           ring_.capacity() * sizeof(Chain) + filled_.capacity() * sizeof(std::uint64_t);
                }

            private:
                static constexpr std::uint64_t NONE = std::numeric_limits<std::uint64_t>::max();
                static constexpr std::uint32_t DONE = std::numeric_limits<std::uint32_t>::max();  ///< pos_ of no entry
                static constexpr std::uint32_t NO_CHUNK = std::numeric_limits<std::uint32_t>::max();

                /** A list of entries: the pool index of its first chunk and one past its last
                    entry (end 0: empty; chunk 0 ends at CHUNK at the earliest). */
                struct Chain
                {
                    std::uint32_t head{0};
                    std::uint32_t end{0};
                };

                /** Whether the entry at pool index \e i is its cell's live one. */
                [[gnu::always_inline]] bool live(std::uint32_t i) const { return bound_[pool_[i].cell] == i; }

                /** Where the served chain goes on after its chunk \e k: the next chunk's first index,
                    or DONE (end_ after a full last chunk) when \e k is the last. */
                std::uint32_t after(std::uint32_t k) const { return k == tail_ ? DONE : link_[k] * CHUNK; }

                /** Bucket index of a key, from 1 (0 is "before every key"); huge and infinite keys
                    share the last index below NONE. */
                std::uint64_t bucketOf(double f) const
                {
                    const double b = f * inverse_;
                    return b < 9.0e18 ? static_cast<std::uint64_t>(b > 0.0 ? b : 0.0) + 1 : NONE - 1;
                }

                /** Append \e item to \e chain; it becomes the live entry of its cell. */
                [[gnu::always_inline]] void append(Chain &chain, const Item &item)
                {
                    std::uint32_t at = chain.end;
                    if (!(at & (CHUNK - 1)))
                        at = newChunk(chain);  // empty, or its last chunk is full
                    pool_[at] = item;
                    bound_[item.cell] = at;
                    chain.end = at + 1;
                }

                /** Link a free chunk to the end of \e chain; its first index. */
                [[gnu::noinline]] std::uint32_t newChunk(Chain &chain)
                {
                    std::uint32_t k;
                    if (!free_.empty())
                    {
                        k = free_.back();
                        free_.pop_back();
                    }
                    else
                    {
                        // Indices stay below DONE (no search queues 2^32 entries at once: that
                        // would be 64 GiB and more).
                        if (usedChunks_ >= DONE / CHUNK - 1)
                            throw std::length_error("BucketQueue: more than 2^32 queued entries");
                        k = usedChunks_++;
                        if (pool_.size() < std::size_t(usedChunks_) * CHUNK)
                        {
                            pool_.resize(std::max<std::size_t>(std::size_t(usedChunks_) * CHUNK, 2 * pool_.size()));
                            link_.resize(pool_.size() / CHUNK);
                        }
                    }
                    if (chain.end == 0)
                        chain.head = k;
                    else
                        link_[(chain.end - 1) / CHUNK] = k;
                    return k * CHUNK;
                }

                [[gnu::always_inline]] void file(const Item &item, std::uint64_t b)
                {
                    // The common case inline: a bucket the ring holds (current_ + 1 .. + size - 1).
                    if (b - current_ - 1 < ring_.size() - 1)
                    {
                        const std::size_t slot = b & (ring_.size() - 1);
                        Chain &chain = ring_[slot];
                        if (chain.end == 0)
                            markFilled(slot);
                        append(chain, item);
                        return;
                    }
                    fileElsewhere(item, b);
                }

                void markFilled(std::size_t slot)
                {
                    filled_[slot >> 6] |= std::uint64_t(1) << (slot & 63);
                    ++filledSlots_;
                }

                [[gnu::noinline]] void fileElsewhere(const Item &item, std::uint64_t b)
                {
                    // b <= current_ only if an edge cost undercut c_min (a kernel's bound that
                    // is wrong): served with the next bucket.
                    if (b <= current_)
                    {
                        file(item, current_ + 1);
                        return;
                    }
                    grow(b - current_ + 1);
                    if (b - current_ < ring_.size())
                        file(item, b);
                    else
                    {
                        append(far_, item);
                        farMin_ = std::min(farMin_, b);
                    }
                }

                /** Ring of at least \e span slots (a power of two, at most MAX_RING); queued items
                    keep their buckets and their pool indices (the chains move). */
                [[gnu::noinline]] void grow(std::uint64_t span)
                {
                    const std::size_t old = ring_.size();
                    std::size_t n = old == 0 ? 64 : old;
                    while (n < span && n < MAX_RING)
                        n *= 2;
                    if (n == old)
                        return;
                    std::vector<Chain> ring(n);
                    ring.swap(ring_);
                    filled_.assign(n / 64, 0);
                    filledSlots_ = 0;
                    // Old slot s holds bucket current_ + 1 + ((s - first) mod old).
                    const std::size_t first = old ? (current_ + 1) & (old - 1) : 0;
                    for (std::size_t s = 0; s < old; ++s)
                        if (ring[s].end != 0)
                        {
                            const std::uint64_t b = current_ + 1 + ((s - first) & (old - 1));
                            const std::size_t slot = b & (n - 1);
                            ring_[slot] = ring[s];
                            markFilled(slot);
                        }
                }

                /** Move on from the entry at pos_, at a chunk's end to the next chunk of the
                    served chain; the flags and bound of entries a few places ahead are fetched
                    early (random cells). */
                [[gnu::always_inline]] void advance()
                {
                    constexpr std::uint32_t AHEAD = 8;
                    ++pos_;
                    if (pos_ & (CHUNK - 1))
                    {
                        const std::uint32_t a = pos_ + AHEAD;
                        if ((a ^ pos_) < CHUNK)
                            prefetch(a);
                    }
                    else
                        nextChunk();
                }

                /** The served chain's chunk just read is done: on to the next, or to DONE after
                    its full last chunk (freed when the next bucket opens). */
                [[gnu::noinline]] void nextChunk()
                {
                    const std::uint32_t k = pos_ / CHUNK - 1;
                    pos_ = after(k);
                    if (pos_ == DONE)
                        return;
                    free_.push_back(k);
                    prefetchChunk();
                }

                /** Fetch the cell state of the first entries of the chunk that starts at pos_. */
                void prefetchChunk() const
                {
                    for (std::uint32_t i = 0; i < 8 && i < CHUNK; ++i)
                        prefetch(pos_ + i);
                }

                /** Fetch the cell state of the entry at pool index \e i, in a chunk of the served
                    chain, early. Past the chain's last entry the chunk holds what an earlier search
                    (of another lattice, perhaps) left: skipped. */
                [[gnu::always_inline]] void prefetch(std::uint32_t i) const
                {
                    if (i >= end_ && i / CHUNK == tail_)
                        return;
                    __builtin_prefetch(bound_ + pool_[i].cell);
                    __builtin_prefetch(flags_ + pool_[i].cell);
                }

                /** Serve \e chain from its first entry (it has one at least). pos_ == end_ when it
                    is done: end_ is its end inside its partly filled last chunk, or DONE after a
                    full one (whose end would be the first index of another chunk). */
                void serve(const Chain &chain)
                {
                    pos_ = chain.head * CHUNK;
                    tail_ = (chain.end - 1) / CHUNK;
                    end_ = chain.end & (CHUNK - 1) ? chain.end : DONE;
                    prefetchChunk();
                }

                /** Skip stale entries, opening buckets until one has a live entry at pos_; false
                    when none is left. */
                [[gnu::noinline]] bool openNonEmpty()
                {
                    for (;;)
                    {
                        for (; pos_ != end_; advance())
                            if (live(pos_))
                                return true;
                        if (tail_ != NO_CHUNK)
                        {
                            free_.push_back(tail_);  // the served chain's last chunk
                            tail_ = NO_CHUNK;
                            pos_ = end_ = DONE;
                        }
                        if (filledSlots_ == 0 && far_.end == 0)
                            return false;
                        openNext();
                    }
                }

                /** Serve the next non-empty bucket, after moving in the side items that come no
                    later. */
                void openNext()
                {
                    const std::uint64_t next = filledSlots_ ? nextFilled() : NONE;
                    if (farMin_ != NONE && farMin_ <= next)
                    {
                        if (filledSlots_ == 0)
                            current_ = farMin_ - 1;  // nothing queued before them: jump
                        refileFar();
                        return;
                    }
                    current_ = next;
                    const std::size_t slot = next & (ring_.size() - 1);
                    filled_[slot >> 6] &= ~(std::uint64_t(1) << (slot & 63));
                    --filledSlots_;
                    serve(ring_[slot]);
                    ring_[slot] = Chain();
                }

                /** Move the live side items that fit in the ring now (all lie above current_);
                    the others start a new side chain. The side chain is read like a bucket (the
                    served one is done), so its chunks are freed as they are read, its last one
                    when the next bucket opens. */
                [[gnu::noinline]] void refileFar()
                {
                    serve(far_);
                    far_ = Chain();
                    farMin_ = NONE;
                    for (; pos_ != end_; advance())
                        if (live(pos_))
                        {
                            const Item it = pool_[pos_];  // a copy: filing may grow the pool
                            file(it, bucketOf(it.f));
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
                    return NONE;  // not reached while filledSlots_ > 0
                }

                std::vector<Item> pool_;             ///< chunks of CHUNK entries
                std::vector<std::uint32_t> link_;    ///< per chunk: the next of its chain
                std::vector<std::uint32_t> free_;    ///< chunks to reuse
                std::uint32_t usedChunks_{0};        ///< chunks handed out at least once
                std::vector<Chain> ring_;            ///< bucket b in slot b mod size
                std::vector<std::uint64_t> filled_;  ///< bit per ring slot: non-empty
                std::size_t filledSlots_{0};         ///< non-empty ring slots
                std::uint32_t pos_{DONE};            ///< next entry of the served bucket
                std::uint32_t end_{DONE};            ///< pos_ once it is done (see serve())
                std::uint32_t tail_{NO_CHUNK};       ///< its last chunk (NO_CHUNK: none served)
                Chain far_;                          ///< buckets beyond the ring
                std::uint64_t farMin_{NONE};         ///< least bucket in far_
                std::uint64_t current_{0};           ///< the bucket served
                double inverse_{1.0};                ///< 1 / width
                std::uint8_t *flags_{nullptr};
                std::uint32_t *bound_{nullptr};
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
