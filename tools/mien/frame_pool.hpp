// Renders the frames of a sequence on N threads with one progress bar. Each frame is an
// independent job, so the output is the same for any number of threads; the first error
// stops the others from starting new frames and is rethrown to the caller.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mien::cli {

void for_each_frame(const std::vector<int>& frames, int threads, const std::string& label,
                    const std::function<void(int frame)>& render);

// --threads: a count of at least 1; 0 means one per core.
int thread_count(int requested);

}  // namespace mien::cli
