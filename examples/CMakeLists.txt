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
