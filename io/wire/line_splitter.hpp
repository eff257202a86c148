#pragma once
// Splits a byte stream into text lines incrementally. \n, \r\n and \r all end a line (so a lone
// \r, as some serial terminals send, works too); empty lines are skipped. Lines longer than the
// limit are discarded whole and reported, so a binary stream fed by mistake cannot grow memory.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace sins::wire {

class LineSplitter {
 public:
  static constexpr std::size_t kMaxLine = 1024;

  LineSplitter() { line_.reserve(kMaxLine); }

  /// Calls on_line(std::string_view) per complete line (without its terminator) and
  /// on_overlong(std::size_t bytes) per discarded overlong line.
  template <class OnLine, class OnOverlong>
  void feed(const std::uint8_t* data, std::size_t n, OnLine&& on_line, OnOverlong&& on_overlong) {
    for (std::size_t i = 0; i < n; ++i) {
      const char c = static_cast<char>(data[i]);
      if (c == '\n' || c == '\r') {
        if (overlong_) {
          on_overlong(line_.size() + dropped_);
          overlong_ = false;
          dropped_ = 0;
        } else if (!line_.empty()) {
          on_line(std::string_view(line_.data(), line_.size()));
        }
        line_.clear();
        continue;
      }
      if (overlong_) {
        ++dropped_;
      } else if (line_.size() == kMaxLine) {
        overlong_ = true;
        dropped_ = 1;
      } else {
        line_.push_back(c);
      }
    }
  }

  /// Bytes of the unfinished last line.
  std::size_t pendingBytes() const { return line_.size() + dropped_; }
  void reset() {
    line_.clear();
    overlong_ = false;
    dropped_ = 0;
  }

 private:
  std::vector<char> line_;
  bool overlong_ = false;
  std::size_t dropped_ = 0;
};

}  // namespace sins::wire
