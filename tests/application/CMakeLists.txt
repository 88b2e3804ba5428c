# The shipped prm files some tests run (application/mmb).
add_compile_definitions(PLYFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
deal_ii_pickup_tests()
# Open MPI refuses to start as root unless told it may (CI runs as root).
get_property(_tests DIRECTORY PROPERTY TESTS)
if(_tests)
  set_tests_properties(${_tests} PROPERTIES ENVIRONMENT "${_plyfrac_test_env}")
endif()
plyfrac_label_tests()
