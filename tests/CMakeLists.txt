# One Boost.Test binary; ctest runs it once per suite.
add_executable(polyaudit_tests
  main_test.cc
  oracle/oracle_agreement_test.cc
  oracle/lazy_truth_test.cc
  generate/generators_test.cc
  generate/byte_decoder_test.cc
  generate/streams_test.cc
  cases/case_json_test.cc
  oracle/oracle_hand_test.cc
  oracle/affine_theorem_test.cc
  oracle/static_filter_test.cc
  impl/lecture_impl_test.cc
  check/compare_test.cc
  check/contract_test.cc
  check/cells_test.cc
  check/domain_sweep_test.cc
  check/judge_test.cc
  check/bucket_test.cc
  check/box_padding_test.cc
  campaign/campaign_test.cc
  corpus/corpus_regression_test.cc
  corpus/corpus_test.cc
  minimize/minimize_test.cc
  report/formats_test.cc
  report/bugs_test.cc
  report/merge_test.cc
  report/grid_test.cc
  pipeline/recorder_test.cc
  pipeline/audit_test.cc
  # the C++ API's one source: in the shared library, its own copy of every stage
  ${PROJECT_SOURCE_DIR}/src/pipeline/audit.cc
  plugin_host/child_test.cc)
# The header-only ("included") Boost.Test: linking the shared library as well would
# give two copies of its statics (a double free at exit, seen under ASan).
function(polyaudit_test_binary target)
  target_link_libraries(${target} PRIVATE pa_corpus pa_kinds Boost::headers)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE POLYAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
polyaudit_test_binary(polyaudit_tests)
# The judge's test on plugins: the plugin host serves them through polyaudit
target_link_libraries(polyaudit_tests PRIVATE pa_pipeline)
target_compile_definitions(polyaudit_tests PRIVATE POLYAUDIT_EXE="$<TARGET_FILE:polyaudit>"
                                                   POLYAUDIT_TEST_PLUGINS="$<TARGET_FILE:test_contracts>")
add_dependencies(polyaudit_tests polyaudit test_contracts)

# The threaded suites alone (campaign, minimizer), for the ThreadSanitizer
# build of `make test-tsan`: it need not compile every other suite.
add_executable(polyaudit_thread_tests EXCLUDE_FROM_ALL
  main_test.cc corpus/corpus_regression_test.cc campaign/campaign_test.cc minimize/minimize_test.cc)
polyaudit_test_binary(polyaudit_thread_tests)

# A dummy kind added to the table (tests/kinds/): a binary of its own, so
# that the kind it adds stays out of every other suite
add_executable(polyaudit_kind_tests kinds/dummy_kind_test.cc)
polyaudit_test_binary(polyaudit_kind_tests)
add_test(NAME kinds COMMAND polyaudit_kind_tests --log_level=message)

foreach(suite cases impl oracle generators check campaign minimizer corpus_files corpus report_formats grid pipeline plugin_host)
  add_test(NAME ${suite} COMMAND polyaudit_tests --run_test=${suite} --log_level=message)
endforeach()

# Plugins that crash, hang or answer out of range, for the isolation tests
add_library(test_misbehaving MODULE plugins/misbehaving.c)
set_target_properties(test_misbehaving PROPERTIES PREFIX "lib")
# A test plugin: the module lib<NAME>.so of these sources, with polyaudit's
# plugin header, linked with the libraries after LIBS
function(add_test_plugin name)
  cmake_parse_arguments(P "" "" "LIBS" ${ARGN})
  add_library(${name} MODULE ${P_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES PREFIX "lib")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE ${P_LIBS})
endfunction()

# Plugins with descriptors and a table (ABI version 2)
add_test_plugin(test_contracts plugins/contracts.c plugins/cells.c plugins/planted.c
                ${PROJECT_SOURCE_DIR}/examples/plugins/ray_moller.c ${PROJECT_SOURCE_DIR}/examples/plugins/point_crossing.c
                LIBS m)
