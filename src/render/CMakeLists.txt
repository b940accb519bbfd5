# The renderer: the water mesh displaced by the height texture, the sky, the pool, the cannon,
# the bodies and the debug lines, in OpenGL ES 3.0 / WebGL2. Reads the core's plain data only;
# the GL program helper, the field uploader and the embedded shaders/*.glsl (render_*.glsl
# included) come from the GPU path's library.
add_library(sumyeon_render STATIC
  camera.cpp
  caustics.cpp
  gpu_mesh.cpp
  line_renderer.cpp
  mesh_shapes.cpp
  lab_shapes.cpp
  scene_renderer.cpp
  splash.cpp
  water_renderer.cpp)
target_link_libraries(sumyeon_render PUBLIC sumyeon_core sumyeon_gpu)
