#pragma once
// One MQTT connection (libmosquitto, MQTT 3.1.1 or 5, QoS 1), run by a network thread of its own,
// which also reconnects after the broker went away (a TLS connection too), and gives up only on
// what trying again will not mend: a refused login, a failed TLS handshake (fatal_error()). Subscriptions are renewed and the
// `on_connect` callback runs again at every (re)connection, so a caller re-announces itself there.
// Callbacks run on the network thread; publish() may be called from any thread.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mqtt/broker.hpp"

namespace midas::mqtt {

struct Will {
  std::string topic;
  std::string payload;
  bool retain = true;
};

class Client {
 public:
  using MessageFn = std::function<void(const std::string& topic, const std::string& payload)>;
  // `retained`: a retained message the broker sent because of a (re)subscription, old news
  // rather than something that just happened.
  using RetainedMessageFn = std::function<void(const std::string& topic, const std::string& payload, bool retained)>;
  using ConnectFn = std::function<void()>;

  Client(const BrokerOptions& broker, std::string client_id, std::optional<Will> will = std::nullopt);
  ~Client();  // disconnects (without the will) and joins the network thread
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // Set before start().
  void on_message(MessageFn fn) {
    on_message_ = [fn = std::move(fn)](const std::string& t, const std::string& p, bool) { fn(t, p); };
  }
  void on_message(RetainedMessageFn fn) { on_message_ = std::move(fn); }
  void on_connect(ConnectFn fn) { on_connect_ = std::move(fn); }
  void subscribe(std::string topic_filter) { subscriptions_.push_back(std::move(topic_filter)); }

  // Starts connecting in the background; throws InputError or std::runtime_error when the options
  // are refused (TLS files that cannot be read, ...). A broker that is not there yet is retried.
  void start();
  // Ends the connection cleanly: the broker does not send the will.
  void stop();

  // QoS 1. False when the message could not even be queued (no connection and not queueable);
  // callers that need the message to arrive wait for its answer and send it again.
  bool publish(const std::string& topic, const std::string& payload, bool retain = false);

  bool connected() const { return connected_; }
  // How many times the connection came up (1 after the first connection).
  unsigned connections() const { return connections_; }
  // Why the last connection attempt failed (the broker's refusal), empty if none.
  std::string last_error() const;
  // A failure that trying again will not mend, after which the client has stopped trying: the
  // broker refused the login ("the MQTT broker at mqtts://... refused the username/password ...")
  // or the TLS handshake failed ("TLS handshake with the MQTT broker at ... failed: ..."). Empty
  // if none.
  std::string fatal_error() const;
  const std::string& id() const { return id_; }

 private:
  struct Native;
  // `reason`: MQTT 5's reason string from the broker, if any.
  static void handle_connect(Client& c, int rc, const std::string& reason);
  static void handle_disconnect(Client& c, int rc, const std::string& reason);
  static void handle_log(Client& c, int level, const char* text);
  void run_network();
  bool attempt(bool first);  // one connection attempt; false: try again later
  void set_fatal(std::string text);
  static void handle_message(Client& c, const std::string& topic, const std::string& payload, bool retained);

  BrokerOptions broker_;
  std::string id_;
  std::optional<Will> will_;
  std::vector<std::string> subscriptions_;
  RetainedMessageFn on_message_;
  ConnectFn on_connect_;
  std::unique_ptr<Native> native_;
  std::atomic<bool> connected_{false};
  std::atomic<unsigned> connections_{0};
  bool started_ = false;
};

// A client id that no other process on this machine uses at the same time: "<stem>-<pid>-<n>".
std::string unique_client_id(const std::string& stem);

}  // namespace midas::mqtt
