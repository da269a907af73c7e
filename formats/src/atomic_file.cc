#include "flange/formats/atomic_file.h"

#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "flange/formats/error.h"

namespace flange {
namespace fs = std::filesystem;

void WriteAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  fs::path dir = target.parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) {
    throw InputError(target.string(), "", "output directory does not exist");
  }
  fs::path tmp = target;
  tmp += ".part-" + std::to_string(::getpid());
  try {
    write(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
      throw InputError(target.string(), "", "cannot rename output into place: " + ec.message());
    }
  } catch (...) {
    std::error_code ignore;
    fs::remove(tmp, ignore);
    throw;
  }
}

std::vector<LeftoverPart> LeftoverParts(const fs::path& target) {
  std::vector<LeftoverPart> out;
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = target.filename().string() + ".part-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    // a process that is gone: kill(pid, 0) finds no such process
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) out.push_back({e.path(), pid});
  }
  std::sort(out.begin(), out.end(), [](const LeftoverPart& a, const LeftoverPart& b) { return a.path < b.path; });
  return out;
}

void WriteTextAtomically(const fs::path& target, const std::string& text) {
  WriteAtomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(target.string(), "", "cannot open for writing");
    out << text;
    out.close();
    if (!out) throw InputError(target.string(), "", "write failed");
  });
}

std::string ReadTextFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw InputError(file.string(), "", "no such file (expected a readable regular file)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace flange

namespace flange {

std::string WhyCannotCreate(const fs::path& target) {
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "its folder " + dir.string() + " does not exist";
  struct statvfs v {};
  if (::statvfs(dir.c_str(), &v) == 0) {
    if (v.f_flag & ST_RDONLY) return "the file system of " + dir.string() + " is read-only";
    if (v.f_blocks > 0 && v.f_bavail == 0) return "no space left on the device of " + dir.string();
  }
  if (::access(dir.c_str(), W_OK) != 0) return "no permission to write in " + dir.string();
  return "";
}

void CheckOutputPaths(const std::vector<fs::path>& outputs, const std::vector<fs::path>& inputs) {
  auto same = [](const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const fs::path& out = outputs[i];
    if (out.empty()) continue;
    for (const fs::path& in : inputs)
      if (!in.empty() && same(out, in))
        throw InputError(
            out.string(), "",
            "is an input of this command too; writing it would overwrite that input (choose another output)");
    for (std::size_t j = 0; j < i; ++j)
      if (same(out, outputs[j])) throw InputError(out.string(), "", "is named twice as an output");
    const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw InputError(out.string(), "", "output folder " + dir.string() + " does not exist");
    if (::access(dir.c_str(), W_OK) != 0)
      throw InputError(out.string(), "", "output folder " + dir.string() + " is not writable");
    if (fs::is_directory(out, ec)) throw InputError(out.string(), "", "is a folder, expected a file name");
  }
}

}  // namespace flange
