#include <terraplan/maps/Clearance.h>

#include <opencv2/imgproc.hpp>

std::vector<float> terraplan::maps::clearanceMap(const RoadMap &map)
{
    const int w = map.width();
    const int h = map.height();
    // One cell of blocked border around the map: leaving the map counts as an obstacle.
    cv::Mat free(h + 2, w + 2, CV_8U, cv::Scalar(0));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            free.at<std::uint8_t>(y + 1, x + 1) = map.isFree(x, y) ? 255 : 0;
    cv::Mat dist;
    cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    std::vector<float> out(map.size(), 0.f);
    const float cell = static_cast<float>(map.cellSize());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            const float d = dist.at<float>(y + 1, x + 1);
            out[map.index(x, y)] = d > 0.f ? (d - 0.5f) * cell : 0.f;
        }
    return out;
}
