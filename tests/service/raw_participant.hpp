#pragma once
// A bare DDS participant of the test domain, over real transports (no c2g client in it), for tests that play a
// peer the client library would never be: a late reader, a malformed sample.
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <string>
#include <thread>

#include "c2g/protocol/dds.hpp"
#include "service_test_util.hpp"

namespace c2g::test {

inline eprosima::fastdds::dds::DomainParticipant* raw_participant(const std::string& name, std::string* error) {
  dds::ParticipantOptions po;
  po.domain = test_domain();
  po.name = name;
  po.intraprocess = false;
  return dds::create_participant(po, error);
}

// Waits (at most `seconds`) until `w` has matched a reader; the number matched.
inline int wait_for_match(eprosima::fastdds::dds::DataWriter* w, double seconds) {
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (w->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK && matched.current_count == 0 &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return matched.current_count;
}

}  // namespace c2g::test
