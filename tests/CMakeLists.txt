# One GoogleTest executable; tests/ mirrors src/. Each TEST is its own ctest case.
include(GoogleTest)

add_executable(railsim_tests
  model/free_free_beam_test.cpp
  model/model_loader_test.cpp
  statespace/state_space_model_test.cpp
  analysis/modal_analysis_test.cpp
  cli/cli_test.cpp
  simbody/simbody_vehicle_test.cpp
  track/track_profile_test.cpp
  track/track_spectrum_test.cpp
  track/measured_profile_test.cpp
  statespace/state_space_simulator_test.cpp
  analysis/engine_comparison_test.cpp
  analysis/spectrum_test.cpp
  analysis/frequency_sweeps_test.cpp
)
target_link_libraries(railsim_tests PRIVATE railsim_core railsim_simbody GTest::gtest_main)
target_include_directories(railsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(railsim_tests PRIVATE
  RAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAILSIM_EXECUTABLE="$<TARGET_FILE:railsim>")
add_dependencies(railsim_tests railsim)
gtest_discover_tests(railsim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Engine cross-validation on both shipped vehicles and several bending-mode counts.
foreach(config config1 config2)
  foreach(modes 1 2 4)
    add_test(NAME validate_${config}_modes${modes}
             COMMAND railsim validate models/${config}.urdf --modes ${modes}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endforeach()
