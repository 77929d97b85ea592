// omni-topic's parts without DDS: the JSON of every message type checked against the IDL files
// themselves (every struct's field names in IDL order, nested types, arrays, enums), the
// JSON of special values, the rate statistics and the discovery listing.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dds/topic_types.hpp"
#include "dds/topics.hpp"
#include "discovery_graph.hpp"
#include "message_json.hpp"
#include "rate_stats.hpp"
#include "support/samples.hpp"

namespace omni::tools::topic {
namespace {

// ---- A reader of the subset of IDL that idl/*.idl uses -------------------------------------

struct IdlField {
  std::string name;
  std::string type;       // element type for arrays and sequences
  bool repeated = false;  // array or sequence
};

struct Idl {
  std::map<std::string, std::vector<IdlField>> structs;
  std::map<std::string, std::vector<std::string>> enums;
};

std::string trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) {
    return {};
  }
  return s.substr(begin, s.find_last_not_of(" \t\r\n") - begin + 1);
}

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, separator);) {
    if (const std::string t = trimmed(item); !t.empty()) {
      out.push_back(t);
    }
  }
  return out;
}

Idl readIdl(const std::filesystem::path& dir) {
  Idl idl;
  const std::regex comment(R"(//[^\n]*)");
  const std::regex block(R"((struct|enum)\s+(\w+)\s*\{([^}]*)\})");
  const std::regex member(
      R"(^(?:@key\s+)?(?:sequence\s*<\s*(\w+)\s*>|(\w+))\s+(\w+)\s*(\[\s*\d+\s*\])?$)");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".idl") {
      continue;
    }
    std::ifstream in(entry.path());
    std::stringstream raw;
    raw << in.rdbuf();
    const std::string text = std::regex_replace(raw.str(), comment, "");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), block);
         it != std::sregex_iterator(); ++it) {
      const std::string kind = (*it)[1];
      const std::string name = (*it)[2];
      if (kind == "enum") {
        idl.enums[name] = split((*it)[3], ',');
        continue;
      }
      std::vector<IdlField>& fields = idl.structs[name];
      for (const std::string& declaration : split((*it)[3], ';')) {
        std::smatch m;
        if (!std::regex_match(declaration, m, member)) {
          ADD_FAILURE() << entry.path() << ": cannot read the member \"" << declaration << "\"";
          continue;
        }
        const bool sequence = m[1].matched;
        fields.push_back({m[3], sequence ? m[1].str() : m[2].str(), sequence || m[4].matched});
      }
    }
  }
  return idl;
}

const Idl& idl() {
  static const Idl parsed = readIdl(OMNI_IDL_DIR);
  return parsed;
}

// Checks that `j` is the JSON of a value of IDL type `type`; records the structs seen.
void expectShape(const Json& j, const std::string& type, const std::string& path,
                 std::set<std::string>& seen) {
  if (const auto s = idl().structs.find(type); s != idl().structs.end()) {
    seen.insert(type);
    ASSERT_TRUE(j.is_object()) << path << " is not an object: " << j.dump();
    std::vector<std::string> keys;
    for (const auto& item : j.items()) {
      keys.push_back(item.key());
    }
    std::vector<std::string> fields;
    for (const IdlField& f : s->second) {
      fields.push_back(f.name);
    }
    ASSERT_EQ(keys, fields) << path << " (" << type << ")";
    for (const IdlField& f : s->second) {
      const Json& value = j.at(f.name);
      if (!f.repeated) {
        expectShape(value, f.type, path + "." + f.name, seen);
        continue;
      }
      ASSERT_TRUE(value.is_array()) << path << "." << f.name << ": " << value.dump();
      EXPECT_FALSE(value.empty()) << path << "." << f.name << " (the samples fill every sequence)";
      for (std::size_t i = 0; i < value.size(); ++i) {
        expectShape(value[i], f.type, path + "." + f.name + "[" + std::to_string(i) + "]", seen);
      }
    }
    return;
  }
  if (const auto e = idl().enums.find(type); e != idl().enums.end()) {
    ASSERT_TRUE(j.is_string()) << path << ": " << j.dump();
    EXPECT_NE(std::find(e->second.begin(), e->second.end(), j.get<std::string>()), e->second.end())
        << path << ": " << j.dump();
    return;
  }
  static const std::set<std::string> kIntegers{"octet", "int8",   "uint8", "int16", "uint16",
                                               "int32", "uint32", "int64", "uint64"};
  if (kIntegers.count(type) > 0) {
    EXPECT_TRUE(j.is_number_integer()) << path << " (" << type << "): " << j.dump();
  } else if (type == "double" || type == "float") {
    EXPECT_TRUE(j.is_number()) << path << " (" << type << "): " << j.dump();
  } else if (type == "boolean") {
    EXPECT_TRUE(j.is_boolean()) << path << ": " << j.dump();
  } else if (type == "string") {
    EXPECT_TRUE(j.is_string()) << path << ": " << j.dump();
  } else {
    ADD_FAILURE() << path << ": IDL type " << type << " unknown to this test";
  }
}

