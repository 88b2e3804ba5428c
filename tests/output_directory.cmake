# Output directories (issue 22, item 3), run as a user would from a shell
# with the plyfrac executable and prm/default.prm (2 steps):
#  1. a rerun removes the files of the earlier run of its Base name (a
#     stale solution_9999.0.vtu, solution_9999.pvtu, solution_fracture_9999.csv)
#     and keeps every other file (notes.txt, other_0000.vtu, a sub-folder);
#  2. a run into a directory whose lock another process holds (flock(1) on
#     DIR/.plyfrac.lock, as a running plyfrac does) exits non-zero with one
#     line naming Output/Directory and "in use", and writes nothing there;
#     the same on 2 MPI ranks (no hang: the test's time limit);
#  3. once the lock is free the run goes ahead;
#  4. on 2 ranks, an output directory that cannot be made (/proc/...) or is
#     a file, and a 3-D model of 2e10 cells: a non-zero exit within 120 s
#     and one plyfrac line naming the entry (no rank waits for another).
# Arguments: -DPLYFRAC=<binary> -DPRM=<prm/default.prm> -DWORK=<folder>
#            -DMPIEXEC=<mpiexec>.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(_dir ${WORK}/out)
file(READ ${PRM} _text)
string(REGEX REPLACE "set Directory *= *[^\n]*" "set Directory = out" _text "${_text}")
file(WRITE ${WORK}/case.prm "${_text}")

function(run_case _label _expect_ok)
  execute_process(COMMAND ${ARGN}
    WORKING_DIRECTORY ${WORK} TIMEOUT 120
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc MATCHES "^-?[0-9]+$")
    message(FATAL_ERROR "${_label}: ${_rc} (a hang?):\n${_out}\n${_err}")
  endif()
  set(_rc ${_rc} PARENT_SCOPE)
  set(_err ${_err} PARENT_SCOPE)
  if(_expect_ok AND NOT _rc EQUAL 0)
    message(FATAL_ERROR "${_label}: exited with ${_rc}:\n${_out}\n${_err}")
  endif()
  if(NOT _expect_ok AND _rc EQUAL 0)
    message(FATAL_ERROR "${_label}: exited 0, expected a refusal:\n${_out}")
  endif()
  message(STATUS "${_label}: exit ${_rc}")
endfunction()

# 1. Rerun cleanup.
run_case("first run" TRUE ${PLYFRAC} --steps 2 case.prm)
foreach(_stale solution_9999.0.vtu solution_9999.pvtu solution_fracture_9999.csv)
  file(WRITE ${_dir}/${_stale} "stale")
endforeach()
foreach(_keep notes.txt other_0000.vtu sub/solution_0000.0.vtu)
  file(WRITE ${_dir}/${_keep} "keep")
endforeach()
run_case("rerun" TRUE ${PLYFRAC} --steps 2 case.prm)
foreach(_stale solution_9999.0.vtu solution_9999.pvtu solution_fracture_9999.csv)
  if(EXISTS ${_dir}/${_stale})
    message(FATAL_ERROR "rerun: the earlier run's ${_stale} is still there")
  endif()
endforeach()
foreach(_keep notes.txt other_0000.vtu sub/solution_0000.0.vtu)
  if(NOT EXISTS ${_dir}/${_keep})
    message(FATAL_ERROR "rerun: removed ${_keep}, which is not a file of its run")
  endif()
endforeach()
foreach(_new solution.pvd statistics.csv solution_0000.0.vtu original.prm)
  if(NOT EXISTS ${_dir}/${_new})
    message(FATAL_ERROR "rerun: no ${_new}")
  endif()
endforeach()
message(STATUS "rerun: the earlier run's 3 stale files removed, 3 other files kept")

# 2. A busy directory, on 1 and 2 ranks.
file(REMOVE ${_dir}/statistics.csv)
set(_lock ${_dir}/.plyfrac.lock)
foreach(_ranks 1 2)
  if(_ranks EQUAL 1)
    set(_command ${PLYFRAC} --steps 2 case.prm)
  else()
    set(_command ${MPIEXEC} -np 2 ${PLYFRAC} --steps 2 case.prm)
  endif()
  run_case("busy directory, ${_ranks} rank(s)" FALSE flock ${_lock} ${_command})
  string(STRIP "${_err}" _line)
  string(REGEX MATCHALL "\n" _newlines "${_line}")
  list(LENGTH _newlines _n)
  if(NOT _line MATCHES "entry 'Output/Directory'.*in use by another plyfrac run")
    message(FATAL_ERROR "busy directory: the message does not name Output/Directory and 'in use':\n${_err}")
  endif()
  if(_ranks EQUAL 1 AND NOT _n EQUAL 0)
    message(FATAL_ERROR "busy directory: more than one line:\n${_err}")
  endif()
  if(EXISTS ${_dir}/statistics.csv)
    message(FATAL_ERROR "busy directory: the refused run wrote statistics.csv")
  endif()
  message(STATUS "busy directory, ${_ranks} rank(s): ${_line}")
endforeach()

# 3. Free again.
run_case("after the lock is released" TRUE ${PLYFRAC} --steps 2 case.prm)

# 4. The hangs of the issue, on 2 ranks (each within the 120 s limit of
# run_case): an output directory that cannot be made, one that is a file,
# and a 3-D model of the default geometry refined 8 times (2e10 cells) (refused by the size estimate before its
# mesh is built); each exits non-zero with one plyfrac line naming its entry.
file(WRITE ${WORK}/a_file "not a directory\n")
file(READ ${WORK}/case.prm _case)
string(REPLACE "set Directory = out" "set Directory = /proc/plyfrac_test" _proc "${_case}")
file(WRITE ${WORK}/proc.prm "${_proc}")
string(REPLACE "set Directory = out" "set Directory = a_file" _file "${_case}")
file(WRITE ${WORK}/file.prm "${_file}")
file(WRITE ${WORK}/huge.prm "set Dimension = 3\nsubsection Finite elements\n  set Global refinements = 8\nend\nsubsection Output\n  set Directory = huge_out\nend\n")
foreach(_pair "proc.prm;Output/Directory" "file.prm;Output/Directory"
              "huge.prm;Finite elements/Global refinements")
  list(GET _pair 0 _prm)
  list(GET _pair 1 _entry)
  run_case("${_prm} on 2 ranks" FALSE ${MPIEXEC} -np 2 ${PLYFRAC} ${_prm})
  string(REGEX MATCHALL "plyfrac: [^\n]*" _lines "${_err}")
  list(LENGTH _lines _n)
  if(NOT _n EQUAL 1 OR NOT _err MATCHES "entry '${_entry}'")
    message(FATAL_ERROR "${_prm} on 2 ranks: expected one plyfrac line naming '${_entry}', got ${_n}:\n${_err}")
  endif()
  message(STATUS "${_prm} on 2 ranks: ${_lines}")
endforeach()
