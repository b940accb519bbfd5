# The playground around the renderer: App (scene, backend choice, camera, input, context-loss
# snapshot), and one of two glues: the GLFW window natively, the canvas and embind on the web.
add_library(sumyeon_app STATIC app.cpp app_input.cpp backend_choice.cpp snapshot_policy.cpp)
target_link_libraries(sumyeon_app PUBLIC sumyeon_render)
if(TARGET sumyeon_gpu)
  target_compile_definitions(sumyeon_app PRIVATE SUMYEON_HAVE_GPU=1)
endif()

if(EMSCRIPTEN)
  # build/web/sumyeon-wasm.js: the wasm inside the .js (file:// has no fetch), a factory
  # function SumyeonWasm() for classic scripts; web/CMakeLists.txt puts the page beside it.
  add_executable(sumyeon-wasm web_main.cpp web_values.cpp)
  target_link_libraries(sumyeon-wasm PRIVATE sumyeon_app)
  # NOTE: -sDYNAMIC_EXECUTION=0: embind builds no code with new Function or eval, so the page
  # runs under script-src 'self' 'wasm-unsafe-eval' (web/README.md, Strict CSP).
  target_link_options(sumyeon-wasm PRIVATE -O3 -msimd128 --bind -sSINGLE_FILE=1 -sMODULARIZE=1
    -sEXPORT_NAME=SumyeonWasm -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1
    -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0
    -sINITIAL_MEMORY=6291456 -sTOTAL_STACK=1048576
    --post-js ${CMAKE_CURRENT_SOURCE_DIR}/web_post.js)
  set_property(TARGET sumyeon-wasm APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web_post.js)
else()
  # build/native/sumyeon-app: the desktop window (GLFW over EGL, GL ES 3.0; src/gpu found glfw).
  add_executable(sumyeon-app native_main.cpp)
  target_link_libraries(sumyeon-app PRIVATE sumyeon_app glfw)
endif()
