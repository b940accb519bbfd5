# The GPU path: GL ES 3.0 / WebGL2 passes around the core, with the shaders of shaders/
# embedded at build time. Builds natively (libGLESv2) and under emscripten (WebGL2).
file(GLOB SUMYEON_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
list(SORT SUMYEON_SHADER_FILES)
set(SUMYEON_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
# NOTE: the list travels '|'-separated: a ';' in a custom command argument splits it.
string(REPLACE ";" "|" shader_list "${SUMYEON_SHADER_FILES}")
add_custom_command(
  OUTPUT ${SUMYEON_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCES=${shader_list} -DOUT=${SUMYEON_SHADER_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SUMYEON_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl"
  VERBATIM)

add_library(sumyeon_gpu STATIC
  field_uploader.cpp
  gpu_gather.cpp
  gl_program.cpp
  gpu_pass.cpp
  gpu_probes.cpp
  gpu_targets.cpp
  gpu_readback.cpp
  gpu_water.cpp
  ${SUMYEON_SHADER_CPP})
target_link_libraries(sumyeon_gpu PUBLIC sumyeon_core)

if(EMSCRIPTEN)
  # The executable that links this gets WebGL2 bindings (the web glue creates the context).
  target_link_options(sumyeon_gpu INTERFACE "-sMAX_WEBGL_VERSION=2")
else()
  find_library(SUMYEON_GLESV2 GLESv2 REQUIRED)
  find_package(glfw3 REQUIRED)
  target_link_libraries(sumyeon_gpu PUBLIC ${SUMYEON_GLESV2})
  # Tests and tools only: a hidden GLFW window with an ES 3.0 context over EGL.
  add_library(sumyeon_gpu_headless STATIC headless_gl.cpp)
  target_link_libraries(sumyeon_gpu_headless PUBLIC sumyeon_gpu glfw)
endif()
