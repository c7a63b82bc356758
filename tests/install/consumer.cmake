# Driver of the embedding tests (CMakeLists.txt beside this file registers them):
#   cmake -DMODE=<install|find_package|add_subdirectory|pkg_config> -D... -P consumer.cmake
# MODE=install installs BUILD_DIR into PREFIX and checks the installed files; the other modes
# build the consumer project (consumer/) in a fresh WORK_DIR and run it.
cmake_minimum_required(VERSION 3.25)

# run(<command>...): print, run, fail on a non-zero exit code.
function(run)
  string(JOIN " " line ${ARGN})
  message(STATUS "$ ${line}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${line}")
  endif()
endfunction()

function(expect_file path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endfunction()

function(join_path out base rel)  # an absolute rel stays as it is
  if(IS_ABSOLUTE "${rel}")
    set(${out} "${rel}" PARENT_SCOPE)
  else()
    set(${out} "${base}/${rel}" PARENT_SCOPE)
  endif()
endfunction()

# The consumer's executable `name` (single- or multi-config layout).
function(consumer_exe out name)
  foreach(candidate ${WORK_DIR}/${name} ${WORK_DIR}/${CONFIG}/${name}
                    ${WORK_DIR}/${name}.exe ${WORK_DIR}/${CONFIG}/${name}.exe)
    if(EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
      set(${out} "${candidate}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "${name} was not built in ${WORK_DIR}")
endfunction()

# Configure, build and run the consumer with the given extra cache options.
function(build_and_run_consumer)
  file(REMOVE_RECURSE "${WORK_DIR}")
  set(generator -G "${GENERATOR}")
  if(MAKE_PROGRAM)
    list(APPEND generator "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
  endif()
  run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR} ${generator}
      -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${CONFIG}
      -DOTG_CONSUMER_EIGEN=${EIGEN} ${ARGN})
  run(${CMAKE_COMMAND} --build ${WORK_DIR} --config ${CONFIG} --parallel)
  set(exes consumer)
  if(EIGEN)
    list(APPEND exes consumer_eigen)
  endif()
  foreach(exe IN LISTS exes)
    consumer_exe(path ${exe})
    run(${path})
  endforeach()
endfunction()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --config ${CONFIG})
  # every runtime header, generated ones included
  join_path(include_dir "${PREFIX}" "${INCLUDEDIR}")
  file(GLOB_RECURSE headers RELATIVE ${OTG_SOURCE_DIR}/runtime/include
       ${OTG_SOURCE_DIR}/runtime/include/otg/*.hpp)
  list(LENGTH headers count)
  if(count LESS 3 OR NOT "otg/generated/type2/trees.hpp" IN_LIST headers)
    message(FATAL_ERROR "unexpected header list: ${headers}")
  endif()
  foreach(h IN LISTS headers)
    expect_file(${include_dir}/${h})
  endforeach()
  join_path(cmake_dir "${PREFIX}" "${CMAKEDIR}")
  foreach(f otgConfig.cmake otgConfigVersion.cmake otgTargets.cmake)
    expect_file(${cmake_dir}/${f})
  endforeach()
  if(EIGEN)
    expect_file(${cmake_dir}/otgEigenTargets.cmake)
  endif()
  join_path(pc_dir "${PREFIX}" "${PKGCONFIGDIR}")
  expect_file(${pc_dir}/otg.pc)
  if(TOOLS)
    join_path(bin_dir "${PREFIX}" "${BINDIR}")
    run(${bin_dir}/otg --help)
    run(${bin_dir}/otg-codegen --help)
  endif()
  message(STATUS "installed ${count} headers, the CMake package and otg.pc into ${PREFIX}")

elseif(MODE STREQUAL "find_package")
  build_and_run_consumer(-DCMAKE_PREFIX_PATH=${PREFIX})
  # the package must have come from PREFIX, not from anywhere else on the machine
  file(STRINGS ${WORK_DIR}/CMakeCache.txt otg_dir REGEX "^otg_DIR:")
  string(REGEX REPLACE "^otg_DIR:[A-Z]+=" "" otg_dir "${otg_dir}")
  join_path(expected "${PREFIX}" "${CMAKEDIR}")
  file(REAL_PATH "${otg_dir}" otg_dir)
  file(REAL_PATH "${expected}" expected)
  if(NOT otg_dir STREQUAL expected)
    message(FATAL_ERROR "otg was found in '${otg_dir}', expected '${expected}'")
  endif()

elseif(MODE STREQUAL "add_subdirectory")
  build_and_run_consumer(-DOTG_SUBDIR=${OTG_SOURCE_DIR})

elseif(MODE STREQUAL "pkg_config")
  if(NOT PKG_CONFIG)
    message("otg-test-skipped: pkg-config is not installed (Debian: apt-get install pkg-config), "
            "so otg.pc was not checked")
    return()
  endif()
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
  join_path(pc_dir "${PREFIX}" "${PKGCONFIGDIR}")
  set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
  unset(ENV{PKG_CONFIG_SYSROOT_DIR})
  foreach(query cflags libs modversion)
    execute_process(COMMAND ${PKG_CONFIG} --${query} otg RESULT_VARIABLE rc
                    OUTPUT_VARIABLE ${query} OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "pkg-config --${query} otg failed (${rc}), PKG_CONFIG_PATH=${pc_dir}")
    endif()
    message(STATUS "pkg-config --${query} otg: '${${query}}'")
  endforeach()
  join_path(include_dir "${PREFIX}" "${INCLUDEDIR}")
  if(NOT cflags STREQUAL "-I${include_dir}")
    message(FATAL_ERROR "pkg-config --cflags otg gives '${cflags}', expected '-I${include_dir}'")
  endif()
  if(NOT libs STREQUAL "" OR NOT modversion STREQUAL VERSION)
    message(FATAL_ERROR "pkg-config: libs '${libs}' (expected none), version '${modversion}' "
                        "(expected ${VERSION})")
  endif()
  # compile main.cpp with nothing but these flags
  separate_arguments(flags UNIX_COMMAND "${cflags}")
  run(${CXX_COMPILER} -std=c++20 -O2 ${flags} ${CONSUMER_SOURCE_DIR}/main.cpp
      -o ${WORK_DIR}/consumer_pc)
  run(${WORK_DIR}/consumer_pc)
  # and main_eigen.cpp with Eigen's pkg-config file, if there is one
  execute_process(COMMAND ${PKG_CONFIG} --cflags otg eigen3 RESULT_VARIABLE rc
                  OUTPUT_VARIABLE cflags OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0)
    separate_arguments(flags UNIX_COMMAND "${cflags}")
    run(${CXX_COMPILER} -std=c++20 -O2 ${flags} ${CONSUMER_SOURCE_DIR}/main_eigen.cpp
        -o ${WORK_DIR}/consumer_eigen_pc)
    run(${WORK_DIR}/consumer_eigen_pc)
  else()
    message(STATUS "eigen3.pc not found: main_eigen.cpp not compiled with pkg-config flags")
  endif()

else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
