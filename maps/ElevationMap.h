#ifndef TERRAPLAN_MAPS_ELEVATION_MAP_H
#define TERRAPLAN_MAPS_ELEVATION_MAP_H

#include <terraplan/maps/Types.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief A terrain elevation model on a raster grid: z [m] at each cell centre, NaN where
            the DEM has no data. Between centres z is bilinear. */
        class ElevationMap
        {
        public:
            /** \brief A DEM of the given size, z row by row [m] (NaN = no data), cell size [m].
                Throws MapError naming \e source if sizes disagree, the cell size is not finite
                and > 0, or no cell has data. */
            ElevationMap(int width, int height, std::vector<float> z, CellSize cellSize, std::string source = "");

            int width() const { return width_; }
            int height() const { return height_; }
            std::size_t size() const { return z_.size(); }
            /** \brief Size of a cell [m] (dx, dy). */
            const CellSize &cell() const { return cellSize_; }
            const std::string &source() const { return source_; }

            /** \brief z at the centre of an inside cell [m] (NaN = no data). */
            float z(int x, int y) const { return z_[static_cast<std::size_t>(y) * width_ + x]; }
            /** \brief Whether an inside cell has data. */
            bool hasData(int x, int y) const { return !std::isnan(z(x, y)); }
            /** \brief All elevations row by row [m]. */
            const std::vector<float> &values() const { return z_; }

            /** \brief Bilinear elevation at continuous pixel coordinates (x, y) [m]: exact at cell
                centres, clamped to the outermost centres at the map edge; NaN if a contributing
                centre has no data. */
            double at(double x, double y) const;

            /** \brief Lowest and highest elevation with data [m]. */
            float minZ() const { return minZ_; }
            float maxZ() const { return maxZ_; }

            const std::optional<GeoReference> &geoReference() const { return geo_; }
            void setGeoReference(std::optional<GeoReference> geo) { geo_ = std::move(geo); }

        private:
            int width_;
            int height_;
            std::vector<float> z_;
            CellSize cellSize_;
            std::string source_;
            float minZ_{0.f};
            float maxZ_{0.f};
            std::optional<GeoReference> geo_;
        };

        using ElevationMapPtr = std::shared_ptr<const ElevationMap>;
    }  // namespace maps
}  // namespace terraplan

#endif
