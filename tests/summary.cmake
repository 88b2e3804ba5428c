# summary.json (issue 23, item 3): every run writes the summary of the
# terminal as JSON into its output folder, and tests/check_summary.py reads
# it back against statistics.csv: a completed static run (prm/default.prm),
# an explicit run stopped by --steps 20 (prm/plate_impact_elastic.prm), and
# the same explicit run failing on 2 MPI ranks (a time step far above the
# stable one, allowed: the energy-growth stop) with its reason.
# Arguments: -DPLYFRAC=<binary> -DPYTHON=<python3> -DSOURCE=<source dir>
#            -DWORK=<folder> -DMPIEXEC=<mpiexec>.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(case_file _name _prm _extra)
  file(READ ${SOURCE}/prm/${_prm}.prm _text)
  string(REGEX REPLACE "set Directory *= *[^\n]*" "set Directory = ${_name}"
    _text "${_text}")
  file(WRITE ${WORK}/${_name}.prm "${_text}${_extra}")
endfunction()

function(check _name _status _expected_rc)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK}
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL _expected_rc)
    message(FATAL_ERROR "${_name}: exit ${_rc}, expected ${_expected_rc}:\n${_out}\n${_err}")
  endif()
  execute_process(COMMAND ${PYTHON} ${SOURCE}/tests/check_summary.py
      ${WORK}/${_name} ${_status}
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  message(STATUS "${_name}:\n${_out}${_err}")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${_name}: summary.json does not match statistics.csv")
  endif()
endfunction()

case_file(static default "")
check(static completed 0 ${PLYFRAC} static.prm)
case_file(explicit plate_impact_elastic "")
check(explicit "stopped at the step limit" 0 ${PLYFRAC} --steps 20 explicit.prm)
case_file(failing plate_impact_elastic
  "subsection Solver\n  subsection Explicit\n    set Time step = 2e-7\n    set Allow unstable time step = true\n  end\nend\n")
check(failing failed 2 ${MPIEXEC} -np 2 ${PLYFRAC} failing.prm)
