#pragma once
// Several output files that belong together (a command's track and summary, a calibration's
// JSON, C header and INI): all or nothing. Every file is written to its temporary file first;
// commit() renames them only when every one of them was written, synced and closed, so a failure
// leaves none of the new files and every previous one intact. If a rename itself fails (the
// folder changed under us), the files renamed before it are put back as they were.
#include <QString>

#include <deque>
#include <string>

#include "io/file/output_file.hpp"

namespace sins::io {

class OutputTransaction {
 public:
  /// Adds an output and opens its temporary file (check ok() or the file's failed()).
  OutputFile& add(const QString& path);
  /// Every file opened and written so far without an error.
  bool ok() const { return error().empty(); }
  /// Finishes every file, then renames them all. False with error(): no target was changed.
  bool commit();
  /// Drops every temporary file; no target is changed.
  void discard();
  /// The first file's message, and that the other outputs were not written either.
  std::string error() const;

 private:
  bool putBack(std::size_t renamed);

  std::deque<OutputFile> files_;
  std::string rollback_error_;
};

}  // namespace sins::io
