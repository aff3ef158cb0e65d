# Fuzzy files (namespace sgfpt::fuzzy_io): fuzzylite FLL and MATLAB FIS text read into fuzzy
# systems (issue 7) and the built-in partitions written as such text. It reads and writes no
# file itself: the bounded reading of a fuzzy file is sgfpt_io's (io/model_files.hpp).
find_package(PkgConfig REQUIRED)  # fuzzylite: an imported target, so its headers are SYSTEM includes
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

file(GLOB SGFPT_FUZZY_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_fuzzy_io ${SGFPT_FUZZY_IO_SOURCES})
add_library(sgfpt::fuzzy_io ALIAS sgfpt_fuzzy_io)  # the name the installed package gives it
set_target_properties(sgfpt_fuzzy_io PROPERTIES EXPORT_NAME fuzzy_io)
# The static command (top-level CMakeLists.txt) links Debian's libfuzzylite-static.a instead.
if(SGFPT_STATIC_COMMAND)
  find_library(SGFPT_FUZZYLITE_ARCHIVE NAMES libfuzzylite-static.a HINTS ${FUZZYLITE_LIBRARY_DIRS})
  if(NOT SGFPT_FUZZYLITE_ARCHIVE)
    set_property(GLOBAL APPEND PROPERTY SGFPT_STATIC_MISSING libfuzzylite-static.a)
  endif()
endif()
target_link_libraries(sgfpt_fuzzy_io PUBLIC sgfpt_core $<IF:${SGFPT_STATIC},${SGFPT_FUZZYLITE_ARCHIVE},PkgConfig::FUZZYLITE>
                                     PRIVATE ${SGFPT_FMT} $<BUILD_INTERFACE:sgfpt_warnings>)
