#ifndef TERRAPLAN_BENCH_TEXTBOOK_DIJKSTRA_H
#define TERRAPLAN_BENCH_TEXTBOOK_DIJKSTRA_H

// The benchmarks' reference: a textbook binary-heap Dijkstra over a lattice kernel (one
// definition for grid_bench and search_report).

#include <terraplan/objectives/LatticeView.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace bench
    {
        namespace tp = terraplan;

        struct TextbookDijkstra
        {
            std::vector<double> dist;
            std::vector<std::uint32_t> parent;
            std::uint64_t expansions{0};
            std::size_t heapBytes{0};

            template <class Kernel>
            double run(const Kernel &k, int width, std::size_t cells, std::uint32_t start, std::uint32_t goal)
            {
                dist.assign(cells, std::numeric_limits<double>::infinity());
                parent.assign(cells, std::numeric_limits<std::uint32_t>::max());
                using Item = std::pair<double, std::uint32_t>;
                std::vector<Item> storage;
                storage.reserve(1024);
                std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq(std::greater<Item>(),
                                                                                    std::move(storage));
                long delta[8];
                for (int d = 0; d < 8; ++d)
                    delta[d] = tp::objectives::LATTICE_DY[d] * long(width) + tp::objectives::LATTICE_DX[d];
                expansions = 0;
                std::size_t most = 0;
                dist[start] = 0.0;
                pq.push({0.0, start});
                while (!pq.empty())
                {
                    const auto [g, c] = pq.top();
                    pq.pop();
                    if (g > dist[c])
                        continue;
                    ++expansions;
                    if (c == goal)
                        break;
                    for (unsigned m = k.edges(c); m; m &= m - 1)
                    {
                        const int d = __builtin_ctz(m);
                        const std::uint32_t n = static_cast<std::uint32_t>(long(c) + delta[d]);
                        const double ng = g + k.edge(c, n, d);
                        if (ng < dist[n])
                        {
                            dist[n] = ng;
                            parent[n] = c;
                            pq.push({ng, n});
                            most = std::max(most, pq.size());
                        }
                    }
                }
                heapBytes = most * sizeof(Item);
                return dist[goal];
            }
        };
    }  // namespace bench
}  // namespace terraplan

#endif
