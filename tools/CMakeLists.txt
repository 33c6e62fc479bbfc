add_executable(mien mien/main.cpp mien/commands.cpp)
target_compile_definitions(mien PRIVATE MIEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(mien PRIVATE mien_core mien_warnings)
