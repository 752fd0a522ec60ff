#include "parse.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "decimal.hpp"

namespace envmap {
namespace {

std::string quoted(std::string_view text) {
    std::string out = "\"";
    for (char c : text.substr(0, 64)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
    return out + (text.size() > 64 ? "...\"" : "\"");
}

// What each parser below expected, in words. The words are here, in a cold function, and not at
// the call (see expected in parse.hpp): the parsers run on every load of the course page, and the
// text stays out of its first module.
enum class Words { Number, WholeNumber, Vector, Size, SizeRange, Switch, UnknownPart, Parts };
[[gnu::noinline, gnu::cold]] const char* words(Words what) {
    switch (what) {
        case Words::Number: return "a number";
        case Words::WholeNumber: return "a whole number";
        case Words::Vector: return "three numbers x,y,z";
        case Words::Size: return "WIDTHxHEIGHT (e.g. 512x512)";
        case Words::SizeRange: return "WIDTHxHEIGHT with each";
        case Words::Switch: return "on or off (or 1 or 0)";
        case Words::UnknownPart: return "unknown part ";
        case Words::Parts: return ": expected 1, 2, 3 or 4 (W07P1 to W07P4), 5 (the glass sphere) or 6 (the environment as light)";
    }
    return "";
}

[[gnu::noinline, gnu::cold]] Error unknown_part(std::string_view text) {
    return Error{words(Words::UnknownPart) + quoted(text) + words(Words::Parts)};
}

}  // namespace

// Out of line and cold: the parsers' own code stays small where it runs on every load (the course
// page's first module, where no message is ever built on the way to the first frame).
Error expected(const char* what, std::string_view got) {
    return Error{std::string("expected ") + what + ", got " + quoted(got)};
}
Error expected_from(const char* what, double min, double max, std::string_view got) {
    return Error{std::string("expected ") + what + " from " + format_number(min) + " to " + format_number(max) +
                 ", got " + quoted(got)};
}

Result<float> parse_float(std::string_view text) {
    const std::string copy(text);  // the parser needs a terminated string
    const bool plain = !copy.empty() && copy.find_first_not_of("+-.0123456789eE") == std::string::npos;
    char* end = nullptr;
    errno = 0;
    const float value = plain ? decimal_to_float(copy.c_str(), &end) : 0.0f;
    if (!plain || end != copy.c_str() + copy.size() || errno == ERANGE || !std::isfinite(value))
        return expected(words(Words::Number), text);
    return value;
}

std::string format_number(double value) {
    const long long thousandths = std::llround(std::fmax(-1e12, std::fmin(1e12, value)) * 1000.0);
    const unsigned long long magnitude = thousandths < 0 ? 0ull - (unsigned long long)thousandths : thousandths;
    std::string text = std::to_string(magnitude / 1000);
    if (const unsigned long long rest = magnitude % 1000; rest) {
        std::string digits = std::to_string(1000 + rest).substr(1);
        while (digits.back() == '0') digits.pop_back();
        text += "." + digits;
    }
    return (thousandths < 0 ? "-" : "") + text;
}

Result<float> parse_float(std::string_view text, float min, float max) {
    Result<float> value = parse_float(text);
    if (!value || *value < min || *value > max)
        return expected_from(words(Words::Number), min, max, text);
    return value;
}

// An optional sign, then decimal digits and nothing else (what strtol reads of a whole word, on
// every target alike; the C library's strtol is larger code in the page's first module).
Result<int> parse_int(std::string_view text, int min, int max) {
    const bool sign = text.size() > 1 && (text[0] == '+' || text[0] == '-');
    long long value = 0;
    bool whole = !text.empty();
    for (std::size_t i = sign; i < text.size() && whole; ++i) {
        whole = text[i] >= '0' && text[i] <= '9' && value <= (std::numeric_limits<long long>::max() - 9) / 10;
        if (whole) value = value * 10 + (text[i] - '0');
    }
    if (!whole) return expected(words(Words::WholeNumber), text);
    if (text[0] == '-') value = -value;
    if (value < min || value > max) return expected_from(words(Words::WholeNumber), min, max, text);
    return int(value);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> pieces;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find(separator), text.size());
        pieces.push_back(text.substr(0, end));
        text.remove_prefix(std::min(end + 1, text.size()));
    }
    return pieces;
}

Result<glm::vec3> parse_vec3(std::string_view text) {
    glm::vec3 v;
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos))
            return expected(words(Words::Vector), text);
        Result<float> component = parse_float(rest.substr(0, comma));
        if (!component) return expected(words(Words::Vector), text);
        v[i] = *component;
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    }
    return v;
}

Result<Size> parse_size(std::string_view text) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) return expected(words(Words::Size), text);
    Result<int> width = parse_int(text.substr(0, x), 1, kMaxFramebufferSide);
    Result<int> height = parse_int(text.substr(x + 1), 1, kMaxFramebufferSide);
    if (!width || !height)
        return expected_from(words(Words::SizeRange), 1, kMaxFramebufferSide, text);
    return Size{*width, *height};
}

Result<Part> parse_part(std::string_view text) {
    Result<int> part = parse_int(text, 1, kPartCount);
    if (!part) return unknown_part(text);
    return Part(*part);
}

Result<bool> parse_bool(std::string_view text) {
    static const char* const kWords[] = {"0", "false", "off", "no", "1", "true", "on", "yes"};  // off, then on
    for (int i = 0; i < 8; ++i)
        if (text == kWords[i]) return i >= 4;
    return expected(words(Words::Switch), text);
}

}  // namespace envmap
