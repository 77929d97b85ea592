#pragma once
// Splits the RefBox's byte stream into messages: every message ends with a NUL byte; there is no
// other framing, a message may be split across reads and several may come in one read.
// A buffer of more than max_frame bytes (100,000, as the RefBox itself) without a NUL is
// discarded and counted, and so is the rest of that message up to its NUL: it would only parse
// as junk. Empty frames (two NULs in a row) are skipped. Standard library only (fuzzed).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

namespace omni::referee_bridge {

class FrameAssembler {
 public:
  static constexpr std::size_t kMaxFrameBytes = 100'000;

  /// Throws std::invalid_argument for max_frame == 0.
  explicit FrameAssembler(std::size_t max_frame = kMaxFrameBytes);

  /// Takes the bytes of one read.
  void feed(std::string_view bytes);
  /// The oldest complete frame (without its NUL), or nothing.
  std::optional<std::string> next();

  /// Buffers discarded because they grew past max_frame without a NUL.
  std::uint64_t oversize() const noexcept { return oversize_; }
  /// Bytes of the unfinished frame held now.
  std::size_t buffered() const noexcept { return current_.size(); }
  /// Forgets everything buffered (a new connection starts a new stream); counters stay.
  void clear();

 private:
  std::size_t max_frame_;
  std::string current_;
  bool skipping_ = false;  // inside an oversized message, until its NUL
  std::deque<std::string> frames_;
  std::uint64_t oversize_ = 0;
};

}  // namespace omni::referee_bridge
