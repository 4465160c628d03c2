#pragma once
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "scene/scene_load.h"

namespace app {

// Loads one model file on a worker thread (loadScene in the file's own axes and units, then, for a
// big model, the simplified version of scene/scene_lod.h in SceneModel::lod) so the editor keeps drawing. A second start() cancels the load still running (its thread is joined
// later, without waiting now). No GUI, no GL: the caller uploads the model on its own thread.
class SceneLoader {
public:
    SceneLoader() = default;
    SceneLoader(const SceneLoader&) = delete;
    SceneLoader& operator=(const SceneLoader&) = delete;
    // Cancels and joins every load still running.
    ~SceneLoader();

    // Start loading `path` (cancelling the current load, whose result is never reported).
    void start(const std::string& path);
    // Cancel the current load (nothing is reported for it).
    void cancel();
    // A load was started and its result not yet taken.
    bool busy() const { return current_ != nullptr; }
    // The file being loaded ("" when idle).
    const std::string& file() const { return file_; }
    // Progress of the current load in [0, 1].
    double fraction() const;
    // Once the current load has finished: its result and its wall time in seconds (the loader becomes
    // idle); nullopt while running or idle. Also joins cancelled loads that have ended.
    struct Finished {
        SceneLoadResult result;
        double seconds = 0.0;
        std::string path;  // the file it loaded
    };
    std::optional<Finished> take();

private:
    struct Run {
        std::atomic<bool> cancel{false}, done{false};
        std::atomic<double> fraction{0.0};
        SceneLoadResult result;  // written by the worker before done is set
        double seconds = 0.0;
        std::thread thread;
    };
    void reap();

    std::unique_ptr<Run> current_;
    std::vector<std::unique_ptr<Run>> cancelled_;  // still running, joined once done
    std::string file_;
};

}  // namespace app
