#ifndef TERRAPLAN_OMPL_EXT_SRC_ANYANGLE_PATH_REFINEMENT_H
#define TERRAPLAN_OMPL_EXT_SRC_ANYANGLE_PATH_REFINEMENT_H

// GridAnyAngle's refinement of a lattice path into an any-angle polyline: exact string pulling
// and local vertex relaxation, every move judged by the exact cost of the segments it changes and
// kept only when it is cheaper and valid. Generic over a segment oracle (OMPL's motionCost and
// checkMotion in the planner; anything in tests).

#include <cstdint>
#include <functional>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace anyangle
            {
                /** A point of the plane in state-space units (cells). */
                struct Point
                {
                    double x{0.0}, y{0.0};
                };

                /** Exact cost and validity of straight segments and of points. */
                class SegmentOracle
                {
                public:
                    virtual ~SegmentOracle() = default;
                    /** The exact cost of the segment a -> b (infinite when it is not drivable). */
                    virtual double cost(const Point &a, const Point &b) = 0;
                    /** Whether the segment a -> b is a valid motion. */
                    virtual bool valid(const Point &a, const Point &b) = 0;
                    /** Whether a point is a valid state. */
                    virtual bool validPoint(const Point &p) = 0;
                };

                /** How hard the refinement works (GridAnyAngle's parameters). */
                struct RefineParams
                {
                    unsigned span{64};          ///< string pulling: vertices one shortcut may skip
                    double segmentLength{4.0};  ///< relaxation: segments split to at most this [cells]
                    double firstStep{2.0};      ///< relaxation: the first move step [cells]
                    unsigned stepLevels{6};     ///< relaxation: move steps firstStep, half that, ... (this many)
                    unsigned passes{8};         ///< relaxation: most passes per step
                    unsigned rounds{1};         ///< pull + split + relax rounds
                };

                /** What refine() returns. */
                struct RefineResult
                {
                    std::vector<Point> points;     ///< the polyline, same ends as the input
                    double cost{0.0};              ///< the sum of its segments' exact costs
                    std::uint64_t evaluations{0};  ///< segment costs asked of the oracle
                    bool stopped{false};           ///< whether \e stop ended it early
                    std::size_t peakVertices{0};   ///< the most vertices the polyline had (working memory)
                };

                /** Refines \e poly (a valid polyline) under \e oracle: rounds of greedy string
                    pulling (from each kept vertex, the farthest vertex within \e span whose straight
                    segment is valid and costs no more than the path between them), splitting into
                    segments of at most segmentLength, and relaxation (each inner vertex is removed
                    when that is not dearer, else moved by the step in one of 8 directions when that
                    lowers the cost of its two segments and they stay valid; steps halve), then a
                    last pull. Every change keeps the polyline valid and never raises its cost, so
                    the result costs at most what \e poly costs. \e stop is asked once per vertex
                    visit; when it returns true the best polyline so far is returned. */
                RefineResult refine(const std::vector<Point> &poly, SegmentOracle &oracle, const RefineParams &params,
                                    const std::function<bool()> &stop);
            }  // namespace anyangle
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
