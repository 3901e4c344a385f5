# A user's project that audits its own inside tests with polyaudit and
# replays the witnesses in its own ctest run (see the README, "Auditing your
# own code"). With polyaudit installed it finds the package
# (-DCMAKE_PREFIX_PATH=/its/prefix when not in a standard place); otherwise
# it uses this source tree (or -DPOLYAUDIT_DIR=...) and
# -DPOLYAUDIT_EXECUTABLE=/path/to/build/polyaudit.
cmake_minimum_required(VERSION 3.16)
project(polyaudit_regression_example C)
enable_testing()

set(POLYAUDIT_DIR "" CACHE PATH "polyaudit's source tree (empty: the installed package, else this example's tree)")
option(MINE_CHANGED "build the changed edge test, whose replay fails" OFF)
if(NOT POLYAUDIT_DIR)
  find_package(polyaudit 0.1 CONFIG QUIET)
  if(NOT polyaudit_FOUND)
    set(POLYAUDIT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../..")
  endif()
endif()
if(POLYAUDIT_DIR)
  message(STATUS "polyaudit: the source tree ${POLYAUDIT_DIR}")
  add_library(polyaudit_plugin_abi INTERFACE)
  target_include_directories(polyaudit_plugin_abi INTERFACE "${POLYAUDIT_DIR}/include")
  add_library(polyaudit::plugin ALIAS polyaudit_plugin_abi)
  list(APPEND CMAKE_MODULE_PATH "${POLYAUDIT_DIR}/cmake")
  include(PolyauditRegression)
else()
  message(STATUS "polyaudit: the installed package in ${polyaudit_DIR}")
endif()

# The code under test: one library, two functions, a descriptor table
add_library(mine MODULE mine.c)
set_target_properties(mine PROPERTIES PREFIX "lib")
target_link_libraries(mine PRIVATE polyaudit::plugin)
if(MINE_CHANGED)
  target_compile_definitions(mine PRIVATE MINE_CHANGED)
endif()

# The line that adds the corpus to this project's ctest run
polyaudit_add_regression(NAME mine-corpus CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus" PLUGINS $<TARGET_FILE:mine>)
