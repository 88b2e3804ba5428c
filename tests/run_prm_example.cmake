# One shipped example (prm/*.prm) run for its first two steps
# (`plyfrac --steps 2`), so that an example cannot rot: the run exits 0;
# it writes one statistics.csv whose rows all have as many fields as its
# header, the last row at step 2 (or 1, a case of one step); and a .pvd
# beside it.
# Arguments: -DPLYFRAC=<binary> -DPRM=<file> -DWORK=<folder>.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${PLYFRAC} --steps 2 ${PRM}
  WORKING_DIRECTORY ${WORK}
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "plyfrac --steps 2 ${PRM} exited with ${_rc}:\n${_out}\n${_err}")
endif()
file(GLOB_RECURSE _csv ${WORK}/statistics.csv)
list(LENGTH _csv _n)
if(NOT _n EQUAL 1)
  message(FATAL_ERROR "${PRM}: ${_n} statistics.csv files under ${WORK}, expected 1")
endif()
file(STRINGS ${_csv} _rows)
list(LENGTH _rows _n_rows)
if(_n_rows LESS 3)
  message(FATAL_ERROR "${PRM}: statistics.csv has ${_n_rows} lines, expected the header and steps 0 to 1 or 2")
endif()
list(GET _rows 0 _header)
string(REGEX MATCHALL "," _commas "${_header}")
list(LENGTH _commas _n_fields)
foreach(_row ${_rows})
  string(REGEX MATCHALL "," _c "${_row}")
  list(LENGTH _c _n_c)
  if(NOT _n_c EQUAL _n_fields)
    message(FATAL_ERROR "${PRM}: a statistics row has ${_n_c} commas, the header ${_n_fields}: ${_row}")
  endif()
endforeach()
list(GET _rows -1 _last)
if(NOT _last MATCHES "^[12],")
  message(FATAL_ERROR "${PRM}: the last statistics row is not step 1 (a one-step case) or 2: ${_last}")
endif()
get_filename_component(_dir ${_csv} DIRECTORY)
file(GLOB _pvd ${_dir}/*.pvd)
if(NOT _pvd)
  message(FATAL_ERROR "${PRM}: no .pvd in ${_dir}")
endif()
message(STATUS "${PRM}: ran 2 steps, ${_n_rows} statistics lines of ${_n_fields} + 1 fields, ${_pvd}")
