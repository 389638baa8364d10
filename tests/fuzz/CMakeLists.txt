# libFuzzer targets, one per loader (ILLUM_FUZZ: the 'sanitize' preset).
# tests/fuzz/run.sh fuzzes each for a bounded time; ctest replays each
# corpus, regression files included, once.
set(ILLUM_FUZZ_TARGETS scene_json_fuzzer gltf_fuzzer builtin_fuzzer hdr_fuzzer)
foreach(target ${ILLUM_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE illum_scene)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  string(REPLACE "_fuzzer" "" corpus ${target})
  add_test(NAME fuzz_corpus.${corpus}
           COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  set_tests_properties(fuzz_corpus.${corpus} PROPERTIES LABELS quick)
endforeach()
