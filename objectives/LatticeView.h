#ifndef TERRAPLAN_OBJECTIVES_LATTICE_VIEW_H
#define TERRAPLAN_OBJECTIVES_LATTICE_VIEW_H

#include <terraplan/maps/LargeArray.h>
#include <terraplan/maps/Types.h>
#include <terraplan/objectives/SlopeModel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <variant>
#include <vector>

namespace terraplan
{
    namespace objectives
    {
        using maps::CellIndex;

        /** \brief The 8 lattice directions in their fixed order (it decides ties, so search
            results are deterministic): E, W, S, N, then SE, SW, NE, NW (x = column, y = row). */
        constexpr int LATTICE_DX[8] = {1, -1, 0, 0, 1, -1, 1, -1};
        constexpr int LATTICE_DY[8] = {0, 0, 1, -1, 1, 1, -1, -1};
        /** \brief Directions 0-3 are orthogonal, 4-7 diagonal. */
        constexpr bool isDiagonal(int d)
        {
            return d >= 4;
        }

        /** \brief The class of each direction's step: 0 = E-W (dx long), 1 = N-S (dy long),
            2 = diagonal (hypot(dx, dy) long). Kernels keep one entry per direction, filled by
            class, so an edge costs a table look-up and no branch. */
        constexpr int LATTICE_STEP_CLASS[8] = {0, 0, 1, 1, 2, 2, 2, 2};

        /** \brief Octile distance between cells with the given costs per orthogonal and per
            diagonal step: the cheapest 8-connected step count when every step costs its minimum. */
        inline double octile(int x, int y, int gx, int gy, double orth, double diag)
        {
            const int ax = x > gx ? x - gx : gx - x;
            const int ay = y > gy ? y - gy : gy - y;
            return ax > ay ? orth * (ax - ay) + diag * ay : orth * (ay - ax) + diag * ax;
        }

        /** \brief Octile distance over rectangular cells: the least cost of an 8-connected path
            from (x, y) to (gx, gy) when an E-W step costs \e ew, a N-S step \e ns and a diagonal
            \e diag, with max(ew, ns) <= diag <= ew + ns (true of w_min x the step lengths dx, dy,
            hypot(dx, dy)): min(ax, ay) diagonals, the rest straight,
            min(ax, ay) diag + (ax - min) ew + (ay - min) ns. With ew == ns it is octile() to the
            last digit. */
        inline double octile(int x, int y, int gx, int gy, double ew, double ns, double diag)
        {
            const int ax = x > gx ? x - gx : gx - x;
            const int ay = y > gy ? y - gy : gy - y;
            return ax > ay ? ew * (ax - ay) + diag * ay : ns * (ay - ax) + diag * ax;
        }

        /** \brief Per-cell weights of a road map that keeps a float per cell. */
        struct FloatWeights
        {
            const float *w;  ///< per cell weight (BLOCKED on blocked cells)
            /** \brief The weight of cell \e c. */
            float operator[](CellIndex c) const { return w[c]; }
        };

        /** \brief Per-cell weights of a road map that keeps 1-byte classes and a table. */
        struct ClassWeights
        {
            const std::uint8_t *classes;  ///< per cell class
            const float *table;           ///< 256 class weights (BLOCKED on blocked classes)
            /** \brief The weight of cell \e c. */
            float operator[](CellIndex c) const { return table[classes[c]]; }
        };

        /** \brief Edge costs of the exact road cost on the lattice: an edge between the centres
            of cells a and b is a segment that spends half its length in each, so its line
            integral is (w(a) + w(b)) / 2 x its length: dx (E-W), dy (N-S) or hypot(dx, dy). \e Weights is
            FloatWeights or ClassWeights, as the map keeps them. */
        template <class Weights>
        struct LineIntegralKernelT
        {
            const std::uint8_t *neighbours;  ///< per cell, bit d set: edge to direction d exists
            Weights weight;                  ///< per cell weight (BLOCKED on blocked cells)
            double halfStep[8];              ///< per direction d: its step length / 2 [m]
            double hx, hy, hDiag;            ///< w_min x the E-W, N-S, diagonal step length [m]

