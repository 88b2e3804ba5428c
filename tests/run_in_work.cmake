# Helpers of the script tests (tests/plot.cmake, tests/pictures.cmake):
# run a command in ${WORK}, run a shipped prm file there, check PNGs.

# Run the command ${ARGN} in ${WORK}; stop the test, with its output, if
# it fails.
function(run _label)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK}
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${_label} exited with ${_rc}:\n${_out}\n${_err}")
  endif()
  message(STATUS "${_label}: ok")
endfunction()

# Run prm/${_case}.prm with ${PLYFRAC}, writing into ${WORK}/${_case}.
function(run_shipped_case _case)
  file(READ ${SOURCE}/prm/${_case}.prm _text)
  string(REGEX REPLACE "set Directory *= *[^\n]*" "set Directory = ${_case}"
    _text "${_text}")
  file(WRITE ${WORK}/${_case}.prm "${_text}")
  run("plyfrac ${_case}.prm" ${PLYFRAC} ${_case}.prm)
endfunction()

# tests/check_png.py on the PNGs ${ARGN} (paths in ${WORK}): each exactly
# @p _width x @p _height pixels and not blank; stop the test with @p _why
# otherwise.
function(check_pngs _width _height _why)
  execute_process(
    COMMAND ${PYTHON} ${SOURCE}/tests/check_png.py ${_width} ${_height} ${ARGN}
    WORKING_DIRECTORY ${WORK} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out
    ERROR_VARIABLE _err)
  message(STATUS "${_out}${_err}")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${_why}")
  endif()
endfunction()
