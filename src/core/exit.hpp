// The exit statuses of the native programs (envmap-render and envmap), for scripts.
#pragma once

namespace envmap {

enum Exit : int {
    kExitOk = 0,
    kExitDiffers = 1,       // envmap-render --compare: the picture differs from the reference
    kExitBadOption = 2,     // a command-line option is wrong
    kExitBadInput = 3,      // an input file (texture, shader) is missing or wrong, or an output cannot be written
    kExitNoContext = 4,     // no GL context or window
    kExitRenderFailed = 5,  // the GL side failed
};

}  // namespace envmap