            std::uint8_t edges(CellIndex c) const { return neighbours[c]; }
            double edge(CellIndex a, CellIndex b, int d) const
            {
                return halfStep[d] * (double(weight[a]) + double(weight[b]));
            }
            /** \brief Admissible and consistent lower bound from cell (x, y) to cell (gx, gy): the
                octile distance over dx, dy x w_min (the exact cost-to-go on a uniform map). */
            double heuristic(int x, int y, int gx, int gy) const { return octile(x, y, gx, gy, hx, hy, hDiag); }
            /** \brief A lower bound of every edge cost: w_min x min(dx, dy). */
            double minEdgeCost() const { return std::min(std::min(hx, hy), hDiag); }
        };

        /** \brief Edge costs of the paper's step model: a step into b costs w(b) orthogonally,
            1.4 w(b) diagonally; the start cell is not charged. Unitless (cells) whatever the cell
            size, as the paper defines it. */
        template <class Weights>
        struct PaperStepKernelT
        {
            const std::uint8_t *neighbours;
            Weights weight;
            double hx, hy, hDiag;  ///< w_min, w_min, 1.4 w_min: the least cost of each step

            std::uint8_t edges(CellIndex c) const { return neighbours[c]; }
            double edge(CellIndex, CellIndex b, int d) const { return (isDiagonal(d) ? 1.4 : 1.0) * weight[b]; }
            /** \brief Admissible and consistent: w_min (max + 0.4 min) of the cell differences. */
            double heuristic(int x, int y, int gx, int gy) const { return octile(x, y, gx, gy, hx, hy, hDiag); }
            /** \brief A lower bound of every edge cost: w_min. */
            double minEdgeCost() const { return std::min(std::min(hx, hy), hDiag); }
        };

        /** \brief Edge costs of the weighted-slope cost on the lattice: an edge is one terrain
            piece (maps::forEachTerrainPiece), so its cost is the road line integral times
            slopeFactor(g) with g = (z(b) - z(a)) / run, run its horizontal length (dx, dy or
            hypot(dx, dy)) and z the DEM at the centres. Edges steeper than max_grade are absent
            from the masks. */
        template <class Weights>
        struct WeightedSlopeKernelT
        {
            const std::uint8_t *neighbours;
            Weights weight;
            const float *z;        ///< per cell elevation [m]
            double halfStep[8];    ///< per direction d: its run / 2 [m]
            double inverseRun[8];  ///< per direction d: 1 / its run [1/m]
            double kUp, kDown;
            double hx, hy, hDiag;  ///< w_min x the E-W, N-S, diagonal run [m]: the slope factor is >= 1

            /** \brief A square root per edge: planners evaluate a cell's edges before relaxing them. */
            static constexpr bool COSTLY_EDGES = true;

            std::uint8_t edges(CellIndex c) const { return neighbours[c]; }
            double edge(CellIndex a, CellIndex b, int d) const
            {
                const double g = (double(z[b]) - double(z[a])) * inverseRun[d];
                return halfStep[d] * (double(weight[a]) + double(weight[b])) * slopeFactor(g, kUp, kDown);
            }
            /** \brief Admissible and consistent: the octile distance over dx, dy x w_min. */
            double heuristic(int x, int y, int gx, int gy) const { return octile(x, y, gx, gy, hx, hy, hDiag); }
            /** \brief A lower bound of every edge cost: w_min x min(dx, dy) (slope factor >= 1). */
            double minEdgeCost() const { return std::min(std::min(hx, hy), hDiag); }
        };

        /** \brief Per direction d, the value of its step class (LATTICE_STEP_CLASS):
            {ew, ew, ns, ns, diag, diag, diag, diag}, into \e out (a kernel's table). */
        inline void fillByStepClass(double (&out)[8], double ew, double ns, double diag)
        {
            const double byClass[3] = {ew, ns, diag};
            for (int d = 0; d < 8; ++d)
                out[d] = byClass[LATTICE_STEP_CLASS[d]];
        }

