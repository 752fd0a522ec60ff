/* Preloaded (LD_PRELOAD) into every process of the asan test run; see the asan test preset.
 *
 * EGL and GLX load Mesa's driver (swrast_dri.so, libEGL_mesa.so, libGLX_mesa.so) with dlopen and
 * unload it with dlclose when the display goes (eglTerminate, XCloseDisplay). The driver's caches
 * hang off its own globals; once they are unmapped LeakSanitizer (and valgrind) count every such
 * block as leaked, and the report cannot even name the library any more, so no suppression can
 * match it. Keeping these libraries loaded until exit keeps their memory reachable: what is left
 * is what really leaks. Our own code is untouched; this is a test-environment shim only, built
 * without sanitizers. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stddef.h>
#include <string.h>

static int is_gl_driver(const char* path) {
    return path && (strstr(path, "_dri.so") || strstr(path, "libEGL_mesa.so") || strstr(path, "libGLX_mesa.so"));
}

int dlclose(void* handle) {
    static int (*real_dlclose)(void*);
    struct link_map* map = NULL;
    if (!real_dlclose) real_dlclose = (int (*)(void*))dlsym(RTLD_NEXT, "dlclose");
    if (dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map && is_gl_driver(map->l_name)) return 0;
    return real_dlclose(handle);
}
