#ifndef TERRAPLAN_TESTS_OMPL_EXT_SEARCH_SEARCH_LATTICES_H
#define TERRAPLAN_TESTS_OMPL_EXT_SEARCH_SEARCH_LATTICES_H

// Synthetic lattices for the search core's tests: edge costs from a table, a textbook
// binary-heap Dijkstra as the reference, and the checks that a search matches it exactly.

#include <terraplan/ompl_ext/src/search/GridSearch.h>

#include <cstdint>
#include <random>
#include <vector>

namespace terraplan
{
    namespace tests
    {
        using objectives::CellIndex;
        namespace detail = ompl_ext::detail;

        /** Edge costs from a table (8 per cell); the heuristic charges \e least per step, and the
            kernel states \e bound as its least edge cost (0: none, so a binary heap serves). */
        struct TableKernel
        {
            const std::uint8_t *neighbours;
            const double *cost;
            double least;
            double bound;

            std::uint8_t edges(CellIndex c) const { return neighbours[c]; }
            double edge(CellIndex a, CellIndex, int d) const { return cost[8 * static_cast<std::size_t>(a) + d]; }
            double heuristic(int x, int y, int gx, int gy) const;
            double minEdgeCost() const { return bound; }
        };

        struct Lattice
        {
            int w, h;
            std::vector<std::uint8_t> neighbours;
            std::vector<double> cost;
        };

        /** A w x h lattice with a fifth of the cells blocked and each edge's cost from \e draw. */
        template <class Draw>
        Lattice randomLattice(int w, int h, std::mt19937 &rng, Draw draw)
        {
            Lattice L{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0),
                      std::vector<double>(8 * std::size_t(w) * h)};
            std::vector<bool> blocked(std::size_t(w) * h);
            std::bernoulli_distribution block(0.2);
            for (std::size_t i = 0; i < blocked.size(); ++i)
                blocked[i] = block(rng);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                {
                    const std::size_t c = std::size_t(y) * w + x;
                    for (int d = 0; d < 8; ++d)
                    {
                        const int nx = x + objectives::LATTICE_DX[d], ny = y + objectives::LATTICE_DY[d];
                        L.cost[8 * c + d] = draw(rng);
                        if (nx >= 0 && ny >= 0 && nx < w && ny < h && !blocked[c] && !blocked[std::size_t(ny) * w + nx])
                            L.neighbours[c] |= static_cast<std::uint8_t>(1u << d);
                    }
                }
            return L;
        }

        /** The reference: every cell's cost from \e start by a textbook binary-heap Dijkstra. */
        std::vector<double> reference(const Lattice &L, CellIndex start);

        /** The sum of the table's edge costs along \e path (a chain of neighbouring cells). */
        double pathCost(const Lattice &L, const std::vector<CellIndex> &path);

        /** A request from \e starts to \e goals on \e L. */
        detail::SearchRequest request(const Lattice &L, std::vector<CellIndex> starts, std::vector<CellIndex> goals,
                                      bool informed);

        /** Both searches (Dijkstra, A*) from one start to \e goals random goals match the reference
            exactly, and the path each returns adds up to its cost. The kernel states \e bound as
            its least edge cost (0: the binary heap serves). */
        void expectExact(const Lattice &L, std::mt19937 &rng, double least, double bound, int goals,
                         long fixedStart = -1);

        /** Both searches from one start to a block of \e side x \e side goal cells find the
            cheapest of them, and its path. */
        void expectCheapestGoal(const Lattice &L, std::mt19937 &rng, double least, double bound, int side,
                                int searches);
    }  // namespace tests
}  // namespace terraplan

#endif
