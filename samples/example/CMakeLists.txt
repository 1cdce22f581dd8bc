# A program that uses an installed curvesmooth: configure with
#   cmake -S samples/example -B build-example -DCMAKE_PREFIX_PATH=/where/curvesmooth/is/installed
cmake_minimum_required(VERSION 3.21)
project(curvesmooth_example LANGUAGES CXX)

find_package(curvesmooth 0.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)

add_executable(example_smooth example_smooth.cpp)
target_link_libraries(example_smooth PRIVATE curvesmooth::curvesmooth opencv_imgcodecs)
