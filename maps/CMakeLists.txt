# terraplan::maps — rasters, no OMPL: road maps, legends, loaders (GDAL), raster geometry.
terraplan_library(maps
  SOURCES
    src/Clearance.cpp
    src/ElevationMap.cpp
    src/ElevationMapIO.cpp
    src/GdalMessages.cpp
    src/GdalRaster.cpp
    src/Legend.cpp
    src/RoadMap.cpp
    src/RoadMapIO.cpp
    src/TerrainRoads.cpp
  HEADERS
    Clearance.h
    ElevationMap.h
    ElevationMapIO.h
    GdalMessages.h
    GridTraversal.h
    Legend.h
    MapError.h
    RoadMap.h
    RoadMapIO.h
    TerrainPieces.h
    TerrainRoads.h
    TextEscape.h
    TextNumber.h
    Types.h
  PRIVATE_DEPS GDAL::GDAL opencv_core opencv_imgproc)
