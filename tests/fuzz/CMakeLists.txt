# The parsers' fuzz targets (README.md here). Built two ways:
# - with WAYMARK_FUZZ=ON (preset "fuzz", clang): libFuzzer executables; the test fuzz.<name>
#   runs a fixed number of inputs mutated from the committed corpus;
# - otherwise: the same targets linked with replay_main.cpp, which feeds them every file of
#   the corpus and of regressions/ once (test fuzz.<name>.replay), so the inputs of crashes
#   found and fixed stay regular tests in every build.
option(WAYMARK_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
set(WAYMARK_FUZZ_RUNS 5000 CACHE STRING "Mutated inputs per fuzz target in the fuzz tests")

set(WAYMARK_FUZZ_TARGETS frame_decoder messages world scenario robot_map user_map route
  mission marker_map marker_mission topo_map topo_mission project camera_yaml known_robots
  vda_order)

if(WAYMARK_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "WAYMARK_FUZZ needs clang (libFuzzer): use the preset 'fuzz'")
endif()

if(NOT WAYMARK_FUZZ)
  add_library(waymark_fuzz_replay STATIC replay_main.cpp)
  target_link_libraries(waymark_fuzz_replay PRIVATE waymark_warnings)
endif()

foreach(name IN LISTS WAYMARK_FUZZ_TARGETS)
  set(target ${name}_fuzz)
  add_executable(${target} ${name}_fuzz.cpp)
  target_link_libraries(${target} PRIVATE waymark_core waymark_warnings)
  target_compile_definitions(${target} PRIVATE WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # Inputs of findings fixed since (kept forever); a target without findings has none.
  set(regressions)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(WAYMARK_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the first directory (the build tree's), never into the sources.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${name})
    file(MAKE_DIRECTORY ${found})
    add_test(NAME fuzz.${name}
      COMMAND ${target} -runs=${WAYMARK_FUZZ_RUNS} -seed=1 -max_len=65536 -rss_limit_mb=2048 -timeout=30
        -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${found} ${corpus} ${regressions})
    # -timeout: an input slower than 30 s is a finding (a hang), kept as an artifact.
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    target_link_libraries(${target} PRIVATE waymark_fuzz_replay)
    add_test(NAME fuzz.${name}.replay COMMAND ${target} ${corpus} ${regressions})
    set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endforeach()

# The project reader lives in the studio's shell but is Qt-free.
target_sources(project_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/app/studio/project_file.cpp)
target_include_directories(project_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/app/studio)
