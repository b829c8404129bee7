#include <terraplan/maps/RasterLimits.h>

#include <terraplan/maps/MapError.h>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace
{
    using terraplan::maps::AvailableMemory;

    /** The value [bytes] of a "Key:   N kB" line of a /proc file, if there is one. */
    std::optional<std::uint64_t> procKilobytes(const std::string &file, const std::string &key)
    {
        std::ifstream in(file);
        std::string line;
        while (std::getline(in, line))
            if (line.rfind(key + ":", 0) == 0)
            {
                std::istringstream s(line.substr(key.size() + 1));
                std::uint64_t kb = 0;
                if (s >> kb)
                    return kb * 1024;
            }
        return std::nullopt;
    }

    /** A file holding one number of bytes ("max" or unreadable: nothing). */
    std::optional<std::uint64_t> fileBytes(const std::string &file)
    {
        std::ifstream in(file);
        std::uint64_t v = 0;
        if (in >> v)
            return v;
        return std::nullopt;
    }

    /** The tightest cgroup v2 memory.max - memory.current on the way from this process's cgroup
        up to the root. */
    std::optional<AvailableMemory> cgroupMemory()
    {
        std::ifstream in("/proc/self/cgroup");
        std::string line, path;
        while (std::getline(in, line))
            if (line.rfind("0::", 0) == 0)
                path = line.substr(3);
        if (path.empty())
            return std::nullopt;
        std::optional<AvailableMemory> best;
        for (;;)
        {
            const std::string dir = "/sys/fs/cgroup" + (path == "/" ? std::string() : path);
            const auto max = fileBytes(dir + "/memory.max");
            const auto current = fileBytes(dir + "/memory.current");
            if (max && current)
            {
                const std::uint64_t free = *max > *current ? *max - *current : 0;
                if (!best || free < best->bytes)
                    best = AvailableMemory{free, "memory.max of cgroup " + (path.empty() ? "/" : path)};
            }
            if (path.empty() || path == "/")
                break;
            const auto slash = path.find_last_of('/');
            path = slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
        }
        return best;
    }

    void keepLeast(std::optional<AvailableMemory> &best, const std::optional<AvailableMemory> &other)
    {
        if (other && (!best || other->bytes < best->bytes))
            best = other;
    }
}  // namespace

std::optional<terraplan::maps::AvailableMemory> terraplan::maps::availableMemory()
{
    std::optional<AvailableMemory> best;
    if (const auto avail = procKilobytes("/proc/meminfo", "MemAvailable"))
        best = AvailableMemory{*avail, "MemAvailable in /proc/meminfo"};
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    {
        const std::uint64_t used = procKilobytes("/proc/self/status", "VmSize").value_or(0);
        const std::uint64_t cap = limit.rlim_cur;
        keepLeast(best, AvailableMemory{cap > used ? cap - used : 0, "the address-space limit, ulimit -v"});
    }
    keepLeast(best, cgroupMemory());
    return best;
}

std::string terraplan::maps::bytesText(double bytes)
{
    static const char *const UNITS[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    int unit = 0;
    while (bytes >= 1000.0 && unit < 6)
    {
        bytes /= 1000.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", bytes, UNITS[unit]);
    return text;
}

void terraplan::maps::checkRasterSize(const std::string &path, long long width, long long height,
                                      const RasterLimits &limits, const std::optional<AvailableMemory> &available)
{
    if (width <= 0 || height <= 0)
        throw MapError(path, "raster claims " + std::to_string(width) + " x " + std::to_string(height) +
                                 " cells (both must be >= 1)");
    const std::uint64_t cells = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    const double needed = static_cast<double>(cells) * limits.bytesPerCell;
    const std::string size = "raster claims " + std::to_string(width) + " x " + std::to_string(height) + " = " +
                             std::to_string(cells) + " cells, needing about " + bytesText(needed) + " for " +
                             limits.purpose + " (" + bytesText(limits.bytesPerCell) + " per cell)";
    const std::string hint = limits.overrideHint.empty() ? "" : "; " + limits.overrideHint + " allows more";
    if (cells > MAX_INDEXABLE_CELLS)
        throw MapError(path, size + ", and a map has at most " + std::to_string(MAX_INDEXABLE_CELLS) +
                                 " cells (32-bit cell indices)");
    if (limits.maxCells)
    {
        if (cells > *limits.maxCells)
            throw MapError(path,
                           size + ", more than the limit of " + std::to_string(*limits.maxCells) + " cells" + hint);
        return;
    }
    if (available && needed > static_cast<double>(available->bytes))
        throw MapError(path, size + ", but only " + bytesText(static_cast<double>(available->bytes)) +
                                 " are available (" + available->source + ")" + hint);
}

void terraplan::maps::checkRasterSize(const std::string &path, long long width, long long height,
                                      const RasterLimits &limits)
{
    checkRasterSize(path, width, height, limits,
                    limits.maxCells ? std::optional<AvailableMemory>() : availableMemory());
}
