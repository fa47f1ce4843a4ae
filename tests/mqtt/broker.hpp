#pragma once
// Processes for the MQTT tests: a Mosquitto broker of their own on a free loopback port (plain
// or TLS, anonymous or with a password file), and the component processes. Every child gets SIGTERM when the test process dies (PR_SET_PDEATHSIG),
// and the destructors stop what is left, so no broker outlives a failed test.
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "pki.hpp"

namespace midas::mqtt::testing {

inline const char* kMosquitto = "/usr/sbin/mosquitto";
inline bool have_mosquitto() { return ::access(kMosquitto, X_OK) == 0; }

// A port nobody listens on right now.
inline int free_port() {
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(s);
  return ntohs(a.sin_port);
}

inline bool port_open(int port) {
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const std::vector<std::string>& argv, const std::string& output) { start(argv, output); }
  ChildProcess(ChildProcess&& o) noexcept : pid_(o.pid_) { o.pid_ = -1; }
  ChildProcess& operator=(ChildProcess&& o) noexcept {
    std::swap(pid_, o.pid_);
    return *this;
  }
  ~ChildProcess() { stop(); }

  void start(const std::vector<std::string>& argv, const std::string& output) {
    pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(1);
      int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  // Sends `sig` and waits for the end.
  void stop(int sig = SIGTERM) {
    if (pid_ <= 0) return;
    ::kill(pid_, sig);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  bool running() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

// A temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "midas-mqtt-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

class TestBroker {
 public:
  struct User {
    std::string name, password;
  };
  struct Config {
    std::vector<User> users;           // empty: anonymous clients welcome
    bool tls = false;                  // a TLS listener, with the certificates of pki()
    bool require_certificate = false;  // TLS: clients must show a certificate signed by pki().ca()
    bool persistence = false;          // keep retained messages across a restart (Debian's default)
  };
  explicit TestBroker(std::vector<User> users = {}) : TestBroker(Config{std::move(users)}) {}
  explicit TestBroker(const Config& config) : port_(free_port()), tls_(config.tls) {
    // Started as root, mosquitto drops to its own user, which must read the password file and
    // the broker's key (throwaway ones).
    std::filesystem::permissions(dir_.file(""), std::filesystem::perms(0755));
    std::ofstream conf(dir_.file("mosquitto.conf"));
    conf << "listener " << port_ << " 127.0.0.1\n";
    if (config.tls) {
      std::filesystem::create_directory(dir_.file("pki"));
      pki_ = std::make_unique<TestPki>(dir_.file("pki"));
      for (const auto& f : std::filesystem::directory_iterator(dir_.file("pki")))
        std::filesystem::permissions(f.path(), std::filesystem::perms(0644));
      conf << "cafile " << pki_->ca() << "\ncertfile " << pki_->server_cert() << "\nkeyfile " << pki_->server_key()
           << "\nrequire_certificate " << (config.require_certificate ? "true" : "false") << "\n";
    }
    // Without set_tcp_nodelay the lock-step ticks wait for delayed ACKs, 40 ms each (through TLS
    // a mission takes minutes instead of seconds).
    if (config.persistence)
      conf << "persistence true\npersistence_location " << dir_.file("") << "\nautosave_interval 1\n";
    else
      conf << "persistence false\n";
    conf << "set_tcp_nodelay true\n";
    const std::vector<User>& users = config.users;
    if (users.empty()) {
      conf << "allow_anonymous true\n";
    } else {
      std::string passwd = dir_.file("passwd");
      for (const User& u : users) {
        std::string cmd = "/usr/bin/mosquitto_passwd -b " + std::string(std::filesystem::exists(passwd) ? "" : "-c ") +
                          passwd + " " + u.name + " " + u.password + " >/dev/null 2>&1";
        if (std::system(cmd.c_str()) != 0) throw std::runtime_error("mosquitto_passwd failed");
      }
      conf << "allow_anonymous false\npassword_file " << passwd << "\n";
    }
    conf.close();
    start();
  }
  int port() const { return port_; }
  std::string url() const { return (tls_ ? "mqtts://127.0.0.1:" : "mqtt://127.0.0.1:") + std::to_string(port_); }
  // The certificates of a TLS broker (Config::tls).
  const TestPki& pki() const {
    if (!pki_) throw std::logic_error("not a TLS broker");
    return *pki_;
  }
  std::string log() const { return dir_.file("broker.log"); }
  const TempDir& dir() const { return dir_; }

  void start() {
    process_.start({kMosquitto, "-c", dir_.file("mosquitto.conf")}, log());
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!port_open(port_)) {
      if (std::chrono::steady_clock::now() > deadline) {
        std::ifstream in(log());
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        throw std::runtime_error("mosquitto did not start:\n" + text);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  // SIGKILL: the broker vanishes; SIGTERM: it shuts down as a service manager stops it, and
  // publishes every client's last will on the way.
  void stop(int sig = SIGKILL) { process_.stop(sig); }
  // Stopped and started again on the same port, as `systemctl restart mosquitto` does with SIGTERM.
  void restart(int sig = SIGKILL) {
    stop(sig);
    start();
  }

 private:
  TempDir dir_;
  int port_;
  bool tls_;
  std::unique_ptr<TestPki> pki_;
  ChildProcess process_;
};

}  // namespace midas::mqtt::testing
