#ifndef TERRAPLAN_IMAGERY_SURFACE_CLUSTERS_H
#define TERRAPLAN_IMAGERY_SURFACE_CLUSTERS_H

#include <terraplan/imagery/SurfaceClass.h>
#include <terraplan/imagery/SurfaceFeatures.h>

#include <cstdint>
#include <vector>

namespace terraplan
{
    namespace imagery
    {
        /** \brief The most K-means classes. */
        constexpr int MAX_CLUSTERS = 16;

        /** \brief The weight of each of \e k classes ordered cheapest first, the default table:
            k = 1: 1; 2: 1, 20; 3: 1, 5, 20; 4: 1, 3, 8, 20; 5: 1, 2, 5, 10, 20; above, 20^(i/(k-1))
            for i = 0 .. k-1 rounded to 0.1 (1 to 20 in equal ratios). 1 is a good paved road,
            20 an overgrown track; the ratios follow the demo legend (paved 1, gravel 5, track 20).
            Throws std::invalid_argument unless 1 <= k <= MAX_CLUSTERS. */
        std::vector<float> defaultWeights(int k);

        /** \brief The preview colour of class \e i of \e k: green (0, 200, 0) for the cheapest,
            through yellow (230, 200, 0), to white (255, 255, 255) for the dearest. */
        std::array<std::uint8_t, 3> rampColour(int i, int k);

        /** \brief How the road pixels are clustered. */
        struct ClusterOptions
        {
            int k{3};               ///< classes, 1 .. MAX_CLUSTERS
            std::uint64_t seed{1};  ///< OpenCV's RNG seed for the k-means++ centres
            int attempts{3};        ///< k-means runs; the most compact is kept
        };

        /** \brief The features K-means clusters: the vegetation index (NDVI with a near-infrared
            band, else ExG), brightness and texture (surfaces, not road geometry: width and
            slope are for rules files). */
        std::vector<Feature> clusterFeatures(const SurfaceFeatures &f);

        /** \brief K-means (OpenCV, k-means++ centres from a seeded RNG: the same input gives
            the same classes) on the clusterFeatures, each standardised over the road pixels (a
            feature with no spread is left out). Classes are ordered by the sum of the
            standardised vegetation and half the standardised texture of their centres
            (overgrown dearer than rough, rough dearer than smooth; brightness breaks ties),
            cheapest first, named surface1 .. surfaceK, weighted by defaultWeights(k) and
            coloured by rampColour. Throws std::invalid_argument for k out of range or fewer road
            pixels than k. */
        Classification clusterSurfaces(const SurfaceFeatures &f, const ClusterOptions &options);
    }  // namespace imagery
}  // namespace terraplan

#endif
