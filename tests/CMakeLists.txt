# One GoogleTest executable; tests/ mirrors src/. Each TEST is its own ctest case.
include(GoogleTest)

add_executable(railsim_tests
  model/free_free_beam_test.cpp
  model/model_loader_test.cpp
  model/wheel_rail_contact_test.cpp
  model/semi_active_damper_test.cpp
  model/semi_active_damper_loader_test.cpp
  model/comfort_point_loader_test.cpp
  model/bump_stop_test.cpp
  statespace/state_space_model_test.cpp
  statespace/linear_model_lateral_test.cpp
  statespace/linear_model_test.cpp
  analysis/modal_analysis_test.cpp
  cli/cli_test.cpp
  cli/cli_control_test.cpp
  simbody/simbody_vehicle_test.cpp
  simbody/simbody_lateral_test.cpp
  simbody/simbody_3d_test.cpp
  simbody/element_law_test.cpp
  track/track_profile_test.cpp
  track/track_spectrum_test.cpp
  track/lateral_spectrum_test.cpp
  track/measured_profile_test.cpp
  statespace/state_space_simulator_test.cpp
  analysis/engine_comparison_test.cpp
  analysis/spectrum_test.cpp
  analysis/frequency_sweeps_test.cpp
  analysis/ride_comfort_test.cpp
  analysis/sperling_test.cpp
  plugins/control_laws_test.cpp
  run/controller_plugin_test.cpp
  statespace/controlled_simulator_test.cpp
  run/controlled_engines_test.cpp
  run/sampled_control_test.cpp
  run/side_dampers_test.cpp
  run/element_damper_force_test.cpp
  run/static_loads_test.cpp
  run/three_dimensional_runs_test.cpp
  run/long_run_invariants_test.cpp
  run/non_finite_run_test.cpp
  simbody/semi_active_damper_test.cpp
  io/time_history_csv_test.cpp
  io/mat_file_test.cpp
  study/study_file_test.cpp
  study/study_comfort_test.cpp
  study/design_sweep_test.cpp
  study/study_runner_test.cpp
  study/result_columns_test.cpp
  study/study_3d_test.cpp
  study/study_calibration_test.cpp
  cli/cli_study_test.cpp
  cli/cli_reliability_test.cpp
  report/report_test.cpp
  cli/cli_report_test.cpp
  cli/cli_sweep_test.cpp
  cli/cli_stability_test.cpp
  cli/cli_bump_stop_test.cpp
)
target_link_libraries(railsim_tests PRIVATE railsim_core railsim_simbody railsim_engines railsim_study
                      railsim_report GTest::gtest_main ${CMAKE_DL_LIBS})
