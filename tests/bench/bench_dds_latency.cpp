// DDS latency per hop inside robot domains, between real processes: this program writes on one
// robot domain, omni_dds_peer echoes every sample onto a second robot domain, and the round
// trip is timed; one hop ≈ half of it. Prints median and p99 for a small message (robot/drive)
// and for a 780 × 580 × 2-byte camera image.
//   bench_dds_latency [SAMPLES]      (OMNI_DOMAIN_OFFSET selects the domain block, default 171)

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "dds/domains.hpp"
#include "dds/typed.hpp"
#include "eval/path_metrics.hpp"
#include "msg/camera_imagePubSubTypes.h"
#include "msg/drive_commandPubSubTypes.h"
#include "process/child_process.hpp"

namespace omni {
namespace {

using Clock = std::chrono::steady_clock;

template <class T, class P, class Fill, class Seq>
void measure(const char* label, dds::TopicId topic, const char* topic_name, int offset, int samples,
             std::chrono::milliseconds period, Fill fill, Seq seq_of) {
  const dds::Domain a = dds::robotDomain(0, 1, offset), b = dds::robotDomain(0, 2, offset);
  process::ChildProcess peer(OMNI_DDS_PEER, {"echo", topic_name, "robot", std::to_string(a.id),
                                             std::to_string(b.id)});
  dds::ParticipantOptions large;
  large.profile = std::string(dds::participantProfile(dds::DomainKind::Robot, true));
  dds::Participant pa(a, large), pb(b);
  dds::Writer<T, P> writer(pa, topic);
  dds::Reader<T, P> reader(pb, topic);
  if (!writer.waitForMatch(std::chrono::seconds(20)) || !reader.waitForMatch(std::chrono::seconds(20))) {
    std::printf("%s: the echo peer did not match\n", label);
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  T sample;
  fill(sample);
  std::vector<double> hop_us;
  int lost = 0;
  for (int i = 1; i <= samples; ++i) {
    seq_of(sample, static_cast<std::uint32_t>(i));
    const auto sent = Clock::now();
    writer.write(sample);
    bool got = false;
    while (!got && Clock::now() - sent < std::chrono::milliseconds(500)) {
      if (!reader.waitForData(std::chrono::milliseconds(50))) continue;
      for (const T& r : reader.takeAll()) {
        if (r.seq() == static_cast<std::uint32_t>(i)) got = true;
      }
    }
    if (got) {
      hop_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count() / 2);
    } else {
      ++lost;
    }
    std::this_thread::sleep_until(sent + period);
  }
  const eval::Percentiles p = eval::percentiles(hop_us);
  std::printf("%-28s hop median %8.1f us  p99 %8.1f us  max %8.1f us  (%zu samples, %d lost)\n",
              label, p.median, p.p99, p.max, hop_us.size(), lost);
}

int run(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 300;
  const char* env = std::getenv(dds::kDomainOffsetEnv);
  const int offset = env ? dds::parseDomainOffset(env) : 171;
  measure<msg::DriveCommand, msg::DriveCommandPubSubType>(
      "robot/drive (small)", dds::TopicId::DriveCommand, "robot/drive", offset, samples,
      std::chrono::milliseconds(10), [](msg::DriveCommand& c) { c.vx(1.0); },
      [](msg::DriveCommand& c, std::uint32_t s) { c.seq(s); });
  measure<msg::CameraImage, msg::CameraImagePubSubType>(
      "camera/image 780x580x2", dds::TopicId::CameraImage, "camera/image", offset, samples / 3,
      std::chrono::milliseconds(40),
      [](msg::CameraImage& m) {
        m.width(780);
        m.height(580);
        m.step(780 * 2);
        m.encoding("yuv422");
        m.data().assign(std::size_t{780} * 580 * 2, 0x5a);
      },
      [](msg::CameraImage& m, std::uint32_t s) { m.seq(s); });
  return 0;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) { return omni::run(argc, argv); }
