#ifndef TERRAPLAN_APPS_QUERY_FILE_H
#define TERRAPLAN_APPS_QUERY_FILE_H

#include "apps/PointText.h"

#include <cstddef>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief One query of a `plan --queries` file. */
        struct Query
        {
            std::size_t index{0};  ///< 0-based, in file order
            std::size_t line{0};   ///< 1-based line of the file
            std::string name;      ///< the name column as given; empty when the file has none or leaves it empty
            std::string stem;      ///< the file name stem of its --path/--image outputs (safe; unique in the file)
            std::string startText, goalText;  ///< "X,Y" or "X,Y,HEADING", as --start/--goal would give them
            QueryPose start, goal;            ///< parsed as --start/--goal (integers: cell centres)
        };

        /** \brief The columns a query file has: start_x,start_y,goal_x,goal_y, optionally name,
            and with \e headings start_heading,goal_heading [deg] (0 = east, counter-clockwise as the
            map is seen), in any order, named by a header row. */
        std::string queryFileFormat(bool headings);

        /** \brief A file name stem made of \e name: letters, digits, '-', '_' and '.' kept, any
            other byte '_', no leading '.', at most 64 bytes; empty for an empty name. */
        std::string safeStem(const std::string &name);

        /** \brief The queries of the CSV file \e path (header row required, blank lines and
            lines starting with '#' skipped, CRLF accepted). \e headings: the vehicle's columns
            start_heading and goal_heading are required (and refused otherwise). A query's output
            stem is safeStem(name), else q<index> (1-based, zero-padded to the count's width);
            two queries with the same stem are refused. Every problem throws maps::MapError
            "PATH:LINE: ..." (one line); an empty file or one without queries as well. */
        std::vector<Query> readQueryFile(const std::string &path, bool headings);
    }  // namespace apps
}  // namespace terraplan

#endif
