#include "mien/base/error.hpp"

namespace mien {

std::string format_error(const ErrorContext& context, const std::string& message) {
  std::string text;
  if (!context.file.empty()) text += context.file + ": ";
  if (context.frame) text += "frame " + std::to_string(*context.frame) + ": ";
  if (!context.field.empty()) text += context.field + ": ";
  return text + message;
}

Error::Error(ErrorContext context, const std::string& message)
    : std::runtime_error(format_error(context, message)),
      context_(std::move(context)),
      message_(message) {}

}  // namespace mien
