# libFuzzer targets (preset fuzz: clang-14 with Debian's libclang-rt-14-dev), each with a
# seed corpus in corpus/<target>/; scripts/fuzz.sh runs each for a bounded time. fuzz_mesh:
# the mesh importer and the sphere fit (its seeds: tests/fuzz/make_mesh_seeds.py).
foreach(target fuzz_cli fuzz_query fuzz_values fuzz_mesh)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sumyeon_tools)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
