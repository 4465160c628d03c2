#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <thread>

namespace app {

// What a background task ended with.
struct JobOutcome {
    bool ok = false;
    bool cancelled = false;
    std::string message;  // on success a summary, on failure what went wrong
};

// Progress report of a running task: (steps done, steps in all); returns false once cancelled.
using JobProgress = std::function<bool(std::size_t done, std::size_t total)>;
// A task run on the worker thread. It must not touch the editor state: give it copies.
using JobTask = std::function<JobOutcome(const JobProgress& progress)>;

// One long task (an export, a render) on a worker thread, so the editor keeps drawing its progress
// bar and Cancel button. No GUI. Destroying a running job cancels it and waits for it.
class BackgroundJob {
public:
    BackgroundJob() = default;
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;
    ~BackgroundJob();

    // Start `task`; false (nothing started) while another task is running or not yet taken.
    bool start(JobTask task);
    // Ask the task to stop at its next progress report.
    void cancel() { cancel_ = true; }
    bool cancelRequested() const { return cancel_; }
    // A task was started and its outcome not yet taken.
    bool busy() const { return started_; }
    // The task has returned; take() will not wait.
    bool finished() const { return finished_; }
    // Once finished: the outcome (the job becomes idle); nullopt while running or idle.
    std::optional<JobOutcome> take();
    // Progress as last reported; fraction in [0, 1] (0 before the first report).
    std::size_t done() const { return done_; }
    std::size_t total() const { return total_; }
    double fraction() const;

private:
    std::thread thread_;
    std::atomic<std::size_t> done_{0}, total_{0};
    std::atomic<bool> cancel_{false}, finished_{false};
    bool started_ = false;
    JobOutcome outcome_;  // written by the worker before finished_ is set
};

}  // namespace app
