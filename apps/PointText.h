#ifndef TERRAPLAN_APPS_POINT_TEXT_H
#define TERRAPLAN_APPS_POINT_TEXT_H

#include <terraplan/maps/RoadMap.h>

#include <array>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Parse "X,Y": integers mean that cell's centre (X + 0.5, Y + 0.5), decimals are
            continuous pixel coordinates. Throws std::invalid_argument naming \e what. */
        std::array<double, 2> parsePoint(const std::string &text, const std::string &what);

        /** \brief Throws std::invalid_argument when the point is outside the map or on a blocked
            cell, naming \e what (e.g. "start") and the map. */
        void checkPoint(const maps::RoadMap &map, const std::array<double, 2> &p, const std::string &what);

        /** \brief The point as the user wrote it back ("X,Y" with cell centres as integers). */
        std::string pointText(const std::array<double, 2> &p);
    }  // namespace apps
}  // namespace terraplan

#endif
