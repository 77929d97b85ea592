// omni_dds_peer: the second process of the DDS round-trip tests.
//
//   omni_dds_peer echo <topic> <robot|team|field> <in-domain-id> <out-domain-id>
//
// Reads <topic> on the input domain and writes every sample it receives, unchanged, on the same
// topic of the output domain, until SIGINT or SIGTERM; then deletes its entities and exits 0.
// The echo runs in the reader's data-available callback, so that path is exercised as well.
// It also ends (SIGTERM) when the test process that started it dies.

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/topic_types.hpp"
#include "dds/topics.hpp"
#include "dds/typed.hpp"

namespace {

omni::dds::DomainKind parseKind(std::string_view text) {
  if (text == "robot") {
    return omni::dds::DomainKind::Robot;
  }
  if (text == "team") {
    return omni::dds::DomainKind::Team;
  }
  if (text == "field") {
    return omni::dds::DomainKind::Field;
  }
  throw std::invalid_argument("domain kind must be robot, team or field, got " + std::string(text));
}

int echo(std::string_view topic, omni::dds::DomainKind kind, int in_id, int out_id) {
  using namespace omni::dds;
  const TopicSpec* spec = findTopic(topic);
  if (spec == nullptr) {
    throw std::invalid_argument("unknown topic " + std::string(topic));
  }
  ShutdownSignal shutdown;
  Participant in(Domain{kind, in_id}, {.name = "omni_dds_peer in"});
  // The echo writes on `out`; writers of large samples need the large shared-memory segment.
  Participant out(Domain{kind, out_id},
                  {.profile = std::string(participantProfile(kind, spec->large_samples)),
                   .name = "omni_dds_peer out"});
  visitTopic(spec->id, [&]<class T, class PubSubT>() {
    Writer<T, PubSubT> writer(out, spec->id);
    Reader<T, PubSubT> reader(in, spec->id, [&writer](Reader<T, PubSubT>& r) {
      for (const T& sample : r.takeAll()) {
        writer.write(sample);
      }
    });
    shutdown.wait();
  });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A test that dies without stopping its peer (a crash, a sanitizer abort) must not leave the
  // peer running: the kernel sends SIGTERM when the parent goes, which ends it cleanly.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() == 1) {
    return 1;
  }
  try {
    if (argc != 6 || std::string_view(argv[1]) != "echo") {
      std::fprintf(stderr, "usage: %s echo <topic> <robot|team|field> <in-domain> <out-domain>\n",
                   argv[0]);
      return 2;
    }
    return echo(argv[2], parseKind(argv[3]), std::stoi(argv[4]), std::stoi(argv[5]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omni_dds_peer: %s\n", e.what());
    return 1;
  }
}
