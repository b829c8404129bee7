// weights_compare: how far `terraplan weights` agrees with a reference weighted map whose roads
// are green (cheap) or white (expensive), e.g. the paper's 70933_weighted.png. Prints, over the
// road pixels of both maps, the share in the same cheap/expensive class for the best threshold
// on our weights (cheap: weight <= threshold), the share a constant answer gets, and writes a
// side-by-side picture: the image, the reference, ours at that threshold, and where they differ.
//
//   weights_compare WEIGHTS.tif REFERENCE.png IMAGE OUT.png
#include <gdal_priv.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
    std::vector<float> readWeights(const std::string &path, int &w, int &h)
    {
        GDALAllRegister();
        GDALDataset *ds = static_cast<GDALDataset *>(GDALOpen(path.c_str(), GA_ReadOnly));
        if (!ds)
            throw std::runtime_error(path + ": cannot open");
        w = ds->GetRasterXSize();
        h = ds->GetRasterYSize();
        std::vector<float> v(static_cast<std::size_t>(w) * h);
        if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, v.data(), w, h, GDT_Float32, 0, 0) != CE_None)
            throw std::runtime_error(path + ": cannot read");
        GDALClose(ds);
        return v;
    }

    cv::Mat panel(const cv::Mat &m, int side, const std::string &title)
    {
        cv::Mat p;
        cv::resize(m, p, cv::Size(side, side), 0, 0, cv::INTER_AREA);
        cv::rectangle(p, cv::Point(0, 0), cv::Point(side, 22), cv::Scalar(0, 0, 0), cv::FILLED);
        cv::putText(p, title, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1,
                    cv::LINE_AA);
        return p;
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc != 5)
    {
        std::cerr << "usage: weights_compare WEIGHTS.tif REFERENCE.png IMAGE OUT.png\n";
        return 2;
    }
    try
    {
        int w = 0, h = 0;
        const std::vector<float> ours = readWeights(argv[1], w, h);
        const cv::Mat ref = cv::imread(argv[2], cv::IMREAD_COLOR);  // B, G, R
        const cv::Mat img = cv::imread(argv[3], cv::IMREAD_COLOR);
        if (ref.empty() || img.empty() || ref.cols != w || ref.rows != h)
            throw std::runtime_error("the reference and the image must be readable and of the weights' size");
        // Road pixels of both; the reference's class: green = cheap, white = expensive.
        std::vector<std::size_t> both;
        std::vector<char> refCheap;
        std::size_t oursOnly = 0, refOnly = 0;
        std::set<float> levels;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                const cv::Vec3b c = ref.at<cv::Vec3b>(y, x);
                const bool green = c[2] < 10 && c[1] > 220 && c[0] < 10;
                const bool white = c[0] >= 250 && c[1] >= 250 && c[2] >= 250;
                const std::size_t i = static_cast<std::size_t>(y) * w + x;
                const bool road = ours[i] > 0.f;
                if (road && (green || white))
                {
                    both.push_back(i);
                    refCheap.push_back(green);
                    levels.insert(ours[i]);
                }
                else if (road)
                    ++oursOnly;
                else if (green || white)
                    ++refOnly;
            }
        if (both.empty())
            throw std::runtime_error("no pixel is road in both maps");
        const double n = static_cast<double>(both.size());
        const double cheapShare = std::count(refCheap.begin(), refCheap.end(), 1) / n;
        std::printf(
            "road pixels in both maps %zu (ours only %zu, reference only %zu); reference cheap (green) %.1f %%\n",
            both.size(), oursOnly, refOnly, 100.0 * cheapShare);
        double best = -1.0;
        float bestT = 0.f;
        std::printf("threshold  agreement  (cheap: our weight <= threshold)\n");
        for (float t : levels)
        {
            std::size_t agree = 0;
            for (std::size_t k = 0; k < both.size(); ++k)
                agree += (ours[both[k]] <= t) == (refCheap[k] != 0);
            std::printf("%9g  %8.1f %%\n", double(t), 100.0 * agree / n);
            if (agree / n > best)
            {
                best = agree / n;
                bestT = t;
            }
        }
        std::printf("best threshold %g: agreement %.1f %%; a constant answer gets %.1f %%\n", double(bestT),
                    100.0 * best, 100.0 * std::max(cheapShare, 1.0 - cheapShare));
        // The pictures.
        cv::Mat mine(h, w, CV_8UC3, cv::Scalar(0, 0, 0)), diff(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                const float v = ours[static_cast<std::size_t>(y) * w + x];
                if (v > 0.f)
                    mine.at<cv::Vec3b>(y, x) = v <= bestT ? cv::Vec3b(0, 230, 0) : cv::Vec3b(255, 255, 255);
            }
        for (std::size_t k = 0; k < both.size(); ++k)
        {
            const int x = static_cast<int>(both[k] % w), y = static_cast<int>(both[k] / w);
            const bool agree = (ours[both[k]] <= bestT) == (refCheap[k] != 0);
            diff.at<cv::Vec3b>(y, x) = agree ? cv::Vec3b(150, 150, 150) : cv::Vec3b(0, 0, 255);
        }
        const int side = 512;
        cv::Mat top, bottom, all;
        cv::hconcat(panel(img, side, "image"), panel(ref, side, "reference (green cheap, white dear)"), top);
        cv::hconcat(panel(mine, side, "terraplan weights <= " + std::to_string(bestT).substr(0, 4) + " cheap"),
                    panel(diff, side, "grey agree, red differ"), bottom);
        cv::vconcat(top, bottom, all);
        if (!cv::imwrite(argv[4], all))
            throw std::runtime_error(std::string(argv[4]) + ": cannot write");
        std::printf("wrote %s\n", argv[4]);
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "weights_compare: error: " << e.what() << "\n";
        return 2;
    }
}
