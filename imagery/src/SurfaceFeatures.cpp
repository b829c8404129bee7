#include <terraplan/imagery/SurfaceFeatures.h>

#include <terraplan/maps/DistanceTransform.h>
#include <terraplan/maps/MapError.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace
{
    /** The farthest a ridge cell paints its width [cells along each axis]. */
    constexpr int MAX_PAINT = 32;

    const char *const NAMES[terraplan::imagery::FEATURE_COUNT] = {"ndvi",    "exg",   "vari", "brightness",
                                                                  "texture", "width", "slope"};
}  // namespace

const char *terraplan::imagery::featureName(Feature f)
{
    return NAMES[static_cast<int>(f)];
}

double terraplan::imagery::featureLeast(Feature f)
{
    return f == Feature::NDVI || f == Feature::EXG || f == Feature::VARI ? -1.0 : 0.0;
}

std::optional<terraplan::imagery::Feature> terraplan::imagery::featureByName(const std::string &name)
{
    for (int i = 0; i < FEATURE_COUNT; ++i)
        if (name == NAMES[i])
            return static_cast<Feature>(i);
    return std::nullopt;
}

float terraplan::imagery::ndvi(float nir, float red)
{
    const float s = nir + red;
    return s > 0.f ? (nir - red) / s : 0.f;
}

float terraplan::imagery::excessGreen(float r, float g, float b)
{
    const float s = r + g + b;
    return s > 0.f ? (2.f * g - r - b) / s : 0.f;
}

float terraplan::imagery::vari(float r, float g, float b)
{
    const float d = g + r - b;
    if (d == 0.f)
        return 0.f;
    return std::clamp((g - r) / d, -1.f, 1.f);
}

std::vector<float> terraplan::imagery::roadWidth(int width, int height, const std::vector<bool> &road,
                                                 maps::CellSize cell)
{
    const std::size_t n = static_cast<std::size_t>(width) * height;
    std::vector<std::uint8_t> blocked(n);
    for (std::size_t i = 0; i < n; ++i)
        blocked[i] = road[i] ? 0 : 1;
    const std::vector<float> d = maps::distanceToBlocked(width, height, blocked, cell);
    std::vector<float> out(n, 0.f);
    for (std::size_t i = 0; i < n; ++i)
        out[i] = road[i] ? 2.f * d[i] : 0.f;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            if (!road[i])
                continue;
            // A ridge cell is a local maximum of the distance across at least one of the four
            // directions, not less than both neighbours and more than one (the centre line of a
            // road of any orientation, also where the road widens or narrows along it, and not
            // every cell along a straight road); outside the grid counts as distance 0.
            auto at = [&](int xx, int yy) -> float {
                return xx >= 0 && yy >= 0 && xx < width && yy < height ? d[static_cast<std::size_t>(yy) * width + xx]
                                                                       : 0.f;
            };
            bool ridge = false;
            for (const auto &e :
                 {std::make_pair(1, 0), std::make_pair(0, 1), std::make_pair(1, 1), std::make_pair(1, -1)})
            {
                const float a = at(x + e.first, y + e.second), b = at(x - e.first, y - e.second);
                if (d[i] >= a && d[i] >= b && (d[i] > a || d[i] > b))
                {
                    ridge = true;
                    break;
                }
            }
            if (!ridge)
                continue;
            // The disc of radius d[i] [m] round the ridge cell's centre: cells whose centres lie
            // strictly inside it (on rectangular cells an ellipse in cells).
            const double r = d[i];
            // At most MAX_PAINT cells either way: exact for roads up to 2 x MAX_PAINT cells wide;
            // in wider areas (squares, yards) the cells farther from a ridge keep twice their
            // own distance, and the cost stays linear in the ridge's length.
            const int rx = std::min(MAX_PAINT, static_cast<int>(std::ceil(r / cell.dx)));
            const int ry = std::min(MAX_PAINT, static_cast<int>(std::ceil(r / cell.dy)));
            const float w = 2.f * d[i];
            for (int yy = std::max(0, y - ry); yy <= std::min(height - 1, y + ry); ++yy)
                for (int xx = std::max(0, x - rx); xx <= std::min(width - 1, x + rx); ++xx)
                {
                    const double ex = (xx - x) * cell.dx, ey = (yy - y) * cell.dy;
                    const std::size_t j = static_cast<std::size_t>(yy) * width + xx;
                    if (road[j] && ex * ex + ey * ey < r * r && out[j] < w)
                        out[j] = w;
                }
        }
    return out;
}

