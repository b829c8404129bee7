# The terraplan command line: thin, over the libraries.
add_executable(terraplan_app
  AtomicFile.cpp
  BenchCommand.cpp
  BenchConfig.cpp
  BenchPicture.cpp
  BenchProgress.cpp
  BenchRecorder.cpp
  BenchResults.cpp
  BenchRun.cpp
  BenchRunKeys.cpp
  BenchTable.cpp
  ChildProcess.cpp
  CommandLine.cpp
  IniFile.cpp
  Interrupt.cpp
  Iterations.cpp
  MapInput.cpp
  MergeCommand.cpp
  OmplAppConfig.cpp
  PathFile.cpp
  PathImage.cpp
  Phase.cpp
  PlanCommand.cpp
  PlanProblemOptions.cpp
  PlanRun.cpp
  PlotSummary.cpp
  PointText.cpp
  ProgressLine.cpp
  QueriesCommand.cpp
  QueryFile.cpp
  Problem.cpp
  ProblemKeys.cpp
  ResultsFolder.cpp
  RunLimits.cpp
  RunTransfer.cpp
  SharedGoals.cpp
  ShellCommand.cpp
  Simplify.cpp
  SlurmShard.cpp
  SynthCommand.cpp
  VehicleFile.cpp
  VehicleProblem.cpp
  VehicleTrack.cpp
  Version.cpp
  WarpInput.cpp
  WeightsCommand.cpp
  main.cpp)
set_target_properties(terraplan_app PROPERTIES OUTPUT_NAME terraplan)
target_link_libraries(terraplan_app PRIVATE terraplan Boost::program_options GDAL::GDAL opencv_core opencv_imgproc
                      opencv_imgcodecs)
target_include_directories(terraplan_app PRIVATE ${PROJECT_SOURCE_DIR})  # "apps/..."
target_compile_definitions(terraplan_app PRIVATE TERRAPLAN_VERSION="${PROJECT_VERSION}")
terraplan_warnings(terraplan_app)
install(TARGETS terraplan_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The summary plot script (bench, merge) is found from the executable: <bindir>/<data_from_bin>/
# plot_summary.py, where it is installed and where the build tree's copy sits next to the build
# tree's executable (this folder), so no absolute path is compiled in and the install relocates.
file(RELATIVE_PATH data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/terraplan)
configure_file(${PROJECT_SOURCE_DIR}/scripts/plot_summary.py ${CMAKE_CURRENT_BINARY_DIR}/${data_from_bin}/plot_summary.py
               COPYONLY)
target_compile_definitions(terraplan_app PRIVATE TERRAPLAN_DATA_FROM_BIN="${data_from_bin}")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_summary.py DESTINATION ${CMAKE_INSTALL_DATADIR}/terraplan)
