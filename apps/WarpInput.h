#ifndef TERRAPLAN_APPS_WARP_INPUT_H
#define TERRAPLAN_APPS_WARP_INPUT_H

#include "apps/Problem.h"

#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief The problem's input rasters made ready to load together, for as long as this
            lives: with `--warp utm` every raster warped to the UTM zone of the road map's centre
            (road map, mask, weights: nearest neighbour; DEM: bilinear); a mask whose grid differs
            from its --map/--weights raster's warped onto that grid (nearest neighbour). Warped
            rasters are GDAL VRTs in GDAL's in-memory file system (/vsimem/), warped as they are
            read and removed by the destructor: nothing is written to disk. Without `--warp`, a
            geographic raster whose cell size errs by more than 0.5% at its top or bottom row gets
            a warning in note(). */
        class PreparedInputs
        {
        public:
            /** \brief Rewrites the file names in \e spec to the warped rasters where needed.
                Throws std::invalid_argument for a bad --warp value or combination, maps::MapError
                for rasters that cannot be warped (no georeference, no overlap). */
            explicit PreparedInputs(ProblemSpec &spec);
            ~PreparedInputs();
            PreparedInputs(const PreparedInputs &) = delete;
            PreparedInputs &operator=(const PreparedInputs &) = delete;

            /** \brief What was warped, or the warnings; "" if nothing to say. */
            const std::string &note() const { return note_; }

        private:
            /** \brief Note \e text, after what is noted already. */
            void add(const std::string &text);
            std::vector<std::string> warped_;  ///< the /vsimem/ files to remove
            std::string note_;
        };

        /** \brief The accepted values of --warp / `warp`: "utm" or "none" ("" = none). */
        bool isWarpValue(const std::string &value);
    }  // namespace apps
}  // namespace terraplan

#endif
