// A small strtof for the web build. The C library's goes through a long-double decimal scanner
// that was about a quarter of the page's wasm; the numbers of a URL (an eye position, a field of
// view) need far less (decimal.hpp). These definitions take the place of the library's strtof,
// strtod and strtold, which share one object file there: defining all three keeps that file out of
// the link (and if it is ever pulled in anyway, the link fails loudly with a duplicate symbol).
// Only strtof is used, by core/parse.cpp's parse_float; strtod and strtold only satisfy libc++'s
// std::stod and friends, which nothing calls. tests/web/decimal_test.cpp checks them against the
// host's C library.
#include "decimal.hpp"

extern "C" float strtof(const char* text, char** end) { return envmap::web::decimal_to_float(text, end); }
extern "C" double strtod(const char* text, char** end) { return envmap::web::decimal_to_double(text, end); }
extern "C" long double strtold(const char* text, char** end) { return envmap::web::decimal_to_double(text, end); }
