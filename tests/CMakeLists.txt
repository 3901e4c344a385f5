add_executable(polyaudit_tests
  main_test.cc)
target_link_libraries(polyaudit_tests PRIVATE pa_oracle pa_impl Boost::unit_test_framework)
