# libFuzzer targets, one per parser. Built with clang only (-DMIEN_FUZZ=ON); scripts/fuzz.sh
# builds them in build-fuzz/ and runs each for a bounded time on the seed corpus.

# The parsers and what they call, as the linker takes them from libmien_core.a (the union over
# the targets below, read from their link maps). The fuzzers link these sources, compiled with
# the fuzzer's coverage, instead of the whole core: the rest is the fit, the tracker and the
# model builder, three quarters of the fuzz build's time, and no parser reaches it. A parser
# that comes to call more of core fails to link here; add the source it names.
set(mien_parser_sources base/atomic_file base/checksum base/error edit/expression_edit model/face_model
    sidecar/fit_sidecar image/frame_rate image/frame_sequence image/image
    sidecar/landmark_pts sidecar/landmark_track model/model_file sidecar/model_reference
    sidecar/retime_sidecar
    image/sequence_lock base/run_lock base/text_file base/remembered_checksum)
list(TRANSFORM mien_parser_sources PREPEND ${PROJECT_SOURCE_DIR}/core/src/)
list(TRANSFORM mien_parser_sources APPEND .cpp)
add_library(mien_parsers STATIC ${mien_parser_sources})
target_include_directories(mien_parsers PUBLIC ${PROJECT_SOURCE_DIR}/core/include
                                        PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(mien_parsers
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE mien_warnings OpenImageIO::OpenImageIO ZLIB::ZLIB Threads::Threads)

foreach(name pts landmarks fit retime edit model)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE mien_parsers mien_warnings)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

# The model fuzzer's seeds are written by the real model writer at fuzz time (binary, and
# they follow the format as it changes); fuzz.sh runs this before the model fuzzer.
add_executable(model_fuzz_seeds model_fuzz_seeds.cpp)
target_link_libraries(model_fuzz_seeds PRIVATE mien_parsers mien_warnings)
