// JSON text: the one format in which the core's structured answers cross to the page's JavaScript
// (src/web/*.cpp build their replies with these, web/*.js reads them with JSON.parse).
#pragma once

#include <string>
#include <string_view>

namespace envmap {

// `text` as a JSON string: quoted, with '"', '\\' and control characters escaped.
std::string json_string(std::string_view text);
// A number as JSON writes it (format_number's shortest form); NaN and the infinities, which JSON
// has not, as null.
std::string json_number(double value);

}  // namespace envmap
