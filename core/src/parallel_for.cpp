#include "campath/detail/parallel_for.h"

#include <algorithm>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace campath {

void parallelFor(std::size_t count, std::size_t minPerThread, const std::function<void(std::size_t, std::size_t)>& body) {
    if (count == 0) return;
    const std::size_t perThread = std::max<std::size_t>(1, minPerThread);
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = std::min<std::size_t>({hardware, kMaxBakeThreads, count / perThread});
    if (threads < 2) {
        body(0, count);
        return;
    }
    std::vector<std::exception_ptr> errors(threads);
    std::vector<std::thread> workers;
    workers.reserve(threads - 1);
    const auto chunk = [&](std::size_t t) {
        try {
            body(count * t / threads, count * (t + 1) / threads);
        } catch (...) {
            errors[t] = std::current_exception();
        }
    };
    for (std::size_t t = 1; t < threads; ++t) {
        try {
            workers.emplace_back(chunk, t);
        } catch (const std::system_error&) {  // no thread to be had: this one does that chunk
            chunk(t);
        }
    }
    chunk(0);
    for (std::thread& w : workers) w.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace campath
