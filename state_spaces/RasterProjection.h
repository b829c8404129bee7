#ifndef TERRAPLAN_STATE_SPACES_RASTER_PROJECTION_H
#define TERRAPLAN_STATE_SPACES_RASTER_PROJECTION_H

#include <ompl/base/ProjectionEvaluator.h>

namespace terraplan
{
    namespace state_spaces
    {
        class RasterStateSpace;

        /** \brief The default projection of a RasterStateSpace (and of the vehicle spaces): a state's (x, y) pixel
           coordinates [cells], bounded by the raster. Projection cells are 1/20 of the raster along each axis (OMPL's
           own split of a real vector space), never smaller than one pixel.

            Why not OMPL's RealVectorIdentityProjectionEvaluator: in OMPL 1.5.2 its project()
            maps getDimension() * sizeof(double) values onto a 2-vector, which Debian's build
            (Eigen assertions on) aborts on, so KPIECE1, BKPIECE1, LBKPIECE1, SBL, ... died with
            "DenseBase::resize() does not actually allow one to resize". */
        class RasterProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            /** \brief The projection of \e space (which must outlive it). */
            explicit RasterProjection(const RasterStateSpace *space);
            /** \brief The projection of any space over a width x height raster whose first two
                state values are x and y [pixels] (the SE(2) vehicle spaces). */
            RasterProjection(const ompl::base::StateSpace *space, int width, int height);

            /** \brief Two: x and y. */
            unsigned int getDimension() const override { return 2; }
            /** \brief (x, y) of the state [cells]. */
            void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override;
            /** \brief Width / 20 and height / 20 [cells], at least 1. */
            void defaultCellSizes() override;

        private:
            int width_;
            int height_;
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
