# Examples build with the project and run in ctest. Each checks its own results against
# independently known values and exits non-zero when one is wrong; the exit status decides the test
# (no PASS_REGULAR_EXPRESSION, which would make CTest ignore it).
add_executable(modal_summary modal_summary.cpp)
target_link_libraries(modal_summary PRIVATE railsim_core)
# Reference frequencies [Hz]: config 1 from thesis Tables 3.6 and 3.7 (bending 2 differs by 0.033 %,
# docs/validation.md); config 2 only bogie pitch, the one mode of Table 3.16 that reproduces.
set(modal_summary_config1
    "carbody bounce=0.8065" "carbody pitch=0.9998" "counter-phase bogie bounce=6.4763"
    "in-phase bogie bounce=6.5790" "bending 1=8.3975" "bogie pitch (bogie_1)=9.2754"
    "bogie pitch (bogie_2)=9.2754" "bending 2=23.3095")
set(modal_summary_config2 "bogie pitch (bogie_1)=22.7716" "bogie pitch (bogie_2)=22.7716")
foreach(config config1 config2)
  add_test(NAME example_modal_summary_${config}
           COMMAND modal_summary models/${config}.urdf ${modal_summary_${config}}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

add_executable(beam_modes beam_modes.cpp)
target_link_libraries(beam_modes PRIVATE railsim_core)
add_test(NAME example_beam_modes COMMAND beam_modes)

add_executable(random_track_study random_track_study.cpp)
target_link_libraries(random_track_study PRIVATE railsim_core)
add_test(NAME example_random_track_study COMMAND random_track_study models/config1.urdf
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# A user's controller plugin, built against plugins/include alone (no railsim library), as a user
# would build it outside the project (see user_controller/bounce_hook.cpp).
add_library(bounce_hook MODULE user_controller/bounce_hook.cpp)
target_include_directories(bounce_hook PRIVATE ${PROJECT_SOURCE_DIR}/plugins/include)
set_target_properties(bounce_hook PROPERTIES
                      CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)

# The user's controller loaded by path into a controlled run; the exit status decides the test.
add_test(NAME example_user_controller
         COMMAND railsim simulate models/config1.urdf --controller $<TARGET_FILE:bounce_hook>
                 --duration 0.5
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# A user's law on the carbody's first bending mode (interface version 2's modes), by path into a
# controlled run of the flexible coach on both engines; the exit status decides the test.
add_library(modal_hook MODULE user_controller/modal_hook.cpp)
target_include_directories(modal_hook PRIVATE ${PROJECT_SOURCE_DIR}/plugins/include)
set_target_properties(modal_hook PROPERTIES
                      CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
foreach(engine statespace simbody)
  add_test(NAME example_modal_hook_${engine}
           COMMAND railsim simulate models/config1_3d.urdf --engine ${engine}
                   --controller $<TARGET_FILE:modal_hook> --param gain_mode=1e6 --duration 0.5
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
