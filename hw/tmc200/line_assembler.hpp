#pragma once
// Splits the byte stream of a serial line into lines (TMC200.md: one answer line per command,
// line endings `\n`, `\r\n` or `\n\r` depending on firmware).
//
// CR and LF both end a line and empty lines are skipped, so all three endings (and a bare CR)
// give exactly one line per answer wherever the chunks are cut. A line longer than the maximum
// is line noise (a lost line ending, a babbling device): its bytes are dropped and counted up
// to the next line end. Only the standard library is used (the fuzzer compiles it alone).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

namespace omni::hw::tmc200 {

/// Reassembles complete lines (without their line end) from arbitrary byte chunks.
class LineAssembler {
 public:
  /// Longest line kept, without its line end. Throws std::invalid_argument unless
  /// 1 ≤ max_line_length ≤ 65536.
  explicit LineAssembler(std::size_t max_line_length = 256);

  /// Appends received bytes; complete lines become available through nextLine().
  void feed(std::string_view bytes);
  /// The oldest complete line not yet taken.
  std::optional<std::string> nextLine();
  /// Complete lines waiting.
  std::size_t linesReady() const { return ready_.size(); }
  /// True when bytes of an unfinished line are buffered.
  bool hasPartialLine() const { return !partial_.empty() || discarding_; }
  /// Forgets every buffered byte and line (after a flush of the port).
  void clear();

  /// Lines dropped for exceeding the maximum length.
  std::uint64_t overlongLines() const { return overlong_lines_; }
  /// Bytes dropped with them.
  std::uint64_t droppedBytes() const { return dropped_bytes_; }
  std::size_t maxLineLength() const { return max_line_length_; }

 private:
  std::size_t max_line_length_;
  std::string partial_;
  bool discarding_ = false;  // inside an overlong line: drop until the next line end
  std::deque<std::string> ready_;
  std::uint64_t overlong_lines_ = 0;
  std::uint64_t dropped_bytes_ = 0;
};

}  // namespace omni::hw::tmc200
