#pragma once
// Shared plumbing of the headless commands: the option parser with --help, one-line errors on
// stderr, and output files that appear only when complete (QSaveFile: nothing is left behind
// when a command fails half way).
#include <QCommandLineParser>
#include <QSaveFile>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace sins::headless {

/// Prints "sins-studio <command>: <message>" on stderr and returns kExitError.
int fail(const QString& command, const QString& message);
int fail(const QString& command, const std::string& message);

/// Parses args (command name first) with a -h/--help option added. Returns an exit code when the
/// command must stop now (help printed: 0; bad arguments: 1 with the message), else nullopt.
/// `usage` is the first help line ("--input FILE --out FILE [...]").
std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& args,
                                    const QString& command, const QString& usage);

/// A text output file written in large blocks and committed atomically. Until commit() the
/// target path is untouched; destroying it uncommitted discards everything written.
class OutputFile {
 public:
  /// Opens a temporary file next to `path`. False with *error (naming the path).
  bool open(const QString& path, std::string* error);
  /// Appends text (buffered; flushed in blocks of ~1 MiB).
  void write(std::string_view text);
  std::string& buffer() { return buffer_; }
  /// Flushes the buffer if it is large (call after appending to buffer() directly).
  void maybeFlush() {
    if (buffer_.size() >= kBlockBytes)
      flush();
  }
  /// Writes the rest and renames the file into place. False with *error.
  bool commit(std::string* error);
  const QString& path() const { return path_; }

 private:
  static constexpr std::size_t kBlockBytes = 1u << 20;
  void flush();

  std::unique_ptr<QSaveFile> file_;
  QString path_;
  std::string buffer_;
  bool write_failed_ = false;
};

/// Writes a whole text file atomically. Empty string on success, else the reason.
std::string writeWholeFile(const QString& path, std::string_view text);

/// Appends `value` with `decimals` digits after the point (fast fixed-point formatting; NaN/Inf
/// written as nan/inf; large magnitudes fall back to exponent notation).
void appendFixed(std::string& out, double value, int decimals);

}  // namespace sins::headless
