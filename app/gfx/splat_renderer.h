#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gfx/splat_detail.h"
#include "gfx/splat_sort.h"
#include "scene/scene_model.h"

namespace app {

// The reference implementation's constants (Kerbl et al. 2023, docs/splats.md).
inline constexpr float kSplatLowPass = 0.3f;          // px^2 added to the 2D covariance's diagonal
inline constexpr float kSplatNearCull = 0.2f;         // splats at view depth <= this are not drawn (scene units)
inline constexpr float kSplatMaxAlpha = 0.99f;        // a splat covers at most this much of a pixel
inline constexpr float kSplatMinAlpha = 1.0f / 255.0f;  // fragments below this are skipped
inline constexpr float kSplatExtentSigmas = 3.0f;     // quad half size: this many std-devs of the major axis
inline constexpr float kSplatDepthAlpha = 0.5f;       // setWriteDepth: pixels where one splat's alpha reaches this

// How SplatRenderer::draw draws.
enum class SplatMode {
    Splats,  // Gaussians, sorted back to front, alpha-blended (the 3DGS forward model)
    Points,  // one pixel-sized dot per splat in its degree-0 colour (cheap overview)
};

// What the last frames cost (for the bench mode and the status bar).
struct SplatStats {
    std::size_t splats = 0;         // uploaded
    std::size_t drawn = 0;          // in the order drawn last (in front of the camera when sorted; the subset with detail < 1)
    std::size_t sorts = 0;          // orders taken from the sorter so far
    double lastSortMs = 0.0;        // the worker's time for the newest order
    bool orderStale = false;        // the last frame drew with an order made for an older view
};

// Draws 3D Gaussian splats (GL 3.3 core features: texture buffers of per-splat data and of the order,
// transform feedback, quads made by a geometry shader), the forward model of Kerbl et al. 2023: per splat the 3D
// covariance R S S^T R^T (built once at upload), projected each frame with the view's Jacobian to a
// 2D conic (+ kSplatLowPass) in a per-splat pass, then a screen quad of kSplatExtentSigmas std-devs, alpha = min(0.99, opacity * exp(-d^T conic d / 2)),
// colour from the SH at the view direction, premultiplied "over" blending back to front.
// Depth-tests against what is in the depth buffer (meshes drawn before); writes depth only with
// setWriteDepth(true).
class SplatRenderer {
public:
    SplatRenderer() = default;
    SplatRenderer(const SplatRenderer&) = delete;
    SplatRenderer& operator=(const SplatRenderer&) = delete;
    ~SplatRenderer();

    // Compile the programs; needs a current GL 3.3 core (or later) context. False with `error`.
    bool init(std::string& error);
    // Free GL objects and stop the sorter; the context must be current.
    void destroy();

    // Upload the splats of a scene (points.positions with gaussians parallel to them; gaussians
    // empty: points-only data, drawn as small isotropic splats). Replaces what was uploaded. False
    // with `error` when the data is inconsistent or over GL_MAX_TEXTURE_BUFFER_SIZE.
    bool upload(const ScenePoints& points, const SceneSplats& gaussians, std::string& error);
    // Forget the uploaded splats.
    void clear();
    bool empty() const { return count_ == 0; }

    // Draw into the bound framebuffer and viewport (`width` x `height` pixels, the size of the
    // current glViewport, which may start anywhere in the window) seen through `view`, the
    // model-view (file -> camera: a rigid view times the scene's placement, which may turn, scale
    // uniformly by > 0 and translate), and `projection` (a symmetric perspective). Splats mode: asks the
    // worker for a new order when the view turned or moved enough since the order in use, and draws
    // with the newest finished order (never waits). Call with blending state free: it sets and
    // restores GL_BLEND, depth mask and the blend function.
    // resolution in (0, 1): Splats mode draws at ceil(width x resolution) x ceil(height x
    // resolution) pixels into a framebuffer of its own and blends that, linearly filtered, over the
    // viewport (while the camera moves: llvmpipe's cost is half per pixel); 1 (or out of range):
    // full resolution. The caller's depth buffer must be GL_DEPTH24_STENCIL8 for the reduced path.
    // detail in (0, 1): Splats mode draws only that fraction of the splats, the most important
    // ones (splat_detail.h: opacity x area, a fixed subset, so no flicker between frames), in the
    // same back-to-front order (while the camera moves: llvmpipe pays per splat); 1 (or more): all.
    void draw(const glm::mat4& view, const glm::mat4& projection, int width, int height, SplatMode mode,
              float resolution = 1.0f, float detail = 1.0f);
    // Sort for `view` (the model-view, as draw's) and wait for it, then use that order from now on (offscreen frames, tests).
    void sortNow(const glm::mat4& view);
    // Wait until the worker has no request left and take its order (bench, tests).
    void waitForSort();

