# Fuzz targets (docs/reliability.md, tests/fuzz/README.md). Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput. With RAILSIM_FUZZ (clang) each becomes a libFuzzer binary and a bounded
# ctest fuzz_<name>; in every other build a replay binary and ctest fuzz_replay_<name> run it once
# on the seed corpus and the crashers, so that what was once found stays fixed.
set(RAILSIM_FUZZ_RUNS 100000 CACHE STRING "libFuzzer executions per fuzz ctest")
add_custom_target(railsim_fuzz_targets)  # what ./setup.sh fuzz builds

# railsim_fuzz_target(NAME LIBRARY [SHIPPED_DIR...]): the seeds are the shipped files of those
# directories, corpus/NAME (small made ones) and crashers/NAME (every input once found crashing).
function(railsim_fuzz_target name library)
  set(seeds ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
            ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
  if(RAILSIM_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME ${target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}>
                     ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${RAILSIM_FUZZ_RUNS} ${seeds})
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME ${target} COMMAND ${target} ${seeds})
  endif()
  target_link_libraries(${target} PRIVATE ${library})
  add_dependencies(railsim_fuzz_targets ${target})
endfunction()

railsim_fuzz_target(model_loader railsim_core ${PROJECT_SOURCE_DIR}/models)
railsim_fuzz_target(measured_profile railsim_core)
railsim_fuzz_target(time_history railsim_core)
railsim_fuzz_target(study_file railsim_study_file ${PROJECT_SOURCE_DIR}/studies)
