// The verdict of the readers' fuzz tests on one malformed input: it is read
// (it was valid after all), or refused with an InputError of one line that
// names its file; any other exception fails the test (a crash ends it).
#pragma once
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <typeinfo>

#include "flange/formats/error.h"

namespace flange::testing {

struct InputOutcomes {
  int read = 0, refused = 0;
};

// Calls read() and counts its outcome in o; `file` is the path the message
// must name (empty: not checked), `what` names the input in a failure.
template <class F>
void ExpectReadOrRefused(const std::string& what, const std::string& file, InputOutcomes* o, F read) {
  try {
    read();
    ++o->read;
  } catch (const InputError& e) {
    ++o->refused;
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << what << ": " << msg;
    if (!file.empty()) {
      EXPECT_NE(msg.find(file), std::string::npos) << what << ": the message names no file: " << msg;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << typeid(e).name() << " instead of InputError: " << e.what();
  }
}

}  // namespace flange::testing
