#include "model/scene_loader.h"

#include <chrono>
#include <exception>

namespace app {

SceneLoader::~SceneLoader() {
    cancel();
    for (auto& run : cancelled_)
        if (run->thread.joinable()) run->thread.join();
}

void SceneLoader::start(const std::string& path) {
    cancel();
    auto run = std::make_unique<Run>();
    Run* r = run.get();
    r->thread = std::thread([r, path] {
        const auto begin = std::chrono::steady_clock::now();
        try {
            r->result = loadScene(path, SceneLoadOptions{}, [r](double f) { r->fraction = f; }, &r->cancel);
            // A big model also gets the simplified version the viewport draws while the camera moves.
            if (r->result.model) r->result.model->lod = buildSceneLod(*r->result.model, LodBudget{}, &r->cancel);
        } catch (const std::exception& e) {  // loadScene does not throw; std::bad_alloc may
            r->result = {};
            r->result.diagnostics.push_back(campath::Diagnostic::atFile(campath::Diagnostic::Code::FileUnreadable, path,
                                                                        std::string("cannot load: ") + e.what()));
        }
        r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        r->done = true;
    });
    current_ = std::move(run);
    file_ = path;
}

void SceneLoader::cancel() {
    reap();
    if (!current_) return;
    current_->cancel = true;
    cancelled_.push_back(std::move(current_));
    file_.clear();
}

double SceneLoader::fraction() const { return current_ ? current_->fraction.load() : 0.0; }

void SceneLoader::reap() {
    for (std::size_t i = 0; i < cancelled_.size();) {
        if (cancelled_[i]->done) {
            cancelled_[i]->thread.join();
            cancelled_.erase(cancelled_.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
            ++i;
        }
    }
}

std::optional<SceneLoader::Finished> SceneLoader::take() {
    reap();
    if (!current_ || !current_->done) return std::nullopt;
    current_->thread.join();
    Finished f{std::move(current_->result), current_->seconds, file_};
    current_.reset();
    file_.clear();
    return f;
}

}  // namespace app
