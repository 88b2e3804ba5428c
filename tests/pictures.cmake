# plyfrac-pictures (issue 23, item 2) on two short cases, as a user would
# run it: the quarter-plate impact (prm/plate_impact.prm, 3-D, DE region,
# delaminates and opens crack faces) and the static default cantilever
# (prm/default.prm, 2-D, no interfaces). Each picture must exist, be
# 800 x 600 pixels and not be blank (tests/check_png.py); the cantilever
# gets no interface pictures; a folder that is no run is refused with one
# line and a non-zero exit. Without pvpython (Debian: python3-paraview),
# or without a display and xvfb-run (Debian: xvfb), the test is skipped
# (exit code 77, SKIP_RETURN_CODE).
# Arguments: -DPLYFRAC=<binary> -DPICTURES=<plyfrac-pictures>
#            -DPYTHON=<python3> -DSOURCE=<source dir> -DWORK=<folder>.
find_program(_pvpython pvpython)
find_program(_xvfb_run xvfb-run)
if(NOT _pvpython OR (NOT DEFINED ENV{DISPLAY} AND NOT _xvfb_run))
  message(STATUS "SKIPPED: no pvpython (Debian: python3-paraview), or no "
                 "display and no xvfb-run (Debian: xvfb)")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${SOURCE}/tests/run_in_work.cmake)

foreach(_case default plate_impact)
  run_shipped_case(${_case})
  run("plyfrac-pictures ${_case}" ${PICTURES} ${_case})
endforeach()

set(_pngs default/deformed.png default/plies.png)
foreach(_png deformed plies interface_damage crack_faces)
  list(APPEND _pngs plate_impact/${_png}.png)
endforeach()
check_pngs(800 600 "a picture is missing, of the wrong size or blank" ${_pngs})
foreach(_png interface_damage crack_faces)
  if(EXISTS ${WORK}/default/${_png}.png)
    message(FATAL_ERROR "default: ${_png}.png of a run without interfaces")
  endif()
endforeach()

# Not a run folder.
execute_process(COMMAND ${PICTURES} ${WORK}/no_such_folder
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
string(STRIP "${_err}" _err)
if(_rc EQUAL 0 OR NOT _err MATCHES "plyfrac-pictures: error: .*does not exist")
  message(FATAL_ERROR "a folder that is no run: exit ${_rc}, '${_err}'")
endif()
message(STATUS "a folder that is no run: exit ${_rc}, ${_err}")
