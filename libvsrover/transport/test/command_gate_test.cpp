// SPDX-License-Identifier: GPL-2.0-or-later
// The command gate DriveServer and PanTiltServer share, on its own: sample screening (age,
// per-writer order, the last stop) from made-up sample stamps, and writer tracking (matched,
// liveliness, deadline, incompatible QoS) against real writers in one process.
#include "command_gate.h"

#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/transport/drive.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {
namespace {

using detail::CommandGate;
using detail::FutureWording;
using detail::WriterLoss;
using test::eventually;
using test::testDomainOptions;
using test::testNamespace;

constexpr double kMaxAge = 0.3;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class CommandGateTest : public ::testing::Test {
 protected:
  std::unique_ptr<CommandGate> gate(FutureWording wording = FutureWording::kStampedAhead) {
    return gateOn(reader_, wording);
  }
  std::unique_ptr<CommandGate> gateOn(const ReaderBase& reader,
                                      FutureWording wording = FutureWording::kStampedAhead) {
    return std::make_unique<CommandGate>(reader, events_.handler(), "commanders must be reliable",
                                         wording);
  }
  static SampleMeta sample(dds_time_t stamp, dds_instance_handle_t writer = 7) {
    return SampleMeta{stamp, writer};
  }
  static std::string never(double) {
    ADD_FAILURE() << "not a stale sample";
    return {};
  }
  // Runs watchWriters and returns the losses it reported.
  std::vector<std::pair<WriterLoss, int>> watch(CommandGate& g) {
    std::vector<std::pair<WriterLoss, int>> losses;
    g.watchWriters([&](WriterLoss loss, int count) { losses.emplace_back(loss, count); });
    return losses;
  }
  static bool has(const std::vector<std::pair<WriterLoss, int>>& losses, WriterLoss loss) {
    for (const auto& l : losses) {
      if (l.first == loss) return true;
    }
    return false;
  }
  // A writer that neither promises a deadline nor has a lease that can lapse.
  std::unique_ptr<Writer<TwistMsg>> writer(const QosProfile& qos = QosProfile{}) {
    auto w = std::make_unique<Writer<TwistMsg>>(participant_, topic_, qos);
    EXPECT_TRUE(w->waitForReaders(1, 5.0));
    return w;
  }
  // Writes one sample from \p w and returns what \p reader knows about it.
  SampleMeta writeAndTake(const Writer<TwistMsg>& w, const Reader<TwistMsg>& reader) {
    w.write(TwistMsg{});
    SampleMeta meta;
    EXPECT_TRUE(eventually(
        [&] { return reader.take([&](const TwistMsg&, const SampleMeta& m) { meta = m; }) > 0; },
        5.0));
    return meta;
  }

  Participant participant_{testDomainOptions()};
  Topic<TwistMsg> topic_{participant_, topicName(testNamespace() + "/gate", topic::kCmdVel)};
  // As the head's: no deadline requested, any reliable writer matches.
  Reader<TwistMsg> reader_{participant_, topic_, commandReaderQos(kMaxAge, false)};
  test::Events events_;
};

TEST_F(CommandGateTest, AdmitsAFreshSampleAndCountsWhatTheServerMakesOfIt) {
  auto g = gate();
  const dds_time_t now = dds_time();
  ASSERT_TRUE(g->admit(sample(now), kMaxAge, now - DDS_SECS(1), never));
  EXPECT_EQ(g->accepted() + g->rejected() + g->dropped(), 0U);
  g->accept(sample(now));
  EXPECT_EQ(g->accepted(), 1U);
  ASSERT_TRUE(g->admit(sample(now + DDS_MSECS(1)), kMaxAge, 0, never));
  g->reject("linear.y = 0.02: a skid-steer base takes only linear.x and angular.z");
  EXPECT_EQ(g->rejected(), 1U);
  EXPECT_EQ(g->lastRejection(),
            "linear.y = 0.02: a skid-steer base takes only linear.x and angular.z");
  EXPECT_TRUE(events_.contains("rejected command on " + topic_.name() + ": linear.y = 0.02"))
      << events_.all();
  EXPECT_EQ(g->topic(), topic_.name());
  DriveReport r;  // what a server reports
  g->countInto(r);
  EXPECT_EQ(r.accepted, 1U);
  EXPECT_EQ(r.rejected, 1U);
  EXPECT_EQ(r.dropped, 0U);
  EXPECT_EQ(r.lastRejection, g->lastRejection());
}

TEST_F(CommandGateTest, DropsLateSamplesNamingTheirAgeAndTheLimit) {
  auto g = gate();
  EXPECT_FALSE(g->admit(sample(dds_time() - DDS_SECS(1)), kMaxAge, 0, never));
  EXPECT_EQ(g->dropped(), 1U);
  const std::string& why = g->lastRejection();
  EXPECT_TRUE(startsWith(why, "late sample on " + topic_.name() + ": 1")) << why;
  EXPECT_TRUE(endsWith(why, " s old (max_command_age 0.3 s)")) << why;
  EXPECT_TRUE(events_.contains("dropped late sample on ")) << events_.all();
  // Within the limit: admitted.
  EXPECT_TRUE(g->admit(sample(dds_time() - DDS_MSECS(100)), kMaxAge, 0, never));
}

TEST_F(CommandGateTest, DropsFutureStampedSamplesInEitherWording) {
  auto ahead = gate(FutureWording::kStampedAhead);
  EXPECT_FALSE(ahead->admit(sample(dds_time() + DDS_SECS(1)), kMaxAge, 0, never));
  EXPECT_TRUE(startsWith(ahead->lastRejection(), "sample on " + topic_.name() + " stamped 0.9") ||
              startsWith(ahead->lastRejection(), "sample on " + topic_.name() + " stamped 1"))
      << ahead->lastRejection();
  EXPECT_TRUE(endsWith(ahead->lastRejection(), " s in the future")) << ahead->lastRejection();

  auto age = gate(FutureWording::kAge);
  EXPECT_FALSE(age->admit(sample(dds_time() + DDS_SECS(1)), kMaxAge, 0, never));
  EXPECT_TRUE(startsWith(age->lastRejection(), "future-stamped sample on " + topic_.name() + ": -"))
      << age->lastRejection();
  EXPECT_TRUE(endsWith(age->lastRejection(), " s old (max_command_age 0.3 s)"))
      << age->lastRejection();
  EXPECT_EQ(age->dropped(), 1U);
}

TEST_F(CommandGateTest, NoMaxCommandAgeMeansNoAgeCheck) {
  auto g = gate();
  EXPECT_TRUE(g->admit(sample(dds_time() - DDS_SECS(100), 1), 0.0, 0, never));
  EXPECT_TRUE(g->admit(sample(dds_time() + DDS_SECS(100), 2), 0.0, 0, never));
  EXPECT_EQ(g->dropped(), 0U);
}

TEST_F(CommandGateTest, DropsDuplicatesAndOutOfOrderSamplesPerWriter) {
  auto g = gate();
  const dds_time_t t = dds_time();
  ASSERT_TRUE(g->admit(sample(t, 1), kMaxAge, 0, never));
  EXPECT_FALSE(g->admit(sample(t, 1), kMaxAge, 0, never));  // the same sample again
  EXPECT_EQ(g->lastRejection(),
            "duplicate or out-of-order sample on " + topic_.name() +
                " (source timestamp not newer than the previous one from the same writer)");
  EXPECT_FALSE(g->admit(sample(t - DDS_MSECS(1), 1), kMaxAge, 0, never));  // older
  EXPECT_EQ(g->dropped(), 2U);
  // Another writer's clock is its own: an older stamp from it is fine.
  EXPECT_TRUE(g->admit(sample(t - DDS_MSECS(1), 2), kMaxAge, 0, never));
  EXPECT_TRUE(g->admit(sample(t + DDS_MSECS(1), 1), kMaxAge, 0, never));
}

TEST_F(CommandGateTest, DropsSamplesWrittenBeforeTheStopWithTheServersDetail) {
  auto g = gate();
  const dds_time_t stop = dds_time();
  double before = -1.0;
  EXPECT_FALSE(g->admit(sample(stop - DDS_MSECS(100)), kMaxAge, stop, [&](double s) {
    before = s;
    return std::string("written before the head last stopped");
  }));
  EXPECT_NEAR(before, 0.1, 1e-9);
  EXPECT_EQ(g->lastRejection(),
            "stale sample on " + topic_.name() + ": written before the head last stopped");
  EXPECT_EQ(g->dropped(), 1U);
  // Stamped at the stop itself or after: fresh.
  EXPECT_TRUE(g->admit(sample(stop), kMaxAge, stop, never));
}

TEST_F(CommandGateTest, ReportsTheLossOfTheWriterInForceOnly) {
  auto g = gate();
  auto inForce = writer();
  auto other = writer();
  ASSERT_TRUE(reader_.waitForWriters(2, 5.0));
  ASSERT_TRUE(eventually([&] { return reader_.liveliness().alive == 2; }, 5.0));
  EXPECT_TRUE(watch(*g).empty());
  g->accept(writeAndTake(*inForce, reader_));

  // Another writer goes: nothing lost (the command in force still has its writer).
  other.reset();
  ASSERT_TRUE(eventually(
      [&] { return reader_.matched().current == 1 && reader_.liveliness().alive == 1; }, 5.0));
  EXPECT_TRUE(watch(*g).empty());

  // The writer in force goes: gone, 0 writers left.
  inForce.reset();
  std::vector<std::pair<WriterLoss, int>> losses;
  ASSERT_TRUE(eventually(
      [&] {
        for (const auto& l : watch(*g)) losses.push_back(l);
        return has(losses, WriterLoss::kGone);
      },
      5.0));
  for (const auto& [loss, count] : losses) EXPECT_EQ(count, 0) << static_cast<int>(loss);
  EXPECT_FALSE(has(losses, WriterLoss::kDeadlineMissed));
  EXPECT_TRUE(watch(*g).empty());  // reported once
}

TEST_F(CommandGateTest, ReportsALapsedLeaseAndAMissedDeadline) {
  // As the drive's: the deadline is required, commanders offer it and a lease of the same.
  const Reader<TwistMsg> strict(participant_, topic_, commandReaderQos(kMaxAge, true));
  auto g = gateOn(strict);
  auto w = writer(commandWriterQos(kMaxAge));
  ASSERT_TRUE(strict.waitForWriters(1, 5.0));
  g->accept(writeAndTake(*w, strict));
  EXPECT_TRUE(watch(*g).empty());
  // Silence for longer than the deadline and the lease; the writer stays matched.
  std::vector<std::pair<WriterLoss, int>> losses;
  ASSERT_TRUE(eventually(
      [&] {
        for (const auto& l : watch(*g)) losses.push_back(l);
        return has(losses, WriterLoss::kDeadlineMissed) && has(losses, WriterLoss::kNotAlive);
      },
      3.0));
  EXPECT_FALSE(has(losses, WriterLoss::kGone));
}

TEST_F(CommandGateTest, WarnsOncePerIncompatibleWriterWithTheServersRequirement) {
  const Reader<TwistMsg> strict(participant_, topic_, commandReaderQos(kMaxAge, true));
  auto g = gateOn(strict);
  const Writer<TwistMsg> noDeadline(participant_, topic_, QosProfile{});
  const std::string warning = "a writer on " + topic_.name() +
                              " offers incompatible QoS (DEADLINE): commanders must be reliable";
  ASSERT_TRUE(eventually(
      [&] {
        watch(*g);
        return events_.contains(warning);
      },
      5.0))
      << events_.all();
  watch(*g);
  const std::string all = events_.all();
  EXPECT_EQ(all.find(warning), all.rfind(warning)) << all;
}

}  // namespace
}  // namespace vsr::transport
