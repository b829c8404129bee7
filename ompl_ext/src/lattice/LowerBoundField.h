#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_LOWER_BOUND_FIELD_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_LOWER_BOUND_FIELD_H

// The 2D lower-bound field of LatticeSE2's heuristic: the cost-to-go of the SE(2) lattice with the
// heading dropped (a private header of ompl_ext).
//
// The relaxed graph. Its nodes are the map's cells. Every motion primitive p, from the lattice
// state (cell u, heading k) to (u + (dx, dy), heading k'), becomes an edge u -> u + (dx, dy) whose
// cost is
//     c(p, u) = weightedMetres(p) x min over p's reference cells o of weight(u + o),
// with weightedMetres(p) = sum over p's reference cells of metres_o x factor_o (factor_o = the
// reverse factor on reversing pieces, else 1), and no edge when a reference cell is blocked or off
// the map, nor out of a blocked cell (a primitive's curve starts at the centre of its start cell,
// so that cell is always one of its reference cells). Moves of one displacement are grouped: the edge u -> u + d costs
// the least c(p, u) over the moves p of displacement d that have an edge at u.
//
// Why it is a lower bound (admissible) and consistent. The objective's exact cost of p at u is
//     C(p, u) = sum over o of metres_o x factor_o x weight(u + o)
//            >= (sum over o of metres_o x factor_o) x min over o of weight(u + o) = c(p, u),
// since every weight is >= their minimum and metres x factor >= 0; and C(p, u) = +inf whenever a
// reference cell is blocked or off the map, exactly where the relaxed graph has no edge. A lattice
// path (u_0, k_0) -> (u_1, k_1) -> ... -> (u_n, k_n) of finite cost therefore projects onto the
// relaxed path u_0 -> u_1 -> ... -> u_n, whose every edge exists and costs at most the primitive's
// cost; so the relaxed distance from u_0 to the seeds is at most the lattice cost from any state of
// u_0 to any state in a seed cell. Seeds are at 0, so when the seeds are the cells from which the
// planner may end its path (the goal cell, the cells of the final analytic shot), the field is a
// lower bound of the remaining cost from any state: admissible. Consistent: for a lattice motion
// s -> s' (cells u -> u'), field(u) <= c(p, u) + field(u') <= C(p, u) + field(u') by the triangle
// inequality of shortest paths in the relaxed graph.
//
// The bound of compute(): Dijkstra settles cells in order of their exact value, so when the
// smallest open value exceeds \e bound, every unsettled cell's value does too; answering \e bound
// for it is still a lower bound, and the field stays consistent wherever it is below \e bound.
//
// Tight cells (blockTightCells, optional): a valid pose has its whole footprint inside the map and
// overlapping no blocked cell with positive area; the footprint contains the disc of radius r
// around the reference point (r = referenceRadius(vehicle)), so at a valid pose the reference point
// is at least r from every blocked cell and from the map's outside. A cell none of whose points is
// that far can hold the reference point of no valid pose, so no valid primitive's reference curve
// meets it, and marking it blocked removes only edges of cost +inf: the field stays a lower bound,
// and it now sees roads narrower than the car.

