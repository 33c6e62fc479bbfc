# libFuzzer targets, one per parser. Built with clang only (-DMIEN_FUZZ=ON); scripts/fuzz.sh
# builds them in build-fuzz/ and runs each for a bounded time on the seed corpus.
foreach(name pts landmarks fit retime edit model)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE mien_core mien_warnings)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

# The model fuzzer's seeds are written by the real model writer at fuzz time (binary, and
# they follow the format as it changes); fuzz.sh runs this before the model fuzzer.
add_executable(model_fuzz_seeds model_fuzz_seeds.cpp)
target_link_libraries(model_fuzz_seeds PRIVATE mien_core mien_warnings)
