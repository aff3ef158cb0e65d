# Accuracy studies (namespace sgfpt::accuracy, docs/model.md §12): candidate integrators against a CVODE
# reference, closed and open loop. Numbers and files only: a study never calls the plotter (the
# work-precision figure is drawn by the caller of write_study, see sgfpt_plot).
file(GLOB SGFPT_ACCURACY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_accuracy ${SGFPT_ACCURACY_SOURCES})
add_library(sgfpt::accuracy ALIAS sgfpt_accuracy)  # the name the installed package gives it
set_target_properties(sgfpt_accuracy PROPERTIES EXPORT_NAME accuracy)
target_link_libraries(sgfpt_accuracy PUBLIC sgfpt_io nlohmann_json::nlohmann_json
                                     PRIVATE ${SGFPT_FMT} $<BUILD_INTERFACE:sgfpt_warnings>)
