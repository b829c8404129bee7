#ifndef TERRAPLAN_MAPS_MAP_ERROR_H
#define TERRAPLAN_MAPS_MAP_ERROR_H

#include <terraplan/maps/TextEscape.h>

#include <stdexcept>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief Bad map input: the message names the file and what was wrong.
            maps/ knows no OMPL, so this is a std::runtime_error rather than ompl::Exception. */
        class MapError : public std::runtime_error
        {
        public:
            /** \brief "<file>: <problem>", the file name escaped (a line break in it would
                break the one line; see escapeText). */
            MapError(const std::string &file, const std::string &problem)
                : std::runtime_error(file.empty() ? problem : escapeText(file) + ": " + problem)
            {
            }
        };
    }  // namespace maps
}  // namespace terraplan

#endif
