#ifndef TERRAPLAN_MAPS_LARGE_ARRAY_H
#define TERRAPLAN_MAPS_LARGE_ARRAY_H

#include <cstddef>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief Arrays from this many bytes on are backed by transparent huge pages where the
            system offers them (2 MiB pages on x86-64 Linux). */
        constexpr std::size_t LARGE_ARRAY_MIN_BYTES = std::size_t(4) << 20;

        /** \brief Asks the kernel to back [data, data + bytes) with transparent huge pages
            (madvise MADV_HUGEPAGE), before the memory is first touched: a per-cell array of a
            full-size tile then takes one page fault per 2 MiB instead of one per 4 KiB, which
            was a third of the time spent building it. Only a hint: nothing changes where the
            system has no huge pages, and the contents are never affected. Smaller ranges than
            LARGE_ARRAY_MIN_BYTES are left alone. */
        void adviseHugePages(void *data, std::size_t bytes);

        /** \brief A vector of \e n value-initialised (zero) elements whose storage is advised
            for huge pages before it is filled (adviseHugePages). */
        template <class T>
        std::vector<T> largeArray(std::size_t n)
        {
            std::vector<T> v;
            v.reserve(n);
            adviseHugePages(v.data(), n * sizeof(T));
            v.resize(n);
            return v;
        }
    }  // namespace maps
}  // namespace terraplan

#endif
