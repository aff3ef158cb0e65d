# Figures (namespace sgfpt::plot, issue 5): gnuplot scripts and the data they read, for runs,
# suites, accuracy studies, sigmoids, fuzzy models and the paper's figure set. It reads the files
# the layers below write (so it needs only sgfpt_io, and sgfpt_tune for a tune's scaled coordinates).
file(GLOB SGFPT_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_plot ${SGFPT_PLOT_SOURCES})
add_library(sgfpt::plot ALIAS sgfpt_plot)  # the name the installed package gives it
set_target_properties(sgfpt_plot PROPERTIES EXPORT_NAME plot)
target_link_libraries(sgfpt_plot PUBLIC sgfpt_io nlohmann_json::nlohmann_json
                                 PRIVATE sgfpt_tune ${SGFPT_FMT} $<BUILD_INTERFACE:sgfpt_warnings>)
