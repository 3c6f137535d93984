// libFuzzer target: one input is one datagram from the network. parse_message must never throw,
// crash, hang or read out of bounds, whatever the bytes (as player and as coach), and whatever it
// returns must be safe to use.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "rcss/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const auto receiver : {parallax::rcss::Receiver::kPlayer, parallax::rcss::Receiver::kCoach}) {
    const parallax::rcss::ParseResult r = parallax::rcss::parse_message(text, receiver);
    // Touch the result so that a message holding garbage (a dangling view, an uninitialised
    // field) is read here under the sanitizers.
    if (r.message) {
      volatile std::size_t index = r.message->index();
      (void)index;
    }
    volatile std::size_t warning_size = r.warning.size();
    (void)warning_size;
  }
  return 0;
}
