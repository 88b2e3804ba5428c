# plyfrac: combined finite/discrete element analysis of fracture and
# delamination in laminated composites, built on deal.II.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4.0 REQUIRED
  HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR} /usr/share/cmake/deal.II)
foreach(_feature TRILINOS P4EST MPI)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "plyfrac needs deal.II configured with ${_feature}.")
  endif()
endforeach()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

deal_ii_initialize_cached_variables()
project(plyfrac VERSION 0.1.0 LANGUAGES CXX)

option(PLYFRAC_NATIVE "Compile plyfrac's own code with -march=native" OFF)

file(GLOB_RECURSE PLYFRAC_LIBRARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*/*.cc)
# Developers working on several features in one tree can leave files of
# unfinished work out of their build, e.g. -DPLYFRAC_EXCLUDE_REGEX=contact_.
set(PLYFRAC_EXCLUDE_REGEX "" CACHE STRING
  "Regular expression of library sources to leave out (development only)")
if(PLYFRAC_EXCLUDE_REGEX)
  list(FILTER PLYFRAC_LIBRARY_SOURCES EXCLUDE REGEX "${PLYFRAC_EXCLUDE_REGEX}")
endif()

add_library(plyfrac_lib SHARED ${PLYFRAC_LIBRARY_SOURCES})
set_target_properties(plyfrac_lib PROPERTIES OUTPUT_NAME plyfrac)
target_include_directories(plyfrac_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(plyfrac_lib)
target_link_libraries(plyfrac_lib Eigen3::Eigen)
target_compile_options(plyfrac_lib PRIVATE
  $<$<CONFIG:Release>:-O3> -Wall -Wextra -Wno-unused-parameter)
if(PLYFRAC_NATIVE)
  target_compile_options(plyfrac_lib PRIVATE -march=native)
endif()
target_precompile_headers(plyfrac_lib PRIVATE
  ${CMAKE_SOURCE_DIR}/include/plyfrac/precompiled.h)

add_executable(plyfrac ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(plyfrac plyfrac_lib)
deal_ii_setup_target(plyfrac)
# plyfrac --version: the project's version and the build type.
if(CMAKE_BUILD_TYPE)
  set(_plyfrac_build_type "${CMAKE_BUILD_TYPE}")
else()
  set(_plyfrac_build_type "unspecified")
endif()
target_compile_definitions(plyfrac PRIVATE
  PLYFRAC_VERSION="${PROJECT_VERSION}"
  PLYFRAC_BUILD_TYPE="${_plyfrac_build_type}")

# plyfrac-plot: PNG plots of a run's folder (Python 3 with matplotlib,
# Debian's python3-matplotlib). Debian's interpreter first: a python3 of
# pyenv or a venv earlier in PATH may lack matplotlib.
find_program(PLYFRAC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PLYFRAC_PYTHON)
  find_program(PLYFRAC_PYTHON NAMES python3)
endif()
configure_file(${CMAKE_SOURCE_DIR}/source/tools/plyfrac_plot.py
  ${CMAKE_BINARY_DIR}/plyfrac-plot @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
  GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(TARGETS plyfrac plyfrac_lib RUNTIME DESTINATION bin
  LIBRARY DESTINATION lib)
install(PROGRAMS ${CMAKE_BINARY_DIR}/plyfrac-plot DESTINATION bin)
# plyfrac-pictures: PNG pictures of a run's fields, a launcher of
# ParaView's pvpython (Debian's python3-paraview; xvfb-run without a
# display) and its script, which it finds beside itself or in
# ../share/plyfrac.
configure_file(${CMAKE_SOURCE_DIR}/source/tools/plyfrac_pictures.sh
  ${CMAKE_BINARY_DIR}/plyfrac-pictures COPYONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
  GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
configure_file(${CMAKE_SOURCE_DIR}/source/tools/plyfrac_pictures.py
  ${CMAKE_BINARY_DIR}/plyfrac_pictures.py COPYONLY)
install(PROGRAMS ${CMAKE_BINARY_DIR}/plyfrac-pictures DESTINATION bin)
install(FILES ${CMAKE_SOURCE_DIR}/source/tools/plyfrac_pictures.py
  DESTINATION share/plyfrac)

enable_testing()
add_subdirectory(tests)

# Performance programs (not tests): each benchmarks/*.cc is one executable.
file(GLOB PLYFRAC_BENCHMARK_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/benchmarks/*.cc)
foreach(_source ${PLYFRAC_BENCHMARK_SOURCES})
  get_filename_component(_name ${_source} NAME_WE)
  add_executable(benchmark_${_name} ${_source})
  target_link_libraries(benchmark_${_name} plyfrac_lib)
  target_compile_options(benchmark_${_name} PRIVATE $<$<CONFIG:Release>:-O3>)
  deal_ii_setup_target(benchmark_${_name})
endforeach()
