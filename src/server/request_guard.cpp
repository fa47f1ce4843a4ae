#include "server/request_guard.hpp"

#include <algorithm>
#include <cctype>

namespace midas::server {

namespace {

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// "::1" -> "[::1]"; names and IPv4 addresses as they are.
std::string as_authority_host(std::string_view host) {
  if (host.find(':') != std::string_view::npos && (host.empty() || host.front() != '[')) {
    return "[" + std::string(host) + "]";
  }
  return std::string(host);
}

}  // namespace

bool is_loopback(std::string_view host) {
  if (host == "localhost" || host == "::1" || host == "[::1]") return true;
  // 127.d.d.d with numbers only: "127.evil.example" is a name, not an address.
  if (host.rfind("127.", 0) != 0) return false;
  int dots = 0;
  std::size_t digits = 0;
  for (char c : host) {
    if (c == '.') {
      if (digits == 0) return false;
      ++dots;
      digits = 0;
    } else if (std::isdigit(static_cast<unsigned char>(c)) && ++digits <= 3) {
    } else {
      return false;
    }
  }
  return dots == 3 && digits > 0;
}

bool host_names_this_server(std::string_view host_header, std::string_view bound_host, int port) {
  const std::string suffix = ":" + std::to_string(port);
  for (std::string_view name : {std::string_view("127.0.0.1"), std::string_view("localhost"),
                                std::string_view("[::1]"), bound_host}) {
    if (name.empty() || name == "0.0.0.0" || name == "::") continue;
    const std::string authority = as_authority_host(name);
    if (iequals(host_header, authority + suffix)) return true;
    if (port == 80 && iequals(host_header, authority)) return true;
  }
  return false;
}

bool origin_is_own(std::string_view origin_header, bool origin_present, std::string_view host_header) {
  if (!origin_present) return true;
  if (host_header.empty()) return false;
  const std::string host(host_header);
  return iequals(origin_header, "http://" + host) || iequals(origin_header, "https://" + host);
}

bool same_secret(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

std::string cookie_value(std::string_view cookies, std::string_view name) {
  std::size_t pos = 0;
  while (pos < cookies.size()) {
    std::size_t end = cookies.find(';', pos);
    if (end == std::string_view::npos) end = cookies.size();
    std::string_view part = cookies.substr(pos, end - pos);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    if (part.size() > name.size() && part.substr(0, name.size()) == name && part[name.size()] == '=') {
      return std::string(part.substr(name.size() + 1));
    }
    pos = end + 1;
  }
  return {};
}

}  // namespace midas::server
