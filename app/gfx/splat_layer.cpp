#include "gfx/splat_layer.h"

namespace app {

bool SplatLayer::sync(const SceneModel* model, std::string& error) {
    const bool has = model && model->splats && model->pointCount() > 0;
    if (!has) {
        if (!renderer_.empty()) renderer_.clear();
        model_ = nullptr;
        file_.clear();
        count_ = 0;
        return true;
    }
    if (model == model_ && model->file == file_ && model->pointCount() == count_) return true;
    model_ = model;
    file_ = model->file;
    count_ = model->pointCount();
    if (!renderer_.upload(model->points, model->gaussians, error)) {
        renderer_.clear();
        return false;
    }
    return true;
}

void SplatLayer::draw(const glm::mat4& view, const glm::mat4& projection, int width, int height, SplatMode mode,
                      bool exactOrder) {
    if (renderer_.empty()) return;
    if (exactOrder && mode == SplatMode::Splats) renderer_.sortNow(view);
    const bool moving = view != lastView_ || projection != lastProjection_ || width != lastWidth_ || height != lastHeight_;
    lastView_ = view;
    lastProjection_ = projection;
    lastWidth_ = width;
    lastHeight_ = height;
    const bool reduced = moving && !exactOrder;
    const float detail = reduced && movingBudget_ > 0 && count_ > movingBudget_
                             ? static_cast<float>(static_cast<double>(movingBudget_) / static_cast<double>(count_))
                             : 1.0f;
    renderer_.draw(view, projection, width, height, mode, reduced ? movingResolution_ : 1.0f, detail);
}

}  // namespace app
