# A program that audits its own code through polyaudit's installed C++ API:
#   cmake -S examples/custom_audit -B build-custom -DCMAKE_PREFIX_PATH=/polyaudit/prefix
#   cmake --build build-custom && build-custom/custom_audit build-custom/libmine_halfspace.so
cmake_minimum_required(VERSION 3.16)
project(polyaudit_custom_audit_example C CXX)
find_package(polyaudit 0.1 CONFIG REQUIRED)

# The code under test, as a plugin (the C ABI of <polyaudit/plugin.h>)
add_library(mine_halfspace MODULE mine.c)
set_target_properties(mine_halfspace PROPERTIES PREFIX "lib")
target_link_libraries(mine_halfspace PRIVATE polyaudit::plugin)

# The program that audits it (<polyaudit/audit.h>)
add_executable(custom_audit custom_audit.cc)
target_link_libraries(custom_audit PRIVATE polyaudit::polyaudit)
