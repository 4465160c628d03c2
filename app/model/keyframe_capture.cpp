#include "model/keyframe_capture.h"

#include "campath/tangents.h"

namespace app {

campath::Keyframe captureKeyframe(const glm::dvec3& eye, const glm::dvec3& forward,
                                  std::optional<double> hitDistance, const campath::Keyframe* current) {
    campath::Keyframe k;
    if (current) {
        k = *current;
    } else {
        k.velocity = kFirstKeyVelocity;
        k.tangentLength = kFirstKeyTangentLength;
    }
    double focus = kDefaultLookDistance;
    if (hitDistance && *hitDistance > 0.0) {
        focus = *hitDistance;
    } else if (current && campath::lookDistance(*current) > 0.0) {
        focus = campath::lookDistance(*current);
    }
    k.position = eye;
    k.lookAt = eye + forward * focus;
    return k;
}

}  // namespace app
