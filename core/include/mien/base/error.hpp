// The one error type of libmien. Every failure that a user can act on carries where it
// happened: the file, the frame and the field (any of them may be absent). The CLI prints
// it as one line, `mien: error: <what()>`; the OFX plugins turn it into a host message.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace mien {

struct ErrorContext {
  std::string file;          // path as the user gave it; empty when not about a file
  std::optional<int> frame;  // frame number in the sequence's own numbering
  std::string field;         // sidecar field, image channel, option name, ...
};

class Error : public std::runtime_error {
 public:
  Error(ErrorContext context, const std::string& message);

  const ErrorContext& context() const { return context_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  ErrorContext context_;
  std::string message_;
};

// Formats "file: frame 12: field: message", leaving out the parts that are absent.
std::string format_error(const ErrorContext& context, const std::string& message);

}  // namespace mien
