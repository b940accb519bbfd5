# The headless core: C++17, GLM, stb_image_write (PNG output), tinyobjloader and tinygltf
# (mesh import). No GL, GLFW or emscripten header may appear here.
add_library(sumyeon_core STATIC
  action_table.cpp
  bodies.cpp
  body_kinds.cpp
  custom_object.cpp
  filter.cpp
  lab_actions.cpp
  fish_mesh.cpp
  height_field.cpp
  line_read.cpp
  mesh_formats.cpp
  mesh_import.cpp
  mesh_sampling.cpp
  mirrored_water.cpp
  params.cpp
  png_image.cpp
  probes.cpp
  row_pool.cpp
  step_isa.cpp
  scene.cpp
  setup.cpp
  setup_gallery.cpp
  sphere_fit.cpp
  sphere_contact.cpp
  float_pressure.cpp
  water_backend.cpp
  wave_lab.cpp)
target_include_directories(sumyeon_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(sumyeon_core SYSTEM PUBLIC ${SUMYEON_GLM_INCLUDE})
target_include_directories(sumyeon_core SYSTEM PRIVATE ${SUMYEON_STB_INCLUDE})
# mesh_formats.cpp alone includes the parsers.
set_source_files_properties(mesh_formats.cpp PROPERTIES COMPILE_OPTIONS "-isystem;${SUMYEON_MESH_INCLUDE}")
target_compile_options(sumyeon_core PUBLIC -O3)
if(EMSCRIPTEN)
  target_compile_options(sumyeon_core PUBLIC -msimd128)
else()
  # Native steps use row bands on every core (row_pool.cpp); WASM stays single-threaded.
  find_package(Threads REQUIRED)
  target_link_libraries(sumyeon_core PUBLIC Threads::Threads)
endif()
