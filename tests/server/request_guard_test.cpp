// Who may talk to the robot: the Host, Origin and token checks on their own (the same checks
// over real HTTP are in api_test.cpp).
#include <gtest/gtest.h>

#include "server/request_guard.hpp"

namespace {

using namespace midas::server;

TEST(RequestGuard, LoopbackAddressesAreNumbersNotNames) {
  for (const char* h : {"127.0.0.1", "127.1.2.3", "localhost", "::1", "[::1]"}) EXPECT_TRUE(is_loopback(h)) << h;
  for (const char* h : {"127.evil.example", "127.0.0.1.evil.example", "127.0.0", "127..0.1", "1270.0.0.1",
                        "192.168.1.2", "0.0.0.0", "", "localhost.evil.example", "127.0.0.1234"}) {
    EXPECT_FALSE(is_loopback(h)) << h;
  }
}

TEST(RequestGuard, OnlyTheExactLoopbackNamesWithThePortAreThisServer) {
  for (const char* h : {"127.0.0.1:8080", "localhost:8080", "LocalHost:8080", "[::1]:8080"}) {
    EXPECT_TRUE(host_names_this_server(h, "127.0.0.1", 8080)) << h;
  }
  for (const char* h : {"127.evil.example:8080", "127.evil.example", "evil.example:8080", "localhost",
                        "127.0.0.1", "localhost:8081", "127.0.0.1:80800", "127.0.0.2:8080", "::1:8080",
                        "localhost.:8080", "", "127.0.0.1:8080.evil.example", " 127.0.0.1:8080"}) {
    EXPECT_FALSE(host_names_this_server(h, "127.0.0.1", 8080)) << h;
  }
  // The address it listens on, when another loopback one; the port alone may be left out at 80.
  EXPECT_TRUE(host_names_this_server("127.0.0.2:8080", "127.0.0.2", 8080));
  EXPECT_TRUE(host_names_this_server("localhost", "127.0.0.1", 80));
  EXPECT_TRUE(host_names_this_server("[::1]:9000", "::1", 9000));
}

TEST(RequestGuard, AStateChangeMustComeFromThePagesOwnOriginOrNoPage) {
  EXPECT_TRUE(origin_is_own("", false, "127.0.0.1:8080"));  // curl
  EXPECT_TRUE(origin_is_own("http://127.0.0.1:8080", true, "127.0.0.1:8080"));
  EXPECT_TRUE(origin_is_own("https://robot.home:443", true, "robot.home:443"));  // behind a TLS proxy
  EXPECT_TRUE(origin_is_own("http://localhost", true, "localhost"));
  EXPECT_FALSE(origin_is_own("http://evil.example", true, "127.0.0.1:8080"));
  EXPECT_FALSE(origin_is_own("http://127.evil.example:8080", true, "127.0.0.1:8080"));
  EXPECT_FALSE(origin_is_own("http://localhost:8080", true, "127.0.0.1:8080"));  // another origin
  EXPECT_FALSE(origin_is_own("null", true, "127.0.0.1:8080"));                   // sandboxed, file://
  EXPECT_FALSE(origin_is_own("", true, "127.0.0.1:8080"));
  EXPECT_FALSE(origin_is_own("http://127.0.0.1:8080", true, ""));
  EXPECT_FALSE(origin_is_own("http://127.0.0.1:8080/", true, "127.0.0.1:8080"));
}

TEST(RequestGuard, SecretsAndCookies) {
  EXPECT_TRUE(same_secret("abc", "abc"));
  EXPECT_FALSE(same_secret("abc", "abd"));
  EXPECT_FALSE(same_secret("abc", "ab"));
  EXPECT_FALSE(same_secret("", "a"));
  EXPECT_EQ(cookie_value("a=b; midas_token=s3cret", "midas_token"), "s3cret");
  EXPECT_EQ(cookie_value("xmidas_token=no; midas_token=yes", "midas_token"), "yes");
  EXPECT_EQ(cookie_value("a=b", "midas_token"), "");
}

}  // namespace
