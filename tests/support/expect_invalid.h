#pragma once
// The check that validation at an edge throws InvalidArgument naming the
// offending field, with a message that shows the value.
#include <gtest/gtest.h>

#include <string>

#include "tsm/common/error.h"

namespace tsm::test {

enum class Message {
  kEquals,              ///< what() is exactly `expected`
  kStartsWithFieldHas,  ///< what() starts with "field: " and contains `expected`
  kContains,            ///< what() contains `expected`
};

/// Runs `make` and checks that it throws InvalidArgument with field() ==
/// `field` and a message matching `expected` as `match` says.
template <typename F>
void ExpectInvalid(F&& make, const std::string& field, const std::string& expected,
                   Message match = Message::kEquals) {
  try {
    make();
    ADD_FAILURE() << "expected InvalidArgument for " << field;
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), field);
    const std::string what = e.what();
    switch (match) {
      case Message::kEquals:
        EXPECT_EQ(what, expected);
        break;
      case Message::kStartsWithFieldHas:
        EXPECT_EQ(what.rfind(field + ": ", 0), 0u) << what;
        [[fallthrough]];
      case Message::kContains:
        EXPECT_NE(what.find(expected), std::string::npos) << what;
        break;
    }
  }
}

}  // namespace tsm::test
