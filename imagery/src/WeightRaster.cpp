#include <terraplan/imagery/WeightRaster.h>

#include <terraplan/maps/GdalMessages.h>
#include <terraplan/maps/MapError.h>

#include <cpl_error.h>
#include <gdal_priv.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <mutex>

std::vector<float> terraplan::imagery::weightGrid(const SurfaceFeatures &f, const Classification &c,
                                                  std::optional<float> offroad)
{
    std::vector<float> w(static_cast<std::size_t>(f.width) * f.height, offroad.value_or(WEIGHT_NODATA));
    for (std::size_t k = 0; k < f.roadCells.size(); ++k)
    {
        const std::uint8_t cls = c.classOf[k];
        const float v = cls == Classification::NO_CLASS ? maps::BLOCKED : c.classes[cls].weight;
        w[f.roadCells[k]] = v == maps::BLOCKED ? WEIGHT_NODATA : v;
    }
    return w;
}

void terraplan::imagery::writeWeightTiff(const std::string &path, int width, int height,
                                         const std::vector<float> &weights,
                                         const std::optional<maps::GeoReference> &geo, const std::string &shownAs)
{
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
    const std::string name = shownAs.empty() ? path : shownAs;
    GDALDriver *tiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    if (!tiff)
        throw maps::MapError(name, "GDAL has no GTiff driver");
    char **options = nullptr;
    options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
    options = CSLSetNameValue(options, "PREDICTOR", "3");  // floating-point predictor
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
    GDALDataset *ds = tiff->Create(path.c_str(), width, height, 1, GDT_Float32, options);
    CSLDestroy(options);
    auto why = [&]
    {
        const char *msg = CPLGetLastErrorMsg();
        return (msg && *msg) ? " (GDAL: " + maps::gdalMessageText(msg, path) + ")" : std::string();
    };
    if (!ds)
    {
        const std::string reason = why();
        CPLPopErrorHandler();
        throw maps::MapError(name, "cannot write the weight raster" + reason);
    }
    if (geo)
    {
        std::array<double, 6> gt = geo->geoTransform;
        ds->SetGeoTransform(gt.data());
        if (!geo->crsWkt.empty())
            ds->SetProjection(geo->crsWkt.c_str());
    }
    GDALRasterBand *band = ds->GetRasterBand(1);
    band->SetNoDataValue(WEIGHT_NODATA);
    std::vector<float> copy = weights;
    CPLErr err = band->RasterIO(GF_Write, 0, 0, width, height, copy.data(), width, height, GDT_Float32, 0, 0);
    const std::string reason = err == CE_None ? "" : why();
    GDALClose(ds);
    if (err == CE_None && CPLGetLastErrorType() == CE_Failure)
        err = CE_Failure;
    const std::string closing = err == CE_None ? "" : (reason.empty() ? why() : reason);
    CPLPopErrorHandler();
    std::remove((path + ".aux.xml").c_str());  // no side file: the TIFF holds everything
    if (err != CE_None)
        throw maps::MapError(name, "cannot write the weight raster" + closing);
}

void terraplan::imagery::writePreviewPng(const std::string &path, const SurfaceFeatures &f, const Classification &c,
                                         bool offroad, const std::string &shownAs)
{
    const std::uint8_t ground = offroad ? 60 : 0;
    cv::Mat img(f.height, f.width, CV_8UC3, cv::Scalar(ground, ground, ground));
    for (std::size_t k = 0; k < f.roadCells.size(); ++k)
    {
        const std::uint8_t cls = c.classOf[k];
        const int x = static_cast<int>(f.roadCells[k] % f.width), y = static_cast<int>(f.roadCells[k] / f.width);
        const auto rgb =
            cls == Classification::NO_CLASS ? std::array<std::uint8_t, 3>{255, 0, 255} : c.classes[cls].colour;
        img.at<cv::Vec3b>(y, x) = cv::Vec3b(rgb[2], rgb[1], rgb[0]);  // OpenCV keeps B, G, R
    }
    // Fixed PNG settings: the bytes depend on the pixels only.
    bool ok = false;
    try
    {
        ok = cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9, cv::IMWRITE_PNG_STRATEGY, 0});
    }
    catch (const cv::Exception &)
    {
        ok = false;
    }
    if (!ok)
        throw maps::MapError(shownAs.empty() ? path : shownAs, "cannot write the preview PNG");
}
