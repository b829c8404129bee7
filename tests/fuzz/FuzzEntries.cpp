#include "tests/fuzz/FuzzEntries.h"

#include "apps/BenchConfig.h"
#include "apps/PointText.h"
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/maps/TextNumber.h>
#include <terraplan/maps/Types.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <mutex>
#include <set>
#include <system_error>

namespace
{
    using terraplan::fuzz::InvariantBroken;

    void require(bool ok, const std::string &what)
    {
        if (!ok)
            throw InvariantBroken(what);
    }

    /** GDAL quiet (bad input makes it print errors), and only the formats the loaders are
        fuzzed with: PNG, GeoTIFF, JPEG (and MEM, which the DEM code uses internally). GDAL_SKIP
        keeps the others out even when terraplan calls GDALAllRegister again. */
    void initGdal()
    {
        static std::once_flag once;
        std::call_once(once,
                       []
                       {
                           CPLSetErrorHandler(CPLQuietErrorHandler);
                           CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
                           GDALAllRegister();
                           const std::set<std::string> keep{"PNG", "GTiff", "JPEG", "MEM"};
                           GDALDriverManager *drivers = GetGDALDriverManager();
                           std::string skip;
                           for (int i = 0; i < drivers->GetDriverCount(); ++i)
                           {
                               const std::string name = drivers->GetDriver(i)->GetDescription();
                               if (!keep.count(name))
                                   skip += (skip.empty() ? "" : ",") + name;
                           }
                           CPLSetConfigOption("GDAL_SKIP", skip.c_str());
                           drivers->AutoSkipDrivers();
                       });
    }

    /** The input as a /vsimem/ file for as long as this lives. */
    class MemFile
    {
    public:
        MemFile(const std::uint8_t *data, std::size_t size) : path_("/vsimem/terraplan_fuzz_input")
        {
            static std::uint8_t empty = 0;
            auto *bytes = size == 0 ? &empty : const_cast<std::uint8_t *>(data);  // read only: GDAL does not write it
            VSILFILE *f = VSIFileFromMemBuffer(path_.c_str(), bytes, size, FALSE);
            if (f)
                VSIFCloseL(f);
        }
        ~MemFile() { VSIUnlink(path_.c_str()); }
        MemFile(const MemFile &) = delete;
        MemFile &operator=(const MemFile &) = delete;
        const std::string &path() const { return path_; }

    private:
        std::string path_;
    };

