# Examples build with the project and run in ctest.
add_executable(modal_summary modal_summary.cpp)
target_link_libraries(modal_summary PRIVATE railsim_core)
foreach(config config1 config2)
  add_test(NAME example_modal_summary_${config}
           COMMAND modal_summary models/${config}.urdf
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_modal_summary_${config} PROPERTIES
                       PASS_REGULAR_EXPRESSION "carbody bounce.*bending 1")
endforeach()

add_executable(beam_modes beam_modes.cpp)
target_link_libraries(beam_modes PRIVATE railsim_core)
add_test(NAME example_beam_modes COMMAND beam_modes)
set_tests_properties(example_beam_modes PROPERTIES PASS_REGULAR_EXPRESSION "4.7300.*32.293")

add_executable(random_track_study random_track_study.cpp)
target_link_libraries(random_track_study PRIVATE railsim_core)
add_test(NAME example_random_track_study COMMAND random_track_study models/config1.urdf
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(example_random_track_study PROPERTIES
                     PASS_REGULAR_EXPRESSION "80 +0\\.[0-9]+ m/s2.*230 +0\\.[0-9]+ m/s2")
