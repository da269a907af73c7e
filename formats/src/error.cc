#include "flange/formats/error.h"

namespace flange {
namespace {
std::string Compose(const std::string& file, const std::string& where, const std::string& message) {
  std::string s = file;
  if (!where.empty()) s += ":" + where;
  if (!s.empty()) s += ": ";
  s += message;
  // keep the message on one line
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& where, const std::string& message)
    : std::runtime_error(Compose(file, where, message)) {}

InputError::InputError(const std::string& message) : std::runtime_error(Compose("", "", message)) {}

std::string AtLine(std::size_t line) { return "line " + std::to_string(line); }

}  // namespace flange
