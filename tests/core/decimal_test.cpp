// The web build's strtof (src/web/decimal.hpp) against the host's C library: the same floats for
// the numbers people put in URLs, the same end of the number, ERANGE alike.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "web/decimal.hpp"

namespace {

using envmap::web::decimal_to_double;
using envmap::web::decimal_to_float;

std::uint32_t bits(float value) {
    std::uint32_t out;
    std::memcpy(&out, &value, sizeof out);
    return out;
}

TEST(Decimal, SameFloatsAsTheCLibraryForUrlValues) {
    std::mt19937 random(42);
    for (int i = 0; i < 200000; ++i) {
        // Up to 7 significant digits, the point anywhere, an optional sign and exponent.
        const int digits = 1 + int(random() % 7);
        std::string text = random() % 3 == 0 ? "-" : (random() % 5 == 0 ? "+" : "");
        std::string number;
        for (int d = 0; d < digits; ++d) number += char('0' + random() % 10);
        const int point = int(random() % (digits + 2)) - 1;  // -1: no point
        if (point >= 0) number.insert(std::size_t(point), ".");
        text += number;
        if (random() % 4 == 0) text += "e" + std::to_string(int(random() % 7) - 3);
        char* expected_end = nullptr;
        char* actual_end = nullptr;
        const float expected = std::strtof(text.c_str(), &expected_end);
        const float actual = decimal_to_float(text.c_str(), &actual_end);
        ASSERT_EQ(bits(actual), bits(expected)) << text;
        ASSERT_EQ(actual_end - text.c_str(), expected_end - text.c_str()) << text;
    }
}

TEST(Decimal, WhereTheNumberEnds) {
    for (const char* text : {"", "+", "-", ".", "+.", "1.", ".5", "1e", "1e+", "1E-2", "1e5x", "--1", "1.2.3",
                             "00012", "0.000", "-0", "0e", "7e-", "12e3e4", "x1"}) {
        char* expected_end = nullptr;
        char* actual_end = nullptr;
        const float expected = std::strtof(text, &expected_end);
        const float actual = decimal_to_float(text, &actual_end);
        EXPECT_EQ(bits(actual), bits(expected)) << '"' << text << '"';
        EXPECT_EQ(actual_end - text, expected_end - text) << '"' << text << '"';
    }
}

TEST(Decimal, OutOfRangeSetsErrno) {
    for (const char* text : {"1e39", "-4e38", "1e-50", "1e-40", "123456789e31"}) {
        errno = 0;
        decimal_to_float(text, nullptr);
        EXPECT_EQ(errno, ERANGE) << text;
    }
    for (const char* text : {"3.4e38", "1.2e-38", "0", "0e999"}) {
        errno = 0;
        decimal_to_float(text, nullptr);
        EXPECT_EQ(errno, 0) << text;
    }
}

TEST(Decimal, LongNumbersWithinOneUnitInTheLastPlace) {
    std::mt19937 random(7);
    for (int i = 0; i < 20000; ++i) {
        std::string text = std::to_string(random() % 1000) + "." + std::to_string(random()) + std::to_string(random()) +
                           "e" + std::to_string(int(random() % 60) - 30);
        const float expected = std::strtof(text.c_str(), nullptr);
        const float actual = decimal_to_float(text.c_str(), nullptr);
        ASSERT_LE(std::abs(double(bits(actual)) - double(bits(expected))), 1.0) << text;
        const double expected_double = std::strtod(text.c_str(), nullptr);
        ASSERT_NEAR(decimal_to_double(text.c_str(), nullptr), expected_double, std::abs(expected_double) * 1e-14) << text;
    }
}

}  // namespace
