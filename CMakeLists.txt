# Sumyeon: one CMake project, two builds from the presets: native (build/native: core,
# tools, tests, the GL path and the desktop window) and WebAssembly (build/web: the core and
# tools for node, and the playground page).
cmake_minimum_required(VERSION 3.20)
# The one version number: water-sim --version, Sumyeon.version and the embed player's ready
# event take it from here; package.json states it too (tests/web/version.test.mjs checks all).
project(Sumyeon VERSION 0.3.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# NOTE: bit-identical results native and WASM need IEEE arithmetic as written: no fused
# multiply-add contraction, no fast-math reassociation.
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)

# The sanitizer build (preset asan: gcc, build/asan) and the fuzzing build (preset fuzz:
# clang-14 with libFuzzer, build/fuzz) instrument everything they compile.
option(SUMYEON_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SUMYEON_FUZZ "libFuzzer targets (clang) instead of the tests" OFF)
if(SUMYEON_SANITIZE OR SUMYEON_FUZZ)
  set(SUMYEON_SANITIZERS address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=${SUMYEON_SANITIZERS} -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${SUMYEON_SANITIZERS})
endif()
if(SUMYEON_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Tools land at the top of the build folder: build/native/water-sim, build/web/water-sim.js.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# GLM is header-only. emcc must see a folder holding only glm/, never all of /usr/include.
find_path(SUMYEON_SYSTEM_GLM glm/glm.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
set(SUMYEON_GLM_INCLUDE ${CMAKE_BINARY_DIR}/glm-include)
file(MAKE_DIRECTORY ${SUMYEON_GLM_INCLUDE})
if(NOT EXISTS ${SUMYEON_GLM_INCLUDE}/glm)
  file(CREATE_LINK ${SUMYEON_SYSTEM_GLM}/glm ${SUMYEON_GLM_INCLUDE}/glm SYMBOLIC)
endif()

# stb_image_write (libstb-dev) likewise: a folder holding that one header.
find_path(SUMYEON_SYSTEM_STB stb_image_write.h PATHS /usr/include/stb NO_CMAKE_FIND_ROOT_PATH
  NO_DEFAULT_PATH REQUIRED)
set(SUMYEON_STB_INCLUDE ${CMAKE_BINARY_DIR}/stb-include)
file(MAKE_DIRECTORY ${SUMYEON_STB_INCLUDE})
if(NOT EXISTS ${SUMYEON_STB_INCLUDE}/stb_image_write.h)
  file(CREATE_LINK ${SUMYEON_SYSTEM_STB}/stb_image_write.h ${SUMYEON_STB_INCLUDE}/stb_image_write.h SYMBOLIC)
endif()

# The mesh importers (issue 10): tinyobjloader and tinygltf (with nlohmann/json), header-only
# from Debian. emcc likewise sees a folder holding only those headers.
find_path(SUMYEON_SYSTEM_TINYOBJ tiny_obj_loader.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH NO_DEFAULT_PATH REQUIRED)
find_path(SUMYEON_SYSTEM_TINYGLTF tiny_gltf.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH NO_DEFAULT_PATH REQUIRED)
find_path(SUMYEON_SYSTEM_JSON nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH NO_DEFAULT_PATH REQUIRED)
set(SUMYEON_MESH_INCLUDE ${CMAKE_BINARY_DIR}/mesh-include)
file(MAKE_DIRECTORY ${SUMYEON_MESH_INCLUDE})
foreach(item ${SUMYEON_SYSTEM_TINYOBJ}/tiny_obj_loader.h ${SUMYEON_SYSTEM_TINYGLTF}/tiny_gltf.h
    ${SUMYEON_SYSTEM_JSON}/nlohmann)
  get_filename_component(name ${item} NAME)
  if(NOT EXISTS ${SUMYEON_MESH_INCLUDE}/${name})
    file(CREATE_LINK ${item} ${SUMYEON_MESH_INCLUDE}/${name} SYMBOLIC)
  endif()
endforeach()

add_subdirectory(src/core)
# Each module around the core brings its own CMakeLists.txt. SUMYEON_MODULES="" builds the
# core, the tools and the core tests alone (for machines without GL).
set(SUMYEON_MODULES "src/gpu;src/render;src/app" CACHE STRING "modules around the core")
foreach(module ${SUMYEON_MODULES})
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(src/tools)

if(EMSCRIPTEN)
  if(EXISTS ${PROJECT_SOURCE_DIR}/web/CMakeLists.txt AND "src/app" IN_LIST SUMYEON_MODULES)
    add_subdirectory(web)
  endif()
else()
  enable_testing()
  if(SUMYEON_FUZZ)
    add_subdirectory(tests/fuzz)
  else()
    add_subdirectory(tests)
  endif()
endif()
