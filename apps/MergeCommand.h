#ifndef TERRAPLAN_APPS_MERGE_COMMAND_H
#define TERRAPLAN_APPS_MERGE_COMMAND_H

#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief `terraplan merge --output OUT SHARD_DIR...`: the results folders of the shards of
            one experiment (`bench --shard I/N`, e.g. one per Slurm array task, each on its own
            node) become one results folder: their logs and pictures copied, the database, table
            and plots made from all the logs as `bench` makes them. The folders must be complete
            results of one config (same bytes) and one N, and hold every shard once; OUT is
            written as bench writes its results (ResultsFolder). Bad input throws before anything
            is written (main prints it, exits 2). */
        int mergeCommand(const std::vector<std::string> &args);
    }  // namespace apps
}  // namespace terraplan

#endif
