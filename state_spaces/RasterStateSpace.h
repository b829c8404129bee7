#ifndef TERRAPLAN_STATE_SPACES_RASTER_STATE_SPACE_H
#define TERRAPLAN_STATE_SPACES_RASTER_STATE_SPACE_H

#include <terraplan/maps/Types.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/ClassForward.h>

#include <cmath>

namespace terraplan
{
    namespace state_spaces
    {
        OMPL_CLASS_FORWARD(RasterStateSpace);

        /** \brief The plane of a raster in continuous pixel coordinates: x = column, y = row, both
            in [0, width] x [0, height]; cell (c, r) covers [c, c+1) x [r, r+1) and its centre is
            (c + 0.5, r + 0.5). Distance is Euclidean [cells]. */
        class RasterStateSpace : public ompl::base::RealVectorStateSpace
        {
        public:
            /** \brief The space of a width x height raster. */
            RasterStateSpace(int width, int height);

            /** \brief Number of columns. */
            int width() const { return width_; }
            /** \brief Number of rows. */
            int height() const { return height_; }

            /** \brief The cell holding (x, y), or false when the point is outside the raster. */
            bool cellOf(double x, double y, maps::Cell &cell) const
            {
                if (!(x >= 0.0 && y >= 0.0 && x < width_ && y < height_))
                    return false;
                cell = {static_cast<int>(x), static_cast<int>(y)};
                return true;
            }
            /** \brief The cell holding a state, or false when it is outside the raster. */
            bool cellOf(const ompl::base::State *state, maps::Cell &cell) const
            {
                const auto *s = state->as<StateType>();
                return cellOf(s->values[0], s->values[1], cell);
            }
            /** \brief Put a state at the centre of a cell. */
            void setToCellCentre(ompl::base::State *state, const maps::Cell &cell) const
            {
                auto *s = state->as<StateType>();
                s->values[0] = cell.x + 0.5;
                s->values[1] = cell.y + 0.5;
            }

            /** \brief Registers a RasterProjection, (x, y) in pixels, as the default projection
                (KPIECE1, BKPIECE1, LBKPIECE1, SBL, ProjEST, PDST need one). */
            void registerProjections() override;

        private:
            int width_;
            int height_;
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
