find_package(GTest REQUIRED)
include(GoogleTest)

# The libraries of a test follow from what it includes, itself and the local headers it includes
# ("x.hpp" of tests/ or fuzz/): <sgfpt/L/...> links the layer sgfpt_L (SGFPT_LAYERS, and
# suite/mpi); a test that includes only the core's and the integrators' headers
# links sgfpt_core alone. Direct uses of fmt, nlohmann-json and fuzzylite link those.
function(sgfpt_test_includes file out)
  set(todo ${file})
  set(done "")
  set(text "")
  while(todo)
    list(POP_FRONT todo f)
    if(f IN_LIST done)
      continue()
    endif()
    list(APPEND done ${f})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
    get_filename_component(dir ${f} DIRECTORY)
    foreach(line IN LISTS lines)
      string(APPEND text "${line}\n")
      if(line MATCHES "include[ \t]*\"([^\"]+)\"")
        foreach(d ${dir} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fuzz)
          if(EXISTS ${d}/${CMAKE_MATCH_1})
            list(APPEND todo ${d}/${CMAKE_MATCH_1})
            break()
          endif()
        endforeach()
      endif()
    endforeach()
  endwhile()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(sgfpt_test_libraries file out)
  sgfpt_test_includes(${file} text)
  set(libs "")
  foreach(layer IN LISTS SGFPT_LAYERS)  # src/sgfpt/CMakeLists.txt
    if(text MATCHES "<sgfpt/${layer}/")
      list(APPEND libs sgfpt_${layer})
    endif()
  endforeach()
  if(text MATCHES "<sgfpt/suite/mpi/" AND TARGET sgfpt_suite_mpi)
    list(APPEND libs sgfpt_suite_mpi)
  endif()
  if(NOT libs)
    set(libs sgfpt_core)
  endif()
  if(text MATCHES "<fmt/")
    list(APPEND libs fmt::fmt)
  endif()
  if(text MATCHES "<nlohmann/")
    list(APPEND libs nlohmann_json::nlohmann_json)
  endif()
  if(text MATCHES "<fl/")
    list(APPEND libs sgfpt_fuzzy_io)  # fuzzylite comes with it
  endif()
  list(REMOVE_DUPLICATES libs)
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

# The tests' own code at -O0 in Release: the libraries under test keep -O3, the test files
# (GoogleTest and nlohmann-json initialiser lists), which mostly check and spawn, compile 1.6x
# faster than at -O1 (test_descriptor.cpp: 17 -> 10.5 s of CPU) and ctest takes 36 s instead of
# 33. The arithmetic is the same at every level (no -ffast-math; no FMA to contract into: the
# flags target baseline x86-64).
# SGFPT_TEST_CXX_FLAGS comes last and wins. The asan preset's "-O0 -fno-sanitize=undefined":
# the libraries and the executable keep -Og with ASan + UBSan, the test files get ASan only at
# -O0 (test_descriptor.cpp: 58 s of CPU at -O1 with both, 20 s at -O0 with both, 13 s at -O0
# with ASan alone), which is most of that tree's build time.
set(SGFPT_TEST_CXX_FLAGS "" CACHE STRING "Extra flags of the test files only (after the build type's)")
separate_arguments(sgfpt_test_flags UNIX_COMMAND "${SGFPT_TEST_CXX_FLAGS}")
add_library(sgfpt_test_options INTERFACE)
target_compile_options(sgfpt_test_options INTERFACE $<$<CONFIG:Release>:-O0> ${sgfpt_test_flags} -Winvalid-pch)

