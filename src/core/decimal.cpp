// Decimal numbers to float and double: see decimal.hpp.
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdint>

#include "decimal.hpp"

namespace envmap {
namespace {

struct Decimal {
    bool negative = false;
    std::uint64_t mantissa = 0;  // up to 19 significant digits
    int exponent = 0;            // value = mantissa * 10^exponent
    bool truncated = false;      // non-zero digits beyond the 19th were dropped
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Scans a decimal number; sets *end past it, or to `text` when there is none.
Decimal scan(const char* text, char** end) {
    Decimal number;
    const char* p = text;
    if (*p == '+' || *p == '-') number.negative = *p++ == '-';
    int digits = 0, significant = 0;
    for (bool fraction = false;; ++p) {
        if (*p == '.' && !fraction) {
            fraction = true;
            continue;
        }
        if (!is_digit(*p)) break;
        ++digits;
        if (number.mantissa == 0 && *p == '0') {
            if (fraction) --number.exponent;  // zeros after the point before the first digit
        } else if (significant < 19) {
            number.mantissa = number.mantissa * 10 + std::uint64_t(*p - '0');
            ++significant;
            if (fraction) --number.exponent;
        } else {
            number.truncated |= *p != '0';
            if (!fraction) ++number.exponent;
        }
    }
    if (digits == 0) {
        if (end) *end = const_cast<char*>(text);
        return Decimal{};
    }
    if (*p == 'e' || *p == 'E') {  // an exponent only counts with digits: "1e" is 1, then "e"
        const char* q = p + 1;
        bool negative = false;
        if (*q == '+' || *q == '-') negative = *q++ == '-';
        if (is_digit(*q)) {
            int value = 0;
            for (; is_digit(*q); ++q) value = value < 100000 ? value * 10 + (*q - '0') : value;
            number.exponent += negative ? -value : value;
            p = q;
        }
    }
    if (end) *end = const_cast<char*>(p);
    return number;
}

// 10^e for e >= 0, by squaring: within a few units in the last place of a double.
double power_of_ten(int e) {
    static const double squares[] = {1e1, 1e2, 1e4, 1e8, 1e16, 1e32, 1e64, 1e128, 1e256};
    if (e >= 512) return HUGE_VAL;
    double result = 1.0;
    for (int bit = 0; bit < 9; ++bit)
        if (e & (1 << bit)) result *= squares[bit];
    return result;
}

double to_double(const Decimal& number) {
    const double m = double(number.mantissa);
    return number.exponent >= 0 ? m * power_of_ten(number.exponent) : m / power_of_ten(-number.exponent);
}

}  // namespace

float decimal_to_float(const char* text, char** end) {
    const Decimal number = scan(text, end);
    if (number.mantissa == 0) return number.negative ? -0.0f : 0.0f;
    static const float exact[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
    const int e = number.exponent;
    float value;
    if (!number.truncated && number.mantissa <= (1u << 24) && e >= -10 && e <= 10)
        value = e >= 0 ? float(number.mantissa) * exact[e] : float(number.mantissa) / exact[-e];
    else
        value = float(to_double(number));
    if (std::isinf(value) || value < FLT_MIN) errno = ERANGE;  // overflow, or underflow below normal
    return number.negative ? -value : value;
}

double decimal_to_double(const char* text, char** end) {
    const Decimal number = scan(text, end);
    const double value = number.mantissa == 0 ? 0.0 : to_double(number);
    if (number.mantissa != 0 && (std::isinf(value) || value < DBL_MIN)) errno = ERANGE;
    return number.negative ? -value : value;
}

}  // namespace envmap
