#ifndef TERRAPLAN_APPS_SHARED_GOALS_H
#define TERRAPLAN_APPS_SHARED_GOALS_H

#include "apps/PlanRun.h"
#include "apps/QueryFile.h"
#include <terraplan/ompl_ext/CostToGoField.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief `plan --queries`' answer to queries that share a goal cell: one backward
            search (ompl_ext::CostToGoField) per goal cell that two or more queries name, each
            start's path read from the field. Used when the planner is GridDijkstra or GridAStar
            (optimal, no --set, no --simplify, no --iterations), the problem a point's with a lattice objective (any
            --cost: the field runs over the reversed edges) and
            --no-shared-goals is not given; otherwise solve() declines every query. */
        class SharedGoals
        {
        public:
            /** \brief Groups \e queries by goal cell (nothing is computed yet). */
            SharedGoals(const Problem &problem, const PlanOptions &o, const std::vector<Query> &queries);

            /** \brief When \e q's goal is shared: its field (computed at the first of its queries,
                whose time includes it), the path from \e q's start added to \e pdef as the
                planner's solution, and \e run filled; returns true. False: solve it with the
                planner. */
            bool solve(const Query &q, const ompl::base::ProblemDefinitionPtr &pdef, SolveRun &run);

            /** \brief Fields computed so far. */
            std::size_t searches() const { return searches_; }
            /** \brief Their search time [s]. */
            double searchSeconds() const { return seconds_; }

        private:
            const Problem &problem_;
            const PlanOptions &options_;
            bool enabled_{false};
            std::map<objectives::CellIndex, std::size_t> goalCount_;  ///< queries per goal cell
            std::map<objectives::CellIndex, std::shared_ptr<ompl_ext::CostToGoField>> fields_;
            std::size_t searches_{0};
            double seconds_{0.0};
        };
    }  // namespace apps
}  // namespace terraplan

#endif
