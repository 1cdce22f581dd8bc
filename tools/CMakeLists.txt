add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE curvesmooth_synthetic)
target_compile_options(bench_flow PRIVATE -Wall -Wextra -Wpedantic)

add_executable(bench_adaptive bench_adaptive.cpp)
target_link_libraries(bench_adaptive PRIVATE curvesmooth_synthetic)
target_compile_options(bench_adaptive PRIVATE -Wall -Wextra -Wpedantic)

# Label images (issue 7): time against total boundary length (a figure for BENCHMARKS.md, not a test).
add_executable(bench_labels bench_labels.cpp)
target_link_libraries(bench_labels PRIVATE curvesmooth)
target_compile_options(bench_labels PRIVATE -Wall -Wextra -Wpedantic)

# Corner keeping (issue 6): figures and gallery overlays of corners off / on.
add_executable(corners_gallery corners_gallery.cpp)
target_link_libraries(corners_gallery PRIVATE curvesmooth_synthetic opencv_imgcodecs)
target_compile_options(corners_gallery PRIVATE -Wall -Wextra -Wpedantic)

# The command-line tool (installed as `curvesmooth`).
include(GNUInstallDirs)
find_package(CLI11 REQUIRED)
find_package(TIFF REQUIRED)  # GeoTIFF tags (--world, georeferenced -o) and TIFF images; Debian's libtiff-dev
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(ZLIB REQUIRED)
# libdeflate (Debian's libdeflate-dev, a pkg-config file and no CMake package): the grey PNGs' inflate.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# OpenCV's codecs for the formats the CLI does not decode itself, in a plugin loaded only when needed
# (issue 15: libopencv_imgcodecs loads GDAL and 110 more libraries, 0.15 s at every start). It is found next
# to the executable (the build tree) or in its installed folder, relative to the installed executable.
add_library(curvesmooth_opencv_codecs MODULE cli/opencv_codecs_plugin.cpp)
target_link_libraries(curvesmooth_opencv_codecs PRIVATE opencv_core opencv_imgcodecs)
target_compile_options(curvesmooth_opencv_codecs PRIVATE -Wall -Wextra -Wpedantic)
set(CURVESMOOTH_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/curvesmooth)
file(RELATIVE_PATH CURVESMOOTH_PLUGIN_RELATIVE_DIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CURVESMOOTH_PLUGIN_DIR})
install(TARGETS curvesmooth_opencv_codecs LIBRARY DESTINATION ${CURVESMOOTH_PLUGIN_DIR})

# The CLI's image codecs: PNG, TIFF and JPEG with their libraries, the rest through the plugin. A library
# of its own so that tests/image_codecs_test.cpp checks these very sources against OpenCV.
add_library(curvesmooth_cli_codecs STATIC
  cli/image_codecs.cpp
  cli/codec_png.cpp
  cli/gray_png.cpp
  cli/codec_tiff.cpp
  cli/codec_jpeg.cpp
  cli/codec_plugin.cpp)
target_include_directories(curvesmooth_cli_codecs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(curvesmooth_cli_codecs PUBLIC opencv_core PRIVATE opencv_imgproc PNG::PNG TIFF::TIFF JPEG::JPEG
                                                                       ZLIB::ZLIB PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})
target_compile_features(curvesmooth_cli_codecs PUBLIC cxx_std_17)
target_compile_definitions(curvesmooth_cli_codecs PRIVATE
                           CURVESMOOTH_PLUGIN_RELATIVE_DIR="${CURVESMOOTH_PLUGIN_RELATIVE_DIR}")
target_compile_options(curvesmooth_cli_codecs PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(curvesmooth_cli_codecs curvesmooth_opencv_codecs)

add_executable(curvesmooth_cli
  cli/main.cpp
  cli/coco_dataset.cpp
  cli/command_line.cpp
  cli/folder_jobs.cpp
  cli/georeference.cpp
  cli/messages.cpp
  cli/output_paths.cpp
  cli/read_image.cpp
  cli/run_job.cpp)
set_target_properties(curvesmooth_cli PROPERTIES OUTPUT_NAME curvesmooth)
target_link_libraries(curvesmooth_cli PRIVATE curvesmooth curvesmooth_cli_codecs CLI11::CLI11 nlohmann_json::nlohmann_json
                                              OpenMP::OpenMP_CXX TIFF::TIFF)
target_compile_definitions(curvesmooth_cli PRIVATE CURVESMOOTH_VERSION="${PROJECT_VERSION}")
target_compile_options(curvesmooth_cli PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(curvesmooth_cli curvesmooth_opencv_codecs)  # the plugin is part of the CLI
install(TARGETS curvesmooth_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The paper's experiments with baselines and a gallery (issue 5); reads samples/ only.
add_executable(bench_paper bench/paper/main.cpp bench/paper/experiments.cpp bench/paper/runs.cpp bench/paper/gallery.cpp)
target_include_directories(bench_paper PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_paper PRIVATE curvesmooth_baselines curvesmooth_synthetic opencv_imgcodecs OpenMP::OpenMP_CXX
                                          CLI11::CLI11)
target_compile_definitions(bench_paper PRIVATE CURVESMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bench_paper PRIVATE -Wall -Wextra -Wpedantic)

# Accuracy against peers (issues 8 and 14): synthetic and thin-part shapes with ground truth, four noise models at
# three levels, peers (potrace included, run as Debian's command) at their best setting per level.
add_executable(bench_accuracy
  bench/accuracy/main.cpp
  bench/accuracy/cases.cpp
  bench/accuracy/metrics.cpp
  bench/accuracy/tables.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/boundary_noise.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/shape_union.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/silhouette.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/specks.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/thin_shapes.cpp
  ${CURVESMOOTH_SUPPORT}/baselines/potrace_trace.cpp)
target_include_directories(bench_accuracy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_accuracy PRIVATE curvesmooth_baselines curvesmooth_synthetic opencv_imgcodecs CLI11::CLI11
                                             nlohmann_json::nlohmann_json)
target_compile_definitions(bench_accuracy PRIVATE CURVESMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bench_accuracy PRIVATE -Wall -Wextra -Wpedantic)

# Issue 13: the adaptive loop against a uniform mesh at its finest size, to the solver's gap rule.
add_executable(bench_convergence bench_convergence.cpp)
target_link_libraries(bench_convergence PRIVATE curvesmooth_synthetic)
target_compile_options(bench_convergence PRIVATE -Wall -Wextra -Wpedantic)

# Issue 15: speed and peak memory of the default pipeline (read, smooth, write) from 512 to 4096 px, on a real
# mask and on a label image, beside blur + threshold, median and a pixel-grid TV-L1; each row in its own child.
add_executable(bench_speed bench_speed.cpp)
target_link_libraries(bench_speed PRIVATE curvesmooth_baselines curvesmooth_synthetic curvesmooth_cli_codecs opencv_imgcodecs CLI11::CLI11
                                          OpenMP::OpenMP_CXX)
target_compile_definitions(bench_speed PRIVATE CURVESMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bench_speed PRIVATE -Wall -Wextra -Wpedantic)
