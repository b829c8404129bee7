#ifndef TERRAPLAN_OBJECTIVES_SLOPE_MODEL_H
#define TERRAPLAN_OBJECTIVES_SLOPE_MODEL_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace terraplan
{
    namespace objectives
    {
        /** \brief Parameters of the weighted-slope cost (real units: grade as rise/run). */
        struct SlopeParams
        {
            double kUp{1.0};                                           ///< extra cost per unit of uphill grade [-]
            double kDown{0.0};                                         ///< extra cost per unit of downhill grade [-]
            double maxGrade{std::numeric_limits<double>::infinity()};  ///< steeper pieces are invalid

            /** \brief Throws std::invalid_argument unless k_up, k_down >= 0 and max_grade > 0. */
            void check() const
            {
                if (!(kUp >= 0.0) || !(kDown >= 0.0) || !std::isfinite(kUp) || !std::isfinite(kDown))
                    throw std::invalid_argument("k_up and k_down must be finite and >= 0");
                if (!(maxGrade > 0.0))
                    throw std::invalid_argument("max_grade must be > 0 (rise/run)");
            }
        };

        /** \brief The factor a piece of grade g multiplies its road cost by:
            (1 + k_up max(g, 0) + k_down max(-g, 0)) sqrt(1 + g^2), the second term turning
            horizontal length into length along the surface. Its minimum is 1 (at g = 0). */
        inline double slopeFactor(double g, double kUp, double kDown)
        {
            // The coefficient is picked by indexing, not by a branch or std::max: grid searches
            // evaluate this on every edge, and the sign of g is as good as random on real terrain
            // (a mispredicted branch per edge). 1 + (-k_down) g equals 1 + k_down (-g) exactly.
            const double k[2] = {kUp, -kDown};
            return (1.0 + k[g < 0.0] * g) * std::sqrt(1.0 + g * g);
        }
    }  // namespace objectives
}  // namespace terraplan

#endif
