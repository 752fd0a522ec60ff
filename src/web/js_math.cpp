// The C library's trigonometry and pow for the page's standalone envmap.wasm, as the browser's
// Math functions (imported from web/main.js's glue): musl's float range reduction alone was 5 KB
// for the few calls a frame makes (Emscripten's -sJS_MATH does the same with its own runtime,
// which this module does without). Defining them here keeps musl's object files out of the link.
#define ENVMAP_MATH_IMPORT(name) __attribute__((import_module("env"), import_name(#name)))

extern "C" {
ENVMAP_MATH_IMPORT(Math_sin) double envmap_math_sin(double);
ENVMAP_MATH_IMPORT(Math_cos) double envmap_math_cos(double);
ENVMAP_MATH_IMPORT(Math_tan) double envmap_math_tan(double);
ENVMAP_MATH_IMPORT(Math_asin) double envmap_math_asin(double);
ENVMAP_MATH_IMPORT(Math_atan2) double envmap_math_atan2(double, double);
ENVMAP_MATH_IMPORT(Math_pow) double envmap_math_pow(double, double);

float sinf(float x) { return float(envmap_math_sin(x)); }
float cosf(float x) { return float(envmap_math_cos(x)); }
float tanf(float x) { return float(envmap_math_tan(x)); }
float asinf(float x) { return float(envmap_math_asin(x)); }
float atan2f(float y, float x) { return float(envmap_math_atan2(y, x)); }
float powf(float x, float y) { return float(envmap_math_pow(x, y)); }
double sin(double x) { return envmap_math_sin(x); }
double cos(double x) { return envmap_math_cos(x); }
double tan(double x) { return envmap_math_tan(x); }
double asin(double x) { return envmap_math_asin(x); }
double atan2(double y, double x) { return envmap_math_atan2(y, x); }
double pow(double x, double y) { return envmap_math_pow(x, y); }
}