        /** \brief The most lattice directions a kernel may have (connectivity 32). */
        constexpr int MAX_DIRECTIONS = 32;
        /** \brief The 32 directions of the wide lattices in their fixed order: 0-7 as LATTICE_DX/DY,
            8-15 the knight moves (+-2, +-1), (+-1, +-2) (connectivity 16), 16-31 (+-3, +-1),
            (+-1, +-3), (+-3, +-2), (+-2, +-3) (connectivity 32). Connectivity n uses directions
            0 to n - 1. */
        constexpr int WIDE_DX[MAX_DIRECTIONS] = {1, -1, 0, 0,  1, -1, 1, -1, 2, -2, 2, -2, 1, -1, 1, -1,
                                                 3, -3, 3, -3, 1, -1, 1, -1, 3, -3, 3, -3, 2, -2, 2, -2};
        constexpr int WIDE_DY[MAX_DIRECTIONS] = {0, 0, 1,  -1, 1, 1, -1, -1, 1, 1, -1, -1, 2, 2, -2, -2,
                                                 1, 1, -1, -1, 3, 3, -3, -3, 2, 2, -2, -2, 3, 3, -3, -3};
        /** \brief Whether \e n is a lattice connectivity the grid planners offer: 8, 16 or 32. */
        constexpr bool isConnectivity(int n)
        {
            return n == 8 || n == 16 || n == 32;
        }

        /** \brief The most cells a long edge crosses ((2, 3) and (3, 2): 6). */
        constexpr int MAX_LONG_EDGE_CELLS = 6;

        /** \brief What a long edge (direction 8-31) from a cell centre crosses: the same cells,
            relative to its start, and the same fractions of its length, from every cell centre
            (maps::traverseSegment from (0.5, 0.5): its border distances are exact halves, so
            the fractions are bit for bit those of any other centre). Its exact road cost is
            (sum_i frac_i w(cell_i)) x lengthA x lengthB, in exactSegmentCost's order of operations. */
        struct LongEdge
        {
            int count{0};                        ///< cells crossed (a corner pass enters neither side cell)
            int ox[MAX_LONG_EDGE_CELLS]{};       ///< per crossed cell, its column offset from the start cell
            int oy[MAX_LONG_EDGE_CELLS]{};       ///< per crossed cell, its row offset
            double frac[MAX_LONG_EDGE_CELLS]{};  ///< per crossed cell, the fraction of the edge inside it
            double lengthA{0.0}, lengthB{0.0};   ///< edge length [m] = lengthA x lengthB (see CellSize::scaledLength)
        };

        /** \brief The long edges of directions 8-31 over cells \e cell (index d - 8). */
        std::vector<LongEdge> longEdges(const maps::CellSize &cell);

        /** \brief Edge costs of the exact road cost on the 16- or 32-connected lattice: the
            8 lattice directions as \e Base (LineIntegralKernelT), the long ones as the exact
            line integral over every cell they cross (a table look-up per cell: offsets and
            fractions from longEdges()); an edge is valid iff all those cells are free (a blocked
            one makes its cost infinite, and the search drops it), as the motion validator has
            it. Heuristic: w_min x the Euclidean distance (octile is no bound for a knight move:
            octile(2, 1) = 2.414 > sqrt 5), consistent since every edge costs at least w_min x its
            length. */
        template <class Weights>
        struct WideLineIntegralKernelT
        {
            LineIntegralKernelT<Weights> base;                   ///< the 8 lattice directions
            int width{0}, height{0};                             ///< the lattice [cells]
            unsigned longMask{0};                                ///< bits of the long directions in use (8-15 or 8-31)
            long offset[MAX_DIRECTIONS][MAX_LONG_EDGE_CELLS]{};  ///< per long direction, crossed cells' index deltas
            double frac[MAX_DIRECTIONS][MAX_LONG_EDGE_CELLS]{};  ///< their fractions of the edge
            int count[MAX_DIRECTIONS]{};                         ///< cells crossed
            double lengthA[MAX_DIRECTIONS]{}, lengthB[MAX_DIRECTIONS]{};  ///< edge length [m] = A x B
            double hdx{0.0}, hdy{0.0};  ///< w_min x (1 - 1e-12) x dx, dy [m]: the Euclidean bound's scales
            /** Per 8-connected mask m, the long directions (of longMask) whose crossed 8-neighbours
                are all free by m (bit k of m: the neighbour in direction k, then free): the
                others cross a blocked cell for certain, so they are left out before any cost. */
            std::uint32_t longByMask[256]{};

            /** \brief Directions this kernel may use (planners size their tables by it). */
            static constexpr int DIRECTIONS = MAX_DIRECTIONS;
            /** \brief Several look-ups per long edge: planners evaluate a cell's edges first. */
            static constexpr bool COSTLY_EDGES = true;

