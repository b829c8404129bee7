#ifndef TERRAPLAN_IMAGERY_SURFACE_CLASS_H
#define TERRAPLAN_IMAGERY_SURFACE_CLASS_H

#include <terraplan/maps/Types.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace terraplan
{
    namespace imagery
    {
        /** \brief A road surface class: its name, its weight (maps::BLOCKED for an impassable
            class) and its colour in the preview. */
        struct SurfaceClass
        {
            std::string name;                      ///< e.g. "paved"
            float weight{1.f};                     ///< [1] per metre, as road-map weights; BLOCKED = impassable
            std::array<std::uint8_t, 3> colour{};  ///< r, g, b of the preview
            std::string description;               ///< for the legend (e.g. a cluster's centre)
        };

        /** \brief The class of every road pixel. */
        struct Classification
        {
            std::vector<SurfaceClass> classes;  ///< the classes, cheapest first for K-means
            /** \brief Per road pixel (in SurfaceFeatures::roadCells order): its index into
                \e classes, or NO_CLASS when a feature it needs has no value (slope without DEM
                data). */
            std::vector<std::uint8_t> classOf;
            /** \brief classOf's mark of a pixel without a class. */
            static constexpr std::uint8_t NO_CLASS = 255;
            /** \brief Pixels of each class (classes.size() entries, then the NO_CLASS pixels). */
            std::vector<std::size_t> counts() const
            {
                std::vector<std::size_t> n(classes.size() + 1, 0);
                for (std::uint8_t c : classOf)
                    ++n[c == NO_CLASS ? classes.size() : c];
                return n;
            }
        };
    }  // namespace imagery
}  // namespace terraplan

#endif
