#pragma once
#include <optional>

#include <glm/mat4x4.hpp>

namespace app {

// Seconds the view must stay still before the viewport draws full detail again.
inline constexpr double kFullDetailIdleSeconds = 0.3;

// Decides, frame by frame, whether the viewport draws the simplified scene (scene/scene_lod.h): while
// the view changes (fly keys, orbit, playback looking through the path camera, a resize) and until it
// has been still for `idleSeconds`; then full detail, and the loop owes one more frame to show it.
// Pure logic: the caller passes the frame's matrix and clock.
class MotionDetail {
public:
    // `idleSeconds` >= 0.
    explicit MotionDetail(double idleSeconds = kFullDetailIdleSeconds) : idleSeconds_(idleSeconds) {}

    // One drawn frame with this view-projection at `now` (seconds, non-decreasing): true to draw the
    // simplified version. The first frame is still (full detail).
    bool simplified(const glm::mat4& viewProjection, double now);
    // True when the last frame was simplified: a full-detail frame is still owed once the view rests
    // (the editor keeps drawing instead of waiting for input).
    bool redrawPending() const { return owed_; }

private:
    double idleSeconds_;
    std::optional<glm::mat4> last_;
    std::optional<double> lastMove_;
    bool owed_ = false;
};

}  // namespace app
