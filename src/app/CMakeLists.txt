# The playground around the renderer: App (scene, backend choice, camera, input, context-loss
# snapshot), and one of two glues: the GLFW window natively, the canvas and embind on the web.
add_library(sumyeon_app STATIC actions.cpp app.cpp app_input.cpp backend_choice.cpp)
target_link_libraries(sumyeon_app PUBLIC sumyeon_render)
if(TARGET sumyeon_gpu)
  target_compile_definitions(sumyeon_app PRIVATE SUMYEON_HAVE_GPU=1)
endif()

if(EMSCRIPTEN)
  # build/web/sumyeon-wasm.js: the wasm inside the .js (file:// has no fetch), a factory
  # function SumyeonWasm() for classic scripts; web/CMakeLists.txt puts the page beside it.
  add_executable(sumyeon-wasm web_main.cpp web_values.cpp)
  target_link_libraries(sumyeon-wasm PRIVATE sumyeon_app)
  target_link_options(sumyeon-wasm PRIVATE -O3 -msimd128 --bind -sSINGLE_FILE=1 -sMODULARIZE=1
    -sEXPORT_NAME=SumyeonWasm -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1
    -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sFILESYSTEM=0)
else()
  # build/native/sumyeon-app: the desktop window (GLFW over EGL, GL ES 3.0; src/gpu found glfw).
  add_executable(sumyeon-app native_main.cpp)
  target_link_libraries(sumyeon-app PRIVATE sumyeon_app glfw)
endif()