terraplan::imagery::SurfaceFeatures terraplan::imagery::computeFeatures(const ImageBands &bands,
                                                                        const std::vector<bool> &road,
                                                                        const FeatureOptions &options,
                                                                        const std::vector<float> *slope)
{
    if (options.window < 3 || options.window > 101 || options.window % 2 == 0)
        throw std::invalid_argument("the texture window must be an odd number of cells from 3 to 101, got " +
                                    std::to_string(options.window));
    const int w = bands.width, h = bands.height;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    SurfaceFeatures f;
    f.width = w;
    f.height = h;
    for (std::size_t i = 0; i < n; ++i)
        if (road[i])
            f.roadCells.push_back(static_cast<maps::CellIndex>(i));
    const std::size_t m = f.roadCells.size();
    {
        std::size_t missing = 0, first = 0;
        for (std::size_t k = m; k-- > 0;)
        {
            const std::size_t i = f.roadCells[k];
            if (std::isnan(bands.red[i]) || std::isnan(bands.green[i]) || std::isnan(bands.blue[i]) ||
                (bands.hasNir() && std::isnan(bands.nir[i])))
            {
                ++missing;
                first = i;
            }
        }
        if (missing)
            throw maps::MapError(bands.source, "has no data (nodata or not finite) at " + std::to_string(missing) +
                                                   " road pixel(s) of the mask, the first at (" +
                                                   std::to_string(first % w) + ", " + std::to_string(first / w) +
                                                   "); every road pixel needs image data");
    }
    auto &ndviV = f.values[static_cast<int>(Feature::NDVI)];
    auto &exgV = f.values[static_cast<int>(Feature::EXG)];
    auto &variV = f.values[static_cast<int>(Feature::VARI)];
    auto &brightV = f.values[static_cast<int>(Feature::BRIGHTNESS)];
    auto &textureV = f.values[static_cast<int>(Feature::TEXTURE)];
    auto &widthV = f.values[static_cast<int>(Feature::WIDTH)];
    exgV.resize(m);
    variV.resize(m);
    brightV.resize(m);
    if (bands.hasNir())
        ndviV.resize(m);
    for (std::size_t k = 0; k < m; ++k)
    {
        const std::size_t i = f.roadCells[k];
        const float r = bands.red[i], g = bands.green[i], b = bands.blue[i];
        exgV[k] = excessGreen(r, g, b);
        variV[k] = vari(r, g, b);
        brightV[k] = (r + g + b) / 3.f;
        if (bands.hasNir())
            ndviV[k] = ndvi(bands.nir[i], r);
    }
    // Texture: the standard deviation of the brightness over the road cells of the window, from
    // summed-area tables of (road, road x brightness, road x brightness^2) in doubles; the sums
    // run in a fixed order, so the result is the same on every run.
    {
        const std::size_t W = static_cast<std::size_t>(w) + 1;
        std::vector<double> s0(W * (h + 1), 0.0), s1(s0.size(), 0.0), s2(s0.size(), 0.0);
        for (int y = 0; y < h; ++y)
        {
            double r0 = 0.0, r1 = 0.0, r2 = 0.0;
            for (int x = 0; x < w; ++x)
            {
                const std::size_t i = static_cast<std::size_t>(y) * w + x;
                if (road[i])
                {
                    const double v = (double(bands.red[i]) + bands.green[i] + bands.blue[i]) / 3.0;
                    r0 += 1.0;
                    r1 += v;
                    r2 += v * v;
                }
                const std::size_t a = (y + 1) * W + (x + 1), up = y * W + (x + 1);
                s0[a] = s0[up] + r0;
                s1[a] = s1[up] + r1;
                s2[a] = s2[up] + r2;
            }
        }
        const int half = options.window / 2;
        textureV.resize(m);
        for (std::size_t k = 0; k < m; ++k)
        {
            const int x = static_cast<int>(f.roadCells[k] % w), y = static_cast<int>(f.roadCells[k] / w);
            const std::size_t x0 = std::max(0, x - half), x1 = std::min(w, x + half + 1);
            const std::size_t y0 = std::max(0, y - half), y1 = std::min(h, y + half + 1);
            auto box = [&](const std::vector<double> &s)
            { return s[y1 * W + x1] - s[y0 * W + x1] - s[y1 * W + x0] + s[y0 * W + x0]; };
            const double c = box(s0), mean = box(s1) / c;
            const double var = std::max(0.0, box(s2) / c - mean * mean);
            textureV[k] = static_cast<float>(std::sqrt(var));
        }
    }
    const std::vector<float> widths = roadWidth(w, h, road, options.cell);
    widthV.resize(m);
    for (std::size_t k = 0; k < m; ++k)
        widthV[k] = widths[f.roadCells[k]];
    if (slope)
    {
        auto &slopeV = f.values[static_cast<int>(Feature::SLOPE)];
        slopeV.resize(m);
        for (std::size_t k = 0; k < m; ++k)
            slopeV[k] = (*slope)[f.roadCells[k]];
    }
    return f;
}
