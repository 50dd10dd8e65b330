# The library every command, test and example links: model description and loader, the
# state-space engine, analysis and I/O.
add_library(railsim_core STATIC
  model/vehicle_description.cpp
  model/free_free_beam.cpp
  model/xml_reader.cpp
  model/model_loader.cpp
  statespace/state_space_model.cpp
  statespace/state_space_simulator.cpp
  track/track_profile.cpp
  track/track_spectrum.cpp
  track/measured_profile.cpp
  analysis/time_history.cpp
  analysis/output_channels.cpp
  analysis/frequency_response.cpp
  analysis/engine_comparison.cpp
  analysis/spectrum.cpp
  analysis/frequency_sweeps.cpp
  analysis/modal_analysis.cpp
  io/atomic_file.cpp
  io/mode_report.cpp
  io/time_history_csv.cpp
)
target_include_directories(railsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(railsim_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(railsim_core PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 PkgConfig::FFTW3
                      ${urdfdom_LIBRARIES})

# The Simbody engine. Simbody's imported targets put its headers on the system include path, and
# none of these files may be compiled with -DNDEBUG (see the top-level CMakeLists.txt).
add_library(railsim_simbody STATIC
  simbody/attachment_point.cpp
  simbody/suspension_force.cpp
  simbody/modal_beam.cpp
  simbody/energy_monitor.cpp
  simbody/simbody_vehicle.cpp
  simbody/simbody_linearization.cpp
  simbody/simbody_simulator.cpp
)
target_link_libraries(railsim_simbody PUBLIC railsim_core ${Simbody_LIBRARIES})

add_executable(railsim
  cli/main.cpp
  cli/arguments.cpp
  cli/command_modes.cpp
  cli/command_simulate.cpp
  cli/command_validate.cpp
  cli/command_frequency.cpp
  cli/command_postprocess.cpp
  cli/command_track.cpp
  cli/track_options.cpp
)
target_link_libraries(railsim PRIVATE railsim_core railsim_simbody)
# The command lands at build/railsim, where the README's commands call it.
set_target_properties(railsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
