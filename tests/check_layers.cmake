# Layer check (doc/architecture.md): a file in source/<layer>/ or
# include/plyfrac/<layer>/ includes headers of its own layer and of the
# layers below only. Run as
#   cmake -DROOT=<checkout> -P tests/check_layers.cmake
# Prints every upward include with its file and line, then a summary; fails
# (non-zero exit) if there is one, or if a layer folder is missing.
set(_layers base material geometry discretization interface contact solver io)

if(NOT ROOT)
  message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<checkout>")
endif()

set(_rank 0)
foreach(_layer ${_layers})
  set(_rank_of_${_layer} ${_rank})
  math(EXPR _rank "${_rank} + 1")
endforeach()

set(_n_files 0)
set(_n_bad 0)
set(_missing "")
foreach(_layer ${_layers})
  if(NOT IS_DIRECTORY ${ROOT}/source/${_layer} AND
     NOT IS_DIRECTORY ${ROOT}/include/plyfrac/${_layer})
    list(APPEND _missing ${_layer})
  endif()
  file(GLOB _files ${ROOT}/source/${_layer}/*.cc
    ${ROOT}/include/plyfrac/${_layer}/*.h)
  foreach(_file ${_files})
    math(EXPR _n_files "${_n_files} + 1")
    file(STRINGS ${_file} _lines)
    set(_line_no 0)
    foreach(_line IN LISTS _lines)
      math(EXPR _line_no "${_line_no} + 1")
      if(_line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]plyfrac/([a-z_]+)/")
        set(_target ${CMAKE_MATCH_1})
        if(DEFINED _rank_of_${_target} AND
           _rank_of_${_target} GREATER _rank_of_${_layer})
          file(RELATIVE_PATH _relative ${ROOT} ${_file})
          message("${_relative}:${_line_no}: layer ${_layer} includes the "
            "higher layer ${_target}")
          math(EXPR _n_bad "${_n_bad} + 1")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

message("layers: ${_n_bad} upward includes in ${_n_files} files")
if(_missing)
  message(FATAL_ERROR "layers: missing layer folders: ${_missing}")
endif()
if(_n_bad GREATER 0)
  message(FATAL_ERROR "layers: includes that run up the layers (see above)")
endif()
