#ifndef TERRAPLAN_MAPS_DISTANCE_TRANSFORM_H
#define TERRAPLAN_MAPS_DISTANCE_TRANSFORM_H

#include <terraplan/maps/Types.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief The lower envelope of the parabolas scale (t - p)^2 + f[p], p = 0 .. n-1 (sites
            with f[p] = +inf take no part), evaluated at increasing positions t: the 1-D step of
            Felzenszwalb and Huttenlocher's distance transform ("Distance Transforms of Sampled
            Functions", Theory of Computing 8, 2012), linear in n plus the number of evaluations.
            Buffers are kept between uses, so one envelope serves every row of a raster. */
        class LowerEnvelope
        {
        public:
            /** \brief The envelope of \e n sites \e f (not copied: it must outlive the evaluations),
                \e scale > 0 (e.g. the squared spacing [m^2] for squared distances). */
            void build(const double *f, int n, double scale);
            /** \brief Restart the evaluations at the smallest t. */
            void rewind() { k_ = 0; }
            /** \brief min over p of scale (t - p)^2 + f[p] (+inf without a site); t must not
                decrease between calls until rewind(). */
            double at(double t)
            {
                if (count_ == 0)
                    return std::numeric_limits<double>::infinity();
                while (k_ + 1 < count_ && z_[k_ + 1] < t)
                    ++k_;
                const double d = t - v_[k_];
                return scale_ * d * d + f_[v_[k_]];
            }

        private:
            const double *f_{nullptr};
            double scale_{1.0};
            std::vector<int> v_;     // sites of the envelope's parabolas, left to right
            std::vector<double> z_;  // z_[k] .. z_[k + 1]: where parabola v_[k] is lowest
            int count_{0};           // parabolas in the envelope
            int k_{0};               // the evaluation cursor
        };

        /** \brief Exact Euclidean distance [m] from each cell centre to the nearest point of a
            blocked cell (blocked[i] != 0, i = y * width + x) or of the grid's outside, on cells of
            \e cell (dx along x, dy along y; any positive sizes). A blocked cell is at 0; a free
            cell next to a blocked one is half a cell from it (dx / 2 across x, dy / 2 across y);
            a free cell diagonal to one is hypot(dx, dy) / 2 from its corner. Separable and linear
            in the number of cells: per column, the rows to the nearest blocked cell; then per row
            the lower envelope of the parabolas dx^2 (t - x')^2 + gy(x')^2 evaluated half a cell
            either side, since the nearest point of a blocked cell x' columns away lies
            max(0, |x - x'| - 1/2) cells away along x. Scratch: 4 bytes per cell. */
        std::vector<float> distanceToBlocked(int width, int height, const std::vector<std::uint8_t> &blocked,
                                             CellSize cell);
    }  // namespace maps
}  // namespace terraplan

#endif
