#ifndef TERRAPLAN_STATE_SPACES_ROAD_VALIDITY_CHECKER_H
#define TERRAPLAN_STATE_SPACES_ROAD_VALIDITY_CHECKER_H

#include <terraplan/maps/RoadMap.h>

#include <ompl/base/StateValidityChecker.h>

#include <mutex>
#include <vector>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief A state is valid iff it lies inside the map on a free cell. Clearance is the
            distance [m] from the state's cell centre to the nearest blocked cell or the map's
            edge (a distance transform computed once, at the first clearance query: planners that
            never ask, such as the grid planners, never pay for it), so benchmark clearance
            figures mean distance to the road's edge. */
        class RoadValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            /** \brief Checker for states of a RasterStateSpace over \e map. */
            RoadValidityChecker(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr map);

            /** \brief Inside the map and on a free cell. */
            bool isValid(const ompl::base::State *state) const override;
            /** \brief isValid() and the clearance [m]. */
            bool isValid(const ompl::base::State *state, double &dist) const override;
            /** \brief Distance [m] to the nearest blocked cell or the map edge (0 when invalid). */
            double clearance(const ompl::base::State *state) const override;

            /** \brief The map checked against. */
            const maps::RoadMapPtr &map() const { return map_; }

        private:
            /** \brief Linear index of the free cell holding the state, or -1. */
            long freeCellOf(const ompl::base::State *state) const;

            /** \brief The clearance map [m], computed once on first use (thread-safe). */
            const std::vector<float> &clearanceMap() const;

            maps::RoadMapPtr map_;
            mutable std::once_flag clearanceOnce_;
            mutable std::vector<float> clearance_;
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
