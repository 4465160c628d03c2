#include "campath/export/gltf_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
// Debian's libtinygltf-dev ships tinygltf compiled as a shared library (README.Debian): the
// header declares it, the implementation is linked, so no TINYGLTF_IMPLEMENTATION here.
#include <tiny_gltf.h>

namespace campath {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Appends `values` (as float) to the buffer, aligned to 4 bytes, as one buffer view and one
// accessor; returns the accessor index.
int addAccessor(tinygltf::Model& model, const std::vector<float>& values, int type, int components,
                const char* name) {
    tinygltf::Buffer& buffer = model.buffers[0];
    while (buffer.data.size() % 4 != 0) buffer.data.push_back(0);
    const std::size_t offset = buffer.data.size();
    buffer.data.resize(offset + values.size() * sizeof(float));
    if (!values.empty()) std::memcpy(buffer.data.data() + offset, values.data(), values.size() * sizeof(float));

    tinygltf::BufferView view;
    view.name = name;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = values.size() * sizeof(float);
    // No target: animation data is neither vertex nor index data.
    model.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.name = name;
    accessor.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = type;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

// tinygltf 2.7 always writes a channel's target "node" (-1 when unset; fixed upstream later),
// but KHR_animation_pointer requires it to be absent: drop it from the pointer channels.
void dropPointerChannelNodes(nlohmann::json& gltf) {
    if (!gltf.contains("animations")) return;
    for (nlohmann::json& animation : gltf["animations"]) {
        if (!animation.contains("channels")) continue;
        for (nlohmann::json& channel : animation["channels"]) {
            nlohmann::json& target = channel["target"];
            if (target.value("path", "") == "pointer") target.erase("node");
        }
    }
}

std::uint32_t readU32(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::size_t>(i)]);
    return v;
}

void appendU32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

// Rewrites the JSON chunk of a GLB container (header, JSON chunk, optional BIN chunk) with
// dropPointerChannelNodes applied.
std::string fixGlb(const std::string& glb) {
    if (glb.size() < 20 || glb.compare(0, 4, "glTF") != 0) throw std::runtime_error("tinygltf wrote no GLB header");
    const std::uint32_t jsonLength = readU32(glb, 12);
    if (readU32(glb, 16) != 0x4E4F534Au || 20 + static_cast<std::size_t>(jsonLength) > glb.size())
        throw std::runtime_error("tinygltf wrote no GLB JSON chunk");
    nlohmann::json gltf = nlohmann::json::parse(glb.substr(20, jsonLength));
    dropPointerChannelNodes(gltf);
    std::string json = gltf.dump();
    while (json.size() % 4 != 0) json.push_back(' ');
    const std::string rest = glb.substr(20 + jsonLength);  // the BIN chunk, already padded
    std::string out = "glTF";
    appendU32(out, 2);
    appendU32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + rest.size()));
    appendU32(out, static_cast<std::uint32_t>(json.size()));
    appendU32(out, 0x4E4F534Au);
    out += json;
    out += rest;
    return out;
}

}  // namespace

bool isGlbPath(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".glb";
}

