# Pictures of trials read back from the database (docs/pictures.md): the trial plot, the grid of
# a run's trials, the node timeline, and writing them as image files.
add_library(c2f_viz plot_trial.cpp timeline.cpp)
c2f_public_headers(c2f_viz viz)
target_link_libraries(c2f_viz PUBLIC c2f_db opencv_core PRIVATE fmt::fmt opencv_imgproc opencv_imgcodecs c2f_warnings)
