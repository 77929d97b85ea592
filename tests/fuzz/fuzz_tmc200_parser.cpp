// libFuzzer target: the TMC200 answer/command parsers and the LineAssembler on arbitrary bytes.
// Besides crashes and UB (ASan, UBSan), it checks two properties on every input:
// - whatever parses re-encodes to a line that parses to the same encoding (no value is read
//   one way and written another), and a parsed command always re-encodes (the parser never
//   accepts a value encodeCommand would reject);
// - the LineAssembler's output is independent of how the bytes are chunked.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tmc200/codec.hpp"
#include "tmc200/line_assembler.hpp"

namespace {

using namespace omni::hw::tmc200;

void require(bool ok) {
  if (!ok) __builtin_trap();
}

void checkLine(std::string_view line) {
  ParseResult<Answer> a = parseAnswer(line);
  if (const Answer* answer = std::get_if<Answer>(&a)) {
    const std::string encoded = encodeAnswer(*answer);
    ParseResult<Answer> again = parseAnswer(encoded);
    require(std::holds_alternative<Answer>(again));
    require(encodeAnswer(std::get<Answer>(again)) == encoded);
  }
  ParseResult<Command> c = parseCommand(line);
  if (const Command* command = std::get_if<Command>(&c)) {
    const std::string encoded = encodeCommand(*command);  // throws (and aborts) if out of range
    ParseResult<Command> again = parseCommand(encoded);
    require(std::holds_alternative<Command>(again));
    require(encodeCommand(std::get<Command>(again)) == encoded);
  }
}

std::vector<std::string> split(std::string_view bytes, std::size_t chunk, std::size_t max_line) {
  LineAssembler assembler(max_line);
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    assembler.feed(bytes.substr(i, chunk));
    while (auto l = assembler.nextLine()) lines.push_back(std::move(*l));
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the chunk size and the maximum line length.
  const std::size_t chunk = 1 + (data[0] & 0x0f);
  const std::size_t max_line = 16 + (data[0] >> 4) * 16;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  checkLine(bytes);
  const std::vector<std::string> lines = split(bytes, chunk, max_line);
  for (const std::string& line : lines) checkLine(line);
  require(split(bytes, bytes.size() + 1, max_line) == lines);
  return 0;
}