    // true: after the colour pass, draw() writes each splat centre's depth where its alpha reaches
    // kSplatDepthAlpha (one more pass over the quads), so that overlays drawn after it (the path)
    // are hidden behind solid splat surfaces; depth-tested as usual. Default false.
    void setWriteDepth(bool on) { writeDepth_ = on; }

    const SplatStats& stats() const { return stats_; }
    // Bytes of GPU buffers held per uploaded splat (texture buffers and the order).
    double gpuBytesPerSplat() const;

private:
    void takeOrder();
    bool ensureLowRes(int width, int height);  // lowFbo_ of width x height; false when incomplete
    // What orderBuffer_ holds: order_ (All), order_ thinned to the bufferKeep_ most important
    // splats (Filtered), or the detail sorter's own order of those (Detail).
    enum class OrderSource { All, Filtered, Detail };
    void uploadOrder(OrderSource source, std::size_t keep);
    // detailSorter_ for the `keep` most important splats (made again when keep changes).
    void ensureDetailSorter(std::size_t keep);
    void takeDetailOrder();
    static SortView sortViewOf(const glm::mat4& modelView);

    GLuint projectProgram_ = 0;                // pass 1: per splat conic, extent, colour (transform feedback)
    GLuint splatProgram_ = 0, pointProgram_ = 0;  // pass 2: the quads (vertex + geometry shader); points mode
    GLuint depthProgram_ = 0;                  // setWriteDepth's pass
    GLuint compositeProgram_ = 0;              // reduced resolution: lowFbo_ over the viewport
    GLuint lowFbo_ = 0, lowColour_ = 0, lowDepth_ = 0;  // reduced resolution's framebuffer
    int lowWidth_ = 0, lowHeight_ = 0;
    GLint cOrigin_ = -1, cSize_ = -1;
    bool writeDepth_ = false;
    GLuint projectedBuffer_ = 0, projectedTexture_ = 0;  // pass 1's output, 3 RGBA32F texels a splat
    GLuint vao_ = 0;                           // empty (core profile draws need one bound)
    GLuint orderBuffer_ = 0, orderTexture_ = 0;  // the back-to-front order (R32UI texture buffer)
    GLuint dataBuffer_ = 0, dataTexture_ = 0;  // 3 RGBA32F texels a splat: position+opacity, covariance
    GLuint shBuffer_ = 0, shTexture_ = 0;      // SH coefficients, shTexels_ RGBA32F texels a splat
    std::size_t count_ = 0;
    int shDegree_ = 0, shTexels_ = 1;
    glm::mat3 shFrame_{1.0f};
    float sceneRadius_ = 1.0f;
    std::unique_ptr<SplatSorter> sorter_;
    std::vector<std::uint32_t> order_;         // the newest order from the sorter (all splats in front)
    std::vector<std::uint32_t> ranks_;         // per splat, its rank by importance (splatDetailRanks)
    std::vector<std::uint32_t> subset_;        // order_ thinned to the bufferKeep_ most important splats
    std::size_t bufferKeep_ = 0;               // orderBuffer_ holds order_ thinned to this many (count_: all of it)
    OrderSource bufferSource_ = OrderSource::All;
    // Detail frames sort only their subset, on a second worker: detailIndex_[j] is the splat index
    // of the sorter's position j; detailOrder_ the newest order in splat indices.
    std::unique_ptr<SplatSorter> detailSorter_;
    std::size_t detailKeep_ = 0;
    std::vector<std::uint32_t> detailIndex_, detailOrder_, detailLocal_;
    SortView detailView_{}, detailRequestedView_{};
    bool haveDetailOrder_ = false, haveDetailRequest_ = false, detailDirty_ = false;
    bool fullOrderBehind_ = false;             // detail frames did not ask for full orders: a full frame waits for one
    std::size_t bufferSize_ = 0;               // entries in orderBuffer_
    std::size_t orderCapacity_ = 0;
    bool orderDirty_ = false;
    SortView orderView_{}, requestedView_{};
    bool haveOrder_ = false, haveRequest_ = false;
    SplatStats stats_;
    GLint uView_ = -1, uProj_ = -1, uFocal_ = -1, uTanFov_ = -1, uViewport_ = -1, uEye_ = -1, uShFrame_ = -1,
          uShDegree_ = -1, uShTexels_ = -1;
    GLint dViewport_ = -1, dOrigin_ = -1, uOrigin_ = -1, sOrigin_ = -1, sViewport_ = -1, pView_ = -1, pProj_ = -1;
};

}  // namespace app
