#ifndef TERRAPLAN_MAPS_ROAD_MAP_H
#define TERRAPLAN_MAPS_ROAD_MAP_H

#include <terraplan/maps/Types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief A pixel-level weighted road map: each cell has a weight (finite, > 0) or is
            blocked. Cell (x, y) covers [x, x+1) x [y, y+1) in continuous pixel coordinates. */
        class RoadMap
        {
        public:
            /** \brief A map of the given size with every weight given row by row (BLOCKED for
                blocked cells). Throws MapError (naming \e source) if a weight is NaN, <= 0 or
                -inf, if the size does not match, or if no cell is free. */
            RoadMap(int width, int height, std::vector<float> weights, CellSize cellSize = 1.0,
                    std::string source = "");

            /** \brief Number of columns. */
            int width() const { return width_; }
            /** \brief Number of rows. */
            int height() const { return height_; }
            /** \brief Number of cells. */
            std::size_t size() const { return weights_.size(); }
            /** \brief Size of a cell [m] (dx, dy). */
            const CellSize &cell() const { return cellSize_; }
            /** \brief Legacy square-cell accessor (dx); every user moves to cell(). */
            double cellSize() const { return cellSize_.dx; }
            /** \brief Where the map came from (file name), for messages. */
            const std::string &source() const { return source_; }

            /** \brief Whether (x, y) lies inside the map. */
            bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
            /** \brief Linear index of an inside cell. */
            CellIndex index(int x, int y) const { return static_cast<CellIndex>(y) * width_ + x; }
            /** \brief Cell of a linear index. */
            Cell cell(CellIndex i) const { return {static_cast<int>(i % width_), static_cast<int>(i / width_)}; }
            /** \brief Weight of an inside cell (BLOCKED if blocked). */
            float weight(int x, int y) const { return weights_[index(x, y)]; }
            /** \brief Whether an inside cell is free. */
            bool isFree(int x, int y) const { return weights_[index(x, y)] != BLOCKED; }
            /** \brief All weights row by row; BLOCKED marks blocked cells. */
            const std::vector<float> &weights() const { return weights_; }

            /** \brief Smallest free weight (> 0). */
            float minWeight() const { return minWeight_; }
            /** \brief Largest free weight. */
            float maxWeight() const { return maxWeight_; }
            /** \brief Number of free cells. */
            std::size_t freeCount() const { return freeCount_; }

            /** \brief Georeference, when the source had one. */
            const std::optional<GeoReference> &geoReference() const { return geo_; }
            /** \brief Set the georeference. */
            void setGeoReference(std::optional<GeoReference> geo) { geo_ = std::move(geo); }

        private:
            int width_;
            int height_;
            std::vector<float> weights_;
            CellSize cellSize_;
            std::string source_;
            float minWeight_{BLOCKED};
            float maxWeight_{0.f};
            std::size_t freeCount_{0};
            std::optional<GeoReference> geo_;
        };

        /** \brief Shared, immutable road map. */
        using RoadMapPtr = std::shared_ptr<const RoadMap>;
    }  // namespace maps
}  // namespace terraplan

#endif