            /** \brief Bit d: an edge in direction d may exist (long ones: the end cell is on the
                lattice; edge() says infinity if a crossed cell is blocked). A cell without
                8-connected edges has none: every long edge crosses an 8-neighbour first. */
            unsigned edges(CellIndex c) const
            {
                const unsigned m = base.edges(c);
                const unsigned wanted = longByMask[m];
                if (wanted == 0)
                    return m;
                const int x = static_cast<int>(c % static_cast<CellIndex>(width));
                const int y = static_cast<int>(c / static_cast<CellIndex>(width));
                if (x >= 3 && y >= 3 && x + 3 < width && y + 3 < height)
                    return m | wanted;
                unsigned inside = 0;
                for (unsigned mm = wanted; mm; mm &= mm - 1)
                {
                    const int d = __builtin_ctz(mm);
                    const int nx = x + WIDE_DX[d], ny = y + WIDE_DY[d];
                    inside |= static_cast<unsigned>(nx >= 0 && ny >= 0 && nx < width && ny < height) << d;
                }
                return m | inside;
            }
            /** \brief The exact line integral of edge a -> b in direction d (infinite across a blocked cell). */
            double edge(CellIndex a, CellIndex b, int d) const
            {
                if (d < 8)
                    return base.edge(a, b, d);
                double sum = 0.0;
                for (int i = 0; i < count[d]; ++i)
                    sum +=
                        double(base.weight[static_cast<CellIndex>(static_cast<long>(a) + offset[d][i])]) * frac[d][i];
                return sum * lengthA[d] * lengthB[d];
            }
            /** \brief Admissible and consistent: w_min x the Euclidean distance [m] (shrunk by
                1e-12 so that rounding never breaks consistency). */
            double heuristic(int x, int y, int gx, int gy) const
            {
                const double ex = (x - gx) * hdx, ey = (y - gy) * hdy;
                return std::sqrt(ex * ex + ey * ey);
            }
            /** \brief A lower bound of every edge cost: the 8-connected one (long edges are longer). */
            double minEdgeCost() const { return base.minEdgeCost(); }
        };

        /** \brief The kernels of the 16- and 32-connected lattices; monostate: none (the view's
            cost model has no long-edge table). */
        using WideKernel =
            std::variant<std::monostate, WideLineIntegralKernelT<FloatWeights>, WideLineIntegralKernelT<ClassWeights>>;

        /** \brief The kernels over float weights. */
        using LineIntegralKernel = LineIntegralKernelT<FloatWeights>;
        using PaperStepKernel = PaperStepKernelT<FloatWeights>;
        using WeightedSlopeKernel = WeightedSlopeKernelT<FloatWeights>;

        /** \brief One flag per cell, packed 64 to a word. */
        class CellBits
        {
        public:
            /** \brief \e n flags, all false. */
            explicit CellBits(std::size_t n = 0) : words_((n + 63) / 64, 0) {}
            /** \brief Set flag \e i. */
            void set(std::size_t i) { words_[i >> 6] |= std::uint64_t(1) << (i & 63); }
            /** \brief Set flag \e i if \e on (no branch). */
            void orBit(std::size_t i, bool on) { words_[i >> 6] |= std::uint64_t(on) << (i & 63); }
            /** \brief Flags 64 k to 64 k + 63 at once (bit j: flag 64 k + j). */
            void setWord(std::size_t k, std::uint64_t bits) { words_[k] = bits; }
            /** \brief Flag \e i. */
            bool operator[](std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
            /** \brief Bytes held. */
            std::size_t bytes() const { return words_.capacity() * sizeof(std::uint64_t); }

        private:
            std::vector<std::uint64_t> words_;
        };

        /** \brief The cell graph an objective offers grid planners: width x height cells, linear
            index y * width + x, cell (x, y) at the state (x + 0.5, y + 0.5); 8-connected edges
            between free cells whose segment is a valid motion, with the objective's exact cost.
            Planners visit the kernel once per search, so the hot loop inlines it.

            A kernel offers edges(c) (bit d set: an edge from c in direction d), edge(a, b, d) (its
            exact cost), heuristic(x, y, gx, gy) (an admissible, consistent lower bound) and
            minEdgeCost() (a lower bound of every edge cost, 0 when none is known; a positive one
            lets the planners use bucket queues on continuous costs). A kernel whose edges take
            long to evaluate declares static constexpr bool COSTLY_EDGES = true. */
        class LatticeView
        {
        public:
            /** \brief Every kernel an objective can offer; planners handle them all generically. */
            using Kernel = std::variant<LineIntegralKernel, PaperStepKernel, WeightedSlopeKernel,
                                        LineIntegralKernelT<ClassWeights>, PaperStepKernelT<ClassWeights>,
                                        WeightedSlopeKernelT<ClassWeights>>;

