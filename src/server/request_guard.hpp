#pragma once
// Who may talk to the robot (docs/web.md, Security): the checks on a request's Host, Origin and
// token, apart from any HTTP library so that they are tested on their own.
#include <string>
#include <string_view>

namespace midas::server {

// 127.0.0.0/8, ::1 and "localhost": an address the server may listen on without a token.
bool is_loopback(std::string_view host);

// Without a token, the Host header must name the server exactly: 127.0.0.1:PORT,
// localhost:PORT, [::1]:PORT or the address it listens on, with its port (the port alone may be
// left out when it is 80, as browsers do). Anything else (127.evil.example, a name rebound to
// 127.0.0.1) is refused, so that a page of another site cannot reach the robot.
bool host_names_this_server(std::string_view host_header, std::string_view bound_host, int port);

// A request that changes the robot's state (a goal, the stop, the live view's socket) is refused
// when its Origin header is present and is not the page's own (http:// or https:// and the
// request's Host): a page of another site cannot post to it (CSRF). A missing Origin (curl, an
// old browser's same-origin request) is let through; "null" is not an origin of ours.
bool origin_is_own(std::string_view origin_header, bool origin_present, std::string_view host_header);

// Constant-time comparison: the time taken does not tell how much of a guess was right.
bool same_secret(std::string_view a, std::string_view b);

// The value of cookie `name` in a Cookie header, or "".
std::string cookie_value(std::string_view cookies, std::string_view name);

}  // namespace midas::server