# One precompiled header for every test file: GoogleTest, nlohmann-json and the standard headers
# are a third of a test file's compile time (test_descriptor.cpp at -O0: 12.6 -> 8.1 s of CPU).
# Its flags are the test files' (REUSE_FROM needs them equal); a test's extra -D of a macro the
# header does not use keeps it valid (fmt is left out: FMT_SHARED differs between tests), and
# -Winvalid-pch says so should one ever not be.
# Its host is an executable, as the tests are: with position-independent code on (the Python
# module), executables compile with -fPIE and libraries with -fPIC, and GCC would refuse it.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp "int main() { return 0; }  // hosts the tests' precompiled header\n")
add_executable(sgfpt_test_pch ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
target_link_libraries(sgfpt_test_pch PRIVATE GTest::gtest nlohmann_json::nlohmann_json sgfpt_warnings
                                             sgfpt_test_options)
target_compile_definitions(sgfpt_test_pch PRIVATE
  SGFPT_EXE="$<TARGET_FILE:sgfpt>"
  SGFPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(sgfpt_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp>
  <algorithm> <cmath> <cstdlib> <filesystem> <fstream> <functional> <map> <memory> <optional>
  <regex> <set> <sstream> <string> <vector>)

# One executable per unit; each is registered test by test with ctest.
function(sgfpt_test name)
  add_executable(${name} ${ARGN})
  sgfpt_test_libraries(${ARGV1} libs)
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main sgfpt_warnings
                                        sgfpt_test_options)
  target_compile_definitions(${name} PRIVATE
    SGFPT_EXE="$<TARGET_FILE:sgfpt>"
    SGFPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} sgfpt)
  if(TARGET sgfpt-mpi)  # `mpiexec sgfpt suite` runs it
    add_dependencies(${name} sgfpt-mpi)
  endif()
  target_precompile_headers(${name} REUSE_FROM sgfpt_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB SGFPT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS SGFPT_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  sgfpt_test(${name} ${src})
endforeach()

# The fuzzers' entry points (fuzz/fuzz_entry.hpp), replayed on tests/fuzz_regressions/.
if(TARGET test_fuzz_regressions)
  target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
endif()
# What the provenance must say, as CMake found it (not as the code under test reads it).
if(TARGET test_provenance)
  target_compile_definitions(test_provenance PRIVATE
    SGFPT_CMAKE_PROJECT_VERSION="${PROJECT_VERSION}"
    SGFPT_CMAKE_SUNDIALS_VERSION="${SUNDIALS_VERSION}"
    SGFPT_CMAKE_EIGEN_VERSION="${Eigen3_VERSION}"
    SGFPT_CMAKE_FMT_VERSION="${fmt_VERSION}"
    SGFPT_CMAKE_NLOHMANN_JSON_VERSION="${nlohmann_json_VERSION}"
    SGFPT_CMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    SGFPT_CMAKE_COMPILER_ID="${CMAKE_CXX_COMPILER_ID}"
    SGFPT_CMAKE_COMPILER_VERSION="${CMAKE_CXX_COMPILER_VERSION}")
endif()
if(SGFPT_STATIC_COMMAND AND TARGET test_startup)
  target_compile_definitions(test_startup PRIVATE SGFPT_STATIC_COMMAND)
endif()
foreach(t test_suite_mpi test_loop_cli test_provenance)
  if(SGFPT_MPI AND TARGET ${t})
    target_compile_definitions(${t} PRIVATE SGFPT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endforeach()

# Every folder of tests/ with a CMakeLists.txt: sundials/ (the SUNDIALS integrators' own tests)
# and any other.
file(GLOB SGFPT_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS SGFPT_TEST_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# GCC 12 at -O1 and above (asan preset) inlines the replaced operator new/delete of this test
# and then warns falsely that free() releases memory from operator new (both are the test's own
# malloc/free pair).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(test_allocations.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)
endif()

# The Python package's tests (python/tests, pytest; docs/python.md), one ctest test per file,
# against the build tree's package and executable. Bytecode and pytest's cache stay out of the
# source tree; each file's temporary directories are below build/…/python/pytest/<file>.
if(TARGET sgfpt_python)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy, pandas, scipy"
                  RESULT_VARIABLE sgfpt_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(sgfpt_pytest_missing)
    message(WARNING "${Python_EXECUTABLE} lacks pytest, NumPy, pandas or SciPy: the Python tests are not registered (scripts/install-deps.sh installs them)")
  else()
    file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/python/pytest)  # pytest makes only the last level
    file(GLOB SGFPT_PYTEST_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
    foreach(file IN LISTS SGFPT_PYTEST_FILES)
      get_filename_component(name ${file} NAME_WE)
      add_test(NAME python.${name}
               COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                       --basetemp=${PROJECT_BINARY_DIR}/python/pytest/${name} ${file}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/python/tests)
      set_tests_properties(python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SGFPT_EXE=$<TARGET_FILE:sgfpt>;SGFPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endforeach()
  endif()
endif()
