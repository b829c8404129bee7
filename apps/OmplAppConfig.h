#ifndef TERRAPLAN_APPS_OMPL_APP_CONFIG_H
#define TERRAPLAN_APPS_OMPL_APP_CONFIG_H

#include "apps/BenchConfig.h"
#include "apps/IniFile.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief OMPL.app's [problem] keys beyond the problem keys (apps/ProblemKeys.h), for
            messages: "name, start.x, ..., sampler". */
        extern const char *const OMPL_APP_PROBLEM_KEYS;

        /** \brief OMPL.app's [problem] keys of a bench config (ompl_benchmark's form): its one
            query (name, start.x, start.y, goal.x, goal.y), objective (as cost), objective.threshold,
            threshold and sampler, and the keys that have no meaning here, refused saying why. */
        class OmplAppProblem
        {
        public:
            /** \brief Reads \e key into \e config if it is one of OMPL.app's [problem] keys, else
                returns false. Throws (\e place .fail) for a bad value or a refused key. */
            bool read(const IniPlace &place, const IniKey &key, BenchConfig &config);

            /** \brief The query of name, start.x, start.y, goal.x and goal.y, if any was given
                (unnamed: the config file's name, else "query"). Throws (\e section .fail) if one of
                the coordinates is missing or a point or name is bad. */
            std::optional<BenchQuery> query(const IniPlace &section) const;

        private:
            std::map<std::string, std::pair<std::string, int>> query_;  ///< key -> value, line
        };

        /** \brief OMPL.app's [planner] section, in its order: "NAME=" makes an instance of NAME (any
            case; kpiece, bkpiece, lbkpiece, spars2 as OMPL.app names them), "NAME.PARAM=VALUE" sets
            PARAM of the last instance of NAME (making one if there is none), "NAME.name=X" names it.
            Unnamed instances are named NAME, NAME_2, ... */
        std::vector<BenchPlanner> omplAppPlanners(const IniPlace &section, const std::vector<IniKey> &keys);

        /** \brief The planner registry's names, "A, B, ...", for messages. */
        std::string registeredPlanners();
    }  // namespace apps
}  // namespace terraplan

#endif
