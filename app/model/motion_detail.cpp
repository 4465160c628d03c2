#include "model/motion_detail.h"

namespace app {

bool MotionDetail::simplified(const glm::mat4& viewProjection, double now) {
    if (last_ && *last_ != viewProjection) lastMove_ = now;
    last_ = viewProjection;
    owed_ = lastMove_ && now - *lastMove_ < idleSeconds_;
    return owed_;
}

}  // namespace app
