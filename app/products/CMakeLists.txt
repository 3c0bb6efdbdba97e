# What a user keeps: figures from stored statistics, images and movies of the cells, thumbnails,
# the text summary of a data file.
add_library(vibrobox_products STATIC
  figure_panels.cpp
  figures.cpp
  images.cpp
  movies.cpp
  picture.cpp
  summary.cpp
  thumb_sheet.cpp
  stored_render.cpp
  stored_run.cpp
  thumbs.cpp
)
target_link_libraries(vibrobox_products PUBLIC vibrobox_control vibrobox_render vibrobox_io)
