#include "io/file/output_transaction.hpp"

#include <QFile>

#include <unistd.h>

#include <vector>

namespace sins::io {

OutputFile& OutputTransaction::add(const QString& path) {
  const bool open_it = ok();  // after a failure nothing more is created
  OutputFile& file = files_.emplace_back(path);
  if (open_it)
    file.open();
  return file;
}

bool OutputTransaction::commit() {
  if (!ok())
    return false;
  for (OutputFile& f : files_)
    if (!f.finish())
      return false;
  // A hard link keeps each previous file reachable until every rename is done, so a failed
  // rename can put the earlier ones back (links cost no data blocks, also on a full disk).
  std::vector<QByteArray> backups(files_.size());
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (!files_[i].target_existed_)
      continue;
    const QByteArray backup = QFile::encodeName(files_[i].temporary_ + QStringLiteral(".old"));
    if (::link(QFile::encodeName(files_[i].target_).constData(), backup.constData()) == 0)
      backups[i] = backup;
  }
  std::size_t renamed = 0;
  while (renamed < files_.size() && files_[renamed].renameIntoPlace())
    ++renamed;
  bool all = renamed == files_.size();
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (backups[i].isEmpty())
      continue;
    if (!all && i < renamed) {
      if (::rename(backups[i].constData(), QFile::encodeName(files_[i].target_).constData()) != 0)
        rollback_error_ += "; '" + files_[i].path_.toStdString() + "' could not be put back";
    } else {
      ::unlink(backups[i].constData());
    }
  }
  if (!all) {
    for (std::size_t i = 0; i < renamed; ++i)
      if (!files_[i].target_existed_)
        ::unlink(QFile::encodeName(files_[i].target_).constData());
  }
  return all;
}

void OutputTransaction::discard() {
  for (OutputFile& f : files_)
    f.discard();
}

std::string OutputTransaction::error() const {
  for (const OutputFile& f : files_) {
    if (!f.failed())
      continue;
    std::string e = f.error() + rollback_error_;
    if (files_.size() > 1)
      e += " (no other output was written either)";
    return e;
  }
  return {};
}

}  // namespace sins::io
