#include "core/common/atomic_file.h"

#include <fcntl.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <climits>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"

namespace fabricqa {

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
  WriteFileAtomically(path, std::vector<std::string_view>{bytes});
}

void WriteFileAtomically(const std::string& path, const std::vector<std::string_view>& pieces) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device rd;
  const fs::path temp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    ThrowBadInput("cannot write '" + path + "': " + std::strerror(errno) +
                  " (check that the folder exists, is writable and the disk is not full)");
  }
  std::vector<iovec> io;
  io.reserve(pieces.size());
  for (const std::string_view piece : pieces) {
    if (!piece.empty()) io.push_back({const_cast<char*>(piece.data()), piece.size()});
  }
  std::size_t next = 0;  // first piece not completely written
  while (next < io.size()) {
    const int count = static_cast<int>(std::min<std::size_t>(io.size() - next, IOV_MAX));
    const ssize_t n = ::writev(fd, io.data() + next, count);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      ThrowBadInput("cannot write '" + path + "': " + reason + " (nothing was saved)");
    }
    // A short write ends inside a piece: skip what was written and go on from there.
    std::size_t done = static_cast<std::size_t>(n);
    while (next < io.size() && done >= io[next].iov_len) done -= io[next++].iov_len;
    if (next < io.size()) {
      io[next].iov_base = static_cast<char*>(io[next].iov_base) + done;
      io[next].iov_len -= done;
    }
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    ThrowBadInput("cannot write '" + path + "': " + reason + " (nothing was saved)");
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    ThrowBadInput("cannot rename into '" + path + "': " + reason);
  }
}

void WriteImageAtomically(const std::string& path, const cv::Mat& image) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<uchar> buffer;
  bool ok = false;
  try {
    ok = cv::imencode(ext.empty() ? ".png" : ext, image, buffer);
  } catch (const cv::Exception& e) {
    ThrowBadInput("cannot encode image for '" + path + "': " + e.what());
  }
  if (!ok) ThrowBadInput("cannot encode image for '" + path + "' (unsupported extension?)");
  WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(buffer.data()), buffer.size()));
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowBadInput("cannot read '" + path + "': it does not exist or is unreadable");
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace fabricqa
