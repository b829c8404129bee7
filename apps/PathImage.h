#ifndef TERRAPLAN_APPS_PATH_IMAGE_H
#define TERRAPLAN_APPS_PATH_IMAGE_H

#include <terraplan/maps/RoadMap.h>

#include <array>
#include <cstdint>
#include <optional>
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
            /** \brief Empty, or one flag per point: the segment ending at that point is driven in
                reverse (drawn dashed, in a lighter shade). */
            std::vector<bool> reverse{};
            /** \brief Vehicle footprints along the path (closed polygons, pixel coordinates), drawn
                as thin outlines. */
            std::vector<std::vector<std::array<double, 2>>> outlines{};
        };

        /** \brief Headings [rad] of the start and goal (0 = east, counter-clockwise as the map is
            seen), drawn as arrows; none for the point robot. */
        struct QueryHeadings
        {
            std::optional<double> start, goal;
        };

        /** \brief Draw paths over the map (blocked black; road from green = cheapest to light grey
            = dearest, log scale), start and goal marked, with a legend; small maps are scaled up
            so that the picture is readable. With \e shade (a hillshade, one byte per cell) the
            terrain shows through: roads tinted, the rest darkened. Returns the encoded image in
            the format \e path's extension names (write it with OutputSet::write); throws
            std::runtime_error naming \e path if there is no encoder for it. */
        std::string encodePathImage(const std::string &path, const maps::RoadMap &map,
                                    const std::vector<DrawnPath> &paths, const std::array<double, 2> &start,
                                    const std::array<double, 2> &goal, const std::vector<std::uint8_t> *shade = nullptr,
                                    const QueryHeadings &headings = {});
    }  // namespace apps
}  // namespace terraplan

#endif