    /** Runs \e f; terraplan's documented errors are expected outcomes. */
    template <typename F>
    void expected(F &&f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &)
        {
        }
        catch (const std::runtime_error &)  // maps::MapError among them
        {
        }
    }

    std::string text(const std::uint8_t *data, std::size_t size)
    {
        return size == 0 ? std::string() : std::string(reinterpret_cast<const char *>(data), size);
    }

    bool weightOk(float w)
    {
        return w == terraplan::maps::BLOCKED || (std::isfinite(w) && w > 0.f);
    }

    void checkRoadMap(const terraplan::maps::RoadMap &map, const std::string &who)
    {
        require(map.width() > 0 && map.height() > 0, who + ": empty map accepted");
        require(map.weightVector().size() == static_cast<std::size_t>(map.width()) * map.height(),
                who + ": weight count is not width x height");
        for (float w : map.weightVector())
            require(weightOk(w), who + ": weight " + std::to_string(w) + " accepted");
    }

    /** The loaders' own size check, at the fuzzer's cap (their default is the memory available). */
    const terraplan::maps::RasterLimits &limits()
    {
        static const auto cap = []
        {
            terraplan::maps::RasterLimits l;
            l.maxCells = terraplan::fuzz::MAX_RASTER_CELLS;
            return l;
        }();
        return cap;
    }

    /** A legend that covers every colour, so that loading reaches the end. */
    const terraplan::maps::Legend &everyColour()
    {
        static const auto legend = terraplan::maps::Legend::parse(
            "0-9 221-255 0-9 1\n"
            "0-9 0-9 0-9 blocked\n"
            "grey 200-255 100\n"
            "0-255 0-255 0-255 5\n",
            "every colour");
        return legend;
    }

    int legend(const std::uint8_t *data, std::size_t size)
    {
        expected(
            [&]
            {
                const auto l = terraplan::maps::Legend::parse(text(data, size), "fuzz.legend");
                require(!l.rules().empty(), "legend: no rules accepted");
                // A blocked rule needs the word: a number must never turn into BLOCKED (+inf).
                const std::string t = text(data, size);
                std::size_t words = 0, blocked = 0;
                for (auto at = t.find("blocked"); at != std::string::npos; at = t.find("blocked", at + 1))
                    ++words;
                for (const auto &rule : l.rules())
                    blocked += rule.weight == terraplan::maps::BLOCKED ? 1 : 0;
                require(blocked <= words, "legend: a number read as blocked");
                for (const auto &rule : l.rules())
                {
                    require(weightOk(rule.weight), "legend: weight " + std::to_string(rule.weight) + " accepted");
                    require(rule.r.lo <= rule.r.hi && rule.g.lo <= rule.g.hi && rule.b.lo <= rule.b.hi,
                            "legend: range with lo > hi accepted");
                }
                for (int v : {0, 9, 128, 250, 255})
                    if (const auto w = l.classify(v, 255 - v, v))
                        require(weightOk(*w), "legend: classify gave a bad weight");
            });
        return 0;
    }

    /** readBenchConfig reads a file: the input goes to an in-memory file of this process
        (memfd: nothing on disk, nothing left behind), read through its /proc/self/fd path. */
    class ConfigFile
    {
    public:
        ConfigFile() : fd_(::memfd_create("terraplan_fuzz.cfg", 0))
        {
            if (fd_ < 0)
                throw std::system_error(errno, std::generic_category(), "memfd_create");
            path_ = "/proc/self/fd/" + std::to_string(fd_);
        }
        ~ConfigFile() { ::close(fd_); }
        ConfigFile(const ConfigFile &) = delete;
        ConfigFile &operator=(const ConfigFile &) = delete;
        const std::string &write(const std::uint8_t *data, std::size_t size)
        {
            if (::ftruncate(fd_, 0) != 0 || (size > 0 && ::pwrite(fd_, data, size, 0) != static_cast<ssize_t>(size)))
                throw std::system_error(errno, std::generic_category(), "cannot write the fuzz input");
            return path_;
        }

    private:
        int fd_;
        std::string path_;
    };

    int benchConfig(const std::uint8_t *data, std::size_t size)
    {
        static ConfigFile file;
        const std::string &path = file.write(data, size);
        expected(
            [&]
            {
                const auto c = terraplan::apps::readBenchConfig(path);
                require(!c.queries.empty() && !c.planners.empty(), "bench config: no query or planner accepted");
                require(c.timeLimit > 0 && std::isfinite(c.timeLimit), "bench config: bad time limit accepted");
                require(c.memoryLimit > 0 && std::isfinite(c.memoryLimit), "bench config: bad memory limit accepted");
                require(c.runCount >= 1, "bench config: run count 0 accepted");
                for (const auto &q : c.queries)
                    for (double v : {q.start[0], q.start[1], q.goal[0], q.goal[1]})
                        require(std::isfinite(v), "bench config: non-finite query point accepted");
            });
        return 0;
    }

    int number(const std::uint8_t *data, std::size_t size)
    {
        const auto v = terraplan::maps::parseFiniteNumber(text(data, size));
        require(!v || std::isfinite(*v), "parseFiniteNumber: non-finite number accepted");
        return 0;
    }

    int point(const std::uint8_t *data, std::size_t size)
    {
        expected(
            [&]
            {
                const auto p = terraplan::apps::parsePoint(text(data, size), "start");
                require(std::isfinite(p[0]) && std::isfinite(p[1]), "parsePoint: non-finite point accepted");
                // Messages print the point back: it must read back as the same point.
                const std::string back = terraplan::apps::pointText(p);
                const auto q = terraplan::apps::parsePoint(back, "start");
                for (int i = 0; i < 2; ++i)
                    require(std::abs(q[i] - p[i]) <= 1e-12 * std::max(1.0, std::abs(p[i])),
                            "pointText: '" + back + "' does not read back as the point parsed");
            });
        return 0;
    }

    int colourMap(const std::uint8_t *data, std::size_t size)
    {
        initGdal();
        const MemFile file(data, size);
        expected(
            [&]
            {
                checkRoadMap(terraplan::maps::loadColourMap(file.path(), terraplan::maps::Legend::paper(), std::nullopt,
                                                            limits()),
                             "loadColourMap");
            });
        expected(
            [&] {
                checkRoadMap(terraplan::maps::loadColourMap(file.path(), everyColour(), std::nullopt, limits()),
                             "loadColourMap");
            });
        return 0;
    }

    int weightRaster(const std::uint8_t *data, std::size_t size)
    {
        initGdal();
        const MemFile file(data, size);
        expected(
            [&]
            {
                checkRoadMap(terraplan::maps::loadWeightRaster(file.path(), std::nullopt, std::nullopt, limits()),
                             "loadWeightRaster");
            });
        expected(
            [&] {
                checkRoadMap(terraplan::maps::loadWeightRaster(file.path(), 0.0, std::nullopt, limits()),
                             "loadWeightRaster");
            });
        return 0;
    }

    int maskMap(const std::uint8_t *data, std::size_t size)
    {
        initGdal();
        const MemFile file(data, size);
        expected(
            [&]
            {
                const auto map = terraplan::maps::loadMaskMap(file.path(), 2.f, std::nullopt, limits());
                checkRoadMap(map, "loadMaskMap");
                checkRoadMap(terraplan::maps::applyMask(map, file.path(), limits()), "applyMask");
            });
        expected(
            [&] {
                checkRoadMap(terraplan::maps::loadMaskMap(file.path(), file.path(), 0.0, std::nullopt, limits()),
                             "loadMaskMap");
            });
        return 0;
    }

    int dem(const std::uint8_t *data, std::size_t size)
    {
        initGdal();
        const MemFile file(data, size);
        expected(
            [&]
            {
                terraplan::maps::DemOptions options;
                options.limits = limits();
                (void)terraplan::maps::loadElevationMap(file.path(), options);
            });
        expected(
            [&]
            {
                terraplan::maps::DemOptions options;
                options.limits = limits();
                options.cellSize = 1.0;
                options.zScale = 0.5;
                const auto dem = terraplan::maps::loadElevationMap(file.path(), options);
                require(dem.values().size() == static_cast<std::size_t>(dem.width()) * dem.height(),
                        "loadElevationMap: value count is not width x height");
                require(std::isfinite(dem.minZ()) && std::isfinite(dem.maxZ()) && dem.minZ() <= dem.maxZ(),
                        "loadElevationMap: bad z range");
                if (dem.size() <= 4096)  // GDAL's DEMProcessing on the loaded DEM, as the terrain code runs it
                {
                    (void)terraplan::maps::slopeMap(dem);
                    (void)terraplan::maps::hillshadeMap(dem);
                }
            });
        return 0;
    }
}  // namespace

const std::vector<terraplan::fuzz::NamedEntry> &terraplan::fuzz::entries()
{
    static const std::vector<NamedEntry> all{
        {"legend", &legend},        {"bench_config", &benchConfig},   {"number", &number},    {"point", &point},
        {"colour_map", &colourMap}, {"weight_raster", &weightRaster}, {"mask_map", &maskMap}, {"dem", &dem}};
    return all;
}

terraplan::fuzz::Entry terraplan::fuzz::entry(const std::string &name)
{
    for (const auto &e : entries())
        if (name == e.name)
            return e.run;
    throw std::out_of_range("no fuzz entry '" + name + "'");
}
