#ifndef TERRAPLAN_APPS_SLURM_SHARD_H
#define TERRAPLAN_APPS_SLURM_SHARD_H

#include "apps/CommandLine.h"

#include <functional>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief What `--shard auto` reads: an environment variable's value, or nullptr if unset. */
        using Environment = std::function<const char *(const char *name)>;

        /** \brief The shard of `--shard auto`, from the Slurm array job this process runs in:
            I = (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP + 1 (step 1
            when unset), N = SLURM_ARRAY_TASK_COUNT. Array ids need not start at 1 (--array=0-1,
            5-6, 1-7:2 all give shards 1..N), but they must be evenly spaced
            (SLURM_ARRAY_TASK_MAX = MIN + (N - 1) x STEP): a list such as --array=1,3,8 is
            refused, as are missing or malformed variables and a task id off the array. Throws
            std::invalid_argument, one line naming the variable and what it holds. */
        Shard slurmArrayShard(const Environment &environment);

        /** \brief slurmArrayShard of this process's environment (::getenv). */
        Shard slurmArrayShard();
    }  // namespace apps
}  // namespace terraplan

#endif
