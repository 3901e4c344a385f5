cmake_minimum_required(VERSION 3.25)
project(polyaudit VERSION 0.1.0 LANGUAGES C CXX)
# Position-independent throughout: the stages also go into the shared API library
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (make tidy)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Floating-point model, pinned for the whole project:
#  - -ffp-contract=off: the implementations under test must round every
#    operation as written; contraction into FMA would change their answers.
#    Only the deliberate FMA lane (src/impl/lane_fma.cc) overrides this.
#  - -ffast-math (and its parts) is forbidden: it breaks exactness, and the
#    oracle translation units refuse to compile under __FAST_MATH__.
#  - CGAL's -frounding-math is added by CGAL::CGAL to the oracle and kept.
if(CMAKE_CXX_FLAGS MATCHES "fast-math|Ofast" OR CMAKE_CXX_FLAGS_RELEASE MATCHES "fast-math|Ofast")
  message(FATAL_ERROR "polyaudit must not be built with -ffast-math / -Ofast")
endif()
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wshadow)
# CI builds treat every warning as an error (make ... WERROR=ON).
option(POLYAUDIT_WERROR "warnings are errors" OFF)
if(POLYAUDIT_WERROR)
  add_compile_options(-Werror)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
if(NOT DEFINED POLYAUDIT_BUILD_TESTS OR POLYAUDIT_BUILD_TESTS)
  find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
endif()
find_library(GMPXX_LIB gmpxx REQUIRED)
find_library(GMP_LIB gmp REQUIRED)

# Record the build in every report: compiler, flags, lanes.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(POLYAUDIT_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} -ffp-contract=off")
configure_file(src/build_info.h.in ${CMAKE_BINARY_DIR}/generated/polyaudit/build_info.h @ONLY)

# Whole files in and out (the one reader and the one atomic writer).
add_library(pa_io STATIC src/io/text_file.cc)
target_include_directories(pa_io PUBLIC include src)
target_link_libraries(pa_io PUBLIC fmt::fmt)

# Stage 1: geometry and the case format (no CGAL).
add_library(pa_cases STATIC
  src/geom/answer.cc
  src/geom/contract.cc
  src/kinds/kind_table.cc
  src/cases/case.cc
  src/cases/hexfloat.cc
  src/cases/json_text.cc
  src/cases/case_reader.cc
  src/cases/case_layouts.cc
  src/cases/case_json.cc)
