#include "flange/scans/preparation.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange::scans {
namespace {

// Runs `flange command args...` in `cwd` with stdout to `log` and stderr
// to `err`; the exit status (-1 when it could not start, 128 + signal).
int RunCommand(const std::filesystem::path& flange, const std::vector<std::string>& argv_text,
               const std::filesystem::path& cwd, const std::filesystem::path& log, const std::filesystem::path& err) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int er = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || er < 0 || dup2(out, 1) < 0 || dup2(er, 2) < 0 || chdir(cwd.c_str()) != 0) _exit(127);
    std::vector<char*> argv;
    std::vector<std::string> owned = argv_text;
    argv.push_back(const_cast<char*>(flange.c_str()));
    for (std::string& a : owned) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(flange.c_str(), argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", flange.c_str(), std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

std::string Quoted(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) {
    const bool plain = !a.empty() && a.find_first_of(" \t'\"\\$*?;&|<>()") == std::string::npos;
    s += (s.empty() ? "" : " ") + (plain ? a : "'" + a + "'");
  }
  return s;
}

}  // namespace

std::filesystem::path PreparedPath(const std::filesystem::path& folder, const PreparedInput& in) {
  return folder / "prepared" / in.file_name;
}

PreparationCounts PrepareInputs(const ScanDefinition& d, const std::vector<ScanCase>& cases,
                                const std::filesystem::path& folder, const std::filesystem::path& flange,
                                const std::function<void(const std::string&)>& progress) {
  PreparationCounts counts;
  std::map<std::string, const PreparedInput*> distinct;
  std::map<std::string, std::size_t> section_line;
  for (const ScanCase& c : cases)
    for (std::size_t k = 0; k < c.prepared.size(); ++k) {
      ++counts.uses;
      distinct.emplace(c.prepared[k].file_name, &c.prepared[k]);
      section_line[c.prepared[k].file_name] = d.prepare[k].line;
    }
  counts.distinct = static_cast<int>(distinct.size());
  if (distinct.empty()) return counts;
  std::filesystem::create_directories(folder / "prepared");
  for (const auto& [name, in] : distinct) {
    const std::filesystem::path target = PreparedPath(folder, *in);
    if (std::filesystem::is_regular_file(target)) {
      ++counts.cached;
      continue;
    }
    std::vector<std::string> args = {in->command};
    args.insert(args.end(), in->args.begin(), in->args.end());
    const std::string line = "flange " + Quoted(args);
    if (progress) progress("prepare: " + line);
    args.push_back("-o");
    args.push_back(target.string());
    const std::filesystem::path log = folder / "prepared" / (in->file_name + ".log");
    const std::filesystem::path err = folder / "prepared" / (in->file_name + ".err");
    const int rc = RunCommand(flange, args, d.file.parent_path(), log, err);
    std::string message;
    try {
      message = std::string(Trim(ReadTextFile(err)));
    } catch (const InputError&) {}
    std::error_code ec;
    std::filesystem::remove(err, ec);
    if (rc != 0 || !std::filesystem::is_regular_file(target)) {
      std::filesystem::remove(log, ec);
      const std::size_t nl = message.find('\n');
      if (nl != std::string::npos) message = message.substr(0, nl);
      throw InputError(d.file.string(), AtLine(section_line[name]),
                       line + " failed" + (message.empty() ? " (exit " + std::to_string(rc) + ")" : ": " + message));
    }
    WriteTextAtomically(folder / "prepared" / (in->file_name + ".txt"), line + "\n");
    ++counts.built;
  }
  return counts;
}

}  // namespace flange::scans
