# Command-line contract tests of waymark-cli (DESIGN.md §5): one CTest test per case of
# cli_test.py, run against fixtures in data/. `cli_test.py --list` prints every case.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

# Registers cli_test.py case `case` as the CTest test cli.<case>.
function(waymark_add_cli_test case)
  add_test(NAME cli.${case}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
            --cli $<TARGET_FILE:waymark-cli> --data ${CMAKE_CURRENT_SOURCE_DIR}/data ${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli;unit" TIMEOUT 120)
endfunction()

foreach(case IN ITEMS help learn.help scenario.help)
  waymark_add_cli_test(${case})
endforeach()

foreach(case IN ITEMS no_arguments unknown_command learn_missing_output
                      learn_output_without_value learn_unknown_option learn_no_scenario
                      scenario_missing_report scenario_unknown_subcommand
                      scenario_unknown_option sweep_bad_noise sweep_bad_seeds option_given_twice
                      sweep_lights_off_above_one sweep_option_on_run route_bad_gap_limit)
  waymark_add_cli_test(usage.${case})
endforeach()

# Fixtures data/bad/<name>.scenario.json (missing_scenario has none, on purpose).
foreach(name IN ITEMS syntax_error wrong_format wrong_version negative_wheel_base
                      unknown_tour_node bad_edge inline_bad_node missing_world missing_scenario)
  waymark_add_cli_test(bad.learn.${name})
  waymark_add_cli_test(bad.scenario.${name})
endforeach()

# A tiny world (two corridors, 26 m tour): about two seconds each.
waymark_add_cli_test(learn.tiny)
waymark_add_cli_test(scenario.run.tiny)
waymark_add_cli_test(scenario.sweep.tiny)

# correct, route convert and export on the tiny scenario's maps (each case learns it first).
foreach(case IN ITEMS malformed_inputs correct.help correct.tiny correct.method correct.manual_pairs correct.unknown_pair correct.repeated_pair
                      correct.same_record correct.damaged_map route.help route.convert.tiny
                      route.convert.bad_route_file route.convert.gap_warning
                      route.convert.gap_limit export.geojson export.needs_a_format)
  waymark_add_cli_test(${case})
endforeach()
foreach(kind IN ITEMS one_waypoint unknown_light unknown_instance foreign_instance does_not_move
                      other_robot_map)
  waymark_add_cli_test(route.convert.refused.${kind})
endforeach()

# The option parser itself (cli_args.hpp), linked to the CLI's library.
add_executable(cli_args_test cli_args_test.cpp)
target_link_libraries(cli_args_test PRIVATE waymark_cli_lib GTest::gtest_main waymark_warnings)
gtest_discover_tests(cli_args_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)
