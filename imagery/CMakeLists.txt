# terraplan::imagery — weighted road maps from imagery: bands, surface features, rules or
# K-means classes, the weight raster. Depends on maps only; GDAL and OpenCV stay inside.
terraplan_library(imagery
  SOURCES
    src/ImageBands.cpp
    src/SurfaceClusters.cpp
    src/SurfaceFeatures.cpp
    src/SurfaceRules.cpp
    src/WeightRaster.cpp
  HEADERS
    ImageBands.h
    SurfaceClass.h
    SurfaceClusters.h
    SurfaceFeatures.h
    SurfaceRules.h
    WeightRaster.h
  PUBLIC_DEPS terraplan_maps
  PRIVATE_DEPS GDAL::GDAL opencv_core opencv_imgproc opencv_imgcodecs)
