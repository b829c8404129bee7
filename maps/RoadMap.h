#ifndef TERRAPLAN_MAPS_ROAD_MAP_H
#define TERRAPLAN_MAPS_ROAD_MAP_H

#include <terraplan/maps/Types.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief A pixel-level weighted road map: each cell has a weight (finite, > 0) or is
            blocked. Cell (x, y) covers [x, x+1) x [y, y+1) in continuous pixel coordinates.

            Storage: maps with at most MAX_WEIGHT_CLASSES distinct free weights (colour legends
            and byte rasters always) keep a 1-byte class index per cell and a table of the class
            weights; others keep a float per cell. weight(), isFree() and the rest behave the
            same for both; code that reads many cells uses weightClasses() / weightTable() or
            floatWeights(), whichever is not null. */
        class RoadMap
        {
        public:
            /** \brief The most distinct free weights kept as 1-byte classes (one more class
                is BLOCKED). */
            static constexpr std::size_t MAX_WEIGHT_CLASSES = 255;

            /** \brief How the weights are kept: classes when they allow it (AUTO), or floats. */
            enum class Storage
            {
                AUTO,
                FLOATS
            };

            /** \brief A map of the given size with every weight given row by row (BLOCKED for
                blocked cells). Throws MapError (naming \e source) if a weight is NaN, <= 0 or
                -inf, if the size does not match, or if no cell is free. Stored as classes when
                the weights allow it (see the class comment), unless \e storage is FLOATS. */
            RoadMap(int width, int height, std::vector<float> weights, CellSize cellSize = 1.0, std::string source = "",
                    Storage storage = Storage::AUTO);

            /** \brief A map of the given size whose cell i has the weight table[classes[i]]
                (table entries are BLOCKED or finite and > 0, at most 256 of them). Throws
                MapError (naming \e source) as the other constructor, and if a class has no
                table entry. */
            RoadMap(int width, int height, std::vector<std::uint8_t> classes, std::vector<float> table,
                    CellSize cellSize = 1.0, std::string source = "");

            /** \brief Number of columns. */
            int width() const { return width_; }
            /** \brief Number of rows. */
            int height() const { return height_; }
            /** \brief Number of cells. */
            std::size_t size() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }
            /** \brief Size of a cell [m] (dx, dy). */
            const CellSize &cell() const { return cellSize_; }
            /** \brief Where the map came from (file name), for messages. */
            const std::string &source() const { return source_; }

            /** \brief Whether (x, y) lies inside the map. */
            bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
            /** \brief Linear index of an inside cell. */
            CellIndex index(int x, int y) const { return static_cast<CellIndex>(y) * width_ + x; }
            /** \brief Cell of a linear index. */
            Cell cell(CellIndex i) const { return {static_cast<int>(i % width_), static_cast<int>(i / width_)}; }
            /** \brief Weight of an inside cell (BLOCKED if blocked). */
            float weight(int x, int y) const { return weightAt(index(x, y)); }
            /** \brief Weight of the cell with linear index \e i (BLOCKED if blocked). */
            float weightAt(CellIndex i) const { return classes_.empty() ? weights_[i] : table_[classes_[i]]; }
            /** \brief Whether an inside cell is free. */
            bool isFree(int x, int y) const { return weightAt(index(x, y)) != BLOCKED; }
            /** \brief Whether the cell with linear index \e i is free. */
            bool isFreeAt(CellIndex i) const { return weightAt(i) != BLOCKED; }
            /** \brief All weights row by row, as a new vector (BLOCKED marks blocked cells): for
                tests and small maps; 4 bytes per cell. */
            std::vector<float> weightVector() const;

            /** \brief Per-cell class indices into weightTable(), or null when the map keeps floats. */
            const std::uint8_t *weightClasses() const { return classes_.empty() ? nullptr : classes_.data(); }
            /** \brief The weight of each class (256 entries, unused ones BLOCKED), or null when
                the map keeps floats. */
            const float *weightTable() const { return classes_.empty() ? nullptr : table_.data(); }
            /** \brief Per-cell weights, or null when the map keeps classes. */
            const float *floatWeights() const { return classes_.empty() ? weights_.data() : nullptr; }
            /** \brief Bytes the weights take [bytes]. */
            std::size_t storageBytes() const
            {
                return classes_.capacity() + (table_.capacity() + weights_.capacity()) * sizeof(float);
            }

            /** \brief This map with every cell where \e blocked(i) is true blocked, in the same
                storage, with cell size \e cellSize and source \e source. */
            template <class Blocked>
            RoadMap withBlocked(Blocked blocked, CellSize cellSize, std::string source) const
            {
                RoadMap out = *this;
                out.cellSize_ = cellSize;
                out.source_ = std::move(source);
                const std::size_t n = size();
                if (!out.classes_.empty())
                {
                    // A BLOCKED class: the table's own, or a spare entry.
                    std::size_t b = 0;
                    while (b < out.table_.size() && out.table_[b] != BLOCKED)
                        ++b;
                    for (std::size_t i = 0; i < n; ++i)
                        if (blocked(i))
                            out.classes_[i] = static_cast<std::uint8_t>(b);
                }
                else
                    for (std::size_t i = 0; i < n; ++i)
                        if (blocked(i))
                            out.weights_[i] = BLOCKED;
                out.summarise();
                return out;
            }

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
            /** \brief Checks the size and cell size. */
            void checkShape(std::size_t cells) const;
            /** \brief Checks the weights and sets minWeight_, maxWeight_ and freeCount_ (from
                \e counts, the cells per class, when given). */
            void summarise(const std::array<std::size_t, 256> *counts = nullptr);

            int width_;
            int height_;
            std::vector<std::uint8_t> classes_;  ///< per cell, into table_ (empty: floats)
            std::vector<float> table_;           ///< 256 class weights (with classes_)
            std::vector<float> weights_;         ///< per cell (without classes_)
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
