find_package(benchmark 1.7 REQUIRED CONFIG)

add_executable(image_io_bench image_io_bench.cpp)
target_link_libraries(image_io_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(image_io_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")

add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(model_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")

add_executable(tracker_bench tracker_bench.cpp)
target_link_libraries(tracker_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(tracker_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")
