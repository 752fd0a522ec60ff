// EXPECT_CONTAINS(text, part): a message check that prints both strings when it fails (the suites
// link GoogleTest without GoogleMock, so HasSubstr is not available).
#pragma once

#include <string>

#include <gtest/gtest.h>

namespace envmap::test {

inline ::testing::AssertionResult text_contains(const char* text_expression, const char* part_expression,
                                                const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << text_expression << " does not contain " << part_expression
                                         << "\n  text: " << text << "\n  part: " << part;
}

}  // namespace envmap::test

#define EXPECT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(::envmap::test::text_contains, text, part)
