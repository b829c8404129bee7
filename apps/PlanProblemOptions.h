#ifndef TERRAPLAN_APPS_PLAN_PROBLEM_OPTIONS_H
#define TERRAPLAN_APPS_PLAN_PROBLEM_OPTIONS_H

#include "apps/Problem.h"

#include <boost/program_options.hpp>

namespace terraplan
{
    namespace apps
    {
        /** \brief One option of `terraplan plan` per problem key (apps/ProblemKeys.h): --map,
            --cell-size, ... Numbers are typed options (boost::program_options refuses what is
            not one); --max-cells is read by readProblemOptions. */
        void addProblemOptions(boost::program_options::options_description &desc);

        /** \brief The problem keys given in \e vm into \e spec. Throws std::invalid_argument for a
            --max-cells that is not a whole number from 1 to maps::MAX_INDEXABLE_CELLS. */
        void readProblemOptions(const boost::program_options::variables_map &vm, ProblemSpec &spec);
    }  // namespace apps
}  // namespace terraplan

#endif
