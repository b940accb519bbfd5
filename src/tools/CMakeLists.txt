# water-sim (batch runs, figures, hashes), water-bench (step rate against memcpy),
# water-gpu-bench (with GL), water-study (equation (3)'s forms measured) and water-reference
# (the docs' generated references).
add_library(sumyeon_tools STATIC sim_cli.cpp backend_factory.cpp)
target_link_libraries(sumyeon_tools PUBLIC sumyeon_core)
if(TARGET sumyeon_gpu_headless)
  # water-sim --backend gpu: the GPU water in a hidden ES 3.0 context (native, src/gpu built).
  target_link_libraries(sumyeon_tools PUBLIC sumyeon_gpu_headless)
  target_compile_definitions(sumyeon_tools PRIVATE SUMYEON_HAVE_GPU=1)
endif()

add_executable(water-sim water_sim.cpp)
target_link_libraries(water-sim PRIVATE sumyeon_tools)
target_compile_definitions(water-sim PRIVATE SUMYEON_VERSION="${PROJECT_VERSION}")

add_executable(water-bench water_bench.cpp)
target_link_libraries(water-bench PRIVATE sumyeon_core)

if(TARGET sumyeon_gpu_headless)
  # water-gpu-bench: the convolution pass against a pass-through copy over the same targets.
  add_executable(water-gpu-bench gpu_bench.cpp)
  target_link_libraries(water-gpu-bench PRIVATE sumyeon_gpu_headless)
endif()

if(EMSCRIPTEN)
  # Runnable with node from build/web/: the wasm inside the .js, files through node's fs.
  foreach(tool water-sim water-bench)
    target_link_options(${tool} PRIVATE -O3 -msimd128 -sENVIRONMENT=node -sNODERAWFS=1
      -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
  endforeach()
endif()

# water-study: the measurements behind src/core/README.md's table of equation (3)'s forms.
# water-reference: the Markdown references the docs commit (scripts/reference.mjs).
if(NOT EMSCRIPTEN)
  add_executable(water-study water_study.cpp)
  target_link_libraries(water-study PRIVATE sumyeon_core)
  add_executable(water-reference reference.cpp)
  target_link_libraries(water-reference PRIVATE sumyeon_tools)
endif()
