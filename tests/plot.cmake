# plyfrac-plot (issue 23, item 1) on the outputs of two short cases, run
# as a user would: the static default case (prm/default.prm) and the
# quarter-plate impact (prm/plate_impact.prm, 260 explicit steps, which
# delaminates and cracks). Each PNG the script writes must exist, be
# 700 x 500 pixels and not be blank (tests/check_png.py: grey-level
# spread and a share of coloured pixels). A folder without statistics.csv
# is refused with one line and a non-zero exit.
# Without matplotlib the test is skipped (exit code 77, SKIP_RETURN_CODE).
# Arguments: -DPLYFRAC=<binary> -DPLOT=<plyfrac-plot> -DPYTHON=<python3>
#            -DSOURCE=<source dir> -DWORK=<folder>.
execute_process(COMMAND ${PYTHON} -c "import matplotlib"
  RESULT_VARIABLE _has_matplotlib OUTPUT_QUIET ERROR_QUIET)
if(NOT _has_matplotlib EQUAL 0)
  message(STATUS "SKIPPED: ${PYTHON} has no matplotlib (Debian: python3-matplotlib)")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${SOURCE}/tests/run_in_work.cmake)


foreach(_case default plate_impact)
  run_shipped_case(${_case})
endforeach()
run("plyfrac-plot default" ${PLOT} default)
run("plyfrac-plot plate_impact --mirror" ${PLOT} plate_impact --mirror)

set(_pngs)
foreach(_png load_displacement energies)
  list(APPEND _pngs default/${_png}.png)
endforeach()
# An elastic run has no damage: no areas.png.
if(EXISTS ${WORK}/default/areas.png)
  message(FATAL_ERROR "default: areas.png of an undamaged run")
endif()
foreach(_png load_displacement energies areas cscan fracture_map)
  list(APPEND _pngs plate_impact/${_png}.png)
endforeach()
check_pngs(700 500 "a plot is missing, of the wrong size or blank" ${_pngs})

# Output/Plots = true: plyfrac runs plyfrac-plot itself at the end.
file(READ ${SOURCE}/prm/plate_impact_elastic.prm _text)
string(REGEX REPLACE "set Directory *= *[^\n]*"
  "set Directory = elastic\n  set Plots = true" _text "${_text}")
file(WRITE ${WORK}/elastic.prm "${_text}")
run("plyfrac elastic.prm with Output/Plots = true" ${PLYFRAC} elastic.prm)
check_pngs(700 500 "Output/Plots = true: the plots are missing or blank"
  elastic/load_displacement.png elastic/energies.png)

# Not a run folder.
execute_process(COMMAND ${PLOT} ${WORK}/no_such_folder
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
string(STRIP "${_err}" _err)
if(_rc EQUAL 0 OR NOT _err MATCHES "^plyfrac-plot: error: no statistics.csv")
  message(FATAL_ERROR "a folder without statistics.csv: exit ${_rc}, '${_err}'")
endif()
message(STATUS "a folder without statistics.csv: exit ${_rc}, ${_err}")