# Exact controls (GMP), some slow or with one deliberate bug, for the trust tests
add_test_plugin(test_exact plugins/exact.c LIBS gmp m)
# Point-in-polyhedron plugins (GMP): exact controls, a planted bug, a nondeterministic answer
add_test_plugin(test_mesh plugins/mesh.c LIBS gmp)
# Ray-box plugins (GMP): exact controls, a conservative one, planted bugs
add_test_plugin(test_box plugins/box.c LIBS gmp m)
# Ray-mesh plugins (GMP): exact controls, the last-hit-wins bug
add_test_plugin(test_raymesh plugins/raymesh.c LIBS gmp)
# Batch forms (SYMBOL_batch): the same code scalar and batched, and a batch that aborts
add_test_plugin(test_batch plugins/batch.c LIBS m)

# Hostile plugins and a hostile name (tests/hostile/): the box, the outputs, the escapes
add_library(test_hostile MODULE hostile/hostile.c ${PROJECT_SOURCE_DIR}/examples/plugins/point_crossing.c)
add_library(test_hangs_on_load MODULE hostile/hangs_on_load.c)
set_target_properties(test_hostile test_hangs_on_load PROPERTIES PREFIX "lib")
target_include_directories(test_hostile PRIVATE ${PROJECT_SOURCE_DIR}/include)
add_executable(hostile_report hostile/hostile_report.cc)
target_link_libraries(hostile_report PRIVATE pa_cli)

# End-to-end: the binary's exit codes, messages and files
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:polyaudit>)
add_test(NAME batch_plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch_plugin_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_batch>)
add_test(NAME plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plugin_test.sh $<TARGET_FILE:polyaudit>
         ${CMAKE_BINARY_DIR}/examples $<TARGET_FILE:test_misbehaving> $<TARGET_FILE:custom_audit>
         $<TARGET_FILE:test_contracts>)
add_test(NAME fuzz_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fuzz_replay_test.sh $<TARGET_FILE:polyaudit>
         ${CMAKE_BINARY_DIR}/fuzz ${PROJECT_SOURCE_DIR}/tests/corpus)
add_test(NAME trust COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/trust_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_exact> ${CMAKE_BINARY_DIR}/examples)
add_test(NAME hostile_box COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile/box_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_hostile> $<TARGET_FILE:test_hangs_on_load> $<TARGET_FILE:hostile_report>)
add_test(NAME token COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/token_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_exact>)
add_test(NAME mesh_plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh_plugin_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_mesh>)
add_test(NAME box_plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/box_plugin_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_box> $<TARGET_FILE:test_mesh>)
add_test(NAME raymesh_plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/raymesh_plugin_test.sh
         $<TARGET_FILE:polyaudit> $<TARGET_FILE:test_raymesh>)
if(TARGET example_embree_ray)
  add_test(NAME embree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/embree_test.sh $<TARGET_FILE:polyaudit>
           $<TARGET_FILE:example_embree_ray>)
endif()
add_test(NAME hostile COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_test.sh $<TARGET_FILE:polyaudit>)
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py)
add_test(NAME schemas COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/schema_test.sh $<TARGET_FILE:polyaudit>
         ${CMAKE_BINARY_DIR}/examples ${PROJECT_SOURCE_DIR}/tests/corpus)
add_test(NAME regression_helper COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/regression_helper_test.sh $<TARGET_FILE:polyaudit>
         ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME durability COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/durability_test.sh $<TARGET_FILE:polyaudit>)
add_test(NAME html_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/html_browser_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_contracts>)
add_test(NAME buckets COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/buckets_test.sh $<TARGET_FILE:polyaudit>
         $<TARGET_FILE:test_contracts> ${CMAKE_BINARY_DIR}/examples ${PROJECT_SOURCE_DIR})

# The benchmark (make bench): built on request only. Speed is measured here,
# as ratios within one run, never asserted in a test.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(polyaudit_bench EXCLUDE_FROM_ALL bench/bench.cc bench/scale.cc)
  target_link_libraries(polyaudit_bench PRIVATE pa_pipeline benchmark::benchmark)
  target_compile_definitions(polyaudit_bench PRIVATE POLYAUDIT_EXE="$<TARGET_FILE:polyaudit>"
                             POLYAUDIT_PLUGIN_DIR="${CMAKE_BINARY_DIR}/examples"
                             POLYAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(polyaudit_bench polyaudit example_point_crossing)
  set_target_properties(polyaudit_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
# Process plugins (docs/protocol.md): the Python and Node.js adapters, real libraries, hostile children
add_test(NAME exec_plugins COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/exec_plugin_test.sh $<TARGET_FILE:polyaudit>
         ${PROJECT_SOURCE_DIR})