namespace {

// `sampled` with strictly increasing float times (an animation input the validator accepts): a
// frame whose float time does not exceed the previous one replaces it.
std::vector<FrameSample> framesWithIncreasingFloatTimes(const std::vector<FrameSample>& sampled) {
    std::vector<FrameSample> frames;
    frames.reserve(sampled.size());
    for (const FrameSample& f : sampled) {
        if (!frames.empty() && static_cast<float>(f.time) <= static_cast<float>(frames.back().time))
            frames.back() = f;
        else
            frames.push_back(f);
    }
    return frames;
}

// Camera 0 and node 0 ("Camera", posed at the first frame), and the scene holding it.
void addCameraNode(tinygltf::Model& model, const std::vector<FrameSample>& frames,
                   const std::vector<glm::dquat>& rotations, const GltfCameraSettings& settings) {
    tinygltf::Camera camera;
    camera.name = "Camera";
    camera.type = "perspective";
    camera.perspective.aspectRatio = settings.aspectRatio;
    camera.perspective.yfov = (frames.empty() ? 60.0 : frames.front().pose.fov) * kDegToRad;
    camera.perspective.znear = settings.znear;
    camera.perspective.zfar = settings.zfar;
    model.cameras.push_back(camera);

    tinygltf::Node node;
    node.name = "Camera";
    node.camera = 0;
    if (!frames.empty()) {
        const glm::dvec3 p = frames.front().pose.position;
        const glm::dquat q = rotations.front();
        node.translation = {p.x, p.y, p.z};
        node.rotation = {q.x, q.y, q.z, q.w};
    } else {
        const glm::dquat q = cameraRotation(CameraPose{}.frame);
        node.rotation = {q.x, q.y, q.z, q.w};
    }
    model.nodes.push_back(node);

    tinygltf::Scene scene;
    scene.name = "Scene";
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
}

// Animation "CameraPath" of node 0: LINEAR translation and rotation per frame, and yfov through
// KHR_animation_pointer when the fov changes. Precondition: frames is not empty.
void addCameraAnimation(tinygltf::Model& model, const std::vector<FrameSample>& frames,
                        const std::vector<glm::dquat>& rotations) {
    model.buffers.emplace_back();
    std::vector<float> times, translations, quats, yfovs;
    bool fovChanges = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const CameraPose& p = frames[i].pose;
        times.push_back(static_cast<float>(frames[i].time));
        for (int c = 0; c < 3; ++c) translations.push_back(static_cast<float>(p.position[c]));
        // Normalize in float so the stored quaternion is unit to float precision.
        float q[4] = {static_cast<float>(rotations[i].x), static_cast<float>(rotations[i].y),
                      static_cast<float>(rotations[i].z), static_cast<float>(rotations[i].w)};
        const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (float& c : q) quats.push_back(c / len);
        yfovs.push_back(static_cast<float>(p.fov * kDegToRad));
        // Linear interpolation of equal fovs may differ in the last bit: that is no change.
        if (std::abs(p.fov - frames.front().pose.fov) > 1e-9) fovChanges = true;
    }
    const int input = addAccessor(model, times, TINYGLTF_TYPE_SCALAR, 1, "time");
    // The spec requires min and max on animation inputs; they must equal the stored floats.
    model.accessors[static_cast<std::size_t>(input)].minValues = {static_cast<double>(times.front())};
    model.accessors[static_cast<std::size_t>(input)].maxValues = {static_cast<double>(times.back())};
    const int translation = addAccessor(model, translations, TINYGLTF_TYPE_VEC3, 3, "translation");
    const int rotation = addAccessor(model, quats, TINYGLTF_TYPE_VEC4, 4, "rotation");

    tinygltf::Animation animation;
    animation.name = "CameraPath";
    const auto addChannel = [&](int output, const char* path) {
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = output;
        sampler.interpolation = "LINEAR";
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = static_cast<int>(animation.samplers.size() - 1);
        channel.target_node = 0;
        channel.target_path = path;
        animation.channels.push_back(channel);
        return &animation.channels.back();
    };
    addChannel(translation, "translation");
    addChannel(rotation, "rotation");
    if (fovChanges) {
        const int yfov = addAccessor(model, yfovs, TINYGLTF_TYPE_SCALAR, 1, "yfov");
        tinygltf::AnimationChannel* channel = addChannel(yfov, "pointer");
        channel->target_node = -1;  // absent (see dropPointerChannelNodes)
        tinygltf::Value::Object pointer;
        pointer["pointer"] = tinygltf::Value(std::string(kYfovPointer));
        channel->target_extensions["KHR_animation_pointer"] = tinygltf::Value(pointer);
        model.extensionsUsed.push_back("KHR_animation_pointer");
    }
    model.animations.push_back(animation);
}

// The model as .glb bytes or .gltf JSON text, with tinygltf's output fixed where
// KHR_animation_pointer needs it (see fixGlb, dropPointerChannelNodes).
std::string serializeModel(tinygltf::Model& model, bool binary) {
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, binary))
        throw std::runtime_error("tinygltf could not serialize the model");
    std::string bytes = stream.str();
    if (model.extensionsUsed.empty()) return bytes;
    if (binary) return fixGlb(bytes);
    nlohmann::json gltf = nlohmann::json::parse(bytes);
    dropPointerChannelNodes(gltf);
    return gltf.dump(2) + "\n";
}

}  // namespace

std::string gltfBytes(const std::vector<FrameSample>& sampled, const GltfCameraSettings& settings, bool binary) {
    const std::vector<FrameSample> frames = framesWithIncreasingFloatTimes(sampled);
    const std::vector<glm::dquat> rotations = continuousRotations(frames);
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "camera-editor";
    addCameraNode(model, frames, rotations, settings);
    if (!frames.empty()) addCameraAnimation(model, frames, rotations);
    return serializeModel(model, binary);
}

}  // namespace campath