#include <terraplan/maps/Types.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                /** \brief One primitive as the 2D relaxation sees it: its end offset [cells], a
                    lower bound of its cost per unit weight (sum of metres x reverse factor [m]),
                    and the reference cells it crosses (offsets [cells] from its start cell). */
                struct RelaxedMove
                {
                    int dx{0};                              ///< end offset along x [cells]
                    int dy{0};                              ///< end offset along y [cells]
                    double weightedMetres{0.0};             ///< sum of metres x factor [m]
                    std::vector<std::array<int, 2>> cells;  ///< reference cells, offsets (dx, dy)
                };

                /** \brief The relaxed (heading-free) cost-to-go of the SE(2) lattice: a lower
                    bound of the lattice cost from any state of a cell to the seed cells, and
                    consistent (the proof is at the top of this header). Flat arrays over the map
                    with a blocked border as wide as the moves reach, so the inner loop does no
                    bounds checks and no allocation. */
                class LowerBoundField
                {
                public:
                    /** \brief \e weight: the weight of each cell (row-major, cell = y * width + x),
                        +inf when blocked (PrimitiveCostTable::weight); read once here. \e moves:
                        the relaxed primitives (a move with a negative or non-finite
                        weightedMetres, or no cells, is refused with std::invalid_argument). */
                    LowerBoundField(unsigned width, unsigned height, std::function<float(std::uint32_t)> weight,
                                    std::vector<RelaxedMove> moves);

                    /** \brief Mark blocked every cell that cannot hold the reference point of a
                        valid pose: each point of it is less than \e radius [m] from a blocked cell
                        or the map's outside. Decided from the exact distance transform of the
                        centres (maps::distanceToBlocked) and, for the cells it leaves open, the
                        exact distance of \e subdivisions x \e subdivisions sub-cell centres plus
                        their half diagonal: never marks a cell that may hold one (finer
                        subdivisions mark more of those that cannot). \e radius <= 0 does nothing.
                        Call before compute(); not undone. */
                    void blockTightCells(maps::CellSize cell, double radius, unsigned subdivisions = 4);

                    /** \brief Backward Dijkstra from the seed cells (value 0) over the relaxed
                        moves, stopped once the smallest open value exceeds \e bound: unsettled
                        cells answer \e bound. A seed outside the map is refused
                        (std::invalid_argument). May be called again (starts afresh). */
                    void compute(const std::vector<std::uint32_t> &seeds, double bound);

                    /** \brief As compute(), each seed cell starting at its own value
                        (>= 0; +inf: no seed; a cell given twice keeps the smaller): the field is then the
                        least relaxed distance to a seed plus that seed's value. A lower bound of
                        the remaining cost whenever each seed's value is a lower bound of the cost
                        from its cell's states to the goal (e.g. radialLowerBounds for the cells of
                        the final analytic shot). */
                    void computeFrom(const std::vector<std::pair<std::uint32_t, double>> &seeds, double bound);

                    /** \brief A lower bound of the lattice cost from any state in \e cell to the
                        seeds [weight x m]: min(relaxed distance, bound); +inf when no relaxed path
                        exists and the bound is +inf; 0 before the first compute(). \e cell <
                        width x height (not checked: the planner's inner loop calls it). */
                    double at(std::uint32_t cell) const
                    {
                        const double v = value_[padded(cell)];
                        return v < bound_ ? v : bound_;
                    }

                    /** \brief The weight as the field sees it (+inf blocked, also tight cells). */
                    float weight(std::uint32_t cell) const { return weight_[padded(cell)]; }

                    /** \brief The map's width [cells]. */
                    unsigned width() const { return width_; }
                    /** \brief The map's height [cells]. */
                    unsigned height() const { return height_; }

                    /** \brief Cells settled by the last compute(). */
                    std::size_t settled() const { return settled_; }

                    /** \brief Distinct displacements (edge groups) after grouping. */
                    std::size_t groups() const { return groups_.size(); }

                    /** \brief Working memory [bytes]: arrays, queue, moves. */
                    std::size_t bytes() const;

                private:
                    /** One move of a group, its cells as linear offsets in the padded grid. */
                    struct Move
                    {
                        double weightedMetres;
                        std::uint32_t first;  // into offsets_
                        std::uint32_t count;
                    };
                    /** The moves of one displacement, by increasing weightedMetres. */
                    struct Group
                    {
                        std::int64_t delta;  // linear offset of the displacement, padded grid
                        double leastMetres;  // the smallest weightedMetres of its moves
                        std::uint32_t firstMove;
                        std::uint32_t moveCount;
                    };

                    std::size_t padded(std::uint32_t cell) const
                    {
                        return (static_cast<std::size_t>(cell / width_) + pad_) * stride_ + cell % width_ + pad_;
                    }
                    /** The least cost of an edge of group \e g out of padded cell \e v; +inf if none. */
                    double edgeCost(const Group &g, std::size_t v) const;

                    unsigned width_;
                    unsigned height_;
                    unsigned pad_{0};
                    std::size_t stride_{0};
                    std::vector<float> weight_;  // padded, +inf outside and blocked
                    std::vector<double> value_;  // padded, relaxed distance to the seeds
                    std::vector<Group> groups_;
                    std::vector<Move> moves_;
                    std::vector<std::int64_t> offsets_;
                    std::vector<std::pair<double, std::uint32_t>> heap_;  // (value, padded cell)
                    double minWeight_{0.0};
                    double bound_{0.0};
                    std::size_t settled_{0};
                };

                /** \brief Lower bounds [weight x m] of the cost of any valid curve of the
                    reference point from the centre of each of \e cells to the point (\e gx, \e gy)
                    [pixels], on cells \e cell [m] of a map \e width cells wide, with the weights
                    \e field sees (blocked and tight cells unusable: no valid pose has its reference
                    point there). Why: a curve from distance d [m] of the goal crosses every circle
                    around the goal of radius r < d, and runs at least dr between the circles r and
                    r + dr (the distance to the goal changes by at most the length travelled), in
                    cells that meet those circles; so it costs at least the integral over [0, d] of
                    w(r), the least usable weight among the cells meeting the circle of radius r
                    (+inf once a circle meets none: no valid curve crosses it). Exact for a
                    straight line over one uniform weight. */
                std::vector<double> radialLowerBounds(const LowerBoundField &field, unsigned width, maps::CellSize cell,
                                                      double gx, double gy, const std::vector<std::uint32_t> &cells);

                /** \brief The radius [m] of the largest disc centred on the reference point inside
                    \e vehicle's footprint (the distance from the origin to the nearest edge of the
                    convex polygon); 0 for the point or an origin outside the footprint. */
                double referenceRadius(const state_spaces::VehicleModel &vehicle);
            }  // namespace lattice
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
