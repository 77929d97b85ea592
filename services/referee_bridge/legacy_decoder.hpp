#pragma once
// The legacy referee protocol (pre-2015 boxes, RefBox 1.x): one ASCII byte per command on the
// same TCP port. Upper case is the cyan team, lower case magenta; `cyan_slot` says which team
// slot plays cyan. Whitespace and NUL bytes are ignored; '*' is a connection test the client
// echoes; the greeting "Welcome.." of very old boxes is one WELCOME (its 'W'), the rest of the
// greeting is consumed rather than read as commands ('e' would be END_GAME, 'c' a corner).
// Any other byte is unknown: counted, dropped. Standard library only (fuzzed).
//
//   S stop   s start   N drop ball   L park   1 2 first/second half   3 4 overtime halves
//   h half time   e end game   z game over   Z reset   W welcome
//   K/k kick-off   F/f free kick   G/g goal kick   T/t throw-in   C/c corner   P/p penalty
//   A/a goal   D/d goal undone   O/o repair (out)   I/i repair end (in)
//   Y/y yellow card   R/r red card   B/b double yellow

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "referee_bridge/refbox_command.hpp"

namespace omni::referee_bridge {

struct LegacyEvent {
  enum class Kind : std::uint8_t { Message, Echo, Unknown };
  Kind kind = Kind::Message;
  RefboxMessage message;   ///< Kind::Message (target_slot set for team commands)
  unsigned char byte = 0;  ///< the byte it came from
};

class LegacyDecoder {
 public:
  /// Throws std::invalid_argument unless cyan_slot is 0 or 1.
  explicit LegacyDecoder(int cyan_slot);

  /// The events of one read, in order.
  std::vector<LegacyEvent> feed(std::string_view bytes);
  /// A new connection: forgets a greeting in progress.
  void clear() noexcept { greeting_ = 0; }

  int cyanSlot() const noexcept { return cyan_slot_; }

 private:
  LegacyEvent decode(unsigned char byte) const;

  int cyan_slot_;
  std::size_t greeting_ = 0;  // characters of "Welcome" matched so far (0: none)
};

}  // namespace omni::referee_bridge
