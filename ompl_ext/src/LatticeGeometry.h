#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_GEOMETRY_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_GEOMETRY_H

// Index maths of the 8-connected lattice that GridPlanner and NIACO share: linear cell index
// c = y * width + x, direction d as in objectives::LATTICE_DX / LATTICE_DY.

#include <terraplan/objectives/LatticeView.h>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Column of cell \e c. */
            inline int cellX(objectives::CellIndex c, int width)
            {
                return int(c % width);
            }
            /** Row of cell \e c. */
            inline int cellY(objectives::CellIndex c, int width)
            {
                return int(c / width);
            }

            /** Change of the linear index for one step in direction \e d. */
            inline long latticeOffset(int d, long width)
            {
                return objectives::LATTICE_DY[d] * width + objectives::LATTICE_DX[d];
            }

            /** The cell one step from \e c in direction \e d (the caller keeps it on the lattice). */
            inline objectives::CellIndex latticeStep(objectives::CellIndex c, int d, long width)
            {
                return static_cast<objectives::CellIndex>(static_cast<long>(c) + latticeOffset(d, width));
            }

            /** Direction d of the step a -> b between lattice neighbours. */
            inline int directionOf(objectives::CellIndex a, objectives::CellIndex b, int width)
            {
                const int dx = cellX(b, width) - cellX(a, width);
                const int dy = cellY(b, width) - cellY(a, width);
                static constexpr int TABLE[3][3] = {{7, 3, 6}, {1, -1, 0}, {5, 2, 4}};  // [dy + 1][dx + 1]
                return TABLE[dy + 1][dx + 1];
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
