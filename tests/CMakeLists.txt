# One GoogleTest executable; tests/ mirrors src/. Each TEST is its own ctest case.
include(GoogleTest)

add_executable(railsim_tests
  model/free_free_beam_test.cpp
  model/model_loader_test.cpp
  statespace/state_space_model_test.cpp
  analysis/modal_analysis_test.cpp
  cli/cli_test.cpp
  simbody/simbody_vehicle_test.cpp
)
target_link_libraries(railsim_tests PRIVATE railsim_core railsim_simbody GTest::gtest_main)
target_include_directories(railsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(railsim_tests PRIVATE
  RAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAILSIM_EXECUTABLE="$<TARGET_FILE:railsim>")
add_dependencies(railsim_tests railsim)
gtest_discover_tests(railsim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
