// Parsing of every textual input: command-line values and URL query values alike. Each function
// returns the value or a message that says what was expected; the caller prefixes the option.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "frame.hpp"
#include "limits.hpp"
#include "result.hpp"

namespace envmap {

struct Size {
    int width = 0;
    int height = 0;
};

// A number as a person writes it, for messages and the page: at most 3 decimals, no trailing
// zeros ("1.6", "-0.25", "45"); for values within +-1e9 (beyond, the nearest of those). No printf:
// its float formatting would double the web page's code.
std::string format_number(double value);

// "expected WHAT, got \"TEXT\"" and "expected WHAT from MIN to MAX, got \"TEXT\"" (TEXT cut at 64
// characters, unprintable ones as ?): built out of line, never inlined into a parser.
[[gnu::noinline, gnu::cold]] Error expected(const char* what, std::string_view got);
[[gnu::noinline, gnu::cold]] Error expected_from(const char* what, double min, double max, std::string_view got);

// The pieces of `text` between `separator`s, in order: "a\n\nb" gives "a", "" and "b"; a separator
// at the end adds no empty piece, and "" gives none. They point into `text`.
std::vector<std::string_view> split(std::string_view text, char separator);

Result<float> parse_float(std::string_view text);            // finite decimal number
Result<float> parse_float(std::string_view text, float min, float max);  // ... from min to max
Result<int> parse_int(std::string_view text, int min, int max);
Result<glm::vec3> parse_vec3(std::string_view text);         // "x,y,z", finite
Result<Size> parse_size(std::string_view text);              // "WxH", 1..kMaxFramebufferSide
Result<Part> parse_part(std::string_view text);              // 1..5
Result<bool> parse_bool(std::string_view text);              // on/off, 1/0, true/false, yes/no

}  // namespace envmap
