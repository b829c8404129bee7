#ifndef TERRAPLAN_APPS_RUN_TRANSFER_H
#define TERRAPLAN_APPS_RUN_TRANSFER_H

#include "apps/BenchPicture.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief What one benchmark run made in a child process sends back to bench: the run as
            OMPL's Benchmark recorded it (its properties, its progress data, the planner's common
            properties) and what bench keeps for the pictures (the best path if the run solved
            the query, the saved paths). */
        struct RunTransfer
        {
            ompl::tools::Benchmark::RunProperties run;
            std::map<std::string, std::string> common;  ///< the planner's parameters, as logged
            std::vector<std::string> progressNames;     ///< its progress properties' names, as logged
            std::optional<ompl::tools::Benchmark::RunProgressData> progress;  ///< if it reports any
            std::optional<BestPath> best;
            std::vector<SavedPath> saved;
        };

        /** \brief \e t as bytes (lengths and digits: every value exactly as it was). */
        std::string encodeRunTransfer(const RunTransfer &t);

        /** \brief The transfer \e bytes hold; a vehicle path's states are made in \e si's space.
            Throws std::runtime_error if the bytes are not one whole transfer. */
        RunTransfer decodeRunTransfer(const std::string &bytes, const ompl::base::SpaceInformationPtr &si);
    }  // namespace apps
}  // namespace terraplan

#endif
