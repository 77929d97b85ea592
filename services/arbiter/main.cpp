// arbiter: the simulated human referee of a simulated match (field domain). Wires Arbiter
// (arbiter.hpp) to sim/truth in and arbiter/call, sim/control and arbiter/report out. The logic
// runs in the sim/truth callback under one mutex, the writes after it; the main thread
// publishes health. Time is the truth's sim_time_ns (run with time.mode=lockstep so that the
// health reports and logs carry it too).

#include <chrono>
#include <mutex>

#include <spdlog/spdlog.h>

#include "arbiter/arbiter.hpp"
#include "arbiter/arbiter_config.hpp"
#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "msg/matchPubSubTypes.h"
#include "msg/simPubSubTypes.h"
#include "service/health_publisher.hpp"
#include "service/service_loop.hpp"

namespace omni {
namespace {

using namespace std::chrono_literals;
using TruthReader = dds::Reader<msg::SimTruth, msg::SimTruthPubSubType>;
using CallWriter = dds::Writer<msg::ArbiterCall, msg::ArbiterCallPubSubType>;
using ControlWriter = dds::Writer<msg::SimControl, msg::SimControlPubSubType>;
using ReportWriter = dds::Writer<msg::MatchReport, msg::MatchReportPubSubType>;

int run(frame::ServiceContext& ctx) {
  dds::ShutdownSignal shutdown;
  arbiter::Arbiter referee(arbiter::readArbiterConfig(ctx.config));
  std::mutex mutex;  // guards referee
  frame::RateLimitedLog invalid_log(ctx.log, "dropped {} bad sim/truth samples", 5s);

  dds::Participant field(dds::fieldDomain(), {.name = "arbiter"});
  CallWriter calls(field, dds::TopicId::ArbiterCall);
  ControlWriter controls(field, dds::TopicId::SimControl);
  ReportWriter reports(field, dds::TopicId::MatchReport);
  service::HealthPublisher health(field, ctx);

  TruthReader truth(field, dds::TopicId::SimTruth, [&](TruthReader& r) {
    for (const msg::SimTruth& m : r.takeAll()) {
      arbiter::Arbiter::Output out;
      {
        std::lock_guard lock(mutex);
        const auto start = std::chrono::steady_clock::now();
        out = referee.step(m);
        if (out.rejected) {
          ctx.health.count(frame::kInvalidMessages);
          invalid_log.record(ctx.clock->now(), *out.rejected);
          continue;
        }
        ctx.clock->observe(m.sim_time_ns());
        ctx.health.recordCycle(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now() - start)
                                   .count());
      }
      for (const msg::SimControl& c : out.placements) controls.write(c);
      for (const msg::ArbiterCall& c : out.calls) {
        ctx.log->info("call {}: command {} team {}", c.seq(), static_cast<int>(c.command()),
                      static_cast<int>(c.target_team()));
        calls.write(c);
      }
      if (out.report) reports.write(*out.report);
    }
  });

  const int code = service::runUntilShutdown(shutdown, mutex, ctx, health, invalid_log);
  {
    std::lock_guard lock(mutex);
    reports.write(referee.report());
  }
  reports.waitForAcknowledgments(500ms);
  calls.waitForAcknowledgments(500ms);
  return code;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  using namespace omni;
  frame::ServiceSpec spec("arbiter",
                          "the simulated referee: goals, outs, set pieces, drop balls, halves and "
                          "rule violations from sim/truth; calls for omni-refbox --auto",
                          frame::ServiceScope::Field);
  spec.declare_config = arbiter::declareArbiterKeys;
  return frame::runService(argc, argv, spec, omni::run);
}
