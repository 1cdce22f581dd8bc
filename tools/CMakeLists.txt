add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE curvesmooth_synthetic)
target_compile_options(bench_flow PRIVATE -Wall -Wextra -Wpedantic)

add_executable(bench_adaptive bench_adaptive.cpp)
target_link_libraries(bench_adaptive PRIVATE curvesmooth_synthetic)
target_compile_options(bench_adaptive PRIVATE -Wall -Wextra -Wpedantic)
