#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_OMPL_LATTICE_KERNEL_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_OMPL_LATTICE_KERNEL_H

// The grid planners' fallback for objectives without a lattice view: the lattice's edges and
// costs asked of OMPL on lattice states (isValid, checkMotion, motionCost,
// motionCostHeuristic). Slow, general, and the same kernel concept as objectives/LatticeView.h.

#include <terraplan/objectives/LatticeView.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** The fallback kernel of \e N directions (8; or objectives::MAX_DIRECTIONS, of which
                the constructor's \e connectivity, 16 or 32, are used: long edges are valid when
                checkMotion says so, and cost motionCost, as short ones). */
            template <int N>
            class OmplLatticeKernelT
            {
            public:
                /** Directions this kernel may use. */
                static constexpr int DIRECTIONS = N;

                OmplLatticeKernelT(const ompl::base::SpaceInformationPtr &si,
                                   const ompl::base::OptimizationObjective &opt, int width, int height, double lowX,
                                   double lowY, int connectivity = 8)
                    : si_(si),
                      opt_(opt),
                      width_(width),
                      height_(height),
                      lowX_(lowX),
                      lowY_(lowY),
                      connectivity_(N == 8 ? 8 : connectivity),
                      a_(si),
                      b_(si)
                {
                }

                unsigned edges(objectives::CellIndex c) const
                {
                    const int x = static_cast<int>(c % width_);
                    const int y = static_cast<int>(c / width_);
                    place(a_.get(), x, y);
                    if (!si_->isValid(a_.get()))
                        return 0;
                    unsigned m = 0;
                    for (int d = 0; d < connectivity_; ++d)
                    {
                        const int nx = x + objectives::WIDE_DX[d];
                        const int ny = y + objectives::WIDE_DY[d];
                        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_)
                            continue;
                        place(b_.get(), nx, ny);
                        if (si_->isValid(b_.get()) && si_->checkMotion(a_.get(), b_.get()))
                            m |= 1u << d;
                    }
                    return m;
                }

                double edge(objectives::CellIndex a, objectives::CellIndex b, int) const
                {
                    place(a_.get(), static_cast<int>(a % width_), static_cast<int>(a / width_));
                    place(b_.get(), static_cast<int>(b % width_), static_cast<int>(b / width_));
                    return opt_.motionCost(a_.get(), b_.get()).value();
                }

                double heuristic(int x, int y, int gx, int gy) const
                {
                    place(a_.get(), x, y);
                    place(b_.get(), gx, gy);
                    return opt_.motionCostHeuristic(a_.get(), b_.get()).value();
                }

                /** No bound known: an OMPL objective's costs may be anything >= 0 (so a binary
                    heap serves the search, see search/GridSearch.h). */
                double minEdgeCost() const { return 0.0; }

            private:
                void place(ompl::base::State *s, int x, int y) const
                {
                    auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    v[0] = lowX_ + x + 0.5;
                    v[1] = lowY_ + y + 0.5;
                }

                ompl::base::SpaceInformationPtr si_;
                const ompl::base::OptimizationObjective &opt_;
                int width_, height_;
                double lowX_, lowY_;
                int connectivity_;
                mutable ompl::base::ScopedState<> a_;
                mutable ompl::base::ScopedState<> b_;
            };

            /** The 8-connected fallback kernel. */
            using OmplLatticeKernel = OmplLatticeKernelT<8>;
            /** The 16- or 32-connected fallback kernel. */
            using OmplWideLatticeKernel = OmplLatticeKernelT<objectives::MAX_DIRECTIONS>;
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
