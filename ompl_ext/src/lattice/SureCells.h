#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_SURE_CELLS_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_SURE_CELLS_H

#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <memory>
#include <mutex>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                /** The convex counter-clockwise polygon \e footprint moved inwards by \e margin [m]
                    along every edge's normal (empty when it vanishes). */
                std::vector<state_spaces::BodyPoint> shrunkFootprint(
                    const std::vector<state_spaces::BodyPoint> &footprint, double margin);

                /** Per heading and primitive (as MotionPrimitives::from), the cells the footprint
                    surely overlaps with positive area along the primitive, computed on first use:
                    the swept cells (state_spaces::sweptCells) of the footprint shrunk by 5 cm,
                    sampled so finely that the sweep's inflation stays well below that margin, so
                    each such cell meets the true footprint's interior. A primitive with one of
                    them blocked (or off the map) is invalid for certain; one whose superset
                    (MotionPrimitive::swept) has a blocked cell but none of these is a grazing
                    case the planner asks the oracle (checkMotion) about. */
                class SureCells
                {
                public:
                    /** \brief For \e primitives (a copy of their shared data is kept). */
                    explicit SureCells(const state_spaces::MotionPrimitives &primitives);
                    /** \brief The sure cells of primitive \e k from heading \e h (thread safe). */
                    const std::vector<state_spaces::CellOffset> &of(unsigned h, unsigned k);
                    /** \brief Bytes held. */
                    std::size_t bytes() const;

                private:
                    state_spaces::MotionPrimitives primitives_;
                    mutable std::mutex mutex_;
                    state_spaces::VehicleModel shrunk_;
                    double step_{0.001};
                    std::vector<std::vector<std::vector<state_spaces::CellOffset>>> cells_;
                    std::vector<std::vector<char>> done_;
                };
                /** The SureCells of \e primitives, shared process-wide (computed cells are kept for
                    every later planner on the same primitives, as makeMotionPrimitives caches
                    them). */
                std::shared_ptr<SureCells> sureCellsOf(const state_spaces::MotionPrimitives &primitives);
            }  // namespace lattice
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
