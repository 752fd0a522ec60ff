// Decimal text to float and double, as strtof and strtod do for what core/parse.cpp passes them, on
// every target (the web build also puts these in place of the C library's strtof and strtod):
// [+-]digits[.digits][(e|E)[+-]digits]. *end is set past the number (to `text` when there is
// none); errno = ERANGE on overflow and on underflow below the normal range.
//
// A number with up to 7 significant digits and a decimal exponent within +-10 (every value a
// person types into a URL) is computed with one correctly rounded float operation on exact
// operands: exactly the float a correct strtof gives. Other numbers go through double, which may
// differ from a correctly rounded float in the last bit, in rare halfway cases.
#pragma once

namespace envmap {

float decimal_to_float(const char* text, char** end);
double decimal_to_double(const char* text, char** end);

}  // namespace envmap
