# The library every command, test and example links, in its layers: model description and loader,
# tracks, the engine-neutral run layer (layout, channels, control), the state-space engine,
# analysis and I/O.
add_library(railsim_core STATIC
  model/vehicle_description.cpp
  model/free_free_beam.cpp
  model/xml_reader.cpp
  model/model_loader.cpp
  model/lateral_attributes.cpp
  model/wheel_rail_contact.cpp
  model/element_laws.cpp
  model/bump_stop.cpp
  model/semi_active_damper.cpp
  track/track_profile.cpp
  track/track_spectrum.cpp
  track/measured_profile.cpp
  track/track_input.cpp
  run/vehicle_layout.cpp
  run/plane.cpp
  run/element_components.cpp
  run/static_loads.cpp
  run/engine.cpp
  run/time_history.cpp
  run/simulation_options.cpp
  run/controller_plugin.cpp
  run/control_request.cpp
  run/sampled_control.cpp
  statespace/state_space_model.cpp
  statespace/discretisation.cpp
  statespace/output_map.cpp
  statespace/state_space_simulator.cpp
  statespace/controlled_simulator.cpp
  statespace/state_space_engine.cpp
  statespace/linear_model.cpp
  statespace/linear_simulator.cpp
  statespace/linear_model_engine.cpp
  analysis/frequency_response.cpp
  analysis/engine_comparison.cpp
  analysis/real_fft.cpp
  analysis/spectrum.cpp
  analysis/frequency_sweeps.cpp
  analysis/modal_analysis.cpp
  analysis/ride_comfort.cpp
  analysis/sperling.cpp
  analysis/stability.cpp
  io/atomic_file.cpp
  io/mat_file.cpp
  io/mode_report.cpp
  io/time_history_csv.cpp
)
target_include_directories(railsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/plugins/include)
target_include_directories(railsim_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(railsim_core PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 PkgConfig::FFTW3
                      ${urdfdom_LIBRARIES} ${CMAKE_DL_LIBS})
# matio only behind io/mat_file.h: its header stays out of every other file.
target_link_libraries(railsim_core PRIVATE PkgConfig::MATIO)

# The Simbody engine. Simbody's imported targets put its headers on the system include path, and
# none of these files may be compiled with -DNDEBUG (see the top-level CMakeLists.txt).
add_library(railsim_simbody STATIC
  simbody/attachment_point.cpp
  simbody/suspension_force.cpp
  simbody/modal_beam.cpp
  simbody/energy_monitor.cpp
  simbody/vehicle_forces.cpp
  simbody/simbody_vehicle.cpp
  simbody/simbody_linearization.cpp
  simbody/simbody_simulator.cpp
  simbody/simbody_engine.cpp
)
target_link_libraries(railsim_simbody PUBLIC railsim_core ${Simbody_LIBRARIES})

# The one place that knows every engine (makeEngine in run/engine.h).
add_library(railsim_engines STATIC engines/make_engine.cpp)
target_link_libraries(railsim_engines PUBLIC railsim_simbody)

# Study files and the names of their runs: no engine, so the fuzz targets (tests/fuzz) link them
# alone.
add_library(railsim_study_file STATIC
  study/toml_reader.cpp
  study/run_naming.cpp
  study/study_file.cpp
)
target_link_libraries(railsim_study_file PUBLIC railsim_core tomlplusplus::tomlplusplus)

# Studies (thesis chapter 5): the runner over worker threads, the tables, the calibrations.
add_library(railsim_study STATIC
  study/result_columns.cpp
  study/study_results.cpp
  study/study_runner.cpp
  study/study_tables.cpp
  study/sweep_outcome.cpp
  study/study_calibration.cpp
  study/design_parameters.cpp
  study/sweep_file.cpp
)
target_link_libraries(railsim_study PUBLIC railsim_study_file railsim_engines Threads::Threads)

# The report: the thesis's figure types drawn with PLplot, and the study's page.
add_library(railsim_report STATIC
  report/run_trace.cpp
  report/figure_renderer.cpp
  report/report_figures.cpp
  report/report_html.cpp
  report/report.cpp
)
target_link_libraries(railsim_report PUBLIC railsim_study PRIVATE PkgConfig::PLPLOT)

add_executable(railsim
  cli/main.cpp
  cli/arguments.cpp
  cli/command_modes.cpp
  cli/command_simulate.cpp
  cli/command_validate.cpp
  cli/command_stability.cpp
  cli/command_study.cpp
  cli/command_sweep.cpp
  cli/command_calibrate.cpp
  cli/command_frequency.cpp
  cli/command_postprocess.cpp
  cli/command_track.cpp
  cli/track_options.cpp
  cli/run_options.cpp
  cli/study_session.cpp
  cli/process_group.cpp
  cli/table_output.cpp
)
target_link_libraries(railsim PRIVATE railsim_report)
# MPI for `mpirun -n N railsim sweep` (Debian's OpenMPI; optional: without it a sweep runs in one
# process and refuses to be started by mpirun with more than one rank).
if(RAILSIM_WITH_MPI)
  target_compile_definitions(railsim PRIVATE RAILSIM_WITH_MPI)
  target_link_libraries(railsim PRIVATE MPI::MPI_CXX)
endif()
# `--controller NAME` loads build/plugins/librailsim_NAME.so: build them with the command.
add_dependencies(railsim railsim_plugins)
# The command lands at build/railsim, where the README's commands call it.
set_target_properties(railsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
