#pragma once
// The teams' worldstate messages as the real box checks them (Comms.pde
// checkBasestationsMessages): NUL-framed; each message must be valid JSON, an object with
// "type" == "worldstate", an integer "ageMs", string "teamName" and "intention", and arrays
// "robots", "balls", "obstacles" (refbox/MSLWMD-schema.json; the box checks no more). A buffer of
// more than 100,000 characters without NUL is discarded. Nothing here ever throws on input.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace omni::refbox {

/// The longest message the box buffers while waiting for its NUL.
inline constexpr std::size_t kMaxWorldstateChars = 100000;

/// The check of one message: ok, or the reason it was dropped.
struct WorldstateVerdict {
  bool ok = false;
  std::string reason;  ///< empty when ok, e.g. "missing key \"ageMs\"" or "malformed JSON"
};

/// Checks one message (without its NUL).
WorldstateVerdict validateWorldstate(std::string_view message);

/// Splits one connection's byte stream at NUL bytes and checks every message. Empty messages
/// (two NULs in a row) are skipped, as the real box does. When more than kMaxWorldstateChars
/// pile up without a NUL the buffer is discarded (one verdict "not terminated with NUL") and
/// the rest of that message, up to its NUL, is skipped.
class WorldstateStream {
 public:
  /// Feeds the bytes of one read; returns one verdict per message completed by them.
  std::vector<WorldstateVerdict> feed(std::string_view bytes);
  /// Characters buffered of an unfinished message.
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::string buffer_;
  bool skipping_ = false;
};

}  // namespace omni::refbox
