#include "mqtt/client.hpp"

#include <mosquitto.h>
#include <unistd.h>

#include <mutex>
#include <stdexcept>

namespace midas::mqtt {
namespace {

void init_library() {
  static std::once_flag once;
  std::call_once(once, [] { mosquitto_lib_init(); });
}

std::string error_text(int rc) { return mosquitto_strerror(rc); }

}  // namespace

struct Client::Native {
  mosquitto* mosq = nullptr;
  mutable std::mutex error_mutex;
  std::string last_error;
};

Client::Client(const BrokerOptions& broker, std::string client_id, std::optional<Will> will)
    : broker_(broker), id_(std::move(client_id)), will_(std::move(will)), native_(std::make_unique<Native>()) {
  init_library();
  native_->mosq = mosquitto_new(id_.c_str(), true, this);
  if (!native_->mosq) throw std::runtime_error("mqtt: cannot create a client (out of memory)");
}

Client::~Client() {
  stop();
  mosquitto_destroy(native_->mosq);
}

void Client::handle_connect(Client& c, int rc) {
  if (rc != 0) {
    std::lock_guard lock(c.native_->error_mutex);
    c.native_->last_error = mosquitto_connack_string(rc);
    return;
  }
  for (const std::string& s : c.subscriptions_) mosquitto_subscribe(c.native_->mosq, nullptr, s.c_str(), 1);
  c.connected_ = true;
  ++c.connections_;
  if (c.on_connect_) c.on_connect_();
}

void Client::handle_disconnect(Client& c, int) { c.connected_ = false; }

void Client::handle_message(Client& c, const std::string& topic, const std::string& payload) {
  if (c.on_message_) c.on_message_(topic, payload);
}

void Client::start() {
  if (started_) return;
  mosquitto* m = native_->mosq;
  mosquitto_int_option(m, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
  // Small messages in lock step: Nagle's algorithm would hold each one back for the last ACK.
  mosquitto_int_option(m, MOSQ_OPT_TCP_NODELAY, 1);
  mosquitto_connect_callback_set(m, [](mosquitto*, void* self, int rc) { handle_connect(*static_cast<Client*>(self), rc); });
  mosquitto_disconnect_callback_set(m, [](mosquitto*, void* self, int rc) {
    handle_disconnect(*static_cast<Client*>(self), rc);
  });
  mosquitto_message_callback_set(m, [](mosquitto*, void* self, const mosquitto_message* msg) {
    std::string payload(static_cast<const char*>(msg->payload), static_cast<std::size_t>(msg->payloadlen));
    handle_message(*static_cast<Client*>(self), msg->topic, payload);
  });
  mosquitto_reconnect_delay_set(m, broker_.reconnect_delay_s, broker_.reconnect_delay_s, false);
  int rc = MOSQ_ERR_SUCCESS;
  if (will_) {
    rc = mosquitto_will_set(m, will_->topic.c_str(), static_cast<int>(will_->payload.size()), will_->payload.data(), 1,
                            will_->retain);
    if (rc != MOSQ_ERR_SUCCESS) throw std::runtime_error("mqtt: bad last will: " + error_text(rc));
  }
  if (!broker_.username.empty()) {
    rc = mosquitto_username_pw_set(m, broker_.username.c_str(), broker_.password.empty() ? nullptr : broker_.password.c_str());
    if (rc != MOSQ_ERR_SUCCESS) throw std::runtime_error("mqtt: bad user name: " + error_text(rc));
  }
  if (broker_.tls || !broker_.cafile.empty() || !broker_.capath.empty()) {
    std::string capath = broker_.capath;
    if (broker_.cafile.empty() && capath.empty()) capath = "/etc/ssl/certs";
    rc = mosquitto_tls_set(m, broker_.cafile.empty() ? nullptr : broker_.cafile.c_str(),
                           capath.empty() ? nullptr : capath.c_str(),
                           broker_.certfile.empty() ? nullptr : broker_.certfile.c_str(),
                           broker_.keyfile.empty() ? nullptr : broker_.keyfile.c_str(), nullptr);
    if (rc != MOSQ_ERR_SUCCESS) throw std::runtime_error("mqtt: TLS options refused: " + error_text(rc));
  }
  rc = mosquitto_connect_async(m, broker_.host.c_str(), broker_.port, broker_.keepalive_s);
  if (rc != MOSQ_ERR_SUCCESS && rc != MOSQ_ERR_ERRNO)
    throw std::runtime_error("mqtt: cannot connect to " + broker_text(broker_) + ": " + error_text(rc));
  if (rc == MOSQ_ERR_ERRNO) {
    // Connection refused for now (the broker is not up yet): the network thread retries.
    std::lock_guard lock(native_->error_mutex);
    native_->last_error = error_text(rc);
  }
  rc = mosquitto_loop_start(m);
  if (rc != MOSQ_ERR_SUCCESS) throw std::runtime_error("mqtt: cannot start the network thread: " + error_text(rc));
  started_ = true;
}

void Client::stop() {
  if (!started_) return;
  started_ = false;
  mosquitto_disconnect(native_->mosq);
  mosquitto_loop_stop(native_->mosq, false);
  connected_ = false;
}

bool Client::publish(const std::string& topic, const std::string& payload, bool retain) {
  int rc = mosquitto_publish(native_->mosq, nullptr, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 1,
                             retain);
  return rc == MOSQ_ERR_SUCCESS;
}

std::string Client::last_error() const {
  std::lock_guard lock(native_->error_mutex);
  return native_->last_error;
}

std::string unique_client_id(const std::string& stem) {
  static std::atomic<unsigned> n{0};
  return stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(n++);
}

}  // namespace midas::mqtt
