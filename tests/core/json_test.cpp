// The JSON the core writes for the page (core/json.hpp): strings escaped so that JSON.parse gives
// them back as they were, numbers in their shortest form, and null where JSON has no number.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/json.hpp"

namespace envmap {
namespace {

TEST(Json, StringsAreQuotedAndEscaped) {
    EXPECT_EQ(json_string("posx.png"), "\"posx.png\"");
    EXPECT_EQ(json_string("a \"quoted\" name\\path"), "\"a \\\"quoted\\\" name\\\\path\"");
    EXPECT_EQ(json_string("line\nbreak\ttab\x01"), "\"line\\u000abreak\\u0009tab\\u0001\"");
    EXPECT_EQ(json_string("h\xc3\xa9"), "\"h\xc3\xa9\"") << "UTF-8 passes as it is";
    EXPECT_EQ(json_string(""), "\"\"");
}

TEST(Json, NumbersAreShortAndInfinityIsNull) {
    EXPECT_EQ(json_number(35.0), "35");
    EXPECT_EQ(json_number(47.65), "47.65");
    EXPECT_EQ(json_number(-0.5), "-0.5");
    EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
    EXPECT_EQ(json_number(std::nan("")), "null");
}

}  // namespace
}  // namespace envmap
