#include "apps/SlurmShard.h"

#include <terraplan/maps/TextEscape.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <stdexcept>

namespace
{
    const char *const HOW = "submit with sbatch --array=A-B (or A-B:STEP), or give --shard I/N";

    /** Slurm's task ids and counts are 32-bit; NO_VAL (2^32 - 2) and above are not ids. */
    constexpr std::uint64_t MOST = std::numeric_limits<std::uint32_t>::max() - 2;

    std::uint64_t variable(const terraplan::apps::Environment &env, const char *name, std::uint64_t min)
    {
        const char *value = env(name);
        if (!value)
            throw std::invalid_argument(std::string("--shard auto: ") + name +
                                        " is not set although SLURM_ARRAY_TASK_ID is (not a complete Slurm array "
                                        "job environment); " +
                                        HOW);
        const auto v = terraplan::apps::parseWhole(value, min, MOST);
        if (!v)
            throw std::invalid_argument(std::string("--shard auto: ") + name + " must be a whole number from " +
                                        std::to_string(min) + " to " + std::to_string(MOST) + ", got '" +
                                        terraplan::maps::escapeText(value) + "'");
        return *v;
    }
}  // namespace

terraplan::apps::Shard terraplan::apps::slurmArrayShard(const Environment &env)
{
    if (!env("SLURM_ARRAY_TASK_ID"))
    {
        const char *job = env("SLURM_JOB_ID");
        throw std::invalid_argument(
            std::string("--shard auto takes the shard from a Slurm array job, but SLURM_ARRAY_TASK_ID is not set (") +
            (job ? "Slurm job " + maps::escapeText(job) + " is not an array job" : std::string("not in a Slurm job")) +
            "); " + HOW);
    }
    const std::uint64_t id = variable(env, "SLURM_ARRAY_TASK_ID", 0);
    const std::uint64_t min = variable(env, "SLURM_ARRAY_TASK_MIN", 0);
    const std::uint64_t max = variable(env, "SLURM_ARRAY_TASK_MAX", 0);
    const std::uint64_t count = variable(env, "SLURM_ARRAY_TASK_COUNT", 1);
    const std::uint64_t step = env("SLURM_ARRAY_TASK_STEP") ? variable(env, "SLURM_ARRAY_TASK_STEP", 1) : 1;
    const std::string ids = "SLURM_ARRAY_TASK_MIN " + std::to_string(min) + ", MAX " + std::to_string(max) + ", STEP " +
                            std::to_string(step) + ", COUNT " + std::to_string(count);
    if (id < min || id > max)
        throw std::invalid_argument("--shard auto: SLURM_ARRAY_TASK_ID " + std::to_string(id) +
                                    " lies outside the array's ids (" + ids + ")");
    // Evenly spaced ids A, A + S, ..., B: each task's place in the array is its shard. A list
    // (--array=1,3,8) gives step 1 with MAX beyond MIN + COUNT - 1, and no place to derive.
    if (min + (count - 1) * step != max)
        throw std::invalid_argument("--shard auto: the array's task ids are not evenly spaced (" + ids +
                                    "; a list such as --array=1,3,8?); " + HOW);
    if ((id - min) % step != 0)
        throw std::invalid_argument("--shard auto: SLURM_ARRAY_TASK_ID " + std::to_string(id) +
                                    " is not one of the array's ids (" + ids + ")");
    return {static_cast<unsigned>((id - min) / step + 1), static_cast<unsigned>(count)};
}

terraplan::apps::Shard terraplan::apps::slurmArrayShard()
{
    return slurmArrayShard([](const char *name) -> const char * { return std::getenv(name); });
}
