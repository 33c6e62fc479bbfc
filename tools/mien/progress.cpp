#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace mien::cli {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      terminal_(isatty(STDERR_FILENO)) {}

void ProgressBar::update(int done, int total) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0;
  const double left = rate > 0 ? (total - done) / rate : 0;
  const int decile = total > 0 ? 10 * done / total : 10;
  if (!terminal_ && decile == last_decile_ && done != total) return;
  last_decile_ = decile;
  constexpr int kWidth = 30;
  const int filled = total > 0 ? kWidth * done / total : kWidth;
  std::fprintf(stderr, "%s%s [%.*s%*s] %d/%d frames, %.1f frames/s, %.0f s left%s",
               terminal_ ? "\r" : "", label_.c_str(), filled, "##############################",
               kWidth - filled, "", done, total, rate, left, terminal_ ? "   " : "\n");
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (terminal_) std::fprintf(stderr, "\n");
}

}  // namespace mien::cli
