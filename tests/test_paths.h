// Where tests find shipped data and the reference data copied into the
// project (tests/data/reference/, its README gives each file's source).
#pragma once

#include <cstdlib>
#include <string>

namespace flange::testing {

inline std::string ReferenceDir() {
  const char* env = std::getenv("FLANGE_REFERENCE_DIR");
  return env ? env : FLANGE_REFERENCE_DIR;
}
inline std::string ContactRepo() { return ReferenceDir() + "/contact-repo/"; }
inline std::string SourceDir() { return FLANGE_SOURCE_DIR; }

}  // namespace flange::testing
