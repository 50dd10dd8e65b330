# Google Benchmark target: wall time per simulated second of both engines, and the time-history
# CSV's write and read speed (not run by ctest).
#   cmake --build build --target railsim_benchmarks && build/benchmarks/railsim_benchmarks
add_executable(railsim_benchmarks simulation_benchmark.cpp output_benchmark.cpp)
target_include_directories(railsim_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(railsim_benchmarks PRIVATE railsim_engines benchmark::benchmark)
target_compile_definitions(railsim_benchmarks PRIVATE RAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           RAILSIM_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins")
add_dependencies(railsim_benchmarks railsim_plugins)
