#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "campath/detail/huge_pages.h"

#if defined(__linux__)
#include <sys/mman.h>

using namespace campath;

namespace {

// The VmFlags of the mapping of /proc/self/smaps that holds `address` (empty when none does).
std::string vmFlagsAt(const void* address) {
    std::ifstream smaps("/proc/self/smaps");
    const auto a = reinterpret_cast<std::uintptr_t>(address);
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream header(line);
        if (header >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' ')) {
            inside = a >= lo && a < hi;
            continue;
        }
        if (inside && line.rfind("VmFlags:", 0) == 0) return line.substr(8) + " ";
    }
    return {};
}

bool advisedHuge(const void* address) { return vmFlagsAt(address).find(" hg ") != std::string::npos; }

}  // namespace

TEST_CASE("adviseHugePages: the 2 MiB-aligned part of a large range is advised, small ranges are not") {
    constexpr std::size_t MiB = std::size_t{1} << 20;
    struct Case {
        std::size_t offset;  // from a 2 MiB boundary of a fresh mapping
        std::size_t bytes;
        bool advised;  // the 2 MiB page after the start's boundary gets the hint
    };
    const Case cases[] = {
        {0, 16 * MiB, true},
        {MiB / 2, 12 * MiB, true},              // unaligned start: rounded up to the next boundary
        {0, kHugePageAdviceBytes, true},        // exactly the threshold
        {0, kHugePageAdviceBytes - 1, false},   // under it
        {0, 4 * MiB, false},
    };
    for (const Case& c : cases) {
        CAPTURE(c.offset);
        CAPTURE(c.bytes);
        // 2 MiB more than needed so that a boundary lies within the first 2 MiB of the mapping.
        const std::size_t mapped = c.offset + c.bytes + 4 * MiB;
        void* map = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        REQUIRE(map != MAP_FAILED);
        const std::uintptr_t boundary = (reinterpret_cast<std::uintptr_t>(map) + 2 * MiB - 1) & ~(2 * MiB - 1);
        char* start = reinterpret_cast<char*>(boundary) + c.offset;
        adviseHugePages(start, c.bytes);
        // The first whole huge page inside the range.
        const char* probe = reinterpret_cast<const char*>((reinterpret_cast<std::uintptr_t>(start) + 2 * MiB - 1) &
                                                          ~(2 * MiB - 1));
        CHECK(advisedHuge(probe) == c.advised);
        if (reinterpret_cast<std::uintptr_t>(map) != boundary)
            CHECK_FALSE(advisedHuge(map));  // before the first boundary: never advised
        ::munmap(map, mapped);
    }
    adviseHugePages(nullptr, 64 * MiB);  // no effect, no crash
}

TEST_CASE("reserveHuge: reserves and advises a large vector's storage") {
    std::vector<double> small, large;
    reserveHuge(small, 1000);
    reserveHuge(large, (std::size_t{32} << 20) / sizeof(double));
    CHECK(small.capacity() >= 1000);
    CHECK(large.capacity() >= (std::size_t{32} << 20) / sizeof(double));
    // The middle of the 32 MiB block (from mmap or the heap: both anonymous) is a huge-page candidate now.
    CHECK(advisedHuge(large.data() + large.capacity() / 2));
}
#endif
