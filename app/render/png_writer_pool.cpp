#include "render/png_writer_pool.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "campath/atomic_file.h"
#include "render/png_encoder.h"

namespace app {

using Clock = std::chrono::steady_clock;

PngWriterPool::PngWriterPool(std::size_t threads, int level, std::size_t capacity)
    : level_(level), capacity_(std::max({capacity, threads, std::size_t{1}})) {
    threads = std::max<std::size_t>(threads, 1);
    workers_.reserve(threads);
    for (std::size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

PngWriterPool::~PngWriterPool() {
    drain();
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : workers_) t.join();
}

std::vector<unsigned char> PngWriterPool::takeBuffer() {
    std::lock_guard lock(mutex_);
    if (spare_.empty()) return {};
    std::vector<unsigned char> buffer = std::move(spare_.back());
    spare_.pop_back();
    return buffer;
}

bool PngWriterPool::submit(std::string file, std::vector<unsigned char> pixels, int width, int height, int channels) {
    const auto t0 = Clock::now();
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return inFlight_ < capacity_ || !error_.empty(); });
    waitSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!error_.empty()) return false;
    queue_.push_back(Job{std::move(file), std::move(pixels), width, height, channels});
    ++inFlight_;
    lock.unlock();
    changed_.notify_all();
    return true;
}

bool PngWriterPool::drain() {
    const auto t0 = Clock::now();
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return inFlight_ == 0; });
    waitSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    return error_.empty();
}

std::string PngWriterPool::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

void PngWriterPool::work() {
    PngEncoder encoder(level_);
    std::string png, error;
    for (;;) {
        Job job;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
            if (queue_.empty()) return;  // stop_ and nothing left
            job = std::move(queue_.front());
            queue_.pop_front();
        }
        error.clear();
        // After a failure the frames still queued are dropped: the render stops at the first error.
        bool failed;
        {
            std::lock_guard lock(mutex_);
            failed = !error_.empty();
        }
        if (!failed) {
            const PngImage image{job.pixels.data(), job.width, job.height, job.channels,
                                 static_cast<std::size_t>(job.width) * static_cast<std::size_t>(job.channels), true};
            if (!encoder.encode(image, png, error)) {
                error = "cannot encode " + job.file + ": " + error;
            } else {
                const campath::AtomicWriteResult written = campath::writeFileAtomically(job.file, png);
                if (!written.ok) error = "cannot write " + written.message;
            }
        }
        {
            std::lock_guard lock(mutex_);
            if (!error.empty() && error_.empty()) error_ = error;
            spare_.push_back(std::move(job.pixels));
            --inFlight_;
        }
        changed_.notify_all();
    }
}

}  // namespace app
