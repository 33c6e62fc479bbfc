# libFuzzer targets, one per parser. Built with clang only (-DMIEN_FUZZ=ON); scripts/fuzz.sh
# builds them in build-fuzz/ and runs each for a bounded time on the seed corpus.
foreach(name pts landmarks fit retime edit)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE mien_core mien_warnings)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
