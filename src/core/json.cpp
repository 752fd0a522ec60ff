#include "json.hpp"

#include <cmath>

#include "parse.hpp"

namespace envmap {

std::string json_string(std::string_view text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            out += "\\u00";
            out += "0123456789abcdef"[(c >> 4) & 15];
            out += "0123456789abcdef"[c & 15];
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string json_number(double value) { return std::isfinite(value) ? format_number(value) : "null"; }

}  // namespace envmap
