#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace app {

// Encodes frames to PNG files on worker threads while the caller draws the next ones. Each worker
// owns a PngEncoder (app/render/png_encoder.h) and writes its file with campath::writeFileAtomically
// (a random O_EXCL temporary, fsync, rename). At most `capacity` frames are queued or being
// encoded; submit() waits for room, so memory stays at capacity frames. Pixel buffers come back
// to the caller through takeBuffer() instead of being freed and allocated per frame.
class PngWriterPool {
public:
    // `threads` workers (>= 1), PNG compression `level` (kMinPngLevel..kMaxPngLevel), room for
    // `capacity` frames (>= threads).
    PngWriterPool(std::size_t threads, int level, std::size_t capacity);
    // Waits for the queued frames, then stops the workers.
    ~PngWriterPool();
    PngWriterPool(const PngWriterPool&) = delete;
    PngWriterPool& operator=(const PngWriterPool&) = delete;

    // An empty or recycled pixel buffer (its content is garbage; its capacity is kept).
    std::vector<unsigned char> takeBuffer();

    // Queue `pixels` (width x height, `channels` bytes per pixel, 3 or 4, tightly packed rows,
    // bottom row first as glReadPixels gives them) to be written as an RGB PNG to `file`. Waits
    // while the pool is full. False when a frame failed: error() tells which and why; nothing more is
    // queued then.
    bool submit(std::string file, std::vector<unsigned char> pixels, int width, int height, int channels);

    // Wait until every queued frame is written. False when any failed (see error()).
    bool drain();

    // The first failure ("cannot write DIR/frame_000012.png: ..."), empty while none.
    std::string error() const;

    // Seconds submit() and drain() spent waiting for the workers (the encoders' share of the wall time).
    double waitSeconds() const { return waitSeconds_; }

private:
    struct Job {
        std::string file;
        std::vector<unsigned char> pixels;
        int width = 0, height = 0, channels = 3;
    };
    void work();

    const int level_;
    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;   // a job queued or finished, or stop_
    std::deque<Job> queue_;             // waiting for a worker
    std::size_t inFlight_ = 0;          // queued or being encoded
    std::vector<std::vector<unsigned char>> spare_;  // buffers of finished frames
    std::string error_;
    bool stop_ = false;
    double waitSeconds_ = 0.0;          // caller's thread only
    std::vector<std::thread> workers_;
};

}  // namespace app
