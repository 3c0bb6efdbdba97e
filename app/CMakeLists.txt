# The application, in layers, each a library that includes only the layers above it here:
# scene (reading scenes) <- control (running kernels so that every run ends, progress)
# <- products (figures, images, movies, thumbnails) <- run (one scene, end to end)
# <- study (sweeps of many scenes, locally or on Slurm).
add_subdirectory(scene)
add_subdirectory(control)
add_subdirectory(products)
add_subdirectory(run)
add_subdirectory(study)
