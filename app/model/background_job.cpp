#include "model/background_job.h"

#include <exception>

namespace app {

BackgroundJob::~BackgroundJob() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
}

bool BackgroundJob::start(JobTask task) {
    if (started_) return false;
    if (thread_.joinable()) thread_.join();
    started_ = true;
    done_ = 0;
    total_ = 0;
    cancel_ = false;
    finished_ = false;
    outcome_ = {};
    thread_ = std::thread([this, task = std::move(task)] {
        const JobProgress progress = [this](std::size_t done, std::size_t total) {
            done_ = done;
            total_ = total;
            return !cancel_.load();
        };
        JobOutcome outcome;
        try {
            outcome = task(progress);
        } catch (const std::exception& e) {
            outcome = {false, false, e.what()};
        } catch (...) {
            outcome = {false, false, "unknown error"};
        }
        outcome_ = std::move(outcome);
        finished_ = true;
    });
    return true;
}

std::optional<JobOutcome> BackgroundJob::take() {
    if (!started_ || !finished_) return std::nullopt;
    thread_.join();
    started_ = false;
    finished_ = false;
    return std::move(outcome_);
}

double BackgroundJob::fraction() const {
    const std::size_t total = total_, done = done_;
    return total == 0 ? 0.0 : done >= total ? 1.0 : double(done) / double(total);
}

}  // namespace app
