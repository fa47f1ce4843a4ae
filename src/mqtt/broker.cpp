#include "mqtt/broker.hpp"

#include <charconv>

#include "common/diagnostic.hpp"

namespace midas::mqtt {
namespace {

[[noreturn]] void bad(std::string_view field, std::string_view url, const std::string& what) {
  throw InputError(Diagnostic{{std::string(field), 0, 0},
                              "broker URL '" + std::string(url) + "': " + what +
                                  " (expected mqtt://HOST[:PORT] or mqtts://HOST[:PORT])"});
}

}  // namespace

BrokerOptions parse_broker_url(std::string_view url, std::string_view field) {
  BrokerOptions b;
  std::string_view rest;
  if (url.starts_with("mqtt://")) {
    rest = url.substr(7);
  } else if (url.starts_with("mqtts://")) {
    rest = url.substr(8);
    b.tls = true;
    b.port = 8883;
  } else {
    bad(field, url, "unknown scheme");
  }
  if (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  if (rest.find('/') != std::string_view::npos) bad(field, url, "a path is not allowed");
  if (rest.find('@') != std::string_view::npos) bad(field, url, "give the user with --username, not in the URL");
  std::string_view host = rest;
  if (rest.starts_with('[')) {  // [::1]:1883
    auto close = rest.find(']');
    if (close == std::string_view::npos) bad(field, url, "unclosed '[' in the host");
    host = rest.substr(1, close - 1);
    rest = rest.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') bad(field, url, "unexpected text after the host");
  } else {
    auto colon = rest.rfind(':');
    host = rest.substr(0, colon);
    rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon);
  }
  if (host.empty()) bad(field, url, "no host");
  if (!rest.empty()) {
    std::string_view digits = rest.substr(1);
    int port = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || port < 1 || port > 65535)
      bad(field, url, "the port must be a number from 1 to 65535");
    b.port = port;
  }
  b.host = std::string(host);
  return b;
}

std::string broker_text(const BrokerOptions& b) {
  bool v6 = b.host.find(':') != std::string::npos;
  return std::string(b.tls ? "mqtts://" : "mqtt://") + (v6 ? "[" + b.host + "]" : b.host) + ":" + std::to_string(b.port);
}

}  // namespace midas::mqtt
