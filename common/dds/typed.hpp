#pragma once
// Typed writers and readers over the fastddsgen-generated types: Writer<T, PubSubT> and
// Reader<T, PubSubT>, where T is the generated type (e.g. omni::msg::DriveCommand) and PubSubT
// its generated TopicDataType (omni::msg::DriveCommandPubSubType). The topic comes from the table
// (topics.hpp), the QoS from the topic's XML profile, checked against the table.
//
// A writer or reader keeps its participant's internals alive (participant.hpp), deletes its own
// DDS entity on destruction, and is neither copyable nor movable (the reader's listener has a
// fixed address). Hold them by value as members, or in std::optional / std::unique_ptr.

#include <chrono>
#include <cstdint>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "dds/participant.hpp"
#include "dds/topics.hpp"

namespace omni::dds {

namespace detail {

// Polls `count()` until it reaches `at_least` or `timeout` passes. Matching is a discovery event
// with no blocking wait in Fast DDS 2.9's API; a 2 ms poll is far below discovery latency.
template <class Count>
bool waitUntilCount(Count&& count, int at_least, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (count() < at_least) {
    if (std::chrono::steady_clock::now() >= until) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

inline eprosima::fastrtps::Duration_t toDuration(std::chrono::milliseconds d) {
  const auto ms = d.count() < 0 ? 0 : d.count();
  return {static_cast<std::int32_t>(ms / 1000), static_cast<std::uint32_t>((ms % 1000) * 1000000)};
}

}  // namespace detail

/// Publishes samples of T on one topic of the table.
template <class T, class PubSubT>
class Writer {
 public:
  /// Creates the data writer of `topic` on `participant`'s domain. Throws std::invalid_argument
  /// when the domain does not carry the topic or T is not the topic's type, std::runtime_error
  /// when the XML profile disagrees with the table or Fast DDS refuses.
  Writer(const Participant& participant, TopicId topic)
      : core_(participant.core()),
        writer_(core_->createWriter(topic, eprosima::fastdds::dds::TypeSupport(new PubSubT()))) {}

  ~Writer() { core_->deleteWriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  Writer(Writer&&) = delete;
  Writer& operator=(Writer&&) = delete;

  /// Publishes one sample; false when Fast DDS refused it (e.g. a reliable history stayed full
  /// past the profile's max blocking time).
  bool write(const T& sample) {
    // Fast DDS takes a non-const pointer but only serializes the sample.
    return writer_->write(const_cast<T*>(&sample));
  }

  /// Readers currently matched.
  int matchedReaders() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  /// Waits until at least `readers` readers are matched; false on timeout. Meant for tests and
  /// start-up sequencing, not for the control loop.
  bool waitForMatch(std::chrono::milliseconds timeout, int readers = 1) const {
    return detail::waitUntilCount([this] { return matchedReaders(); }, readers, timeout);
  }

  /// Waits until every matched reliable reader acknowledged all samples; false on timeout.
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) {
    return writer_->wait_for_acknowledgments(detail::toDuration(timeout)) ==
           ReturnCode_t::RETCODE_OK;
  }

  eprosima::fastdds::dds::DataWriter& native() const { return *writer_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
  eprosima::fastdds::dds::DataWriter* writer_;
};

/// Receives samples of T from one topic of the table, by polling (take, takeAll) or from an
/// optional callback.
template <class T, class PubSubT>
class Reader {
 public:
  /// Called on a Fast DDS thread when samples arrived; it typically calls take() or takeAll().
  using DataCallback = std::function<void(Reader&)>;
  /// Called on a Fast DDS thread when the writer side missed the topic's deadline.
  using DeadlineCallback = std::function<void(Reader&)>;

  /// Creates the data reader of `topic` on `participant`'s domain; throws like Writer.
  Reader(const Participant& participant, TopicId topic, DataCallback on_data = {},
         DeadlineCallback on_deadline_missed = {})
      : core_(participant.core()),
        listener_(*this, std::move(on_data), std::move(on_deadline_missed)),
        reader_(core_->createReader(topic, eprosima::fastdds::dds::TypeSupport(new PubSubT()),
                                    listener_.active() ? &listener_ : nullptr, listener_.mask())) {
    // Enabled only now that reader_ is set: a callback may call take() at once.
    core_->enableReader(reader_);
  }

  ~Reader() {
    // The entity goes first, so that no callback can reach the listener once it is destroyed.
    reader_->set_listener(nullptr);
    core_->deleteReader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  Reader(Reader&&) = delete;
  Reader& operator=(Reader&&) = delete;

  /// The oldest sample not taken yet, or nothing. Skips instance-state notifications (disposed,
  /// no writers), which carry no data.
  std::optional<T> take() {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        return sample;
      }
    }
    return std::nullopt;
  }

  /// Every sample not taken yet, oldest first.
  std::vector<T> takeAll() {
    std::vector<T> samples;
    while (std::optional<T> sample = take()) {
      samples.push_back(std::move(*sample));
    }
    return samples;
  }

  /// Waits until a sample is available to take; false on timeout.
  bool waitForData(std::chrono::milliseconds timeout) {
    return reader_->wait_for_unread_message(detail::toDuration(timeout));
  }

  /// Writers currently matched.
  int matchedWriters() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

  /// Waits until at least `writers` writers are matched; false on timeout.
  bool waitForMatch(std::chrono::milliseconds timeout, int writers = 1) const {
    return detail::waitUntilCount([this] { return matchedWriters(); }, writers, timeout);
  }

  eprosima::fastdds::dds::DataReader& native() const { return *reader_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    Listener(Reader& owner, DataCallback on_data, DeadlineCallback on_deadline)
        : owner_(owner), on_data_(std::move(on_data)), on_deadline_(std::move(on_deadline)) {}

    bool active() const { return on_data_ || on_deadline_; }

    std::uint32_t mask() const {
      eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::none();
      if (on_data_) {
        mask << eprosima::fastdds::dds::StatusMask::data_available();
      }
      if (on_deadline_) {
        mask << eprosima::fastdds::dds::StatusMask::requested_deadline_missed();
      }
      return static_cast<std::uint32_t>(mask.to_ulong());
    }

    void on_data_available(eprosima::fastdds::dds::DataReader* /*reader*/) override {
      if (on_data_) {
        on_data_(owner_);
      }
    }

    void on_requested_deadline_missed(
        eprosima::fastdds::dds::DataReader* /*reader*/,
        const eprosima::fastrtps::RequestedDeadlineMissedStatus& /*status*/) override {
      if (on_deadline_) {
        on_deadline_(owner_);
      }
    }

   private:
    Reader& owner_;
    DataCallback on_data_;
    DeadlineCallback on_deadline_;
  };

  std::shared_ptr<detail::ParticipantCore> core_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_;
};

}  // namespace omni::dds
