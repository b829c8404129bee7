// plan --queries on the paper's 2D map: the real terraplan program on query files of random
// queries, its --timings line read back. Prints figures, asserts nothing (docs/benchmarks.md).
//
//   queries_bench PAPER_DIR [COUNT=100] [SEED=1] [PLANNER=GridDijkstra]
//
// 1. COUNT random queries (start and goal drawn from the free cells connected to the paper's
//    2D path 1 start, fixed seed): one call's total time against the sum of its solves' times.
// 2. COUNT random starts with one goal: the call's query loop against its one backward search
//    (the cost-to-go field), and the same file solved query by query (--no-shared-goals).

#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
    namespace tp = terraplan;

    /** Free cells 8-connected to (x0, y0) (the lattice's edges: both ends free). */
    std::vector<std::pair<int, int>> component(const tp::maps::RoadMap &m, int x0, int y0)
    {
        const int w = m.width(), h = m.height();
        std::vector<char> seen(static_cast<std::size_t>(w) * h, 0);
        std::vector<std::pair<int, int>> out{{x0, y0}};
        seen[static_cast<std::size_t>(y0) * w + x0] = 1;
        for (std::size_t i = 0; i < out.size(); ++i)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    const int x = out[i].first + dx, y = out[i].second + dy;
                    if (x < 0 || y < 0 || x >= w || y >= h || seen[static_cast<std::size_t>(y) * w + x] ||
                        !m.isFree(x, y))
                        continue;
                    seen[static_cast<std::size_t>(y) * w + x] = 1;
                    out.push_back({x, y});
                }
        return out;
    }

    /** The key/value words of the --timings line ("load_s 0.1 ..."). */
    std::map<std::string, double> timings(const std::string &err)
    {
        std::map<std::string, double> t;
        const auto at = err.find("terraplan: timings:");
        if (at == std::string::npos)
            return t;
        std::istringstream in(err.substr(at + 19, err.find('\n', at) - at - 19));
        std::string key;
        double v = 0;
        while (in >> key >> v)
            t[key] = v;
        return t;
    }

    std::map<std::string, double> run(const std::string &args, const std::string &dir)
    {
        const std::string err = dir + "/stderr.txt";
        const std::string cmd =
            std::string(TERRAPLAN_APP) + " plan " + args + " --timings > " + dir + "/stdout.txt 2> " + err;
        const int rc = std::system(cmd.c_str());
        std::ifstream in(err);
        std::stringstream s;
        s << in.rdbuf();
        if (rc != 0)
            std::cerr << "queries_bench: note: exit status " << rc << " of: " << cmd << "\n";
        return timings(s.str());
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: queries_bench PAPER_DIR [COUNT=100] [SEED=1] [PLANNER=GridDijkstra]\n";
        return 2;
    }
    const std::string paper = argv[1];
    const int count = argc > 2 ? std::atoi(argv[2]) : 100;
    const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1u;
    const std::string planner = argc > 4 ? argv[4] : "GridDijkstra";
    const std::string mapFile = paper + "/maps/70933_weighted.png";
    const auto map = tp::maps::loadColourMap(mapFile, tp::maps::Legend::paper());
    const auto cells = component(map, 82, 176);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    char tmpl[] = "/tmp/queries_bench.XXXXXX";
    const std::string dir = ::mkdtemp(tmpl);
    {
        std::ofstream a(dir + "/random.csv"), b(dir + "/one_goal.csv");
        a << "start_x,start_y,goal_x,goal_y,name\n";
        b << "start_x,start_y,goal_x,goal_y,name\n";
        const auto goal = cells[pick(rng)];
        for (int i = 0; i < count; ++i)
        {
            const auto s = cells[pick(rng)], g = cells[pick(rng)], t = cells[pick(rng)];
            a << s.first << "," << s.second << "," << g.first << "," << g.second << ",r" << i << "\n";
            b << t.first << "," << t.second << "," << goal.first << "," << goal.second << ",g" << i << "\n";
        }
    }
    const std::string common = "--map " + mapFile + " --legend paper --planner " + planner + " --json ";
    std::cout << "queries_bench: " << count << " queries, seed " << seed << ", " << planner << ", " << cells.size()
              << " connected free cells of " << mapFile << "\n";
    const auto r = run(common + "--queries " + dir + "/random.csv", dir);
    std::cout << "1. random queries, one call: total_s " << r.at("total_s") << " (load_s " << r.at("load_s")
              << ", queries_s " << r.at("queries_s") << "), sum of the solves' time_s " << r.at("search_s")
              << ": total / sum = " << r.at("total_s") / r.at("search_s")
              << ", query loop / sum = " << r.at("queries_s") / r.at("search_s") << "\n";
    const auto one = run(common + "--queries " + dir + "/one_goal.csv", dir);
    std::cout << "2. one goal, shared: query loop queries_s " << one.at("queries_s") << ", its backward search "
              << one.at("shared_search_s") << " s (" << one.at("shared_searches")
              << " field): loop / field = " << one.at("queries_s") / one.at("shared_search_s") << ", total_s "
              << one.at("total_s") << "\n";
    const auto sep = run(common + "--no-shared-goals --queries " + dir + "/one_goal.csv", dir);
    std::cout << "   one goal, query by query (--no-shared-goals): queries_s " << sep.at("queries_s")
              << ", sum of time_s " << sep.at("search_s") << ": shared is " << sep.at("queries_s") / one.at("queries_s")
              << "x faster\n";
    std::cout << "   (the files: " << dir << ")\n";
    return 0;
}
