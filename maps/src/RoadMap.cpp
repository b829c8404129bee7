#include <terraplan/maps/RoadMap.h>

#include <terraplan/maps/MapError.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

namespace
{
    /** How many cells each class has (four partial histograms: no store-to-load stalls on runs
        of one class). */
    std::array<std::size_t, 256> classCounts(const std::vector<std::uint8_t> &classes)
    {
        std::array<std::array<std::uint32_t, 256>, 4> part{};
        std::array<std::size_t, 256> count{};
        const std::size_t n = classes.size();
        const std::uint8_t *c = classes.data();
        std::size_t i = 0;
        // Partial counts stay below 2^32: flush them every 2^30 cells.
        while (i < n)
        {
            const std::size_t end = std::min(n, i + (std::size_t(1) << 30));
            for (; i + 4 <= end; i += 4)
            {
                ++part[0][c[i]];
                ++part[1][c[i + 1]];
                ++part[2][c[i + 2]];
                ++part[3][c[i + 3]];
            }
            for (; i < end; ++i)
                ++part[0][c[i]];
            for (std::size_t k = 0; k < 256; ++k)
            {
                count[k] += std::size_t(part[0][k]) + part[1][k] + part[2][k] + part[3][k];
                part[0][k] = part[1][k] = part[2][k] = part[3][k] = 0;
            }
        }
        return count;
    }

    /** The message for a bad weight \e w at linear index \e i of a map \e width cells wide. */
    std::string badWeight(std::size_t i, int width, float w)
    {
        std::ostringstream msg;
        msg << "weight at pixel (" << i % width << ", " << i / width << ") is " << w
            << "; weights must be finite and > 0";
        return msg.str();
    }

    bool validWeight(float w)
    {
        return w == terraplan::maps::BLOCKED || (w > 0.f && std::isfinite(w));
    }

    std::uint32_t bitsOf(float w)
    {
        std::uint32_t b;
        std::memcpy(&b, &w, sizeof b);
        return b;
    }
}  // namespace

void terraplan::maps::RoadMap::checkShape(std::size_t cells) const
{
    if (width_ <= 0 || height_ <= 0)
        throw MapError(source_, "empty map (" + std::to_string(width_) + " x " + std::to_string(height_) + " cells)");
    if (size() != cells)
        throw MapError(source_, "map of " + std::to_string(width_) + " x " + std::to_string(height_) + " cells has " +
                                    std::to_string(cells) + " weights");
    if (!cellSize_.isValid())
        throw MapError(source_, "cell size must be finite and > 0, got " + std::to_string(cellSize_.dx) + " x " +
                                    std::to_string(cellSize_.dy) + " m");
}

terraplan::maps::RoadMap::RoadMap(int width, int height, std::vector<float> weights, CellSize cellSize,
                                  std::string source, Storage storage)
    : width_(width), height_(height), weights_(std::move(weights)), cellSize_(cellSize), source_(std::move(source))
{
    checkShape(weights_.size());
    // Classes when there are few distinct weights: BLOCKED is class 0, the others in order of
    // first appearance (any order gives the same weights).
    std::vector<float> table{BLOCKED};
    std::vector<std::uint32_t> bits{bitsOf(BLOCKED)};
    std::uint32_t lastBits = bitsOf(BLOCKED);
    bool fits = storage == Storage::AUTO;
    for (std::size_t i = 0; i < weights_.size() && fits; ++i)
    {
        const float w = weights_[i];
        if (!validWeight(w))
            throw MapError(source_, badWeight(i, width_, w));
        const std::uint32_t b = bitsOf(w);
        if (b == lastBits)
            continue;
        const auto at = std::find(bits.begin(), bits.end(), b);
        if (at == bits.end())
        {
            if (table.size() == MAX_WEIGHT_CLASSES + 1)
                fits = false;
            else
            {
                bits.push_back(b);
                table.push_back(w);
            }
        }
        lastBits = b;
    }
    if (fits)
    {
        classes_.resize(weights_.size());
        std::array<std::uint32_t, 256> key{};
        const std::size_t k = bits.size();
        for (std::size_t c = 0; c < k; ++c)
            key[c] = bits[c];
        lastBits = bits[0];
        std::uint8_t lastClass = 0;
        for (std::size_t i = 0; i < weights_.size(); ++i)
        {
            const std::uint32_t b = bitsOf(weights_[i]);
            if (b != lastBits)
            {
                lastBits = b;
                lastClass = static_cast<std::uint8_t>(std::find(key.begin(), key.begin() + k, b) - key.begin());
            }
            classes_[i] = lastClass;
        }
        table.resize(256, BLOCKED);
        table_ = std::move(table);
        std::vector<float>().swap(weights_);
    }
    summarise();
}

terraplan::maps::RoadMap::RoadMap(int width, int height, std::vector<std::uint8_t> classes, std::vector<float> table,
                                  CellSize cellSize, std::string source)
    : width_(width),
      height_(height),
      classes_(std::move(classes)),
      table_(std::move(table)),
      cellSize_(cellSize),
      source_(std::move(source))
{
    checkShape(classes_.size());
    if (table_.size() > 256)
        throw MapError(source_, "a class table has at most 256 weights, got " + std::to_string(table_.size()));
    if (table_.size() == 256 && std::find(table_.begin(), table_.end(), BLOCKED) == table_.end())
        throw MapError(source_, "a class table of 256 free weights leaves no class for blocked cells");
    const std::size_t given = table_.size();
    table_.resize(256, BLOCKED);
    const auto count = classCounts(classes_);
    for (std::size_t c = 0; c < 256; ++c)
        if (count[c] != 0 && (c >= given || !validWeight(table_[c])))
        {
            const std::size_t i = static_cast<std::size_t>(
                std::find(classes_.begin(), classes_.end(), static_cast<std::uint8_t>(c)) - classes_.begin());
            if (c >= given)
                throw MapError(source_, "class " + std::to_string(c) + " at pixel (" + std::to_string(i % width_) +
                                            ", " + std::to_string(i / width_) + ") has no weight in the table of " +
                                            std::to_string(given));
            throw MapError(source_, badWeight(i, width_, table_[c]));
        }
    summarise(&count);
}

void terraplan::maps::RoadMap::summarise(const std::array<std::size_t, 256> *counts)
{
    minWeight_ = BLOCKED;
    maxWeight_ = 0.f;
    freeCount_ = 0;
    if (!classes_.empty())
    {
        const auto count = counts ? *counts : classCounts(classes_);
        for (std::size_t c = 0; c < 256; ++c)
        {
            const float w = table_[c];
            if (count[c] == 0 || w == BLOCKED)
                continue;
            freeCount_ += count[c];
            minWeight_ = std::min(minWeight_, w);
            maxWeight_ = std::max(maxWeight_, w);
        }
    }
    else
        for (std::size_t i = 0; i < weights_.size(); ++i)
        {
            const float w = weights_[i];
            if (w == BLOCKED)
                continue;
            if (!validWeight(w))
                throw MapError(source_, badWeight(i, width_, w));
            ++freeCount_;
            minWeight_ = std::min(minWeight_, w);
            maxWeight_ = std::max(maxWeight_, w);
        }
    if (freeCount_ == 0)
        throw MapError(source_, "every cell is blocked");
}

std::vector<float> terraplan::maps::RoadMap::weightVector() const
{
    if (classes_.empty())
        return weights_;
    std::vector<float> w(classes_.size());
    for (std::size_t i = 0; i < w.size(); ++i)
        w[i] = table_[classes_[i]];
    return w;
}