target_include_directories(railsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(railsim_tests PRIVATE
  RAILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAILSIM_EXECUTABLE="$<TARGET_FILE:railsim>"
  RAILSIM_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins"
  RAILSIM_BROKEN_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/broken_plugins"
  RAILSIM_USER_CONTROLLER="$<TARGET_FILE:bounce_hook>"
  RAILSIM_MODAL_HOOK="$<TARGET_FILE:modal_hook>")
add_dependencies(railsim_tests railsim railsim_plugins railsim_broken_plugins bounce_hook
                 modal_hook)

# Deliberately broken controller plugins for the loader's misuse tests, and `constant`, a
# well-behaved one for the engines' physics tests: built here, never installed, never in plugins/.
add_custom_target(railsim_broken_plugins)
foreach(broken no_symbols wrong_version version_1 null_descriptor descriptor_version
               null_compute misbehaving constant)
  add_library(broken_${broken} MODULE plugins/broken/${broken}.cpp)
  target_include_directories(broken_${broken} PRIVATE ${PROJECT_SOURCE_DIR}/plugins/include)
  set_target_properties(broken_${broken} PROPERTIES
                        CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/broken_plugins)
  add_dependencies(railsim_broken_plugins broken_${broken})
endforeach()

gtest_discover_tests(railsim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Engine cross-validation on both shipped vehicles and several bending-mode counts.
foreach(config config1 config2)
  foreach(modes 1 2 4)
    add_test(NAME validate_${config}_modes${modes}
             COMMAND railsim validate models/${config}.urdf --modes ${modes}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endforeach()

# The controlled engines against each other (railsim validate --controller) on both vehicles.
foreach(config config1 config2)
  foreach(law skyhook add)
    add_test(NAME validate_${config}_${law}
             COMMAND railsim validate models/${config}.urdf --controller ${law}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endforeach()

# The planes (issue 20, item 8): the shipped 3-D vehicles in 3d, passive, and the 3-D coach under
# SkyHook on its 8 dampers.
foreach(config config1_3d manchester_benchmark_1)
  add_test(NAME validate_${config}_3d
           COMMAND railsim validate models/${config}.urdf --plane 3d
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
add_test(NAME validate_config1_3d_3d_skyhook
         COMMAND railsim validate models/config1_3d.urdf --plane 3d --controller skyhook
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The shipped chapter-5 studies (state-space engine) and the K_PC sweep: each prints its tables and
# writes its CSVs into the build tree.
foreach(study section_5_1 section_5_2 section_5_3 section_5_4 kpc_sweep_5_1 config1_3d)
  add_test(NAME study_${study}
           COMMAND railsim study studies/${study}.toml --out ${CMAKE_CURRENT_BINARY_DIR}/${study}_results
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(study_${study} PROPERTIES FAIL_REGULAR_EXPRESSION "[ (]-?(nan|inf)")
endforeach()
# A long study (config 2, passive and SkyHook, four speeds of 60 s) with one worker and with two:
# every file the same, byte for byte (docs/reliability.md).
set(jobs_dir ${CMAKE_CURRENT_BINARY_DIR}/study_jobs)
add_test(NAME study_jobs_identical
         COMMAND sh -c "rm -rf '${jobs_dir}' && mkdir -p '${jobs_dir}' && \
$<TARGET_FILE:railsim> study studies/section_5_2.toml --jobs 1 --out '${jobs_dir}/one' >/dev/null && \
$<TARGET_FILE:railsim> study studies/section_5_2.toml --jobs 2 --out '${jobs_dir}/two' >/dev/null && \
diff -r '${jobs_dir}/one' '${jobs_dir}/two' && test $(ls '${jobs_dir}/one' | wc -l) -gt 10"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every MAT file of a study and of a controlled simulate run read by another reader than ours
# (scipy.io.loadmat, tests/io/check_mat_with_scipy.py) and compared with the CSV beside it.
set(mat_dir ${CMAKE_CURRENT_BINARY_DIR}/mat_scipy)
add_test(NAME mat_files_read_by_scipy
         COMMAND sh -c "rm -rf '${mat_dir}' && \
$<TARGET_FILE:railsim> study tests/io/mat_check_study.toml --formats csv,mat --out '${mat_dir}' >/dev/null && \
$<TARGET_FILE:railsim> simulate models/config1.urdf --controller skyhook --duration 2 --csv '${mat_dir}/run.csv' --mat '${mat_dir}/run.mat' >/dev/null && \
/usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/io/check_mat_with_scipy.py' '${mat_dir}'"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The shipped design sweep (config 1's primary stiffness up to config 2's, docs/validation.md).
add_test(NAME study_sweep_primary_stiffness
         COMMAND railsim sweep studies/primary_stiffness_sweep.toml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/primary_stiffness_sweep
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(study_sweep_primary_stiffness PROPERTIES FAIL_REGULAR_EXPRESSION "[ (]-?(nan|inf)")

# With MPI: a sweep over two ranks writes what one process writes, byte for byte.
if(RAILSIM_WITH_MPI)
  set(mpi_dir ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi)
  add_test(NAME study_sweep_mpi_identical
           COMMAND sh -c "rm -rf '${mpi_dir}' && \
$<TARGET_FILE:railsim> sweep tests/study/mpi_check_sweep.toml --out '${mpi_dir}/one' >/dev/null && \
${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:railsim> sweep tests/study/mpi_check_sweep.toml \
--jobs 1 --out '${mpi_dir}/two' >'${mpi_dir}.out' && grep -q 'on 2 MPI ranks' '${mpi_dir}.out' && \
diff -r '${mpi_dir}/one' '${mpi_dir}/two'"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # A design failing on rank 1: the root says so, with the run's exit status, and writes nothing.
  add_test(NAME study_sweep_mpi_failure
           COMMAND sh -c "rm -rf '${mpi_dir}_fail'; \
${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:railsim> sweep tests/study/mpi_failing_sweep.toml \
--jobs 1 --out '${mpi_dir}_fail' >/dev/null 2>'${mpi_dir}_fail.err'; status=$?; \
test $status -eq 3 && grep -q '^railsim: MPI rank 1: design 1: ' '${mpi_dir}_fail.err' && \
test ! -e '${mpi_dir}_fail'"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # CI runs as root, which OpenMPI refuses unless told.
  set_tests_properties(study_sweep_mpi_identical study_sweep_mpi_failure PROPERTIES
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# The shipped studies' reports, each looked at by a real browser: headless Chromium through its
# WebDriver (tests/report/check_report_in_browser.py) loads index.html and checks that every figure
# loads and the tables are there. The figure counts follow from the studies: 5.1 (config 1, two
# SkyHook runs, 4 speeds) has mode shapes, the critical map, 4 + 1 frequency responses, 2 figures
# per controlled run and 3 per speed: 23; 5.2 (config 2, one SkyHook run) adds the air spring and
# has one controlled run: 22.
# config1_3d (one SkyHook run, 4 speeds, no air spring): 1 + 1 + 5 + 2 + 3 x 4 = 21 vertical
# figures, and the lateral ones: the stability figure and 2 per speed: 30.
foreach(report "section_5_1;23" "section_5_2;22" "config1_3d;30")
  list(GET report 0 study)
  list(GET report 1 figures)
  set(report_dir ${CMAKE_CURRENT_BINARY_DIR}/${study}_report)
  add_test(NAME study_report_${study}
           COMMAND sh -c "rm -rf '${report_dir}' && \
$<TARGET_FILE:railsim> report studies/${study}.toml --out '${report_dir}' >/dev/null && \
/usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/report/check_report_in_browser.py' '${report_dir}' ${figures} 4"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

add_subdirectory(fuzz)
