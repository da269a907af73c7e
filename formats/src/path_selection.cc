#include "flange/formats/path_selection.h"

#include <fnmatch.h>

#include <algorithm>

namespace flange::h5 {
namespace {

std::string Relative(const std::string& path) { return path.empty() || path[0] != '/' ? path : path.substr(1); }

// `pattern` matches `path` or one of the groups above it
bool Matches(const std::string& pattern, const std::string& path) {
  for (std::size_t end = path.find('/');; end = path.find('/', end + 1)) {
    const std::string prefix = end == std::string::npos ? path : path.substr(0, end);
    if (fnmatch(pattern.c_str(), prefix.c_str(), FNM_PATHNAME) == 0) return true;
    if (end == std::string::npos) return false;
  }
}

std::vector<std::string> Relatives(std::vector<std::string> v) {
  for (std::string& p : v) p = Relative(p);
  return v;
}

}  // namespace

PathSelection::PathSelection(std::vector<std::string> include, std::vector<std::string> exclude,
                             std::vector<std::string> always)
    : include_(Relatives(std::move(include))),
      exclude_(Relatives(std::move(exclude))),
      always_(Relatives(std::move(always))) {}

bool PathSelection::Keeps(const std::string& path) const {
  const std::string p = Relative(path);
  if (std::find(always_.begin(), always_.end(), p) != always_.end()) return true;
  if (!include_.empty() &&
      std::none_of(include_.begin(), include_.end(), [&](const std::string& q) { return Matches(q, p); }))
    return false;
  return std::none_of(exclude_.begin(), exclude_.end(), [&](const std::string& q) { return Matches(q, p); });
}

std::vector<std::string> PathSelection::Unmatched(const std::vector<std::string>& paths) const {
  std::vector<std::string> out;
  for (const std::vector<std::string>* patterns : {&include_, &exclude_})
    for (const std::string& q : *patterns)
      if (std::none_of(paths.begin(), paths.end(), [&](const std::string& p) { return Matches(q, Relative(p)); }))
        out.push_back(q);
  return out;
}

std::string PathSelection::Describe() const {
  auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (const std::string& p : v) out += (out.empty() ? "" : ", ") + p;
    return out;
  };
  std::string out;
  if (!include_.empty()) out = "include " + list(include_);
  if (!exclude_.empty()) out += (out.empty() ? "exclude " : "; exclude ") + list(exclude_);
  return out.empty() ? "everything" : out;
}

std::string PathSelection::Problem(const std::vector<std::string>& patterns) {
  for (const std::string& p : patterns) {
    if (Relative(p).empty()) return "an empty pattern";
    // an unclosed '[' set never matches anything: say so rather than select nothing
    const std::size_t open = p.find('[');
    if (open != std::string::npos && p.find(']', open + 1) == std::string::npos)
      return "'" + p + "' has an unclosed '['";
  }
  return "";
}

}  // namespace flange::h5
