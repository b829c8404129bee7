#ifndef TERRAPLAN_OBJECTIVES_VEHICLE_CURVE_COST_H
#define TERRAPLAN_OBJECTIVES_VEHICLE_CURVE_COST_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/SlopeModel.h>
#include <terraplan/state_spaces/VehicleCurve.h>

namespace terraplan
{
    namespace objectives
    {
        /** \brief Sub-arcs shorter than this angle [rad] are left out of an arc's cost (they cost
            at most w x radius x 1e-12): the two crossings of an arc passing exactly through a cell
            corner come out of acos/asin a few ulps apart, and the sliver between them must not
            enter a side cell (the grid traversal's corner rule: neither side cell is entered). */
        constexpr double ARC_SLIVER = 1e-12;

        /** \brief Parts of a straight piece shorter than this [m] are merged into the next cell's
            part (a last one is left out): a straight between cell centres through a cell corner
            (a diagonal lattice step) passes it a few ulps off, on a side that depends on where on
            the map it lies, and must enter neither side cell, as the grid traversal's corner rule
            and ARC_SLIVER have it. */
        constexpr double SEGMENT_SLIVER = 1e-9;

        /** \brief Exact line integral of the cell weight along one curve piece of the reference
            point [weight x m], without any reverse factor; +infinity if it crosses a blocked cell
            or leaves the map.

            A straight piece is maps::traverseSegment between its ends in pixel coordinates
            (exactSegmentCost: the same number on the same segment, but for parts shorter than
            SEGMENT_SLIVER, merged into the next cell). An arc is cut, with no
            approximation, where its circle (in metres) crosses the grid lines X = k dx and
            Y = -k dy (angles from acos / asin, sorted along the arc); each sub-arc lies in one
            cell, found from its midpoint, and costs w(cell) x radius x angle. */
        double pieceRoadCost(const maps::RoadMap &roads, const state_spaces::MetricFrame &frame,
                             const state_spaces::CurvePiece &piece);

        /** \brief Road cost of a vehicle curve [weight x m]: the sum of pieceRoadCost, reversing
            pieces times \e reverseFactor (>= 1). An empty curve costs 0. */
        double curveRoadCost(const maps::RoadMap &roads, const state_spaces::MetricFrame &frame,
                             const state_spaces::VehicleCurve &curve, double reverseFactor);

        /** \brief Weighted-slope cost of a vehicle curve over \e dem (same grid and cell as
            \e roads): the curve is cut into steps of at most one cell along either axis
            (state_spaces::forEachCurveStep); a step of grade g = (z_b - z_a) / its length (z
            bilinear at its ends, g along the motion, so uphill while reversing is uphill) costs
            its exact road line integral (pieceRoadCost of the step) x slopeFactor(g, k_up,
            k_down), times \e reverseFactor when reversing. +infinity if a step is steeper than
            params.maxGrade, has no DEM data or crosses a blocked cell. A straight curve costs what
            weightedSlopeSegmentCost gives on the same segment. */
        double curveSlopeCost(const maps::RoadMap &roads, const maps::ElevationMap &dem, const SlopeParams &params,
                              const state_spaces::MetricFrame &frame, const state_spaces::VehicleCurve &curve,
                              double reverseFactor);
    }  // namespace objectives
}  // namespace terraplan

#endif
