// The C library's strtof, strtod and strtold, replaced for the web build. The library's go through
// a long-double decimal scanner that was about a quarter of the page's wasm; the project's own
// parser (core/decimal.hpp, behind parse_float on every target) is enough. The three share one
// object file in the library: defining all three keeps that file out of the link (and if it is
// ever pulled in anyway, the link fails loudly with a duplicate symbol). Nothing of ours calls
// them; they satisfy libc++'s std::stof and friends.
#include "core/decimal.hpp"

extern "C" float strtof(const char* text, char** end) { return envmap::decimal_to_float(text, end); }
extern "C" double strtod(const char* text, char** end) { return envmap::decimal_to_double(text, end); }
extern "C" long double strtold(const char* text, char** end) { return envmap::decimal_to_double(text, end); }
