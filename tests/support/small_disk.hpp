#pragma once
// Real filesystem faults for the output tests: a small tmpfs mounted on a folder (needs the right
// to mount: root, as in CI), filled up to leave an exact number of bytes, or remounted read-only.
// Where mounting is not permitted the tests use RLIMIT_FSIZE with SIGXFSZ ignored instead (the
// OS then refuses a write past the limit with EFBIG, "File too large") and say so.
#include <fcntl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace sins::testfs {

class SmallDisk {
 public:
  /// Mounts a tmpfs of `size_bytes` on the existing, empty folder `dir`.
  SmallDisk(std::string dir, std::uint64_t size_bytes) : dir_(std::move(dir)) {
    const std::string options = "size=" + std::to_string(size_bytes) + ",mode=0755";
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted_)
      why_ = std::strerror(errno);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  ~SmallDisk() {
    if (mounted_)
      ::umount2(dir_.c_str(), MNT_DETACH);
  }

  bool mounted() const { return mounted_; }
  const std::string& whyNotMounted() const { return why_; }
  const std::string& dir() const { return dir_; }

  std::uint64_t freeBytes() const {
    struct statvfs s {};
    return ::statvfs(dir_.c_str(), &s) == 0 ? std::uint64_t(s.f_bavail) * s.f_frsize : 0;
  }

  /// Fills the disk with a filler file until the OS refuses, then gives back all but
  /// `free_bytes` (rounded down to whole pages, as tmpfs allocates them). True when done.
  bool fill(std::uint64_t free_bytes) {
    const std::string filler = dir_ + "/.filler";
    const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
      return false;
    const std::vector<char> block(4096, 'F');
    off_t size = 0;
    for (;;) {
      const ssize_t n = ::write(fd, block.data(), block.size());
      if (n <= 0)
        break;
      size += n;
    }
    const bool full = errno == ENOSPC;
    const off_t keep = size - static_cast<off_t>(free_bytes / 4096 * 4096);
    const bool ok = full && ::ftruncate(fd, keep > 0 ? keep : 0) == 0;
    ::close(fd);
    return ok;
  }
  /// The filler's own name, so that listings can leave it out.
  static const char* fillerName() { return ".filler"; }

  /// Remounts the filesystem read-only (or writable again).
  bool setReadOnly(bool read_only) {
    const unsigned long flags =
        MS_REMOUNT | (read_only ? static_cast<unsigned long>(MS_RDONLY) : 0ul);
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", flags, nullptr) == 0;
  }

 private:
  std::string dir_;
  bool mounted_ = false;
  std::string why_;
};

/// The calling process's file size limit (RLIMIT_FSIZE) set for a scope, SIGXFSZ ignored, so a
/// write past it fails with EFBIG instead of killing the process.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limit = old_;
    limit.rlim_cur = bytes;
    ok_ = ::setrlimit(RLIMIT_FSIZE, &limit) == 0;
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  bool ok() const { return ok_; }

 private:
  struct rlimit old_ {};
  void (*old_handler_)(int) = nullptr;
  bool ok_ = false;
};

}  // namespace sins::testfs