std::string idlName(std::string_view registered) {
  constexpr std::string_view kPrefix = "omni::msg::";
  return std::string(registered.substr(registered.rfind(kPrefix, 0) == 0 ? kPrefix.size() : 0));
}

TEST(MessageJson, EveryTopicTypeHasTheIdlFieldsInIdlOrder) {
  ASSERT_FALSE(idl().structs.empty());
  std::set<std::string> seen;
  for (const dds::TopicSpec& spec : dds::topicTable()) {
    dds::visitTopic(spec.id, [&]<class T, class PubSubT>() {
      const T sample = test::makeSample<T>(17);
      // Through text, as the tool prints it; array_limit 0 keeps every sequence whole.
      const Json j = Json::parse(toJson(sample, JsonOptions{.array_limit = 0}).dump());
      expectShape(j, idlName(spec.type_name), std::string(spec.name), seen);
    });
  }
  // Every struct of the IDL was reached from some topic, so every one has its toJson.
  for (const auto& [name, fields] : idl().structs) {
    EXPECT_EQ(seen.count(name), 1u) << name << " is on no topic";
  }
}

template <class E>
void expectEnumNames(const std::string& idl_name, std::size_t count_in_code) {
  const auto it = idl().enums.find(idl_name);
  ASSERT_NE(it, idl().enums.end()) << idl_name;
  ASSERT_EQ(it->second.size(), count_in_code) << idl_name;
  for (std::size_t i = 0; i < it->second.size(); ++i) {
    EXPECT_EQ(toJson(static_cast<E>(i)), it->second[i]) << idl_name << " " << i;
  }
  // A value the enum does not have (a corrupt or newer writer) shows as its number.
  EXPECT_EQ(toJson(static_cast<E>(it->second.size())), it->second.size());
}

TEST(MessageJson, EnumsAreTheirIdlNamesAndUnknownValuesTheirNumbers) {
  expectEnumNames<msg::RefereeStage>("RefereeStage", msg::STAGE_POST_GAME + 1);
  expectEnumNames<msg::RefereeCommand>("RefereeCommand", msg::COMMAND_WELCOME + 1);
  expectEnumNames<msg::Role>("Role", msg::ROLE_DEFENDER + 1);
  expectEnumNames<msg::Intention>("Intention", msg::INTENTION_BLOCK + 1);
  expectEnumNames<msg::SimEventKind>("SimEventKind", msg::SIM_EVENT_COLLISION + 1);
  expectEnumNames<msg::SimControlKind>("SimControlKind", msg::SIM_CONTROL_PLACE_ROBOT + 1);
}

TEST(MessageJson, FieldValuesAreTheSamples) {
  const auto odometry = test::makeSample<msg::Odometry>(3);
  const Json j = toJson(odometry);
  EXPECT_EQ(j.at("robot"), odometry.robot());
  EXPECT_EQ(j.at("seq"), odometry.seq());
  EXPECT_EQ(j.at("stamp_ns"), odometry.stamp_ns());
  EXPECT_EQ(j.at("wheel_speeds"), Json(std::vector<double>(odometry.wheel_speeds().begin(),
                                                           odometry.wheel_speeds().end())));
  EXPECT_EQ(j.at("increment").at("theta"), odometry.increment().theta());

  const auto truth = test::makeSample<msg::SimTruth>(4);
  const Json t = toJson(truth);
  ASSERT_EQ(t.at("robots").size(), truth.robots().size());
  EXPECT_EQ(t.at("robots")[3].at("holds_ball"), true);
  EXPECT_EQ(t.at("robots")[2].at("velocity").at("omega"), truth.robots()[2].velocity().omega());
  EXPECT_EQ(t.at("events")[0].at("kind"), "SIM_EVENT_GOAL");
  EXPECT_EQ(t.at("events")[0].at("goal_side"), 1);

  const auto health = test::makeSample<msg::Health>(5);
  EXPECT_EQ(toJson(health).at("process"), "robot_server");
  EXPECT_EQ(toJson(health).at("cycle_time").at("p99_ns"), health.cycle_time().p99_ns());
}

