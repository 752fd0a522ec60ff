#include "gl_version.hpp"

#include <cctype>
#include <string>

namespace envmap::desktop {
namespace {

// Reads the digits at `at`, moving past them; -1 if there are none.
int read_number(std::string_view text, std::size_t& at) {
    const std::size_t start = at;
    int value = 0;
    while (at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])) && at - start < 6)
        value = value * 10 + (text[at++] - '0');
    return at == start ? -1 : value;
}

}  // namespace

Result<GlVersion> parse_gl_version(std::string_view text) {
    std::string_view rest = text;
    constexpr std::string_view kEsPrefix = "OpenGL ES ";
    if (rest.substr(0, kEsPrefix.size()) == kEsPrefix) rest.remove_prefix(kEsPrefix.size());
    std::size_t at = 0;
    const int major = read_number(rest, at);
    if (major < 0 || at >= rest.size() || rest[at] != '.')
        return Error{"unreadable GL_VERSION \"" + std::string(text) + "\""};
    ++at;
    const int minor = read_number(rest, at);
    if (minor < 0) return Error{"unreadable GL_VERSION \"" + std::string(text) + "\""};
    return GlVersion{major, minor};
}

bool at_least(GlVersion version, GlVersion required) {
    return version.major != required.major ? version.major > required.major : version.minor >= required.minor;
}

}  // namespace envmap::desktop
