#ifndef TERRAPLAN_APPS_QUERIES_COMMAND_H
#define TERRAPLAN_APPS_QUERIES_COMMAND_H

#include "apps/PlanRun.h"
#include "apps/QueryFile.h"

#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Checks the options that go with --queries (--path-format \e format: csv,
            geojson, gpkg or shp) into \e o; throws std::invalid_argument naming the option. */
        void readQueriesOptions(const std::string &format, PlanOptions &o);

        /** \brief `terraplan plan --queries FILE.csv`: the map loaded once, one planner object
            solving every query of the file in order (clearQuery() and a fresh problem definition each: a grid
            planner's working memory is reused, PRM's roadmap kept), one JSON
            line (--json) or table row per query on stdout as it is answered. Queries that share
            a goal cell are answered from one backward search when the planner is GridDijkstra
            or GridAStar on a point problem (unless o.sharedGoals is false). --path DIR and
            --image DIR get one file per query (the query's stem), all renamed into place at the
            end, together; an existing file there is refused unless --force. Returns 0 when every
            query was solved, 1 when some were not (a start or goal off the map or blocked: that
            query's line says so and the others go on), 128 + the signal when Ctrl-C or SIGTERM
            stopped the run (nothing written). A bad row throws maps::MapError "FILE:LINE: ..."
            before any map is read. */
        int queriesCommand(const PlanOptions &o);
    }  // namespace apps
}  // namespace terraplan

#endif
