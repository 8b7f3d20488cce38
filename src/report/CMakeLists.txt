# report/: the figures (plot/), the frames (render/) and the pages.
add_subdirectory(plot)
add_subdirectory(render)
