# Fuzz harnesses of the input readers (README "Fuzzing"). Each harness's
# LLVMFuzzerTestOneInput goes into fuzz_<name>_replay, which CTest runs over
# its regression corpus (regressions/<name>/) and its seeds (seeds.list) in
# every build, and with TSM_FUZZ also into the libFuzzer executable
# fuzz_<name> that tools/fuzz.sh runs.
add_library(tsm_fuzz_support STATIC fuzz_support.cc)
target_link_libraries(tsm_fuzz_support PUBLIC tsm::spec)
target_include_directories(tsm_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/temp_dir.h
tsm_fuzz_coverage(tsm_fuzz_support)

file(STRINGS seeds.list seed_lines REGEX "^[a-z]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS seeds.list)

# tsm_add_fuzzer(NAME LIBRARIES...): NAME_fuzzer.cc linked with LIBRARIES.
function(tsm_add_fuzzer name)
  add_library(fuzz_${name}_harness OBJECT ${name}_fuzzer.cc)
  target_link_libraries(fuzz_${name}_harness PUBLIC tsm_fuzz_support ${ARGN})
  tsm_fuzz_coverage(fuzz_${name}_harness)

  add_executable(fuzz_${name}_replay replay_main.cc $<TARGET_OBJECTS:fuzz_${name}_harness>)
  target_link_libraries(fuzz_${name}_replay PRIVATE tsm_fuzz_support ${ARGN})
  set(seeds)
  foreach(line ${seed_lines})
    string(REGEX MATCH "^([a-z]+)[ \t]+(.*)$" _ "${line}")
    if(CMAKE_MATCH_1 STREQUAL name)
      file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_2})
      list(APPEND seeds ${found})
    endif()
  endforeach()
  add_test(NAME fuzz_${name}_replay
           COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${seeds})
  set_tests_properties(fuzz_${name}_replay PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       TIMEOUT 300)

  if(TSM_FUZZ)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:fuzz_${name}_harness>)
    target_link_libraries(fuzz_${name} PRIVATE tsm_fuzz_support ${ARGN})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

tsm_add_fuzzer(spec tsm::spec)
tsm_add_fuzzer(gains tsm::app)
tsm_add_fuzzer(checkpoint tsm::app)
tsm_add_fuzzer(cli tsm_cli)
tsm_add_fuzzer(options tsm_cli)
tsm_add_fuzzer(front tsm_cli)
