#ifndef TERRAPLAN_APPS_POINT_TEXT_H
#define TERRAPLAN_APPS_POINT_TEXT_H

#include <terraplan/maps/RoadMap.h>

#include <array>
#include <optional>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Parse "X,Y": integers mean that cell's centre (X + 0.5, Y + 0.5), decimals are
            continuous pixel coordinates. Throws std::invalid_argument naming \e what. */
        std::array<double, 2> parsePoint(const std::string &text, const std::string &what);

        /** \brief A query as `--start` and bench's `start =` give it: "X,Y" (parsePoint) or, for a
            vehicle, "X,Y,HEADING" with HEADING in degrees, 0 = east, counter-clockwise as the map is
            seen (90 = north, up in the picture); any finite number (360 = 0, -90 = south). */
        struct QueryPose
        {
            std::array<double, 2> point;           ///< continuous pixel coordinates
            std::optional<double> headingDegrees;  ///< as given [deg], if given
        };

        /** \brief Parse "X,Y" or "X,Y,HEADING" (QueryPose). Throws std::invalid_argument naming
            \e what for anything else, a heading that is not a finite number included. */
        QueryPose parsePose(const std::string &text, const std::string &what);

        /** \brief A heading [deg] into radians. */
        double headingRadians(double degrees);

        /** \brief Throws std::invalid_argument when the point is outside the map or on a blocked
            cell, naming \e what (e.g. "start") and the map. */
        void checkPoint(const maps::RoadMap &map, const std::array<double, 2> &p, const std::string &what);

        /** \brief The point as the user wrote it back ("X,Y" with cell centres as integers). */
        std::string pointText(const std::array<double, 2> &p);
    }  // namespace apps
}  // namespace terraplan

#endif
