#include "worldstate_validator.hpp"

#include <nlohmann/json.hpp>

namespace omni::refbox {
namespace {

WorldstateVerdict fail(std::string reason) { return {false, std::move(reason)}; }

}  // namespace

WorldstateVerdict validateWorldstate(std::string_view message) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(message, nullptr, false);
  } catch (...) {
    // parse() with exceptions off reports errors by a discarded value; this catches anything else
    // (e.g. allocation failure), so a message never ends the box.
    return fail("malformed JSON");
  }
  if (doc.is_discarded() || !doc.is_object()) {
    return fail("malformed JSON");
  }
  const auto type = doc.find("type");
  if (type == doc.end() || !type->is_string()) {
    return fail("missing key \"type\"");
  }
  if (type->get_ref<const std::string&>() != "worldstate") {
    return fail("key \"type\" is not \"worldstate\"");
  }
  const auto age = doc.find("ageMs");
  if (age == doc.end() || !age->is_number_integer()) {
    return fail("missing key \"ageMs\" (or not an integer)");
  }
  for (const char* key : {"teamName", "intention"}) {
    const auto it = doc.find(key);
    if (it == doc.end() || !it->is_string()) {
      return fail(std::string("missing key \"") + key + "\" (or not a string)");
    }
  }
  for (const char* key : {"robots", "balls", "obstacles"}) {
    const auto it = doc.find(key);
    if (it == doc.end() || !it->is_array()) {
      return fail(std::string("key \"") + key + "\" is missing or is not array");
    }
  }
  return {true, {}};
}

std::vector<WorldstateVerdict> WorldstateStream::feed(std::string_view bytes) {
  std::vector<WorldstateVerdict> verdicts;
  while (!bytes.empty()) {
    const std::size_t nul = bytes.find('\0');
    if (skipping_) {
      if (nul == std::string_view::npos) {
        return verdicts;
      }
      skipping_ = false;
      bytes.remove_prefix(nul + 1);
      continue;
    }
    if (nul == std::string_view::npos) {
      if (buffer_.size() + bytes.size() > kMaxWorldstateChars) {
        buffer_.clear();
        skipping_ = true;
        verdicts.push_back(fail("JSON not terminated with NUL within 100000 characters"));
        return verdicts;
      }
      buffer_.append(bytes);
      return verdicts;
    }
    if (buffer_.size() + nul > kMaxWorldstateChars) {
      verdicts.push_back(fail("JSON not terminated with NUL within 100000 characters"));
    } else {
      buffer_.append(bytes.substr(0, nul));
      if (!buffer_.empty()) {
        verdicts.push_back(validateWorldstate(buffer_));
      }
    }
    buffer_.clear();
    bytes.remove_prefix(nul + 1);
  }
  return verdicts;
}

}  // namespace omni::refbox
