#pragma once
// Writing a whole buffer to a file with the OS's reason when it cannot be done. QFileDevice
// reports a short write (disk full, file size limit: write(2) took part of the buffer) as a
// success with a smaller count and no error, so its errorString() then says "Unknown error".
// writeFully() keeps writing the rest until the OS refuses, and that refusal carries errno's
// reason ("No space left on device", "File too large").
#include <QFileDevice>
#include <QString>

namespace sins::io {

struct WriteOutcome {
  qint64 written = 0;  ///< bytes written by this call (all of them unless error is set)
  QString error;       ///< the OS's reason for stopping (empty: everything written)
  bool ok() const { return error.isEmpty(); }
};

/// Writes `size` bytes of `data` to the open `file`. Open the file Unbuffered, so the error
/// shows at the write that hit it rather than at a later flush.
WriteOutcome writeFully(QFileDevice& file, const char* data, qint64 size);

}  // namespace sins::io