            /** \brief A view over \e neighbours (bit d of cell c: edge c -> direction d exists)
                and \e free flags; \e kernel points into data kept alive by \e owner. */
            LatticeView(int width, int height, std::vector<std::uint8_t> neighbours, CellBits free,
                        std::shared_ptr<const void> owner)
                : width_(width),
                  height_(height),
                  neighbours_(std::move(neighbours)),
                  free_(std::move(free)),
                  owner_(std::move(owner))
            {
            }

            int width() const { return width_; }
            int height() const { return height_; }
            /** \brief Whether a cell may be occupied. */
            bool isFree(CellIndex c) const { return free_[c]; }
            /** \brief Per-cell edge masks (see constructor). */
            const std::uint8_t *neighbours() const { return neighbours_.data(); }
            /** \brief The edge cost model. */
            const Kernel &kernel() const { return kernel_; }
            /** \brief Set the edge cost model (done once by the objective that builds the view). */
            void setKernel(Kernel k) { kernel_ = k; }
            /** \brief Bytes this view holds (masks: 1 byte per cell, free flags: 1 bit), for
                honest memory figures. */
            std::size_t memoryBytes() const { return neighbours_.capacity() + free_.bytes(); }

        private:
            int width_;
            int height_;
            std::vector<std::uint8_t> neighbours_;
            CellBits free_;
            std::shared_ptr<const void> owner_;
            Kernel kernel_{};
        };

        using LatticeViewPtr = std::shared_ptr<const LatticeView>;

        /** \brief The kernel of the \e connectivity-connected lattice (16 or 32) over \e view:
            the line-integral kernels get their long edges (WideLineIntegralKernelT); other cost
            models have none (monostate: the paper's step model defines no cost for a long
            edge; the weighted-slope one is searched through its objective). */
        WideKernel wideKernel(const LatticeView &view, int connectivity);

        /** \brief Implemented by objectives that grid planners can search exactly. */
        class LatticeObjective
        {
        public:
            virtual ~LatticeObjective() = default;
            /** \brief The objective's lattice over the space's cells. */
            virtual LatticeViewPtr latticeView() const = 0;
        };

        /** \brief Edge masks of the 8-connected lattice over free cells (free[c] != 0): an edge
            exists when both ends are free; a diagonal passes exactly through the corner, so the
            two side cells do not matter (the exact motion check agrees). */
        std::vector<std::uint8_t> latticeEdges(int width, int height, const std::vector<std::uint8_t> &free);

