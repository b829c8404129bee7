// Full-size tile benchmark (issue 13, section 4): the paper's weighted road map 70933 upscaled by
// nearest neighbour to N x N cells (8192^2 and 19456^2 by default; DeepGlobe's source tiles are
// 19584^2), written as a single-band byte weight GeoTIFF (weights 1 and 100, nodata 0 = blocked,
// tiled 256 x 256, uncompressed, 0.5 m UTM cells), then the real process
//   terraplan plan --map M.tif --cost paper --planner GridDijkstra --time inf --json --timings
// on the paper's 2D query 1 scaled to the map. Prints per phase (load, prepare, search, write,
// total as the process reports them with --timings), the process's wall time and max RSS
// and CPU time (getrusage of the child: ru_maxrss, ru_utime + ru_stime) and bytes per cell, medians over RUNS runs, and
// the cost as plan prints it. Prints figures; asserts nothing (docs/benchmarks.md).
//
// usage: tile_bench [--terraplan BIN] [--maps DIR] [PAPER_DIR] [RUNS] [SIZE ...]
//   BIN defaults to the terraplan built with this benchmark; DIR keeps the generated maps between
//   invocations (made when missing), else they go to a temporary folder removed at the end;
//   PAPER_DIR defaults to ../shared/paper, RUNS to 3, SIZE to 8192 19456.
#include "bench/PaperScenes.h"
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef TERRAPLAN_APP
#define TERRAPLAN_APP "terraplan"
#endif

