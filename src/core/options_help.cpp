// --help's lines for the scene options, from options.def: "  --name VALUE" and the help wrapped
// beside it, the default taken from a default SceneOptions where the help does not say one. The
// native programs link it; the course page, which has no --help, does not.
#include <string>
#include <string_view>

#include "options.hpp"

namespace envmap {
namespace {

struct OptionHelp {
    const char* name;
    const char* value;
    const char* help;
};
constexpr OptionHelp kHelp[] = {
#define ENVMAP_OPTION(name, kind, min, max, step, in_view, field, value, help) {#name, value, help},
#include "options.def"
#undef ENVMAP_OPTION
};

constexpr std::size_t kIndent = 23;  // the column the help starts at
constexpr std::size_t kWidth = 96;   // no line longer

}  // namespace

std::string scene_options_help() {
    static const SceneOptions defaults;
    std::string text;
    for (const OptionHelp& entry : kHelp) {
        std::string help = entry.help;
        if (help.find("(default") == std::string::npos)
            help += " (default " + option_value(*find_option(entry.name), defaults) + ")";
        std::string line = "  --" + std::string(entry.name) + " " + entry.value;
        line.resize(std::max(line.size() + 1, kIndent), ' ');
        // Word by word, wrapped at kWidth onto lines indented to kIndent.
        std::size_t at = 0;
        bool first = true;
        while (at < help.size()) {
            std::size_t next = help.find(' ', at);
            if (next == std::string::npos) next = help.size();
            const std::string_view word = std::string_view(help).substr(at, next - at);
            if (!first && line.size() + 1 + word.size() > kWidth) {
                text += line + "\n";
                line = std::string(kIndent, ' ');
                first = true;
            }
            line += (first ? "" : " ") + std::string(word);
            first = false;
            at = next + 1;
        }
        text += line + "\n";
    }
    return text;
}

}  // namespace envmap
