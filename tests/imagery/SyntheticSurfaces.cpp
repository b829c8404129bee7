#include "tests/imagery/SyntheticSurfaces.h"

#include "tests/support/TestRasters.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace
{
    using terraplan::test::SceneGrid;

    void writeByteTiff(const std::string &path, const SceneGrid &g, const std::vector<std::vector<std::uint8_t>> &bands)
    {
        GDALAllRegister();
        GDALDriver *tiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        GDALDataset *ds =
            tiff->Create(path.c_str(), g.width, g.height, static_cast<int>(bands.size()), GDT_Byte, nullptr);
        if (!ds)
            throw std::runtime_error("cannot write " + path);
        if (g.epsg)
        {
            std::array<double, 6> gt = g.geoTransform;
            ds->SetGeoTransform(gt.data());
            OGRSpatialReference srs;
            srs.importFromEPSG(g.epsg);
            srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
            ds->SetSpatialRef(&srs);
        }
        for (std::size_t b = 0; b < bands.size(); ++b)
        {
            std::vector<std::uint8_t> copy = bands[b];
            if (ds->GetRasterBand(static_cast<int>(b) + 1)
                    ->RasterIO(GF_Write, 0, 0, g.width, g.height, copy.data(), g.width, g.height, GDT_Byte, 0, 0) !=
                CE_None)
                throw std::runtime_error("cannot write " + path);
        }
        GDALClose(ds);
        std::remove((path + ".aux.xml").c_str());
    }

    std::uint8_t clamp8(int v)
    {
        return static_cast<std::uint8_t>(std::clamp(v, 0, 255));
    }
}  // namespace

terraplan::test::SceneGrid terraplan::test::utmGrid()
{
    return SceneGrid{};
}

terraplan::test::SceneGrid terraplan::test::geographicGrid()
{
    SceneGrid g;
    g.geoTransform = {{10.0, 2e-5, 0.0, 50.0, 0.0, -1e-5}};
    g.epsg = 4326;
    return g;
}

terraplan::test::SurfaceScene terraplan::test::writeSurfaceScene(const std::string &name, const SceneGrid &grid,
                                                                 bool nir)
{
    SurfaceScene s;
    s.grid = grid;
    const int w = grid.width, h = grid.height;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    s.truth.assign(n, OFF_ROAD);
    std::vector<std::uint8_t> mask(n, 0), r(n), g(n), b(n), ir(n);
    std::mt19937 rng(17);  // the engine's output is fixed by the standard; no distributions
    auto noise = [&](int amplitude) { return static_cast<int>(rng() % (2 * amplitude + 1)) - amplitude; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            int surface = OFF_ROAD;
            if (y >= 8 && y <= 16)
                surface = PAVED;
            else if (y >= 40 && y <= 48)
                surface = GRAVEL;
            else if (y >= 72 && y <= 80)
                surface = VEGETATED;
            s.truth[i] = surface;
            mask[i] = surface == OFF_ROAD ? 0 : 255;
            switch (surface)
            {
                case PAVED:
                {
                    const int e = noise(3);
                    r[i] = clamp8(118 + e), g[i] = clamp8(118 + e), b[i] = clamp8(122 + e), ir[i] = clamp8(110 + e);
                    break;
                }
                case GRAVEL:
                {
                    const int e = noise(60);  // speckle: the same offset in every band
                    r[i] = clamp8(165 + e), g[i] = clamp8(135 + e), b[i] = clamp8(100 + e), ir[i] = clamp8(175 + e);
                    break;
                }
                case VEGETATED:
                    r[i] = clamp8(70 + noise(8)), g[i] = clamp8(125 + noise(8)), b[i] = clamp8(55 + noise(8));
                    ir[i] = clamp8(200 + noise(8));
                    break;
                default:
                    r[i] = clamp8(90 + noise(30)), g[i] = clamp8(100 + noise(30)), b[i] = clamp8(70 + noise(30));
                    ir[i] = clamp8(150 + noise(30));
            }
        }
    s.mask = tempDir() + "/" + name + "_mask.tif";
    s.image = tempDir() + "/" + name + "_image.tif";
    writeByteTiff(s.mask, grid, {mask});
    if (nir)
        writeByteTiff(s.image, grid, {r, g, b, ir});
    else
        writeByteTiff(s.image, grid, {r, g, b});
    return s;
}

std::string terraplan::test::sceneRules(bool nir)
{
    const std::string veg = nir ? "ndvi" : "exg";
    const std::string cut = nir ? "0.25" : "0.2";
    return "# the synthetic scene's surfaces\n"
           "paved      1   0,200,0      " +
           veg + "=-inf.." + cut +
           "  texture=-inf..0.05\n"
           "gravel     5   230,200,0    " +
           veg + "=-inf.." + cut +
           "  texture=0.05..inf   # speckled\n"
           "vegetated  20  255,255,255  " +
           veg + "=" + cut + "..inf\n";
}
