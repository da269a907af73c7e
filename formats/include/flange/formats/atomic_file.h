// Atomic output: write beside the target, then rename over it, so an
// interrupted run never leaves a half-written file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace flange {

// Calls write(tmp) with a temporary path in the target's directory, then
// renames tmp to target. On any exception the temporary is removed and the
// exception propagates; the target is left untouched.
void WriteAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes text through WriteAtomically.
void WriteTextAtomically(const std::filesystem::path& target, const std::string& text);

// Refuses, before any work, with one line (InputError): an output that is
// one of the inputs (the same file, also through another path or a link),
// two outputs that are the same file, and an output whose folder is missing
// or not writable.
void CheckOutputPaths(const std::vector<std::filesystem::path>& outputs,
                      const std::vector<std::filesystem::path>& inputs);

// Why a file cannot be created at `target`, for the message of a failed
// create: "its folder X does not exist", "no permission to write in X",
// "the file system of X is read-only", "no space left on the device of X"
// (or "" when none of these holds; the error is then the library's).
std::string WhyCannotCreate(const std::filesystem::path& target);

// What an output killed outright leaves beside its target: the
// `<target>.part-<pid>` files or folders whose process is gone (a running
// process's own are not listed). Sorted by path.
struct LeftoverPart {
  std::filesystem::path path;
  long pid = 0;
};
std::vector<LeftoverPart> LeftoverParts(const std::filesystem::path& target);

// Reads a whole text file; throws InputError naming the file if it cannot.
std::string ReadTextFile(const std::filesystem::path& file);

}  // namespace flange
