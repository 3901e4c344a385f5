# polyaudit's regression corpus in your own ctest run:
#
#   find_package(polyaudit CONFIG REQUIRED)  # or, from a source tree:
#   # list(APPEND CMAKE_MODULE_PATH /path/to/polyaudit/cmake) and include(PolyauditRegression)
#   polyaudit_add_regression(NAME mine-corpus CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus PLUGINS $<TARGET_FILE:mine>)
#
# The test runs `polyaudit replay CORPUS --plugin P...`: it fails (exit 1)
# when an answer of a plugin changed, naming each case, and when the corpus
# names a plugin that is not given. Optional: TEST KIND (for plugins without
# a descriptor), POLYAUDIT EXE (default: POLYAUDIT_EXECUTABLE, else the
# installed package's polyaudit::cli, else the polyaudit on the PATH). PLUGINS take polyaudit's --plugin syntax,
# PATH[:SYMBOL][=NAME], and generator expressions; PLUGIN_EXECS process plugins' commands (--plugin-exec,
# docs/protocol.md), e.g. PLUGIN_EXECS "node ${CMAKE_CURRENT_SOURCE_DIR}/mine.mjs".
function(polyaudit_add_regression)
  cmake_parse_arguments(PA "" "NAME;CORPUS;TEST;POLYAUDIT" "PLUGINS;PLUGIN_EXECS" ${ARGN})
  if(NOT PA_NAME OR NOT PA_CORPUS)
    message(FATAL_ERROR "polyaudit_add_regression: NAME and CORPUS are required")
  endif()
  if(NOT PA_POLYAUDIT)
    if(POLYAUDIT_EXECUTABLE)
      set(PA_POLYAUDIT "${POLYAUDIT_EXECUTABLE}")
    elseif(TARGET polyaudit::cli)  # from find_package(polyaudit)
      set(PA_POLYAUDIT "$<TARGET_FILE:polyaudit::cli>")
    else()
      find_program(PA_POLYAUDIT polyaudit REQUIRED)
    endif()
  endif()
  set(args replay "${PA_CORPUS}")
  foreach(plugin IN LISTS PA_PLUGINS)
    list(APPEND args --plugin "${plugin}")
  endforeach()
  foreach(command IN LISTS PA_PLUGIN_EXECS)
    list(APPEND args --plugin-exec "${command}")
  endforeach()
  if(PA_TEST)
    list(APPEND args --test "${PA_TEST}")
  endif()
  add_test(NAME ${PA_NAME} COMMAND "${PA_POLYAUDIT}" ${args})
endfunction()
