// The one source of mien_test_headers, the target whose precompiled header every test reuses
// (tests/CMakeLists.txt). Nothing else belongs here.