        namespace detail
        {
            /** \brief Rows [y0, y1) of latticeEdgesByRows into \e edges (the whole map's masks)
                and \e free; reads rows y0 - 1 to y1 with \e freeRow. Writes only the free-flag
                words of its rows, so ranges starting on a 64-cell boundary may run concurrently. */
            template <class FreeRow>
            void latticeEdgeRows(int width, int height, int y0, int y1, FreeRow &freeRow, std::uint8_t *edges,
                                 CellBits &free)
            {
                const std::size_t w = static_cast<std::size_t>(width);
                // Rows y-1, y, y+1 with a blocked cell at each end, so neighbours need no bounds tests.
                std::vector<std::uint8_t> rows(3 * (w + 2), 0);
                std::uint8_t *up = rows.data() + 1, *mid = up + (w + 2), *down = mid + (w + 2);
                if (y0 > 0)
                    freeRow(y0 - 1, up);
                freeRow(y0, mid);
                for (int y = y0; y < y1; ++y)
                {
                    if (y + 1 < height)
                        freeRow(y + 1, down);
                    else
                        std::fill(down, down + w, std::uint8_t(0));
                    std::uint8_t *__restrict e = edges + static_cast<std::size_t>(y) * w;
                    const std::uint8_t *__restrict u = up, *__restrict m = mid, *__restrict dn = down;
                    const std::size_t base = static_cast<std::size_t>(y) * w;
                    // Branch-free, so that the compiler vectorises it: a blocked cell gets no edges.
                    for (std::size_t x = 0; x < w; ++x)
                    {
                        // Bit d for direction d in LATTICE_DX/DY order: E, W, S, N, SE, SW, NE, NW,
                        // gathered from bit 7 (NW) down to bit 0 (E) by Horner's scheme: one
                        // shift per direction instead of d shifts for bit d.
                        unsigned bits = u[x - 1];
                        bits = (bits << 1) | u[x + 1];
                        bits = (bits << 1) | dn[x - 1];
                        bits = (bits << 1) | dn[x + 1];
                        bits = (bits << 1) | u[x];
                        bits = (bits << 1) | dn[x];
                        bits = (bits << 1) | m[x - 1];
                        bits = (bits << 1) | m[x + 1];
                        e[x] = m[x] ? static_cast<std::uint8_t>(bits) : std::uint8_t(0);
                    }
                    // Free flags a 64-bit word at a time where the row covers whole words.
                    std::size_t x = 0;
                    for (; x < w && ((base + x) & 63) != 0; ++x)
                        free.orBit(base + x, m[x] != 0);
                    for (; x + 64 <= w; x += 64)
                    {
                        // Eight 0/1 bytes to eight bits with one multiplication: byte k of v
                        // lands on bit 56 + k of the product (bytes read little-endian).
                        std::uint64_t word = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
                        for (unsigned k = 0; k < 8; ++k)
                        {
                            std::uint64_t v;
                            std::memcpy(&v, m + x + 8 * k, sizeof v);
                            word |= ((v * 0x0102040810204080ull) >> 56) << (8 * k);
                        }
#else
                        for (unsigned k = 0; k < 64; ++k)
                            word |= std::uint64_t(m[x + k]) << k;
#endif
                        free.setWord((base + x) >> 6, word);
                    }
                    for (; x < w; ++x)
                        free.orBit(base + x, m[x] != 0);
                    std::uint8_t *t = up;  // rotate: up <- mid <- down <- old up
                    up = mid;
                    mid = down;
                    down = t;
                }
            }

            /** \brief The first rows of up to \e parts row ranges of about equal size, each
                starting on a cell index divisible by 64 (so that no two ranges share a word of
                free flags), then \e height; a single range {0, height} when no such split exists. */
            std::vector<int> latticeRowSplits(int width, int height, int parts);

            /** \brief Runs \e job(k) for k in [0, n), k > 0 on threads of their own, k = 0 on
                the caller's; rethrows the first exception after all have ended. */
            void runParts(int n, const std::function<void(int)> &job);
        }  // namespace detail

        /** \brief Maps from this many cells on are split over threads by latticeEdgesByRows. */
        constexpr std::size_t LATTICE_THREAD_MIN_CELLS = std::size_t(1) << 21;

        /** \brief The threads latticeEdgesByRows uses by default for \e cells cells: 1 below
            LATTICE_THREAD_MIN_CELLS, else min(2, the hardware's threads). */
        int latticeEdgeThreads(std::size_t cells);

        /** \brief The edge masks of latticeEdges and the free flags in one pass over the rows:
            \e freeRow(y, row) fills row[x] (x < width) with 1 where cell (x, y) is free, else 0.
            Sets \e free and returns the masks; only three rows of flags per thread are held
            besides them. The rows are split over \e threads threads (0: latticeEdgeThreads),
            so \e freeRow must be safe to call concurrently; the result is the same, bit for bit,
            whatever the number of threads. */
        template <class FreeRow>
        std::vector<std::uint8_t> latticeEdgesByRows(int width, int height, FreeRow freeRow, CellBits &free,
                                                     int threads = 0)
        {
            const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
            auto edges = maps::largeArray<std::uint8_t>(cells);
            free = CellBits(cells);
            const std::vector<int> splits =
                detail::latticeRowSplits(width, height, threads > 0 ? threads : latticeEdgeThreads(cells));
            detail::runParts(
                static_cast<int>(splits.size()) - 1, [&](int k)
                { detail::latticeEdgeRows(width, height, splits[k], splits[k + 1], freeRow, edges.data(), free); });
            return edges;
        }
    }  // namespace objectives
}  // namespace terraplan

#endif
