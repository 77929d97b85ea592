#include "tmc200/line_assembler.hpp"

#include <stdexcept>

namespace omni::hw::tmc200 {

LineAssembler::LineAssembler(std::size_t max_line_length) : max_line_length_(max_line_length) {
  if (max_line_length < 1 || max_line_length > 65536) {
    throw std::invalid_argument("LineAssembler: max_line_length must be in 1..65536, got " +
                                std::to_string(max_line_length));
  }
}

void LineAssembler::feed(std::string_view bytes) {
  for (char c : bytes) {
    if (c == '\n' || c == '\r') {
      if (discarding_) {
        discarding_ = false;
      } else if (!partial_.empty()) {
        ready_.push_back(std::move(partial_));
        partial_.clear();
      }
      continue;
    }
    if (discarding_) {
      ++dropped_bytes_;
      continue;
    }
    if (partial_.size() == max_line_length_) {
      ++overlong_lines_;
      dropped_bytes_ += partial_.size() + 1;
      partial_.clear();
      discarding_ = true;
      continue;
    }
    partial_.push_back(c);
  }
}

std::optional<std::string> LineAssembler::nextLine() {
  if (ready_.empty()) return std::nullopt;
  std::string line = std::move(ready_.front());
  ready_.pop_front();
  return line;
}

void LineAssembler::clear() {
  partial_.clear();
  ready_.clear();
  discarding_ = false;
}

}  // namespace omni::hw::tmc200
