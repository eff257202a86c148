#include "io/file/write_fully.hpp"

#include <cerrno>

namespace sins::io {

WriteOutcome writeFully(QFileDevice& file, const char* data, qint64 size) {
  WriteOutcome out;
  while (out.written < size) {
    errno = 0;
    const qint64 n = file.write(data + out.written, size - out.written);
    if (n > 0) {
      out.written += n;
      continue;
    }
    const int os_error = errno;
    if (file.error() != QFileDevice::NoError)
      out.error = file.errorString();  // set by Qt from errno of the failed write(2)
    else if (os_error != 0)
      out.error = qt_error_string(os_error);
    else
      out.error = QStringLiteral("the file accepted no more bytes");
    break;
  }
  return out;
}

}  // namespace sins::io
