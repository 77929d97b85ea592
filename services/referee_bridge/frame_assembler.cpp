#include "referee_bridge/frame_assembler.hpp"

#include <stdexcept>
#include <utility>

namespace omni::referee_bridge {

FrameAssembler::FrameAssembler(std::size_t max_frame) : max_frame_(max_frame) {
  if (max_frame_ == 0) throw std::invalid_argument("FrameAssembler: max_frame must be > 0");
}

void FrameAssembler::feed(std::string_view bytes) {
  while (!bytes.empty()) {
    const std::size_t nul = bytes.find('\0');
    const std::string_view part = bytes.substr(0, nul);
    if (skipping_) {
      // The tail of a discarded message: dropped up to its NUL.
    } else if (current_.size() + part.size() > max_frame_) {
      ++oversize_;
      current_.clear();
      skipping_ = true;
    } else {
      current_.append(part);
    }
    if (nul == std::string_view::npos) return;
    if (skipping_) {
      skipping_ = false;
    } else if (!current_.empty()) {
      frames_.push_back(std::move(current_));
      current_.clear();
    }
    bytes.remove_prefix(nul + 1);
  }
}

std::optional<std::string> FrameAssembler::next() {
  if (frames_.empty()) return std::nullopt;
  std::string frame = std::move(frames_.front());
  frames_.pop_front();
  return frame;
}

void FrameAssembler::clear() {
  current_.clear();
  skipping_ = false;
  frames_.clear();
}

}  // namespace omni::referee_bridge