namespace
{
    namespace fs = std::filesystem;
    namespace tp = terraplan;

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** The paper map's weights as bytes: 1 and 100 as they are, 0 for blocked. */
    std::vector<std::uint8_t> paperBytes(const std::string &paperDir, int &w, int &h)
    {
        const auto map = tp::maps::loadColourMap(paperDir + "/maps/70933_weighted.png", tp::maps::Legend::paper());
        w = map.width();
        h = map.height();
        std::vector<std::uint8_t> bytes(map.size());
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                const float v = map.weight(x, y);
                if (v != tp::maps::BLOCKED && (v < 1.f || v > 255.f || v != float(int(v))))
                    throw std::runtime_error("paper weight " + std::to_string(v) + " does not fit a byte");
                bytes[map.index(x, y)] = v == tp::maps::BLOCKED ? 0 : static_cast<std::uint8_t>(v);
            }
        return bytes;
    }

    /** Writes the \e n x \e n nearest-neighbour upscale of \e src (sw x sh) to \e path, strip by
        strip (one block row at a time). */
    void writeTile(const std::string &path, const std::vector<std::uint8_t> &src, int sw, int sh, int n)
    {
        GDALAllRegister();
        GDALDriver *drv = GetGDALDriverManager()->GetDriverByName("GTiff");
        char **opts = nullptr;
        opts = CSLSetNameValue(opts, "TILED", "YES");
        opts = CSLSetNameValue(opts, "BLOCKXSIZE", "256");
        opts = CSLSetNameValue(opts, "BLOCKYSIZE", "256");
        opts = CSLSetNameValue(opts, "BIGTIFF", "IF_SAFER");
        const std::string tmp = path + ".part";
        GDALDataset *ds = drv->Create(tmp.c_str(), n, n, 1, GDT_Byte, opts);
        CSLDestroy(opts);
        if (!ds)
            throw std::runtime_error("cannot create " + tmp);
        const double cell = 0.5 * sw / n;  // [m]: the paper map's 0.5 m over its extent
        double gt[6] = {500000.0, cell, 0.0, 7600000.0, 0.0, -cell};
        ds->SetGeoTransform(gt);
        OGRSpatialReference srs;
        srs.importFromEPSG(32733);  // WGS 84 / UTM zone 33S
        ds->SetSpatialRef(&srs);
        GDALRasterBand *band = ds->GetRasterBand(1);
        band->SetNoDataValue(0.0);
        const int strip = 256;
        std::vector<std::uint8_t> buf(static_cast<std::size_t>(n) * strip);
        std::vector<int> sx(n);
        for (int x = 0; x < n; ++x)
            sx[x] = static_cast<int>(static_cast<long long>(x) * sw / n);
        for (int y0 = 0; y0 < n; y0 += strip)
        {
            const int rows = std::min(strip, n - y0);
            for (int r = 0; r < rows; ++r)
            {
                const int srow = static_cast<int>(static_cast<long long>(y0 + r) * sh / n);
                const std::uint8_t *s = &src[static_cast<std::size_t>(srow) * sw];
                std::uint8_t *d = &buf[static_cast<std::size_t>(r) * n];
                for (int x = 0; x < n; ++x)
                    d[x] = s[sx[x]];
            }
            if (band->RasterIO(GF_Write, 0, y0, n, rows, buf.data(), n, rows, GDT_Byte, 0, 0) != CE_None)
                throw std::runtime_error("cannot write " + tmp);
        }
        GDALClose(ds);
        fs::rename(tmp, path);
    }

    std::string readFile(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** The text after `key` up to the next separator (, } or space), "" if absent. */
    std::string field(const std::string &text, const std::string &key)
    {
        const auto at = text.find(key);
        if (at == std::string::npos)
            return "";
        std::size_t b = at + key.size();
        if (b < text.size() && text[b] == '"')  // a JSON string: up to its closing quote
        {
            const auto close = text.find('"', b + 1);
            return close == std::string::npos ? "" : text.substr(b + 1, close - b - 1);
        }
        std::size_t e = b;
        while (e < text.size() && text[e] != ',' && text[e] != '}' && text[e] != ' ' && text[e] != '\n')
            ++e;
        return text.substr(b, e - b);
    }

    double number(const std::string &text, const std::string &key)
    {
        const std::string v = field(text, key);
        return v.empty() ? -1.0 : std::atof(v.c_str());
    }

    /** One run of the plan process. */
    struct Run
    {
        double load{0}, prepare{0}, search{0}, write{0}, total{0}, wall{0}, cpu{0}, rssBytes{0};
        std::string cost, status;
        int exitCode{0};
    };

    Run runPlan(const std::string &bin, const std::vector<std::string> &args, const std::string &dir)
    {
        const std::string out = dir + "/plan.out", err = dir + "/plan.err";
        const auto t0 = std::chrono::steady_clock::now();
        const pid_t pid = fork();
        if (pid < 0)
            throw std::runtime_error("fork failed");
        if (pid == 0)
        {
            const int fo = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            const int fe = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            dup2(fo, 1);
            dup2(fe, 2);
            std::vector<char *> argv;
            argv.push_back(const_cast<char *>(bin.c_str()));
            for (const auto &a : args)
                argv.push_back(const_cast<char *>(a.c_str()));
            argv.push_back(nullptr);
            execv(bin.c_str(), argv.data());
            _exit(127);
        }
        int status = 0;
        struct rusage ru
        {
        };
        wait4(pid, &status, 0, &ru);
        Run r;
        r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        r.rssBytes = 1024.0 * static_cast<double>(ru.ru_maxrss);
        r.cpu = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        const std::string o = readFile(out), e = readFile(err);
        r.cost = field(o, "\"cost\": ") + " / " + field(o, "\"paper_cost\": ");
        r.status = field(o, "\"status\": ");
        r.load = number(e, "load_s ");
        r.prepare = number(e, "prepare_s ");
        r.search = number(e, "search_s ");
        r.write = number(e, "write_s ");
        r.total = number(e, "total_s ");
        if (r.exitCode != 0 || r.status.empty())
            std::cerr << "tile_bench: plan exited with " << r.exitCode << ": " << e << o << std::endl;
        return r;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string bin = TERRAPLAN_APP, mapsDir, paperDir = "../shared/paper";
    int runs = 3;
    std::vector<int> sizes;
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--terraplan" && i + 1 < argc)
            bin = argv[++i];
        else if (a == "--maps" && i + 1 < argc)
            mapsDir = argv[++i];
        else
            positional.push_back(a);
    }
    if (!positional.empty())
        paperDir = positional[0];
    if (positional.size() > 1)
        runs = std::max(1, std::atoi(positional[1].c_str()));
    for (std::size_t i = 2; i < positional.size(); ++i)
        sizes.push_back(std::atoi(positional[i].c_str()));
    if (sizes.empty())
        sizes = {8192, 19456};
    if (!fs::exists(paperDir + "/maps/70933_weighted.png"))
    {
        std::cout << "tile_bench: skipped: no paper data in " << paperDir << "\n";
        return 0;
    }
    const bool keep = !mapsDir.empty();
    const std::string dir =
        keep ? mapsDir : (fs::temp_directory_path() / ("tile_bench." + std::to_string(getpid()))).string();
    fs::create_directories(dir);
    int sw = 0, sh = 0;
    const auto src = paperBytes(paperDir, sw, sh);
    const auto q = tp::bench::paperQueries2d().front();
    std::cout << "terraplan plan --cost paper --planner GridDijkstra on " << q.name << " scaled; " << runs
              << " runs, medians; " << bin << "\n\n";
    std::printf(
        "| map | cells | load [s] | prepare [s] | search time_s [s] | write [s] | total [s] | process wall [s] "
        "| process CPU [s] | max RSS [MB] | bytes per cell | cost / paper_cost | status "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const int n : sizes)
    {
        const std::string map = dir + "/paper_" + std::to_string(n) + ".tif";
        if (!fs::exists(map))
            writeTile(map, src, sw, sh, n);
        // The query's cells scaled: the centre cell of each source cell's block.
        auto scale = [&](int v, int s) { return std::to_string(static_cast<long long>(v) * n / s + n / (2 * s)); };
        const std::vector<std::string> args = {"plan",
                                               "--map",
                                               map,
                                               "--cost",
                                               "paper",
                                               "--planner",
                                               "GridDijkstra",
                                               "--start",
                                               scale(q.sx, sw) + "," + scale(q.sy, sh),
                                               "--goal",
                                               scale(q.gx, sw) + "," + scale(q.gy, sh),
                                               "--time",
                                               "inf",
                                               "--json",
                                               "--timings"};
        std::vector<double> load, prep, search, write, total, wall, cpu, rss;
        std::string cost, status;
        for (int r = 0; r < runs; ++r)
        {
            const Run run = runPlan(bin, args, dir);
            load.push_back(run.load);
            prep.push_back(run.prepare);
            search.push_back(run.search);
            write.push_back(run.write);
            total.push_back(run.total);
            wall.push_back(run.wall);
            cpu.push_back(run.cpu);
            rss.push_back(run.rssBytes);
            if (r > 0 && run.cost != cost)
                std::cerr << "tile_bench: cost differs between runs: " << cost << " vs " << run.cost << std::endl;
            cost = run.cost;
            status = run.status;
        }
        const double cells = static_cast<double>(n) * n;
        std::printf("| %d^2 | %.0f M | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f | %.2f | %s | %s |\n", n,
                    cells / 1e6, median(load), median(prep), median(search), median(write), median(total), median(wall),
                    median(cpu), median(rss) / 1e6, median(rss) / cells, cost.c_str(), status.c_str());
        std::fflush(stdout);
    }
    if (!keep)
        fs::remove_all(dir);
    return 0;
}
