// Turns one server datagram into a typed Message. Never throws: anything it cannot read comes
// back as a warning, and the caller logs it and skips the message.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rcss/messages.h"

namespace parallax::rcss {

struct ParseResult {
  std::optional<Message> message;
  std::string warning;  // why nothing (or not everything) could be read; empty when clean

  bool ok() const { return message.has_value() && warning.empty(); }
};

// Which process is reading: the coach gets (init l ok) and (hear T (p ...) ...) forms.
enum class Receiver { kPlayer, kCoach };

ParseResult parse_message(std::string_view text, Receiver receiver = Receiver::kPlayer);

}  // namespace parallax::rcss
