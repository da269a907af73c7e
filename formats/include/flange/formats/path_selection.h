// Which datasets of a file to keep, by shell-style patterns over their paths
// (fnmatch(3) with FNM_PATHNAME: `*` and `?` stay within one name, `[...]`
// sets), written without the leading '/': "wheelset*/*/Y", "sensors".
// A pattern that matches a group keeps everything below it. A path is kept
// when it matches an `include` pattern (or there are none) and no `exclude`
// pattern; the paths in `always` are kept whatever the patterns say.
#pragma once
#include <string>
#include <vector>

namespace flange::h5 {

class PathSelection {
 public:
  PathSelection() = default;  // keeps everything
  PathSelection(std::vector<std::string> include, std::vector<std::string> exclude,
                std::vector<std::string> always = {});
  // path: "/a/b/c" or "a/b/c"
  bool Keeps(const std::string& path) const;
  bool KeepsAll() const { return include_.empty() && exclude_.empty(); }
  // the patterns (include, then exclude) that match none of `paths`: a
  // pattern that selects nothing is most likely misspelt
  std::vector<std::string> Unmatched(const std::vector<std::string>& paths) const;
  // the patterns in words: "include a, b; exclude c"
  std::string Describe() const;
  // the first pattern that is empty or not a valid pattern, with why ("" when all are)
  static std::string Problem(const std::vector<std::string>& patterns);

 private:
  std::vector<std::string> include_, exclude_, always_;
};

}  // namespace flange::h5
