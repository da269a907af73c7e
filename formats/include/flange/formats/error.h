// Errors for bad user input: one line naming the file, the place in it
// (line or dataset) and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace flange {

class InputError : public std::runtime_error {
 public:
  // file: the file (or "<stdin>", "<command line>"); where: "line 12",
  // "dataset /y" or empty; message: what was wrong and what was expected.
  InputError(const std::string& file, const std::string& where, const std::string& message);
  explicit InputError(const std::string& message);
};

// A dataset a results file does not hold because the run recorded only a
// selection of its series ([output]): readers throw it so that callers
// drawing what they can (flange report) can tell it from a broken file.
class NotRecordedError : public InputError {
 public:
  using InputError::InputError;
};

// "line N" for InputError's where argument.
std::string AtLine(std::size_t line);

}  // namespace flange
