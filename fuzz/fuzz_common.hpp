// What the fuzz targets share: reading the input as fields, and checks that stop the run loudly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace envmap::fuzz {

// A broken promise of the code under test: print it and abort, so that libFuzzer (or the replay
// test) reports the input.
[[noreturn]] inline void fail(const char* what, const std::string& detail = {}) {
    std::fprintf(stderr, "fuzz check failed: %s%s%s\n", what, detail.empty() ? "" : ": ", detail.c_str());
    std::abort();
}

inline void check(bool ok, const char* what, const std::string& detail = {}) {
    if (!ok) fail(what, detail);
}

// Every message is one line of text, a user can read it and a page can show it: not empty, no
// control characters (a newline or an escape sequence from a file name or a URL value included).
inline void check_message(const std::string& message, std::string_view must_start = {}) {
    check(!message.empty(), "empty error message");
    for (unsigned char c : message) check(c >= 0x20 && c != 0x7f, "control character in message", message);
    if (!must_start.empty()) check(message.rfind(must_start, 0) == 0, "message does not name its input", message);
}

// Consumes the input from the front.
class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size) : rest_(reinterpret_cast<const char*>(data), size) {}
    bool empty() const { return rest_.empty(); }
    std::uint8_t byte() {
        if (rest_.empty()) return 0;
        const std::uint8_t value = std::uint8_t(rest_[0]);
        rest_.remove_prefix(1);
        return value;
    }
    std::uint16_t u16() { return std::uint16_t(byte() | byte() << 8); }
    std::string_view take(std::size_t count) {
        const std::string_view part = rest_.substr(0, count);
        rest_.remove_prefix(part.size());
        return part;
    }
    std::string_view rest() { return take(rest_.size()); }

private:
    std::string_view rest_;
};

}  // namespace envmap::fuzz
