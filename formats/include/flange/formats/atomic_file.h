// Atomic output: write beside the target, then rename over it, so an
// interrupted run never leaves a half-written file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace flange {

// Calls write(tmp) with a temporary path in the target's directory, then
// renames tmp to target. On any exception the temporary is removed and the
// exception propagates; the target is left untouched.
void WriteAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes text through WriteAtomically.
void WriteTextAtomically(const std::filesystem::path& target, const std::string& text);

// Reads a whole text file; throws InputError naming the file if it cannot.
std::string ReadTextFile(const std::filesystem::path& file);

}  // namespace flange
