#include "core/common/process_memory.h"

// Any C library header defines __GLIBC__; without one the test below was always false and
// RetainFreedMemory did nothing.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <opencv2/core/mat.hpp>

namespace fabricqa {
namespace {

#if defined(__linux__) && defined(MADV_HUGEPAGE)
// OpenCV's standard allocator, plus the huge-page advice on the 2 MB-aligned interior of large
// blocks. The blocks keep the standard allocator as their owner (UMatData::currAllocator), so
// freeing them never comes back here.
class HugePageAdvisingAllocator : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data, size_t* step,
                         cv::AccessFlag flags, cv::UMatUsageFlags usage) const override {
    cv::UMatData* u = Std()->allocate(dims, sizes, type, data, step, flags, usage);
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (!data && u && u->origdata && u->size >= 2 * kHuge) {
      const auto begin = reinterpret_cast<std::uintptr_t>(u->origdata);
      const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
      const std::uintptr_t last = (begin + u->size) & ~(kHuge - 1);
      if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    }
    return u;
  }
  bool allocate(cv::UMatData* data, cv::AccessFlag flags, cv::UMatUsageFlags usage) const override {
    return Std()->allocate(data, flags, usage);
  }
  void deallocate(cv::UMatData* data) const override { Std()->deallocate(data); }

 private:
  static cv::MatAllocator* Std() { return cv::Mat::getStdAllocator(); }
};
#endif

}  // namespace

void RetainFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);               // large blocks come from the heap and can be reused
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and are not trimmed back after each stage
  // One arena for every thread: a thread's own arena takes a large block from a fresh mmap
  // whatever M_MMAP_MAX says, and returns it on free, so image buffers allocated on worker
  // threads (decoding the right image, the file writers, OpenCV's parallel_for_) were faulted in
  // anew on every grade.
  mallopt(M_ARENA_MAX, 1);
#endif
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  static HugePageAdvisingAllocator allocator;  // lives as long as the process's Mats
  cv::Mat::setDefaultAllocator(&allocator);
#endif
}

bool AdvisedForHugePages(const void* data) {
  std::ifstream smaps("/proc/self/smaps");
  const auto address = reinterpret_cast<std::uintptr_t>(data);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    // A mapping's header: "start-end perms offset dev inode [path]" (hex addresses).
    std::uintptr_t start = 0, end = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> start >> dash >> end && dash == '-') {
      inside = address >= start && address < end;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) {
      std::istringstream flags(line.substr(8));
      std::string flag;
      while (flags >> flag) {
        if (flag == "hg") return true;
      }
      return false;
    }
  }
  return false;
}

}  // namespace fabricqa
