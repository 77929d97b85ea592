// libFuzzer target: the referee bridge's protocol path on arbitrary bytes — FrameAssembler →
// parseJsonCommand → GameStateKeeper (RefBox 2.x JSON), and LegacyDecoder → GameStateKeeper
// (one byte per command). Besides crashes and UB (ASan, UBSan) it checks on every input:
// - a message that fails to parse, or is ignored, leaves the game state and the own id as
//   they were;
// - the outcome (final state, own id, counts) does not depend on how the bytes are chunked;
// - the state stays in range: target and set-piece slots 0, 1 or none, at most kMaxPenalties
//   entries, robot ids 0..99, the command counter equal to the commands that changed it.
//
// The first input byte picks the chunk size (low nibble), the frame limit (bits 4-6) and the
// protocol (bit 7: legacy); the rest is the stream.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "referee_bridge/command_parser.hpp"
#include "referee_bridge/frame_assembler.hpp"
#include "referee_bridge/game_state.hpp"
#include "referee_bridge/legacy_decoder.hpp"

namespace {

using namespace omni::referee_bridge;

void require(bool ok) {
  if (!ok) __builtin_trap();
}

bool slotOrNone(std::uint8_t s) { return s == 0 || s == 1 || s == kNoTeam; }

struct Outcome {
  GameState state;
  std::string own_id;
  std::uint64_t changed = 0, failed = 0, ignored = 0, oversize = 0, echoes = 0;

  bool operator==(const Outcome&) const = default;
};

void checkState(const GameStateKeeper& keeper, std::uint64_t changed) {
  const GameState& s = keeper.state();
  require(slotOrNone(s.command_target_team));
  require(slotOrNone(s.set_piece_owner));
  require(s.penalties.size() <= kMaxPenalties);
  require(s.command_robot <= kMaxRobotId);
  require(s.command_counter == changed);
  for (const RobotPenalty& p : s.penalties) {
    require(p.team <= 1);
    require(p.robot <= kMaxRobotId);
  }
}

void apply(GameStateKeeper& keeper, const RefboxMessage& m, Outcome& out) {
  const GameState before = keeper.state();
  const std::string id_before = keeper.ownTeamId();
  switch (keeper.apply(m, 1000)) {
    case Applied::Changed:
      ++out.changed;
      break;
    case Applied::OwnIdSet:
      require(keeper.state() == before);
      break;
    case Applied::NoTarget:
      require(keeper.state() == before && keeper.ownTeamId() == id_before);
      break;
  }
  checkState(keeper, out.changed);
}

Outcome runJson(std::string_view bytes, std::size_t chunk, std::size_t max_frame, int slot) {
  FrameAssembler assembler(max_frame);
  GameStateKeeper keeper(slot, "224.16.32.127");
  Outcome out;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    assembler.feed(bytes.substr(i, chunk));
    while (auto frame = assembler.next()) {
      require(!frame->empty() && frame->size() <= max_frame);
      require(frame->find('\0') == std::string::npos);
      const ParseResult r = parseJsonCommand(*frame);
      if (const auto* m = std::get_if<RefboxMessage>(&r)) {
        require(m->robot_id >= 0 && m->robot_id <= kMaxRobotId);
        require(!isTeamCommand(m->command) || !m->target_team.empty());
        require(namesRobot(m->command) || m->robot_id == 0);
        require(!requiresRobot(m->command) || m->robot_id >= kMinRobotId);
        apply(keeper, *m, out);
      } else {
        const GameState before = keeper.state();
        if (std::holds_alternative<Ignored>(r)) {
          ++out.ignored;
        } else {
          ++out.failed;
        }
        require(keeper.state() == before);
      }
    }
  }
  out.state = keeper.state();
  out.own_id = keeper.ownTeamId();
  out.oversize = assembler.oversize();
  return out;
}

Outcome runLegacy(std::string_view bytes, std::size_t chunk, int cyan_slot) {
  LegacyDecoder decoder(cyan_slot);
  GameStateKeeper keeper(0, "224.16.32.127");
  Outcome out;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    for (const LegacyEvent& e : decoder.feed(bytes.substr(i, chunk))) {
      if (e.kind == LegacyEvent::Kind::Message) {
        apply(keeper, e.message, out);
      } else if (e.kind == LegacyEvent::Kind::Echo) {
        ++out.echoes;
      } else {
        ++out.failed;
      }
    }
  }
  out.state = keeper.state();
  out.own_id = keeper.ownTeamId();
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + (data[0] & 0x0f);
  const std::size_t max_frame = std::size_t{64} << ((data[0] >> 4) & 0x07);
  const bool legacy = (data[0] & 0x80) != 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);

  // The whole stream as one frame: the parser alone on anything.
  const ParseResult whole = parseJsonCommand(bytes);
  if (const auto* m = std::get_if<RefboxMessage>(&whole)) {
    require(m->robot_id >= 0 && m->robot_id <= kMaxRobotId);
  }
  if (legacy) {
    require(runLegacy(bytes, chunk, 0) == runLegacy(bytes, bytes.size() + 1, 0));
  } else {
    require(runJson(bytes, chunk, max_frame, 1) == runJson(bytes, bytes.size() + 1, max_frame, 1));
  }
  return 0;
}
