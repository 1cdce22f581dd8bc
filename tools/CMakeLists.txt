add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE curvesmooth_synthetic)
target_compile_options(bench_flow PRIVATE -Wall -Wextra -Wpedantic)
