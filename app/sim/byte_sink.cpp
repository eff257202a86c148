#include "app/sim/byte_sink.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sins::simapp {
namespace {

class FileSink final : public ByteSink {
 public:
  FileSink(std::FILE* f, bool owned) : f_(f), owned_(owned) {}
  ~FileSink() override {
    if (owned_)
      std::fclose(f_);
    else
      std::fflush(f_);
  }
  bool write(const char* data, std::size_t size) override {
    if (std::fwrite(data, 1, size, f_) != size) {
      error_ = std::string("write failed: ") + std::strerror(errno);
      return false;
    }
    return true;
  }
  bool flush() override {
    if (std::fflush(f_) == 0)
      return true;
    error_ = std::string("write failed: ") + std::strerror(errno);
    return false;
  }
  std::string error() const override { return error_; }

 private:
  std::FILE* f_;
  bool owned_;
  std::string error_;
};

class PtySinkImpl final : public PtySink {
 public:
  static constexpr int kMaxBacklogBytes = 3072;  // below the 4 KiB N_TTY read buffer

  PtySinkImpl(int master, int slave, std::string path)
      : master_(master), slave_(slave), path_(std::move(path)) {}
  ~PtySinkImpl() override {
    ::close(master_);
    ::close(slave_);
  }
  bool write(const char* data, std::size_t size) override {
    // A reader keeps the slave's input queue short; a long queue means nobody reads (closed or
    // stalled client): discard it so a client that (re)opens the port gets fresh data.
    int queued = 0;
    if (::ioctl(slave_, FIONREAD, &queued) == 0 && queued > kMaxBacklogBytes) {
      ::tcflush(slave_, TCIFLUSH);
      dropped_ += static_cast<std::uint64_t>(queued);
    }
    bool flushed_once = false;
    while (size > 0) {
      const ssize_t n = ::write(master_, data, size);
      if (n > 0) {
        data += n;
        size -= static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        // Nobody is reading: throw away what waits in the slave's input so a client that
        // (re)opens the port gets fresh data, then retry once; after that, drop the rest.
        if (!flushed_once) {
          ::tcflush(slave_, TCIFLUSH);
          flushed_once = true;
          continue;
        }
        dropped_ += size;
        return true;
      }
      error_ = std::string("pty write failed: ") + std::strerror(errno);
      return false;
    }
    return true;
  }
  std::string error() const override { return error_; }
  std::string slavePath() const override { return path_; }
  std::uint64_t droppedBytes() const override { return dropped_; }
  std::size_t readFromClient(std::uint8_t* buf, std::size_t cap) override {
    const ssize_t n = ::read(master_, buf, cap);  // the master is non-blocking
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }

 private:
  int master_;
  int slave_;
  std::string path_;
  std::string error_;
  std::uint64_t dropped_ = 0;
};

}  // namespace

std::unique_ptr<ByteSink> openFileSink(const std::string& path, std::string& error) {
  if (path == "-")
    return std::make_unique<FileSink>(stdout, false);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    error = "cannot open '" + path + "' for writing: " + std::strerror(errno);
    return nullptr;
  }
  return std::make_unique<FileSink>(f, true);
}

std::unique_ptr<PtySink> openPtySink(std::string& error) {
  int master = -1, slave = -1;
  char name[256] = {};
  termios tio{};
  ::cfmakeraw(&tio);
  if (::openpty(&master, &slave, name, &tio, nullptr) != 0) {
    error = std::string("openpty failed: ") + std::strerror(errno);
    return nullptr;
  }
  const int flags = ::fcntl(master, F_GETFL);
  ::fcntl(master, F_SETFL, flags | O_NONBLOCK);
  return std::make_unique<PtySinkImpl>(master, slave, name);
}

}  // namespace sins::simapp
