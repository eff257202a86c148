#include "io/file/output_file.hpp"

#include <QFile>
#include <QFileInfo>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <random>

namespace sins::io {
namespace {

QByteArray nativePath(const QString& path) {
  return QFile::encodeName(path);
}

QString randomSuffix() {
  static std::atomic<unsigned> counter{0};
  static const unsigned seed = std::random_device{}();
  std::minstd_rand gen(seed ^ (static_cast<unsigned>(getpid()) << 16) ^ counter++);
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  QString s;
  for (int i = 0; i < 6; ++i)
    s += QLatin1Char(kChars[gen() % (sizeof kChars - 1)]);
  return s;
}

}  // namespace

OutputFile::OutputFile(QString path) : path_(std::move(path)) {}

OutputFile::~OutputFile() {
  if (!committed_)
    discard();
}

bool OutputFile::open() {
  // A link to a file is written through (the file it names is replaced, the link stays), as an
  // editor would; the temporary file goes next to that file so the rename stays in one folder.
  target_ = path_;
  if (const QFileInfo info(path_); info.isSymLink() && !info.canonicalFilePath().isEmpty())
    target_ = info.canonicalFilePath();
  struct stat st {};
  if (::stat(nativePath(target_).constData(), &st) == 0) {
    target_existed_ = true;
    if (S_ISDIR(st.st_mode))
      return fail("it is a folder", 0);
    // Renaming over a device, pipe or socket would replace it, not write to it.
    if (!S_ISREG(st.st_mode))
      return fail("it is not a regular file", 0);
  }
  const QString folder = QFileInfo(target_).absolutePath();
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporary_ = target_ + QStringLiteral(".partial-") + randomSuffix();
    // 0666 and the umask, as for any new file; an existing target keeps its own mode below.
    fd_ = ::open(nativePath(temporary_).constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0 || errno != EEXIST)
      break;
  }
  if (fd_ < 0) {
    const int os_error = errno;
    temporary_.clear();
    return fail("cannot create a file in '" + folder.toStdString() + "'", os_error);
  }
  if (target_existed_)
    (void)::fchmod(fd_, st.st_mode & 07777);  // best effort: the content is what matters
  buffer_.reserve(kBlockBytes + 4096);
  return true;
}

bool OutputFile::write(std::string_view bytes) {
  if (failed() || fd_ < 0)
    return false;
  buffer_ += bytes;
  return maybeFlush();
}

bool OutputFile::flush() {
  if (failed() || fd_ < 0)
    return false;
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      written_ += n;
      continue;
    }
    if (n < 0 && errno == EINTR)
      continue;
    // A short write (disk full, file size limit) is followed by this refusal with errno's reason.
    buffer_.clear();
    return fail("write stopped at byte " + std::to_string(written_), n < 0 ? errno : ENOSPC);
  }
  buffer_.clear();
  return true;
}

bool OutputFile::finish() {
  if (finished_)
    return !failed();
  if (failed() || fd_ < 0)
    return false;
  if (!flush())
    return false;
  // Synced before the rename: after a power cut the target is the old file or the whole new one.
  if (::fsync(fd_) != 0)
    return fail("sync to disk failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0)
    return fail("close failed", errno);
  finished_ = true;
  return true;
}

bool OutputFile::commit() {
  return finish() && renameIntoPlace();
}

bool OutputFile::renameIntoPlace() {
  if (committed_)
    return true;
  if (::rename(nativePath(temporary_).constData(), nativePath(target_).constData()) != 0)
    return fail("rename of '" + temporary_.toStdString() + "' failed", errno);
  committed_ = true;
  temporary_.clear();
  // The new directory entry reaches the disk too; a folder that cannot be synced (some
  // filesystems refuse fsync on directories) still has the renamed, complete file.
  const int dir = ::open(nativePath(QFileInfo(target_).absolutePath()).constData(),
                         O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
  return true;
}

void OutputFile::discard() {
  closeAndRemoveTemporary();
  buffer_.clear();
}

void OutputFile::closeAndRemoveTemporary() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!temporary_.isEmpty()) {
    ::unlink(nativePath(temporary_).constData());
    temporary_.clear();
  }
}

bool OutputFile::fail(const std::string& what, int os_error) {
  if (failed())
    return false;
  closeAndRemoveTemporary();
  error_ = "cannot write '" + path_.toStdString() + "': " + what;
  if (os_error != 0)
    error_ += ": " + qt_error_string(os_error).toStdString();
  error_ += target_existed_ ? "; the previous file is unchanged" : "; no file was created";
  return false;
}

std::string writeFileAtomically(const QString& path, std::string_view bytes) {
  OutputFile file(path);
  if (file.open() && file.write(bytes))
    file.commit();
  return file.error();
}

}  // namespace sins::io
