# The figures quoted in README.md and doc/ against what the code prints
# (issue: documentation that cannot drift). doc/cases/regenerate.sh runs
# the short cases (prm/default.prm, prm/plate_impact.prm with and without
# its DE faces and at 4 times the penalty, prm/plate_impact_elastic.prm;
# about 2 min on one core) into ${WORK}/runs and prints their figures,
# and those of the tests' expected outputs, as "key = value" lines;
# tests/check_quoted_figures.py then checks every line of
# doc/quoted_figures.txt: its text is in its document, and the figure in
# it agrees with the value to the digits it shows (or within the line's
# bound). Long runs and run times are compared with the values the
# manifest records, and must say their date.
# Arguments: -DPLYFRAC=<binary> -DPYTHON=<python3> -DSOURCE=<source dir>
#            -DWORK=<folder> [-DDOCS=<folder with README.md and doc/,
#            default SOURCE>].
if(NOT DOCS)
  set(DOCS ${SOURCE})
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHON=${PYTHON}
          bash ${SOURCE}/doc/cases/regenerate.sh ${PLYFRAC} ${WORK}/runs
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE _rc
  OUTPUT_FILE ${WORK}/figures.txt ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "doc/cases/regenerate.sh exited with ${_rc}:\n${_err}")
endif()
message(STATUS "doc/cases/regenerate.sh: ${WORK}/figures.txt")

execute_process(
  COMMAND ${PYTHON} ${SOURCE}/tests/check_quoted_figures.py
          --figures ${WORK}/figures.txt --docs ${DOCS}
          --manifest ${DOCS}/doc/quoted_figures.txt
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message(STATUS "\n${_out}${_err}")
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "a figure of README.md or doc/ does not match what the "
    "code prints, or its text is gone (the FAIL lines above; "
    "doc/quoted_figures.txt)")
endif()
