# The terraplan command line: thin, over the libraries.
add_executable(terraplan_app
  AtomicFile.cpp
  BenchTable.cpp
  Interrupt.cpp
  Iterations.cpp
  ResultsFolder.cpp
  BenchCommand.cpp
  BenchConfig.cpp
  BenchRunKeys.cpp
  CommandLine.cpp
  IniFile.cpp
  MapInput.cpp
  MergeCommand.cpp
  OmplAppConfig.cpp
  PathImage.cpp
  Phase.cpp
  Problem.cpp
  PlanCommand.cpp
  PlanProblemOptions.cpp
  PointText.cpp
  ProblemKeys.cpp
  RunLimits.cpp
  Simplify.cpp
  SlurmShard.cpp
  SynthCommand.cpp
  Version.cpp
  main.cpp)
set_target_properties(terraplan_app PROPERTIES OUTPUT_NAME terraplan)
target_link_libraries(terraplan_app PRIVATE terraplan Boost::program_options GDAL::GDAL opencv_core opencv_imgproc
                      opencv_imgcodecs)
target_include_directories(terraplan_app PRIVATE ${PROJECT_SOURCE_DIR})  # "apps/..."
target_compile_definitions(terraplan_app PRIVATE TERRAPLAN_VERSION="${PROJECT_VERSION}")
terraplan_warnings(terraplan_app)
install(TARGETS terraplan_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
