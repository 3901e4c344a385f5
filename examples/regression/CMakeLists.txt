# A user's project that audits its own inside tests with polyaudit and
# replays the witnesses in its own ctest run (see the README, "Auditing your
# own code"). Configure with -DPOLYAUDIT_EXECUTABLE=/path/to/polyaudit.
cmake_minimum_required(VERSION 3.16)
project(polyaudit_regression_example C)
enable_testing()

set(POLYAUDIT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "polyaudit's source tree or install prefix")
option(MINE_CHANGED "build the changed edge test, whose replay fails" OFF)

# The code under test: one library, two functions, a descriptor table
add_library(mine MODULE mine.c)
set_target_properties(mine PROPERTIES PREFIX "lib")
target_include_directories(mine PRIVATE "${POLYAUDIT_DIR}/include")
if(MINE_CHANGED)
  target_compile_definitions(mine PRIVATE MINE_CHANGED)
endif()

# The three lines that add the corpus to this project's ctest run
list(APPEND CMAKE_MODULE_PATH "${POLYAUDIT_DIR}/cmake" "${POLYAUDIT_DIR}/lib/cmake/polyaudit")
include(PolyauditRegression)
polyaudit_add_regression(NAME mine-corpus CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus" PLUGINS $<TARGET_FILE:mine>)
