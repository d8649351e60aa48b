#pragma once
// Output files written on threads of their own while the job goes on: a full-resolution grade
// writes ~250 MB (xyz_left.pfm alone is 121 MB), and most of that time is the disk's (fsync), when
// the CPU could already measure wrinkles and pills. Whoever starts writes must Wait() for them
// before it reports the result as done: a result is only complete once all its files are.
#include <functional>
#include <future>
#include <string>
#include <vector>

namespace fabricqa {

class BackgroundWrites {
 public:
  BackgroundWrites() = default;
  BackgroundWrites(const BackgroundWrites&) = delete;
  BackgroundWrites& operator=(const BackgroundWrites&) = delete;
  // Waits for what is still being written (a failed job must not leave threads behind that use
  // its data); failures found here are dropped: the job failed already.
  ~BackgroundWrites();

  // `write` runs on a thread of its own at once. It must own (or share) what it writes.
  void Start(std::function<void()> write);
  // Waits for every started write; then throws the first failure (in start order) as it was
  // thrown, e.g. WriteFileAtomically's Error naming the file. Writes after Wait() may be started.
  void Wait();
  bool pending() const { return !pending_.empty(); }

 private:
  std::vector<std::future<void>> pending_;
};

}  // namespace fabricqa
