# One Boost.Test binary; ctest runs it once per suite.
add_executable(polyaudit_tests
  main_test.cc
  oracle/oracle_agreement_test.cc
  fuzz/generators_test.cc
  cases/case_json_test.cc
  oracle/oracle_hand_test.cc
  impl/lecture_impl_test.cc
  check/compare_test.cc
  campaign/campaign_test.cc
  corpus/corpus_regression_test.cc
  corpus/corpus_test.cc
  minimize/minimize_test.cc)
target_link_libraries(polyaudit_tests PRIVATE pa_corpus Boost::unit_test_framework)
target_include_directories(polyaudit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(polyaudit_tests PRIVATE
  POLYAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(suite cases impl oracle fuzz check campaign minimizer corpus_files corpus)
  add_test(NAME ${suite} COMMAND polyaudit_tests --run_test=${suite} --log_level=message)
endforeach()

# End-to-end: the binary's exit codes, messages and files
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:polyaudit>)
