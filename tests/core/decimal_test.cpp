// The project's one float parser (src/core/decimal.hpp, behind parse_float on every target) against
// the host's C library: the same floats for
// the numbers people put in URLs, the same end of the number, ERANGE alike.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/decimal.hpp"
#include "native/files.hpp"

namespace {

using envmap::decimal_to_double;
using envmap::decimal_to_float;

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

namespace {

// Every number in the fuzz target's kept inputs and dictionary (fuzz/): the strings that probe the
// edges (e38, e-38, long mantissas), each cut out at every start position so that signs, points and
// exponents are met in every combination.
std::vector<std::string> fuzz_numbers() {
    std::vector<std::string> texts;
    std::vector<std::string> sources;
    const std::string fuzz = std::string(ENVMAP_SOURCE_DIR) + "/fuzz";
    sources.push_back(envmap::read_file(fuzz + "/fuzz_text.dict").value());
    for (const auto& entry : std::filesystem::directory_iterator(fuzz + "/regressions/fuzz_text"))
        sources.push_back(envmap::read_file(entry.path().string()).value());
    const std::string number_chars = "+-.0123456789eE";
    for (const std::string& source : sources)
        for (std::size_t at = 0; at < source.size(); ++at) {
            if (number_chars.find(source[at]) == std::string::npos) continue;
            const std::size_t end = source.find_first_not_of(number_chars, at);
            texts.push_back(source.substr(at, end == std::string::npos ? std::string::npos : end - at));
        }
    for (const char* edge : {"3.4028235e38", "3.4028236e38", "3.40282357e38", "1.17549435e-38", "1.1754942e-38",
                             "99999999999", "16777217", "0.1", "2.5e-1", "1e-45", "-0.0"})
        texts.push_back(edge);
    return texts;
}

TEST(Decimal, TheFuzzInputsWithinOneUnitInTheLastPlaceOfTheCLibrary) {
    const std::vector<std::string> texts = fuzz_numbers();
    ASSERT_GT(texts.size(), 100u);
    for (const std::string& text : texts) {
        char* expected_end = nullptr;
        char* actual_end = nullptr;
        errno = 0;
        const float expected = std::strtof(text.c_str(), &expected_end);
        const bool expected_range = errno == ERANGE;
        errno = 0;
        const float actual = decimal_to_float(text.c_str(), &actual_end);
        const bool actual_range = errno == ERANGE;
        ASSERT_EQ(actual_end - text.c_str(), expected_end - text.c_str()) << text;
        if (expected_range || actual_range) {
            // At the edges of the range the two may round to either side of FLT_MAX or FLT_MIN.
            EXPECT_TRUE(expected_range == actual_range || std::abs(double(bits(actual)) - double(bits(expected))) <= 1.0)
                << text;
            continue;
        }
        EXPECT_LE(std::abs(double(bits(actual)) - double(bits(expected))), 1.0) << text;
        const double expected_double = std::strtod(text.c_str(), nullptr);
        EXPECT_NEAR(decimal_to_double(text.c_str(), nullptr), expected_double, std::abs(expected_double) * 1e-14) << text;
    }
}

}  // namespace
