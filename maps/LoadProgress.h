#ifndef TERRAPLAN_MAPS_LOAD_PROGRESS_H
#define TERRAPLAN_MAPS_LOAD_PROGRESS_H

#include <cstddef>
#include <functional>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief Rasters of more cells than this report their loading progress. */
        constexpr std::size_t PROGRESS_MIN_CELLS = 50'000'000;

        /** \brief Called while a large raster loads: the file and the fraction read so far
            (0 to 1; exactly 1 once, at the end). maps/ prints nothing itself. */
        using LoadProgressHook = std::function<void(const std::string &path, double fraction)>;

        /** \brief Install \e hook (empty: none) for rasters above PROGRESS_MIN_CELLS; not
            thread-safe, set it once before loading. */
        void setLoadProgressHook(LoadProgressHook hook);

        /** \brief Report \e fraction of \e path to the hook, if the raster has more than
            PROGRESS_MIN_CELLS \e cells and a hook is set. */
        void reportLoadProgress(const std::string &path, std::size_t cells, double fraction);
    }  // namespace maps
}  // namespace terraplan

#endif
