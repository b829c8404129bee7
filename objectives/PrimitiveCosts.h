#ifndef TERRAPLAN_OBJECTIVES_PRIMITIVE_COSTS_H
#define TERRAPLAN_OBJECTIVES_PRIMITIVE_COSTS_H

#include <terraplan/maps/RoadMap.h>
#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/VehicleCurve.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace terraplan
{
    namespace objectives
    {
        /** \brief Metres of the reference point's curve in one cell (the cut of pieceRoadCost). */
        struct CellLength
        {
            state_spaces::CellOffset cell;  ///< relative to the curve's start cell
            double metres{0.0};             ///< [m]
            bool reverse{false};            ///< driven backwards (the reverse factor applies)
        };

        /** \brief The reference point's cells of a curve starting at cell (0,0)'s centre, in the
            order pieceRoadCost / curveRoadCost visit them (one shared cutting routine, so the
            numbers agree); consecutive parts in the same cell and direction are merged. Cells are
            found where the curve lies (the start's cell is floor of its pixel coordinates), so a
            curve starting elsewhere gives absolute cells. */
        std::vector<CellLength> referenceCells(const state_spaces::MetricFrame &frame,
                                               const state_spaces::VehicleCurve &curve);

        /** \brief Costs of the primitives at any start cell by table look-up: sum of metres x
            weight (x the reverse factor when reversing), +inf through a blocked cell or off the
            map; equal to VehicleRoadObjective::motionCost of the same two lattice states to 1e-9
            relative (the same cut, summed in another order). Validity by the swept cells:
            sweptFree. Read only after construction: safe from several threads. */
        class PrimitiveCostTable
        {
        public:
            /** \brief Tables of \e primitives on \e roads (same cell size, else ompl::Exception),
                reversing parts times \e reverseFactor (>= 1). */
            PrimitiveCostTable(maps::RoadMapPtr roads, const state_spaces::MotionPrimitives &primitives,
                               double reverseFactor);

            /** \brief Cost [weight x m] of primitive \e k of from(\e heading) from cell \e start
                (a cell of the map; k < from(heading).size()); +inf through a blocked cell or off
                the map. */
            double cost(maps::CellIndex start, unsigned heading, unsigned k) const;
            /** \brief Whether all swept cells of that primitive from \e start are free and
                inside the map (then VehicleMotionValidator accepts its curve). */
            bool sweptFree(maps::CellIndex start, unsigned heading, unsigned k) const;
            /** \brief The reference cells of primitive \e k of from(\e heading). */
            const std::vector<CellLength> &cells(unsigned heading, unsigned k) const;

            /** \brief Columns of the map. */
            unsigned width() const { return width_; }
            /** \brief Rows of the map. */
            unsigned height() const { return height_; }
            /** \brief The cell size [m]. */
            maps::CellSize cell() const { return cell_; }
            /** \brief Weight of cell \e c (linear index), +inf when blocked. */
            float weight(maps::CellIndex c) const { return roads_->weightAt(c); }
            /** \brief w_min over free cells (+inf when none is free). */
            double minWeight() const { return minWeight_; }
            /** \brief The reverse factor. */
            double reverseFactor() const { return reverseFactor_; }
            /** \brief The primitives. */
            const state_spaces::MotionPrimitives &primitives() const { return primitives_; }
            /** \brief Memory of the tables (not the map, not the primitives) [bytes]. */
            std::size_t bytes() const;

        private:
            /** \brief One primitive's tables. */
            struct Entry
            {
                std::vector<CellLength> cells;         ///< reference cells
                std::vector<std::int64_t> refDelta;    ///< their linear index offsets
                std::vector<double> factor;            ///< metres x (reverse factor when reversing)
                std::vector<std::int64_t> sweptDelta;  ///< swept cells' linear index offsets
                int refBox[4]{0, 0, 0, 0};             ///< min dx, max dx, min dy, max dy of the reference cells
                int sweptBox[4]{0, 0, 0, 0};           ///< the same for the swept cells
            };
            /** \brief Whether cell (x, y) + every offset in \e box is inside the map. */
            bool inside(int x, int y, const int box[4]) const;
            const Entry &entry(unsigned heading, unsigned k) const { return entries_[first_[heading] + k]; }

            maps::RoadMapPtr roads_;
            state_spaces::MotionPrimitives primitives_;
            double reverseFactor_;
            unsigned width_{0}, height_{0};
            maps::CellSize cell_;
            double minWeight_{0.0};
            std::vector<std::size_t> first_;  ///< index of each heading's first entry
            std::vector<Entry> entries_;
        };
    }  // namespace objectives
}  // namespace terraplan

#endif
