# Precompiled headers: Eigen, nlohmann/json and the standard headers nearly every source of
# core, the command line and the tests includes. Parsing them was a third of the build's time
# (GCC 12 -ftime-report: 28 % of ict_identity_model.cpp, 38 % of sidecar_test.cpp), and CI
# builds the tree three times (plain, ASan, TSan). A source whose flags differ from its
# target's (another -march, -fno-math-errno) opts out with SKIP_PRECOMPILE_HEADERS: GCC would
# ignore the header and parse the text anyway, and the CPU checks must not see Eigen at all.
# ccache caches these compilations only with the sloppiness scripts/build.sh sets.
set(MIEN_COMMON_HEADERS
    <Eigen/Dense> <nlohmann/json.hpp>
    <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
    <string> <vector>)

# One header per target: core and the command line each compile their own.
function(mien_precompile_common_headers target)
  target_precompile_headers(${target} PRIVATE ${MIEN_COMMON_HEADERS})
endfunction()
