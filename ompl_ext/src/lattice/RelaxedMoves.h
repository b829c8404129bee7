#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_RELAXED_MOVES_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_RELAXED_MOVES_H

#include <terraplan/objectives/PrimitiveCosts.h>
#include <terraplan/ompl_ext/src/lattice/LowerBoundField.h>
#include <terraplan/state_spaces/MotionPrimitives.h>

#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                /** The primitives as the 2D relaxation (LowerBoundField) sees them, headings
                    dropped: one move per primitive, its end offset, its metres x the reverse
                    factor on reversing cells (\e reverseFactor), and the reference cells it
                    crosses (PrimitiveCostTable::cells). Primitives equal in all three are given
                    once. */
                std::vector<RelaxedMove> relaxedMoves(const state_spaces::MotionPrimitives &primitives,
                                                      const objectives::PrimitiveCostTable &table,
                                                      double reverseFactor);
            }  // namespace lattice
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
