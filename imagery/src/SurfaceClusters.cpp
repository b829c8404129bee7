#include <terraplan/imagery/SurfaceClusters.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

std::vector<float> terraplan::imagery::defaultWeights(int k)
{
    if (k < 1 || k > MAX_CLUSTERS)
        throw std::invalid_argument("the number of classes must be from 1 to " + std::to_string(MAX_CLUSTERS) +
                                    ", got " + std::to_string(k));
    switch (k)
    {
        case 1:
            return {1.f};
        case 2:
            return {1.f, 20.f};
        case 3:
            return {1.f, 5.f, 20.f};
        case 4:
            return {1.f, 3.f, 8.f, 20.f};
        case 5:
            return {1.f, 2.f, 5.f, 10.f, 20.f};
        default:
            break;
    }
    std::vector<float> w;
    for (int i = 0; i < k; ++i)
        w.push_back(static_cast<float>(std::round(10.0 * std::pow(20.0, double(i) / (k - 1))) / 10.0));
    return w;
}

std::array<std::uint8_t, 3> terraplan::imagery::rampColour(int i, int k)
{
    const double t = k > 1 ? double(i) / (k - 1) : 0.0;
    // green -> yellow on [0, 1/2], yellow -> white on [1/2, 1]
    const double g[3] = {0, 200, 0}, y[3] = {230, 200, 0}, w[3] = {255, 255, 255};
    std::array<std::uint8_t, 3> c{};
    for (int j = 0; j < 3; ++j)
    {
        const double v = t <= 0.5 ? g[j] + (y[j] - g[j]) * (t / 0.5) : y[j] + (w[j] - y[j]) * ((t - 0.5) / 0.5);
        c[static_cast<std::size_t>(j)] = static_cast<std::uint8_t>(std::lround(v));
    }
    return c;
}

std::vector<terraplan::imagery::Feature> terraplan::imagery::clusterFeatures(const SurfaceFeatures &f)
{
    return {f.vegetation(), Feature::BRIGHTNESS, Feature::TEXTURE};
}

terraplan::imagery::Classification terraplan::imagery::clusterSurfaces(const SurfaceFeatures &f,
                                                                       const ClusterOptions &options)
{
    const std::vector<float> weights = defaultWeights(options.k);
    const std::size_t m = f.roadCells.size();
    if (m < static_cast<std::size_t>(options.k))
        throw std::invalid_argument("the mask has " + std::to_string(m) + " road pixel(s), fewer than the " +
                                    std::to_string(options.k) + " classes asked for");
    const std::vector<Feature> features = clusterFeatures(f);
    // Standardise each feature (mean 0, standard deviation 1 over the road pixels).
    std::vector<double> mean(features.size(), 0.0), sd(features.size(), 0.0);
    for (std::size_t d = 0; d < features.size(); ++d)
    {
        for (std::size_t k = 0; k < m; ++k)
            mean[d] += f.value(features[d], k);
        mean[d] /= static_cast<double>(m);
        for (std::size_t k = 0; k < m; ++k)
        {
            const double e = f.value(features[d], k) - mean[d];
            sd[d] += e * e;
        }
        sd[d] = std::sqrt(sd[d] / static_cast<double>(m));
    }
    std::vector<std::size_t> used;
    for (std::size_t d = 0; d < features.size(); ++d)
        if (sd[d] > 1e-9)
            used.push_back(d);
    Classification out;
    out.classOf.assign(m, 0);
    std::vector<std::vector<double>> centres(static_cast<std::size_t>(options.k),
                                             std::vector<double>(features.size(), 0.0));
    if (used.empty() || options.k == 1)
    {
        for (std::size_t d = 0; d < features.size(); ++d)
            for (auto &c : centres)
                c[d] = mean[d];
    }
    else
    {
        cv::Mat data(static_cast<int>(m), static_cast<int>(used.size()), CV_32F);
        for (std::size_t k = 0; k < m; ++k)
            for (std::size_t j = 0; j < used.size(); ++j)
            {
                const std::size_t d = used[j];
                data.at<float>(static_cast<int>(k), static_cast<int>(j)) =
                    static_cast<float>((f.value(features[d], k) - mean[d]) / sd[d]);
            }
        cv::Mat labels, centers;
        cv::theRNG() = cv::RNG(options.seed);
        cv::kmeans(data, options.k, labels,
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-6), options.attempts,
                   cv::KMEANS_PP_CENTERS, centers);
        for (int c = 0; c < options.k; ++c)
        {
            for (std::size_t d = 0; d < features.size(); ++d)
                centres[static_cast<std::size_t>(c)][d] = 0.0;  // standardised: 0 for a feature left out
            for (std::size_t j = 0; j < used.size(); ++j)
                centres[static_cast<std::size_t>(c)][used[j]] = centers.at<float>(c, static_cast<int>(j));
        }
        for (std::size_t k = 0; k < m; ++k)
            out.classOf[k] = static_cast<std::uint8_t>(labels.at<int>(static_cast<int>(k)));
    }
    // Order: vegetation + texture / 2 (standardised) ascending, then brightness, then the label.
    std::vector<int> order(static_cast<std::size_t>(options.k));
    std::iota(order.begin(), order.end(), 0);
    // Vegetation counts twice as much as texture: an overgrown road is dearer than a rough one,
    // a rough one dearer than a smooth one.
    auto score = [&](int c)
    { return centres[static_cast<std::size_t>(c)][0] + 0.5 * centres[static_cast<std::size_t>(c)][2]; };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b)
                     {
                         if (score(a) != score(b))
                             return score(a) < score(b);
                         return centres[static_cast<std::size_t>(a)][1] < centres[static_cast<std::size_t>(b)][1];
                     });
    std::vector<std::uint8_t> rank(static_cast<std::size_t>(options.k));
    for (int r = 0; r < options.k; ++r)
        rank[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])] = static_cast<std::uint8_t>(r);
    for (auto &c : out.classOf)
        c = rank[c];
    for (int r = 0; r < options.k; ++r)
    {
        const auto &c = centres[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])];
        SurfaceClass s;
        s.name = "surface" + std::to_string(r + 1);
        s.weight = weights[static_cast<std::size_t>(r)];
        s.colour = rampColour(r, options.k);
        std::ostringstream d;
        d.setf(std::ios::fixed);
        d.precision(3);
        for (std::size_t j = 0; j < features.size(); ++j)
            d << (j ? " " : "") << featureName(features[j]) << " " << mean[j] + c[j] * sd[j];
        s.description = "centre " + d.str();
        out.classes.push_back(s);
    }
    return out;
}
