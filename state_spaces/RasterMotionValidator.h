#ifndef TERRAPLAN_STATE_SPACES_RASTER_MOTION_VALIDATOR_H
#define TERRAPLAN_STATE_SPACES_RASTER_MOTION_VALIDATOR_H

#include <terraplan/maps/RoadMap.h>

#include <ompl/base/MotionValidator.h>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief Exact motion check on a road map: a straight motion is valid iff its end state is
            valid and every cell it crosses (exact grid traversal, maps::traverseSegment) is inside
            the map and free. No resolution to tune: unlike OMPL's DiscreteMotionValidator it
            never lets a path slip diagonally through a one-pixel gap or across a thin wall. */
        class RasterMotionValidator : public ompl::base::MotionValidator
        {
        public:
            /** \brief Validator for motions of a RasterStateSpace over \e map. */
            RasterMotionValidator(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr map);

            /** \brief Whether the straight motion s1 -> s2 is valid (s1 assumed valid). */
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            /** \brief As above; when invalid, \e lastValid gets the last valid state on the motion
                and its fraction of the motion. */
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

        private:
            /** \brief Fraction of the motion where it first enters a bad cell, or 1 if none. */
            double firstBlocked(const ompl::base::State *s1, const ompl::base::State *s2) const;

            maps::RoadMapPtr map_;
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
