#ifndef TERRAPLAN_APPS_PATH_IMAGE_H
#define TERRAPLAN_APPS_PATH_IMAGE_H

#include <terraplan/maps/RoadMap.h>

#include <array>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief One path to draw, in continuous pixel coordinates, with its colour (B, G, R). */
        struct DrawnPath
        {
            std::vector<std::array<double, 2>> points;
            std::array<int, 3> bgr{{0, 0, 255}};
            std::string label;
        };

        /** \brief Draw paths over the map (blocked black; road from green = cheapest to light grey
            = dearest, log scale), start and goal marked, with a legend; small maps are scaled up
            so that the picture is readable. With \e shade (a hillshade, one byte per cell) the
            terrain shows through: roads tinted, the rest darkened. Returns the encoded image in
            the format \e path's extension names (write it with OutputSet::write); throws
            std::runtime_error naming \e path if there is no encoder for it. */
        std::string encodePathImage(const std::string &path, const maps::RoadMap &map,
                                    const std::vector<DrawnPath> &paths, const std::array<double, 2> &start,
                                    const std::array<double, 2> &goal,
                                    const std::vector<std::uint8_t> *shade = nullptr);
    }  // namespace apps
}  // namespace terraplan

#endif