TEST(MessageJson, NonFiniteDoublesAreStrings) {
  msg::Pose2D p;
  p.x(std::numeric_limits<double>::quiet_NaN());
  p.y(std::numeric_limits<double>::infinity());
  p.theta(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(toJson(p).dump(), R"({"x":"nan","y":"inf","theta":"-inf"})");
}

TEST(MessageJson, LongSequencesAreSummarisedUnlessTheLimitIsOff) {
  const auto image = test::makeSample<msg::CameraImage>(6);
  const Json j = toJson(image);
  ASSERT_TRUE(j.at("data").is_object()) << j.at("data").dump().substr(0, 200);
  EXPECT_EQ(j.at("data").at("length"), image.data().size());
  ASSERT_EQ(j.at("data").at("first").size(), kArrayHeadLength);
  for (std::size_t i = 0; i < kArrayHeadLength; ++i) {
    EXPECT_EQ(j.at("data").at("first")[i], image.data()[i]);
  }
  EXPECT_EQ(j.at("encoding"), "rgb8");
  EXPECT_EQ(toJson(image, {.array_limit = 0}).at("data").size(), image.data().size());
  // At the limit a sequence is still whole.
  const auto features = test::makeSample<msg::VisionFeatures>(7);
  const Json f = toJson(features, {.array_limit = features.line_points().size()});
  EXPECT_TRUE(f.at("line_points").is_array());
  EXPECT_TRUE(toJson(features, {.array_limit = 10}).at("line_points").is_object());
}

// ---- Rate statistics -----------------------------------------------------------------------

constexpr std::int64_t kMs = 1'000'000;

TEST(RateStats, SteadyArrivalsGiveTheirRate) {
  RateStats stats(2'000 * kMs);
  EXPECT_FALSE(stats.hasNewSamples());
  for (int i = 0; i <= 20; ++i) {
    stats.add(i * 50 * kMs);
  }
  EXPECT_TRUE(stats.hasNewSamples());
  const auto r = stats.report(1'000 * kMs);
  ASSERT_TRUE(r);
  EXPECT_FALSE(stats.hasNewSamples());
  EXPECT_NEAR(r->rate_hz, 20.0, 1e-9);
  EXPECT_NEAR(r->min_interval_s, 0.05, 1e-12);
  EXPECT_NEAR(r->max_interval_s, 0.05, 1e-12);
  EXPECT_NEAR(r->stddev_interval_s, 0.0, 1e-12);
  EXPECT_EQ(r->intervals, 20u);
  EXPECT_EQ(formatReport(*r),
            "average rate: 20.000\n\tmin: 0.050s max: 0.050s std dev: 0.00000s window: 21");
}

TEST(RateStats, IntervalsGiveMinMaxAndStandardDeviation) {
  RateStats stats(10'000 * kMs);
  for (const std::int64_t t : {0, 100, 300, 400, 600}) {  // intervals 0.1 0.2 0.1 0.2
    stats.add(t * kMs);
  }
  const auto r = stats.report(600 * kMs);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->rate_hz, 1.0 / 0.15, 1e-9);
  EXPECT_NEAR(r->min_interval_s, 0.1, 1e-12);
  EXPECT_NEAR(r->max_interval_s, 0.2, 1e-12);
  EXPECT_NEAR(r->stddev_interval_s, 0.05, 1e-12);
}

TEST(RateStats, TheWindowForgetsOldArrivals) {
  RateStats stats(1'000 * kMs);
  for (int i = 0; i < 10; ++i) {  // 10 Hz for a second ...
    stats.add(i * 100 * kMs);
  }
  for (int i = 0; i < 20; ++i) {  // ... then 20 Hz
    stats.add(1'000 * kMs + i * 50 * kMs);
  }
  const auto r = stats.report(1'950 * kMs);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->rate_hz, 20.0, 1e-9);
  // With every arrival outside the window there is nothing to report.
  EXPECT_FALSE(stats.report(10'000 * kMs));
  EXPECT_FALSE(RateStats(kMs).report(0));
  EXPECT_THROW(RateStats(0), std::invalid_argument);
}

// ---- Discovery listing ---------------------------------------------------------------------

TEST(DiscoveryGraph, CountsEndpointsPerTopicAndNamesTheParticipants) {
  DiscoveryGraph g;
  g.participantDiscovered("01.aa", "robot_server");
  g.participantDiscovered("01.bb", "tactics");
  g.endpointDiscovered("01.aa|1", "01.aa", "robot/odometry", "omni::msg::Odometry", true);
  g.endpointDiscovered("01.aa|2", "01.aa", "robot/status", "omni::msg::RobotStatus", true);
  g.endpointDiscovered("01.aa|3", "01.aa", "robot/drive", "omni::msg::DriveCommand", false);
  g.endpointDiscovered("01.bb|1", "01.bb", "robot/drive", "omni::msg::DriveCommand", true);
  g.endpointDiscovered("01.bb|2", "01.bb", "robot/odometry", "omni::msg::Odometry", false);
  g.endpointDiscovered("01.cc|1", "01.cc", "debug/extra", "Extra", true);

  const auto topics = g.topics();
  ASSERT_EQ(topics.size(), 4u);
  EXPECT_EQ(topics[0].name, "debug/extra");
  EXPECT_FALSE(topics[0].in_table);
  EXPECT_EQ(topics[2].name, "robot/odometry");
  EXPECT_EQ(topics[2].type, "omni::msg::Odometry");
  EXPECT_EQ(topics[2].writers, 1u);
  EXPECT_EQ(topics[2].readers, 1u);
  EXPECT_TRUE(topics[2].in_table);

  const auto participants = g.participants();
  ASSERT_EQ(participants.size(), 3u);
  EXPECT_EQ(participants[0].name, "?");  // an endpoint seen before its participant
  EXPECT_EQ(participants[1].name, "robot_server");
  EXPECT_EQ(participants[1].writes, (std::vector<std::string>{"robot/odometry", "robot/status"}));
  EXPECT_EQ(participants[1].reads, (std::vector<std::string>{"robot/drive"}));

  const std::string text = formatListing(g, "robot domain 3");
  EXPECT_NE(text.find("robot domain 3: 4 topics, 3 participants\n"), std::string::npos) << text;
  EXPECT_TRUE(std::regex_search(
      text, std::regex(R"(\n  robot/odometry +omni::msg::Odometry +1 writer, 1 reader\n)")))
      << text;
  EXPECT_NE(text.find("(not in the topic table)"), std::string::npos) << text;
  EXPECT_TRUE(std::regex_search(
      text,
      std::regex(
          R"(\n  robot_server +01\.aa  writes robot/odometry, robot/status; reads robot/drive\n)")))
      << text;

  const Json j = listingJson(g, "robot domain 3");
  EXPECT_EQ(j.at("domain"), "robot domain 3");
  EXPECT_EQ(j.at("topics").size(), 4u);
  EXPECT_EQ(j.at("participants")[2].at("name"), "tactics");
}

TEST(DiscoveryGraph, RemovalsForgetEndpointsAndParticipants) {
  DiscoveryGraph g;
  g.participantDiscovered("01.aa", "robot_server");
  g.endpointDiscovered("01.aa|1", "01.aa", "robot/odometry", "omni::msg::Odometry", true);
  g.endpointDiscovered("01.aa|2", "01.aa", "robot/status", "omni::msg::RobotStatus", true);
  g.endpointRemoved("01.aa|2");
  ASSERT_EQ(g.topics().size(), 1u);
  EXPECT_EQ(g.topics()[0].name, "robot/odometry");
  g.participantRemoved("01.aa");
  EXPECT_TRUE(g.topics().empty());
  EXPECT_TRUE(g.participants().empty());
  EXPECT_NE(formatListing(g, "team domain 1").find("0 topics, 0 participants"), std::string::npos);
}

}  // namespace
}  // namespace omni::tools::topic
