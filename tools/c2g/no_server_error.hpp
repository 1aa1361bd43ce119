#pragma once
#include "c2g/common/status.hpp"

namespace c2g::tool {

// No server answered within the connect wait under --remote: the call's time ran out (status `timeout`); the input
// was fine. An InputError, so that a command that does not map it still exits 2 with the message.
class NoServerError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace c2g::tool