target_include_directories(pa_cases PUBLIC include src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(pa_cases PUBLIC pa_io fmt::fmt nlohmann_json::nlohmann_json)

# Stage 2: implementations under test, in float/double (strict) and double/FMA.
add_library(pa_impl STATIC
  src/impl/lane_strict.cc
  src/impl/lane_fma.cc
  src/impl/registry.cc)
target_link_libraries(pa_impl PUBLIC pa_cases)
set_source_files_properties(src/impl/lane_fma.cc PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=fast;-mfma")

# Stage 2: the exact oracles. CGAL is included only here, in src/oracle
# (cgal_oracle.cc, and predicates.cc for the filter test and the benchmark).
add_library(pa_oracle STATIC
  src/oracle/truth.cc
  src/oracle/cgal_oracle.cc
  src/oracle/lazy_truth.cc
  src/oracle/gmp_oracle.cc
  src/oracle/polyhedron_cgal.cc
  src/oracle/polyhedron_gmp.cc
  src/oracle/box_cgal.cc
  src/oracle/box_gmp.cc
  src/oracle/raymesh.cc
  src/oracle/predicates.cc)
target_link_libraries(pa_oracle PUBLIC pa_cases ${GMPXX_LIB} ${GMP_LIB})
target_link_libraries(pa_oracle PRIVATE CGAL::CGAL)

# Stage 1: degeneracy-targeted generators (no CGAL).
add_library(pa_generate STATIC
  src/generate/case_class.cc
  src/generate/shapes.cc
  src/generate/generators.cc
  src/generate/cells.cc
  src/generate/multipolygon.cc
  src/generate/polyhedra.cc
  src/generate/boxes.cc
  src/generate/ray_meshes.cc
  src/generate/uniform.cc
  src/generate/trivial.cc
  src/generate/byte_decoder.cc)
target_link_libraries(pa_generate PUBLIC pa_cases)

# Stage 2: users' implementations through the C plugin ABI, in child processes.
add_library(pa_plugin_host STATIC
  src/plugin_host/plugin_host.cc
  src/plugin_host/child.cc
  src/plugin_host/serve.cc
  src/plugin_host/wire.cc
  src/plugin_host/kind_calls.cc
  src/plugin_host/batch_calls.cc)
target_link_libraries(pa_plugin_host PUBLIC pa_impl pa_generate ${CMAKE_DL_LIBS})

# Stage 3: the comparator and the multi-answer checks (no CGAL).
add_library(pa_check STATIC
  src/check/compare.cc
  src/check/domain.cc
  src/check/judge.cc
  src/check/metamorphic.cc
  src/check/cells.cc
  src/check/bucket.cc)
target_link_libraries(pa_check PUBLIC pa_impl pa_oracle pa_generate)

# Stage 4: campaigns over threads.
add_library(pa_campaign STATIC
  src/campaign/campaign.cc
  src/campaign/buckets.cc
  src/campaign/checkpoint.cc
  src/campaign/token.cc)
target_link_libraries(pa_campaign PUBLIC pa_check)
find_package(Threads REQUIRED)
target_link_libraries(pa_campaign PUBLIC Threads::Threads)

# Stage 5: the minimizer.
add_library(pa_minimize STATIC
  src/minimize/minimize.cc
  src/minimize/witnesses.cc)
target_link_libraries(pa_minimize PUBLIC pa_campaign)

# Stage 6: logs, reports and pictures.
add_library(pa_report STATIC
  src/report/report.cc
  src/report/buckets.cc
  src/report/bugs.cc
  src/report/html.cc
  src/report/jsonl.cc
  src/report/merge.cc
  src/report/formats.cc
  src/report/grid.cc
  src/report/svg.cc
  src/report/finding_read.cc
  src/report/outputs.cc)
target_link_libraries(pa_report PUBLIC pa_campaign PNG::PNG)

# Stage 7: the regression corpus, and findings read back from any file.
add_library(pa_corpus STATIC
  src/corpus/corpus.cc
  src/corpus/finding_input.cc
  src/corpus/maintain.cc)
target_link_libraries(pa_corpus PUBLIC pa_report pa_minimize)

# The kind modules: each layout's functions of every stage, attached to the
# kind table's rows by register_builtin_kinds() (src/kinds/builtin.h).
add_library(pa_kinds STATIC
  src/kinds/builtin.cc
  src/kinds/polygon.cc
  src/kinds/multipolygon.cc
  src/kinds/ray.cc
  src/kinds/barycentric.cc
  src/kinds/affine.cc
  src/kinds/polyhedron.cc
  src/kinds/box.cc
  src/kinds/raymesh.cc)
target_link_libraries(pa_kinds PUBLIC pa_report pa_minimize pa_plugin_host)

# The whole run of audit and fuzz: every stage in order, within one budget.
add_library(pa_pipeline STATIC
  src/pipeline/plugins.cc
  src/pipeline/request.cc
  src/pipeline/run.cc
  src/pipeline/recorder.cc)
target_link_libraries(pa_pipeline PUBLIC pa_minimize pa_report pa_plugin_host pa_kinds)

# The command line, as a library so a custom audit binary can link it.
add_library(pa_cli STATIC
  src/cli/cli.cc
  src/cli/cmd_list.cc
  src/cli/cmd_eval.cc
  src/cli/cmd_audit.cc
  src/cli/campaign_cli.cc
  src/cli/cmd_minimize.cc
  src/cli/cmd_corpus.cc
  src/cli/cmd_show.cc
  src/cli/cmd_serve_plugin.cc
  src/cli/plugin_flags.cc
  src/cli/cmd_grid.cc
  src/cli/cmd_merge.cc)
target_include_directories(pa_cli PUBLIC src/cli)
target_link_libraries(pa_cli PUBLIC pa_corpus pa_pipeline CLI11::CLI11)

add_executable(polyaudit src/cli/main.cc)
target_link_libraries(polyaudit PRIVATE pa_cli)

# The C++ API (include/polyaudit/audit.h): one shared library with every
# stage inside and only the API exported. It serves plugin calls through the
# polyaudit executable, whose path its users get as POLYAUDIT_EXECUTABLE_PATH.
add_library(polyaudit_api SHARED src/pipeline/audit.cc)
target_link_libraries(polyaudit_api PRIVATE pa_pipeline)
target_link_options(polyaudit_api PRIVATE -Wl,--exclude-libs,ALL)
target_compile_features(polyaudit_api INTERFACE cxx_std_17)
target_include_directories(polyaudit_api INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
target_compile_definitions(polyaudit_api INTERFACE
  $<BUILD_INTERFACE:POLYAUDIT_EXECUTABLE_PATH="$<TARGET_FILE:polyaudit>">
  $<INSTALL_INTERFACE:POLYAUDIT_EXECUTABLE_PATH="$<INSTALL_PREFIX>/bin/polyaudit">)
set_target_properties(polyaudit_api PROPERTIES OUTPUT_NAME polyaudit EXPORT_NAME polyaudit CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON VERSION ${PROJECT_VERSION})
add_library(polyaudit::polyaudit ALIAS polyaudit_api)

# Example plugins (the C ABI of include/polyaudit/plugin.h) and a custom audit binary
foreach(example point_crossing ray_moller bary_cramer multipolygon)
  add_library(example_${example} MODULE examples/plugins/${example}.c)
  set_target_properties(example_${example} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  target_link_libraries(example_${example} PRIVATE m)
  target_include_directories(example_${example} PRIVATE include)
endforeach()
# A real library as a plugin: Embree 3's ray/triangle test, where Debian's libembree-dev is installed
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  add_library(example_embree_ray MODULE examples/plugins/embree_ray.c)
  set_target_properties(example_embree_ray PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  target_include_directories(example_embree_ray PRIVATE include)
  target_link_libraries(example_embree_ray PRIVATE embree m)
endif()
# The README's worked example (examples/regression builds it with its own CMake too)
add_library(example_mine MODULE examples/regression/mine.c)
set_target_properties(example_mine PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
target_include_directories(example_mine PRIVATE include)
add_executable(custom_audit examples/custom_audit/custom_audit.cc)
set_target_properties(custom_audit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
target_link_libraries(custom_audit PRIVATE polyaudit::polyaudit)
add_library(example_custom_audit_mine MODULE examples/custom_audit/mine.c)
set_target_properties(example_custom_audit_mine PROPERTIES PREFIX "lib" OUTPUT_NAME mine_halfspace
                                                           LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
target_link_libraries(example_custom_audit_mine PRIVATE polyaudit::plugin)

add_subdirectory(fuzz)

option(POLYAUDIT_BUILD_TESTS "build the test suite" ON)
if(POLYAUDIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installed, as the CMake package `polyaudit` (find_package(polyaudit CONFIG)):
# the command (polyaudit::cli), the plugin ABI header (polyaudit::plugin,
# an interface target a plugin links for its include directory), and the
# helper that adds a corpus to a user's own ctest run (polyaudit_add_regression).
add_library(polyaudit_plugin_abi INTERFACE)
target_include_directories(polyaudit_plugin_abi INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                          $<INSTALL_INTERFACE:include>)
set_target_properties(polyaudit_plugin_abi PROPERTIES EXPORT_NAME plugin)
add_library(polyaudit::plugin ALIAS polyaudit_plugin_abi)
set_target_properties(polyaudit PROPERTIES EXPORT_NAME cli)
install(TARGETS polyaudit polyaudit_plugin_abi polyaudit_api EXPORT polyauditTargets RUNTIME DESTINATION bin
        LIBRARY DESTINATION lib)
install(FILES include/polyaudit/plugin.h include/polyaudit/audit.h DESTINATION include/polyaudit)
install(EXPORT polyauditTargets NAMESPACE polyaudit:: DESTINATION lib/cmake/polyaudit)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/polyauditConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES cmake/polyauditConfig.cmake ${CMAKE_BINARY_DIR}/polyauditConfigVersion.cmake
              cmake/PolyauditRegression.cmake DESTINATION lib/cmake/polyaudit)
