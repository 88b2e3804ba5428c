# Test suite: deal.II's test machinery. Each folder is a ctest label:
#   unit        - programs that check one layer against closed forms
#   application - runs of the plyfrac executable or of whole simulations
#   mpi         - the same on 2 ranks (files named *.mpirun=2.output)
set(TEST_LIBRARIES plyfrac_lib)
set(TEST_TARGET plyfrac)
set(TEST_TIME_LIMIT 900)
set(_plyfrac_test_env
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1")
# Checks that take minutes each (or two cores for minutes) carry the label
# 'long': the README's test command skips them (ctest -LE long), ctest -L
# long runs them. Each has a shorter relative in the default run: mmb by
# enf and load_point, the 2-rank finite-kinematics runs by their 1-rank
# versions, dcb_hanging by mpi/dcb_refinement.
set(PLYFRAC_LONG_TESTS
  application/mmb
  application/dcb_hanging
  mpi/finite_dcb.mpirun=2
  mpi/finite_kinematics.mpirun=2)
# deal.II 9.4's test macro sets the property LABEL, which ctest -L does not
# read: each test gets LABELS here, its folder and 'long' if listed.
function(plyfrac_label_tests)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test ${_tests})
    string(REGEX REPLACE "/.*" "" _labels "${_test}")
    foreach(_long ${PLYFRAC_LONG_TESTS})
      string(FIND "${_test}" "${_long}." _at)
      if(_at EQUAL 0)
        list(APPEND _labels long)
      endif()
    endforeach()
    set_tests_properties(${_test} PROPERTIES LABELS "${_labels}")
  endforeach()
endfunction()

foreach(_category unit application mpi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_category})
    add_subdirectory(${_category})
  endif()
endforeach()

# Layer check: no file includes a header of a higher layer (doc/architecture.md).
add_test(NAME unit/layers
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(unit/layers PROPERTIES LABELS unit)

# Every shipped example runs its first two steps (tests/run_prm_example.cmake).
file(GLOB _plyfrac_examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/prm/*.prm)
foreach(_prm ${_plyfrac_examples})
  get_filename_component(_name ${_prm} NAME_WE)
  add_test(NAME prm/${_name}
    COMMAND ${CMAKE_COMMAND} -DPLYFRAC=$<TARGET_FILE:plyfrac> -DPRM=${_prm}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/prm_examples/${_name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_prm_example.cmake)
  set_tests_properties(prm/${_name} PROPERTIES LABELS application
    ENVIRONMENT "${_plyfrac_test_env}")
endforeach()

# Output directories: rerun cleanup and the lock (tests/output_directory.cmake).
add_test(NAME application/output_directory
  COMMAND ${CMAKE_COMMAND} -DPLYFRAC=$<TARGET_FILE:plyfrac>
          -DPRM=${CMAKE_SOURCE_DIR}/prm/default.prm
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output_directory
          -DMPIEXEC=${DEAL_II_MPIEXEC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/output_directory.cmake)
set_tests_properties(application/output_directory PROPERTIES LABELS application
  ENVIRONMENT "${_plyfrac_test_env}" TIMEOUT 300)

# Checkpoint and restart of an explicit run with cracks, delamination and
# contact, on 1 and 2 ranks, after SIGTERM and SIGKILL
# (tests/checkpoint_restart.py).
add_test(NAME application/checkpoint_restart
  COMMAND ${PLYFRAC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_restart.py
          $<TARGET_FILE:plyfrac> ${DEAL_II_MPIEXEC}
          ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_restart)
set_tests_properties(application/checkpoint_restart PROPERTIES
  LABELS application ENVIRONMENT "${_plyfrac_test_env}" TIMEOUT 600)

# plyfrac-plot on two short cases (tests/plot.cmake).
add_test(NAME application/plot
  COMMAND ${CMAKE_COMMAND} -DPLYFRAC=$<TARGET_FILE:plyfrac>
          -DPLOT=${CMAKE_BINARY_DIR}/plyfrac-plot -DPYTHON=${PLYFRAC_PYTHON}
          -DSOURCE=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plot.cmake)
set_tests_properties(application/plot PROPERTIES LABELS application
  ENVIRONMENT "${_plyfrac_test_env}" TIMEOUT 300 SKIP_RETURN_CODE 77)

# plyfrac-pictures on two short cases (tests/pictures.cmake); skipped
# without pvpython.
add_test(NAME application/pictures
  COMMAND ${CMAKE_COMMAND} -DPLYFRAC=$<TARGET_FILE:plyfrac>
          -DPICTURES=${CMAKE_BINARY_DIR}/plyfrac-pictures
          -DPYTHON=${PLYFRAC_PYTHON} -DSOURCE=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pictures
          -P ${CMAKE_CURRENT_SOURCE_DIR}/pictures.cmake)
set_tests_properties(application/pictures PROPERTIES LABELS application
  ENVIRONMENT "${_plyfrac_test_env}" TIMEOUT 300 SKIP_RETURN_CODE 77)

# summary.json against statistics.csv (tests/summary.cmake).
add_test(NAME application/summary_json
  COMMAND ${CMAKE_COMMAND} -DPLYFRAC=$<TARGET_FILE:plyfrac>
          -DPYTHON=${PLYFRAC_PYTHON} -DSOURCE=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/summary_json
          -DMPIEXEC=${DEAL_II_MPIEXEC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/summary.cmake)
set_tests_properties(application/summary_json PROPERTIES LABELS application
  ENVIRONMENT "${_plyfrac_test_env}" TIMEOUT 300)

# The figures quoted in README.md and doc/ against what the code prints
# (tests/quoted_figures.cmake, doc/quoted_figures.txt).
add_test(NAME application/quoted_figures
  COMMAND ${CMAKE_COMMAND} -DPLYFRAC=$<TARGET_FILE:plyfrac>
          -DPYTHON=${PLYFRAC_PYTHON} -DSOURCE=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/quoted_figures
          -P ${CMAKE_CURRENT_SOURCE_DIR}/quoted_figures.cmake)
set_tests_properties(application/quoted_figures PROPERTIES LABELS application
  ENVIRONMENT "${_plyfrac_test_env}" TIMEOUT 600)
