#pragma once
// The generated type support with one change: a sample that fails to decode is dropped, whatever fastcdr throws.
// fastddsgen's deserialize() catches only NotEnoughMemoryException; a bool byte other than 0 or 1, or an enum value
// out of range, throws BadParamException through Fast DDS's take() into the reader's listener thread, so a single
// malformed request from any participant would terminate the server (found by fuzz/fuzz_request.cpp). Returning
// false makes Fast DDS drop the sample as it drops a truncated one.
#include <fastcdr/exceptions/Exception.h>
#include <fastrtps/rtps/common/SerializedPayload.h>

namespace c2g::dds {

template <typename Generated>
class CheckedType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace c2g::dds
