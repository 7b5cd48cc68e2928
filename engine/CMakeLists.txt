# One static library per module, so dependencies point one way (DESIGN.md):
# mesh, doi, io and gpu at the bottom; graph on gpu; scene, volume and lines on top; job on
# them, parallel (several processes, MPI) on job, and the viewer shows a job in a window.
foreach(module mesh io gpu graph scene volume lines doi job parallel viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
