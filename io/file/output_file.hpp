#pragma once
// The one way SINS Studio writes a file (every headless command, the GUI exports, the recorder).
// The bytes go to a temporary file next to the target ("<path>.partial-XXXXXX"); commit() syncs
// it to disk and renames it over the target. The target is therefore either the previous file,
// untouched, or the complete new one, never a half-written file. Every write (byte for byte), the
// sync, the close and the rename are checked; on any failure the temporary file is removed and
// error() says which path, what failed (with the OS's reason) and "the previous file is
// unchanged" (or "no file was created"). A symbolic link to a file is written through: the file
// it names is replaced, the link stays. Several files that belong together: OutputTransaction.
#include <QString>

#include <cstdint>
#include <string>
#include <string_view>

namespace sins::io {

class OutputFile {
 public:
  explicit OutputFile(QString path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  ///< not committed: the temporary file is removed, the target untouched

  /// Creates the temporary file. False with error() when the target is a folder or not a regular
  /// file, or the folder is missing or cannot be written.
  bool open();
  /// Queues `bytes` (written out in blocks of ~1 MiB). False once anything failed.
  bool write(std::string_view bytes);
  /// The queue itself, for callers that format in place; call maybeFlush() after appending.
  std::string& buffer() { return buffer_; }
  bool maybeFlush() { return buffer_.size() < kBlockBytes || flush(); }
  /// Writes the queue to the temporary file now (the recorder does so at least once a second).
  bool flush();
  /// Writes the rest, syncs and closes the temporary file; the target is still untouched.
  bool finish();
  /// finish(), then renames the temporary file over the target.
  bool commit();
  /// Removes the temporary file; the target stays as it was.
  void discard();

  bool failed() const { return !error_.empty(); }
  bool committed() const { return committed_; }
  const QString& path() const { return path_; }
  const QString& temporaryPath() const { return temporary_; }
  /// Bytes that reached the temporary file.
  std::int64_t bytesWritten() const { return written_; }
  const std::string& error() const { return error_; }

 private:
  friend class OutputTransaction;
  static constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

  bool fail(const std::string& what, int os_error);
  bool renameIntoPlace();
  void closeAndRemoveTemporary();

  QString path_;
  QString target_;  ///< path_, or the file a symbolic link at path_ names
  QString temporary_;
  int fd_ = -1;
  bool target_existed_ = false;
  bool finished_ = false;
  bool committed_ = false;
  std::int64_t written_ = 0;
  std::string buffer_;
  std::string error_;
};

/// Writes `bytes` as the whole content of `path` through one OutputFile. Empty string on
/// success, else OutputFile's message.
std::string writeFileAtomically(const QString& path, std::string_view bytes);

}  // namespace sins::io
