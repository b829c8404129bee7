#ifndef TERRAPLAN_MAPS_RASTER_LIMITS_H
#define TERRAPLAN_MAPS_RASTER_LIMITS_H

#include <cstdint>
#include <optional>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief Memory a raster costs per cell [bytes/cell]: loading it and planning on it with a
            grid planner, measured as the growth of the peak resident size of `terraplan plan`
            between 1000 x 1000 and 3000 x 3000 maps (GridDijkstra and GridAStar, corner to
            corner): 15.6 (weight raster), 16.6 to 35.6 (colour map; A* queue with many ties),
            24.6 (terrain: roads, DEM, slope kernel). Rounded up to leave room for the picture. */
        constexpr double BYTES_PER_CELL = 40.0;

        /** \brief The most cells a map may have: cell indices are 32-bit (maps::CellIndex). */
        constexpr std::uint64_t MAX_INDEXABLE_CELLS = 0xffffffffull;

        /** \brief How large a raster the loaders accept, checked on the size its header claims,
            before any pixel is read. */
        struct RasterLimits
        {
            /** \brief The most cells accepted; unset = as many as fit in the memory available at
                \e bytesPerCell. Set, it replaces the memory estimate (for big machines). */
            std::optional<std::uint64_t> maxCells;
            /** \brief Memory needed per cell [bytes/cell] for the memory estimate. */
            double bytesPerCell{BYTES_PER_CELL};
            /** \brief How the user raises the limit, for the message (e.g. "--max-cells N"). */
            std::string overrideHint;
            /** \brief What the memory is for, for the message. */
            std::string purpose{"loading and planning"};
        };

        /** \brief Memory this process may still allocate and what bounds it. */
        struct AvailableMemory
        {
            std::uint64_t bytes{0};  ///< [bytes]
            std::string source;      ///< e.g. "MemAvailable in /proc/meminfo"
        };

        /** \brief The least of: MemAvailable (/proc/meminfo), the address-space limit (RLIMIT_AS,
            `ulimit -v`) minus the process's current size, and the cgroup's memory.max minus its
            memory.current. Nothing if none is known. */
        std::optional<AvailableMemory> availableMemory();

        /** \brief Throws MapError naming \e path, its size and the cells or bytes it needs when a
            \e width x \e height raster is more than \e limits allow, given \e available (the
            memory estimate is skipped when it is unknown or \e limits.maxCells is set). */
        void checkRasterSize(const std::string &path, long long width, long long height, const RasterLimits &limits,
                             const std::optional<AvailableMemory> &available);

        /** \brief checkRasterSize with availableMemory() (read only when needed). */
        void checkRasterSize(const std::string &path, long long width, long long height,
                             const RasterLimits &limits = {});

        /** \brief A byte count for people: "9.8 GB", "512 MB", "300 bytes" (decimal units). */
        std::string bytesText(double bytes);
    }  // namespace maps
}  // namespace terraplan

#endif
