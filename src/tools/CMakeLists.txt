# water-sim (batch runs, figures, hashes) and water-bench (step rate against memcpy).
add_library(sumyeon_tools STATIC sim_cli.cpp png_writer.cpp backend_factory.cpp)
target_link_libraries(sumyeon_tools PUBLIC sumyeon_core)

add_executable(water-sim water_sim.cpp)
target_link_libraries(water-sim PRIVATE sumyeon_tools)

add_executable(water-bench water_bench.cpp)
target_link_libraries(water-bench PRIVATE sumyeon_core)

if(EMSCRIPTEN)
  # Runnable with node from build/web/: the wasm inside the .js, files through node's fs.
  foreach(tool water-sim water-bench)
    target_link_options(${tool} PRIVATE -O3 -msimd128 -sENVIRONMENT=node -sNODERAWFS=1
      -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
  endforeach()
endif()
