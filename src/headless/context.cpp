#include "context.hpp"

#include <GL/osmesa.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace envmap {

const char* backend_name(Backend backend) { return backend == Backend::OSMesa ? "osmesa" : "egl"; }

namespace {

// EGL error codes as the spec writes them: 0x3009, not 12297.
std::string hex(EGLint code) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", unsigned(code));
    return text;
}

class OSMesaContextHolder final : public HeadlessContext {
public:
    ~OSMesaContextHolder() override {
        if (context_) OSMesaDestroyContext(context_);
    }
    GlProcAddress proc_address() const override {
        return [](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
    }

    static Result<std::unique_ptr<HeadlessContext>> create() {
        auto holder = std::make_unique<OSMesaContextHolder>();
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                  OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        holder->context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (!holder->context_) return Error{"OSMesaCreateContextAttribs failed to make a GL 3.3 core context"};
        // The context needs a buffer to be current; we draw into our own framebuffer object.
        if (!OSMesaMakeCurrent(holder->context_, holder->buffer_, GL_UNSIGNED_BYTE, 1, 1))
            return Error{"OSMesaMakeCurrent failed"};
        return std::unique_ptr<HeadlessContext>(std::move(holder));
    }

private:
    OSMesaContext context_ = nullptr;
    unsigned char buffer_[4] = {};
};

class EglContextHolder final : public HeadlessContext {
public:
    ~EglContextHolder() override {
        if (display_ == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    GlProcAddress proc_address() const override {
        return [](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); };
    }

    static Result<std::unique_ptr<HeadlessContext>> create() {
        auto holder = std::make_unique<EglContextHolder>();
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto has = [](const char* list, const char* name) { return list && std::strstr(list, name); };
        auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!get_platform_display) return Error{"EGL has no eglGetPlatformDisplayEXT"};

        // Mesa's surfaceless platform first; on drivers without it (NVIDIA), the first device.
        if (has(client, "EGL_MESA_platform_surfaceless"))
            holder->display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (holder->display_ == EGL_NO_DISPLAY && has(client, "EGL_EXT_platform_device")) {
            auto query_devices =
                reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
            EGLDeviceEXT devices[8];
            EGLint count = 0;
            if (query_devices && query_devices(8, devices, &count) && count > 0)
                holder->display_ = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
        }
        if (holder->display_ == EGL_NO_DISPLAY)
            return Error{"no surfaceless or device EGL display (EGL client extensions: " +
                         std::string(client ? client : "none") + ")"};
        if (!eglInitialize(holder->display_, nullptr, nullptr)) return Error{"eglInitialize failed"};
        if (!eglBindAPI(EGL_OPENGL_API)) return Error{"EGL cannot bind desktop OpenGL"};
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
        holder->context_ = eglCreateContext(holder->display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
        if (holder->context_ == EGL_NO_CONTEXT)
            return Error{"eglCreateContext failed to make a GL 3.3 core context (error " + hex(eglGetError()) + ")"};
        if (!eglMakeCurrent(holder->display_, EGL_NO_SURFACE, EGL_NO_SURFACE, holder->context_))
            return Error{"eglMakeCurrent without a surface failed"};
        return std::unique_ptr<HeadlessContext>(std::move(holder));
    }

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(Backend backend) {
    Result<std::unique_ptr<HeadlessContext>> context =
        backend == Backend::OSMesa ? OSMesaContextHolder::create() : EglContextHolder::create();
    const char* other = backend == Backend::OSMesa ? "egl" : "osmesa";
    if (!context)
        return Error{std::string("--backend ") + backend_name(backend) + ": " + context.error() +
                     "; try --backend " + other};
    if (Status loaded = load_gl((*context)->proc_address()); !loaded)
        return Error{std::string("--backend ") + backend_name(backend) + ": " + loaded.error() +
                     "; try --backend " + other};
    return context;
}

}  // namespace envmap
