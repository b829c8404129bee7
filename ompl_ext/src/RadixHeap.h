#ifndef TERRAPLAN_OMPL_EXT_SRC_RADIX_HEAP_H
#define TERRAPLAN_OMPL_EXT_SRC_RADIX_HEAP_H

#include <cstdint>
#include <cstring>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Monotone priority queue on non-negative double keys (member \e f of Item): a radix
                heap over the keys' IEEE bit patterns, which order like the numbers. Valid when no
                key pushed is below the last key popped: Dijkstra, and A* with a consistent
                heuristic (a key a rounding error below is raised to the last key). O(1) push,
                amortised O(log C) pop; items of equal key come out last-in first-out.

                R. K. Ahuja, K. Mehlhorn, J. B. Orlin, R. E. Tarjan, Faster algorithms for the
                shortest path problem, J. ACM 37(2), 213-223, 1990. */
            template <class Item>
            class RadixHeap
            {
            public:
                bool empty() const { return size_ == 0; }
                std::size_t size() const { return size_; }
                void clear()
                {
                    for (auto &b : buckets_)
                        b.clear();
                    filled_ = 0;
                    last_ = 0;
                    size_ = 0;
                }
                void push(Item item)
                {
                    std::uint64_t k = bits(item.f);
                    if (k < last_)
                    {
                        k = last_;
                        std::memcpy(&item.f, &last_, sizeof(double));
                    }
                    put(k, item);
                    ++size_;
                }
                /** The item of smallest key (the queue must not be empty). */
                Item pop()
                {
                    if (buckets_[0].empty())
                    {
                        const int i = __builtin_ctzll(filled_);  // the lowest filled bucket
                        filled_ &= filled_ - 1;
                        std::vector<Item> &b = buckets_[i];
                        std::uint64_t least = bits(b[0].f);
                        for (const Item &it : b)
                            least = std::min(least, bits(it.f));
                        last_ = least;
                        for (const Item &it : b)
                            put(bits(it.f), it);  // all land below i
                        b.clear();
                    }
                    Item top = buckets_[0].back();
                    buckets_[0].pop_back();
                    --size_;
                    return top;
                }
                std::size_t bytes() const
                {
                    std::size_t n = 0;
                    for (const auto &b : buckets_)
                        n += b.capacity() * sizeof(Item);
                    return n;
                }

            private:
                static std::uint64_t bits(double v)
                {
                    std::uint64_t b;
                    std::memcpy(&b, &v, sizeof b);
                    return b;
                }
                /** Bucket 0: keys equal to last_; bucket i > 0: keys whose highest bit differing from
                    last_ is bit i - 1. Keys are non-negative doubles (sign bit clear), so i < 64. */
                int bucketOf(std::uint64_t k) const { return k == last_ ? 0 : 64 - __builtin_clzll(k ^ last_); }
                void put(std::uint64_t k, const Item &item)
                {
                    const int i = bucketOf(k);
                    buckets_[i].push_back(item);
                    filled_ |= std::uint64_t(i != 0) << i;  // bucket 0 is tested directly
                }

                std::vector<Item> buckets_[64];
                std::uint64_t filled_{0};  ///< bit i set: bucket i > 0 may be non-empty (found in O(1))
                std::uint64_t last_{0};
                std::size_t size_{0};
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
