// envmap-bench: warm frame times of the headless renderer, inside one process.
//
//   envmap-bench --backend osmesa|egl [--cubemap DIR] [--sizes 512,1024] [--parts 1,2,3,4]
//                [--subdivisions N] [--frames N] [--warmup N] [any scene option: --tonemap clamp ...]
//
// One context, one Renderer, the textures uploaded once; then for each size and part: `warmup`
// untimed frames, and `frames` timed frames of two kinds: draw + glFinish (the GPU work alone),
// and draw + read_pixels (what envmap-render does to turn out a picture); then part 6's CPU work
// (the spherical harmonics of six 1024^2 faces, the DFG table). Prints one JSON object.
// Start-up to the first PNG is timed from outside, by bench/run.mjs, as envmap-render's wall time.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/lighting.hpp"
#include "core/options.hpp"
#include "core/parse.hpp"
#include "gl/renderer.hpp"
#include "headless/context.hpp"
#include "native/assets.hpp"

using namespace envmap;

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "envmap-bench: %s\n", message.c_str());
    return 1;
}

std::vector<int> parse_list(const std::string& text) {
    std::vector<int> values;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');) values.push_back(std::stoi(item));
    return values;
}

std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

std::string json_list(const std::vector<double>& values) {
    std::string out = "[";
    char buffer[32];
    for (std::size_t i = 0; i < values.size(); ++i) {
        std::snprintf(buffer, sizeof buffer, "%s%.4f", i ? "," : "", values[i]);
        out += buffer;
    }
    return out + "]";
}

double now_ms() {
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double, std::milli>(clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
    Backend backend = Backend::OSMesa;
    SceneOptions scene;
    std::vector<int> sizes{512, 1024}, parts{1, 2, 3, 4};
    int frames = 20, warmup = 3;
    for (int i = 1; i < argc; ++i) {
        const std::string name = argv[i];
        if (i + 1 >= argc) return fail(name + ": needs a value");
        const std::string value = argv[++i];
        if (name == "--backend") {
            if (value != "osmesa" && value != "egl") return fail("--backend: osmesa or egl");
            backend = value == "egl" ? Backend::Egl : Backend::OSMesa;
        } else if (name == "--cubemap") {
            scene.cubemap = value;
        } else if (name == "--sizes") {
            sizes = parse_list(value);
        } else if (name == "--parts") {
            parts = parse_list(value);
        } else if (name == "--subdivisions") {
            scene.frame.subdivisions = std::stoi(value);
        } else if (name == "--frames") {
            frames = std::max(1, std::stoi(value));
        } else if (name == "--warmup") {
            warmup = std::max(0, std::stoi(value));
        } else {
            // Any scene option of the core's table (--tonemap clamp, --roughness 0.5, ...).
            Result<bool> applied = apply_scene_option(Argument{name.substr(2), value, true}, scene);
            if (!applied) return fail(applied.error());
            if (!*applied) return fail(name + ": unknown option");
        }
    }

    const double start = now_ms();
    Result<SceneTextures> textures = load_scene_textures(scene);
    if (!textures) return fail(textures.error());
    Result<ShaderSources> shaders = load_shaders();
    if (!shaders) return fail(shaders.error());
    const double loaded = now_ms();
    Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create(backend);
    if (!context) return fail(context.error());
    const double context_made = now_ms();
    Result<Renderer> renderer = Renderer::create(*shaders);
    if (!renderer) return fail(renderer.error());
    renderer->set_cube_map(textures->cube_map);
    renderer->set_normal_map(textures->normal_map);
    glFinish();
    const double uploaded = now_ms();

    std::printf("{\"backend\":%s,\"gl\":%s,\"face\":%d,\"subdivisions\":%d,\"frames\":%d,"
                "\"load_ms\":%.3f,\"context_ms\":%.3f,\"setup_ms\":%.3f,\"results\":[",
                json_string(backend_name(backend)).c_str(), json_string(gl_description()).c_str(),
                textures->cube_map.faces[0].width, scene.frame.subdivisions, frames, loaded - start,
                context_made - loaded, uploaded - context_made);
    bool first = true;
    for (int size : sizes) {
        Result<RenderTarget> target = RenderTarget::create(size, size);
        if (!target) return fail(target.error());
        target->bind();
        Frame frame = scene.frame;
        frame.width = frame.height = size;
        for (int part : parts) {
            frame.part = Part(part);
            for (int i = 0; i < warmup; ++i) renderer->draw(renderer->describe(frame)), read_pixels(size, size);
            std::vector<double> finish, readback;
            for (int i = 0; i < frames; ++i) {
                const double t0 = now_ms();
                renderer->draw(renderer->describe(frame));
                glFinish();
                finish.push_back(now_ms() - t0);
            }
            for (int i = 0; i < frames; ++i) {
                const double t0 = now_ms();
                renderer->draw(renderer->describe(frame));
                const Image image = read_pixels(size, size);
                readback.push_back(now_ms() - t0);
                if (image.rgba.empty()) return fail("read_pixels returned nothing");
            }
            std::printf("%s{\"size\":%d,\"part\":%d,\"finish_ms\":%s,\"readback_ms\":%s}", first ? "" : ",", size,
                        part, json_list(finish).c_str(), json_list(readback).c_str());
            first = false;
        }
    }
    // Part 6's work on the CPU when an environment comes in: its spherical harmonics (six faces of
    // 1024^2, 8-bit, decoded from sRGB), and the DFG table, made once (core/lighting.hpp).
    CubeMap faces;
    for (int face = 0; face < kFaceCount; ++face) {
        Image& image = faces.faces[face];
        image.width = image.height = 1024;
        image.rgba.resize(std::size_t(1024) * 1024 * 4);
        for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = std::uint8_t((i * 7 + std::size_t(face) * 31) & 0xff);
    }
    std::vector<double> projection, table;
    for (int i = 0; i < 5; ++i) {
        const double t0 = now_ms();
        const Sh9 radiance = project_radiance(faces);
        projection.push_back(now_ms() - t0);
        if (!(radiance[0].x > 0.0)) return fail("project_radiance gave nothing");
    }
    for (int i = 0; i < 3; ++i) {
        const double t0 = now_ms();
        if (dfg_table().empty()) return fail("dfg_table gave nothing");
        table.push_back(now_ms() - t0);
    }
    std::printf("],\"lighting\":{\"sh_six_1024_ms\":%s,\"dfg_table_ms\":%s}}\n", json_list(projection).c_str(),
                json_list(table).c_str());
    return 0;
}
