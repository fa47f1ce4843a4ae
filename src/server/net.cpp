#include "server/net.hpp"

#include <sys/resource.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <deque>
#include <list>
#include <stdexcept>

namespace midas::server::net {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using error_code = boost::system::error_code;

namespace {

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decoded(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 && hex_digit(s[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

template <class Body>
Request request_of(const http::request<Body>& m) {
  Request r;
  r.method = std::string(m.method_string());
  r.target = std::string(m.target());
  const auto q = r.target.find('?');
  r.path = r.target.substr(0, q);
  if (q != std::string::npos) {
    std::string_view rest = std::string_view(r.target).substr(q + 1);
    while (!rest.empty()) {
      const auto amp = rest.find('&');
      std::string_view part = rest.substr(0, amp);
      const auto eq = part.find('=');
      if (!part.empty()) {
        r.query.emplace_back(percent_decoded(part.substr(0, eq)),
                             eq == std::string_view::npos ? std::string() : percent_decoded(part.substr(eq + 1)));
      }
      if (amp == std::string_view::npos) break;
      rest.remove_prefix(amp + 1);
    }
  }
  for (const auto& f : m) r.headers.emplace_back(std::string(f.name_string()), std::string(f.value()));
  return r;
}

// Bodies of the answers the listener gives on its own (the handler's carry the same headers).
Reply error_reply(int status, std::string_view reason) {
  Reply r;
  r.status = status;
  std::string escaped;
  for (char c : reason) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  r.body = "{\"error\":\"" + escaped + "\",\"diagnostics\":[]}";
  r.headers = {{"X-Content-Type-Options", "nosniff"}, {"Cache-Control", "no-store"}};
  return r;
}

// What a view has to write: in order, one write at a time; a replaceable text (the world)
// waiting to be written gives way to the next one.
class Outbox {
 public:
  static constexpr std::size_t kMaxWaiting = 1024;
  // False when the reader is too far behind (the view is then closed).
  bool push(std::string text, bool replaceable) {
    if (replaceable) {
      const std::size_t first_waiting = writing_ ? 1 : 0;
      for (std::size_t i = first_waiting; i < queue_.size(); ++i) {
        if (queue_[i].replaceable) {
          queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(i));
          break;
        }
      }
    }
    queue_.push_back({std::make_shared<const std::string>(std::move(text)), replaceable});
    return queue_.size() <= kMaxWaiting;
  }
  // The next text to write, or null when there is none or one is being written.
  std::shared_ptr<const std::string> start() {
    if (writing_ || queue_.empty()) return nullptr;
    writing_ = true;
    return queue_.front().text;
  }
  void written() {
    writing_ = false;
    queue_.pop_front();
  }

 private:
  struct Item {
    std::shared_ptr<const std::string> text;
    bool replaceable;
  };
  std::deque<Item> queue_;
  bool writing_ = false;
};

}  // namespace

std::optional<std::string> Request::header(std::string_view name) const {
  for (const auto& [k, v] : headers) {
    if (iequals(k, name)) return v;
  }
  return std::nullopt;
}

std::string Request::header_or(std::string_view name, std::string fallback) const {
  auto h = header(name);
  return h ? *h : std::move(fallback);
}

std::optional<std::string> Request::param(std::string_view name) const {
  for (const auto& [k, v] : query) {
    if (k == name) return v;
  }
  return std::nullopt;
}

class HttpSession;
class ViewBase;

struct Listener::Impl {
  Impl(Handler& h, ListenerOptions o) : handler(h), options(o), ioc(1) {
    // Room for the connections within the limit on open files, with some to spare for the rest
    // of the process (trace files, the planner's temporary files).
    rlimit limit{};
    if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
      const auto room = limit.rlim_cur > 96 ? static_cast<std::size_t>(limit.rlim_cur - 64) : std::size_t{32};
      options.max_connections = std::min(options.max_connections, room);
    }
  }

  void accept();
  void make_room();
  void shutdown();

  // In this order: the io_context goes before the counters its pending handlers' sessions
  // update when they go, and after the sockets of its own.
  Handler& handler;
  ListenerOptions options;
  std::size_t open = 0;  // connections, views included
  bool stopped = false;
  asio::io_context ioc;
  std::optional<tcp::acceptor> acceptor;
  std::optional<asio::steady_timer> retry;
  std::list<std::weak_ptr<HttpSession>> sessions;  // HTTP connections, oldest first
  std::list<std::weak_ptr<ViewBase>> views;
};

// A live view's connection, after the HTTP request that opened it.
class ViewBase : public View {
 public:
  explicit ViewBase(Listener::Impl& impl) : impl_(impl) { ++impl_.open; }
  ~ViewBase() override { --impl_.open; }
  virtual void drop() = 0;  // the network thread: close now

 protected:
  Listener::Impl& impl_;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Listener::Impl& impl, tcp::socket socket) : impl_(impl), stream_(std::move(socket)) { ++impl_.open; }
  ~HttpSession() { --impl_.open; }

  void start() { read_header(); }
  // Closed to make room for a newer connection, or at shutdown.
  void evict() {
    if (handed_over_) return;
    error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    stream_.socket().close(ec);
  }

 private:
  std::chrono::seconds timeout() const { return std::chrono::seconds(impl_.options.request_timeout_s); }

  void read_header() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(impl_.options.max_header_bytes));
    parser_->body_limit(impl_.options.max_body_bytes);
    stream_.expires_after(timeout());
    http::async_read_header(stream_, buffer_, *parser_,
                            [self = shared_from_this()](error_code ec, std::size_t) { self->on_header(ec); });
  }

  void on_header(error_code ec) {
    if (ec == http::error::body_limit) return fail(413, "the request body is too large");
    if (ec == http::error::header_limit) return fail(431, "the request's header is too large");
    if (ec == http::error::end_of_stream || ec == asio::error::operation_aborted || ec == beast::error::timeout ||
        ec == asio::error::connection_reset || ec == asio::error::eof) {
      return evict();
    }
    if (ec) return fail(400, "malformed request");
    auto& message = parser_->get();
    Request request = request_of(message);
    Handler::Decision d;
    try {
      d = impl_.handler.head(request);
    } catch (const std::exception&) {
      return fail(500, "internal error");
    }
    switch (d.next) {
      case Handler::Next::Answer:
        // A body not read (the stop needs none) would be taken for the next request: close.
        return write(std::move(d.reply), message.keep_alive() && parser_->is_done());
      case Handler::Next::ReadBody: return read_body(std::move(request));
      case Handler::Next::OpenWebSocket: return open_websocket(std::move(request));
      case Handler::Next::OpenEventStream: return open_event_stream(std::move(request));
    }
  }

  void read_body(Request request) {
    auto read = [self = shared_from_this(), request = std::move(request)]() mutable {
      self->stream_.expires_after(self->timeout());
      http::async_read(self->stream_, self->buffer_, *self->parser_,
                       [self, request = std::move(request)](error_code ec, std::size_t) mutable {
                         self->on_body(ec, std::move(request));
                       });
    };
    if (iequals(parser_->get()[http::field::expect], "100-continue") && !parser_->is_done()) {
      static const std::string kContinue = "HTTP/1.1 100 Continue\r\n\r\n";
      stream_.expires_after(timeout());
      asio::async_write(stream_, asio::buffer(kContinue),
                        [self = shared_from_this(), read = std::move(read)](error_code ec, std::size_t) mutable {
                          if (ec) return self->evict();
                          read();
                        });
      return;
    }
    read();
  }

  void on_body(error_code ec, Request request) {
    if (ec == http::error::body_limit) return fail(413, "the request body is too large");
    if (ec == asio::error::operation_aborted || ec == beast::error::timeout || ec == http::error::end_of_stream) {
      return evict();
    }
    if (ec) return fail(400, "malformed request");
    request.body = std::move(parser_->get().body());
    const bool keep_alive = parser_->get().keep_alive();
    auto& ioc = impl_.ioc;
    // The answer may come from another thread: it is written on the network thread.
    auto respond = [&ioc, self = shared_from_this(), keep_alive](Reply reply) {
      asio::post(ioc, [self, reply = std::move(reply), keep_alive]() mutable { self->write(std::move(reply), keep_alive); });
    };
    try {
      impl_.handler.request(std::move(request), std::move(respond));
    } catch (const std::exception&) {
      fail(500, "internal error");
    }
  }

  void write(Reply reply, bool keep_alive) {
    auto res = std::make_shared<http::response<http::string_body>>(static_cast<http::status>(reply.status), 11);
    res->set(http::field::content_type, reply.content_type);
    for (const auto& [k, v] : reply.headers) res->insert(k, v);
    res->body() = std::move(reply.body);
    res->keep_alive(keep_alive);
    res->prepare_payload();
    stream_.expires_after(timeout());
    http::async_write(stream_, *res, [self = shared_from_this(), res, keep_alive](error_code ec, std::size_t) {
      if (ec || self->impl_.stopped) return self->evict();
      if (!keep_alive) return self->linger();
      self->read_header();
    });
  }

  // The answer is sent but the client may still be sending (a body not read): closing now
  // would reset the connection and could lose the answer. End our side, read and drop what
  // comes for a short while, then close.
  void linger() {
    error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(std::chrono::seconds(2));
    linger_read();
  }
  void linger_read() {
    stream_.async_read_some(asio::buffer(scratch_), [self = shared_from_this()](error_code ec, std::size_t n) {
      self->drained_ += n;
      if (ec || self->drained_ > (1u << 20)) return self->evict();
      self->linger_read();
    });
  }

  void fail(int status, std::string_view reason) { write(error_reply(status, reason), false); }

  void open_websocket(Request request);
  void open_event_stream(Request request);

  Listener::Impl& impl_;
  beast::tcp_stream stream_;
  bool handed_over_ = false;  // the stream now belongs to a view
  beast::flat_buffer buffer_;
  std::array<char, 4096> scratch_{};
  std::size_t drained_ = 0;
  std::optional<http::request_parser<http::string_body>> parser_;
  friend class WebSocketView;
  friend class EventStreamView;
};

class WebSocketView : public ViewBase, public std::enable_shared_from_this<WebSocketView> {
 public:
  WebSocketView(Listener::Impl& impl, beast::tcp_stream stream) : ViewBase(impl), ws_(std::move(stream)) {}
  Kind kind() const override { return Kind::WebSocket; }

  void accept(http::request<http::string_body> upgrade, Request request) {
    // The socket's own pings find a peer that vanished; the page's messages are small.
    websocket::stream_base::timeout t{};
    t.handshake_timeout = std::chrono::seconds(impl_.options.request_timeout_s);
    t.idle_timeout = std::chrono::seconds(30);
    t.keep_alive_pings = true;
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(t);
    ws_.read_message_max(4096);
    ws_.text(true);
    ws_.async_accept(upgrade, [self = shared_from_this(), request = std::move(request)](error_code ec) {
      if (ec || self->impl_.stopped) return self->drop();
      self->open_ = true;
      self->impl_.views.push_back(self);
      self->impl_.handler.view_opened(self, request);
      self->read();
      self->write_next();
    });
  }

  void send(std::string text, bool replaceable) override {
    asio::post(impl_.ioc, [self = shared_from_this(), text = std::move(text), replaceable]() mutable {
      if (self->gone_) return;
      if (!self->out_.push(std::move(text), replaceable)) return self->drop();
      self->write_next();
    });
  }
  void close() override {
    asio::post(impl_.ioc, [self = shared_from_this()] { self->drop(); });
  }
  void drop() override {
    error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).socket().close(ec);
    gone();
  }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](error_code ec, std::size_t) {
      if (ec) return self->drop();
      const std::string text = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      self->impl_.handler.view_message(self, text);
      self->read();
    });
  }
  void write_next() {
    if (!open_ || gone_) return;
    auto text = out_.start();
    if (!text) return;
    ws_.async_write(asio::buffer(*text), [self = shared_from_this(), text](error_code ec, std::size_t) {
      if (ec) return self->drop();
      self->out_.written();
      self->write_next();
    });
  }
  void gone() {
    if (gone_) return;
    gone_ = true;
    if (open_) impl_.handler.view_closed(*this);
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer in_;
  Outbox out_;
  bool open_ = false;
  bool gone_ = false;
};

class EventStreamView : public ViewBase, public std::enable_shared_from_this<EventStreamView> {
 public:
  EventStreamView(Listener::Impl& impl, beast::tcp_stream stream) : ViewBase(impl), stream_(std::move(stream)) {}
  Kind kind() const override { return Kind::EventStream; }

  void open(const Request& request) {
    stream_.expires_never();
    // No length: the stream ends when the connection closes.
    out_.push("HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
              "X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
              false);
    impl_.views.push_back(shared_from_this());
    impl_.handler.view_opened(shared_from_this(), request);
    watch();
    write_next();
  }

  void send(std::string text, bool replaceable) override {
    asio::post(impl_.ioc, [self = shared_from_this(), text = std::move(text), replaceable]() mutable {
      if (self->gone_) return;
      if (!self->out_.push(std::move(text), replaceable)) return self->drop();
      self->write_next();
    });
  }
  void close() override {
    asio::post(impl_.ioc, [self = shared_from_this()] { self->drop(); });
  }
  void drop() override {
    error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    stream_.socket().close(ec);
    gone();
  }

 private:
  // The reader sends nothing more; its end (or anything it sends) closes the view.
  void watch() {
    stream_.async_read_some(asio::buffer(scratch_), [self = shared_from_this()](error_code ec, std::size_t) {
      if (ec) return self->drop();
      self->watch();
    });
  }
  void write_next() {
    if (gone_) return;
    auto text = out_.start();
    if (!text) return;
    asio::async_write(stream_, asio::buffer(*text), [self = shared_from_this(), text](error_code ec, std::size_t) {
      if (ec) return self->drop();
      self->out_.written();
      self->write_next();
    });
  }
  void gone() {
    if (gone_) return;
    gone_ = true;
    impl_.handler.view_closed(*this);
  }

  beast::tcp_stream stream_;
  std::array<char, 256> scratch_{};
  Outbox out_;
  bool gone_ = false;
};

void HttpSession::open_websocket(Request request) {
  if (!websocket::is_upgrade(parser_->get())) return fail(426, "this route is a WebSocket: it needs an upgrade");
  handed_over_ = true;
  auto view = std::make_shared<WebSocketView>(impl_, std::move(stream_));
  view->accept(parser_->release(), std::move(request));
}

void HttpSession::open_event_stream(Request request) {
  handed_over_ = true;
  std::make_shared<EventStreamView>(impl_, std::move(stream_))->open(request);
}

void Listener::Impl::accept() {
  acceptor->async_accept([self = this](error_code ec, tcp::socket socket) {
    if (self->stopped) return;
    if (ec) {
      if (ec == asio::error::operation_aborted) return;
      // Out of file descriptors (or another passing error): free one and try again shortly.
      self->make_room();
      self->retry->expires_after(std::chrono::milliseconds(20));
      self->retry->async_wait([self](error_code e) {
        if (!e) self->accept();
      });
      return;
    }
    error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);  // small answers: no Nagle delay
    if (self->open >= self->options.max_connections) self->make_room();
    auto session = std::make_shared<HttpSession>(*self, std::move(socket));
    while (!self->sessions.empty() && self->sessions.front().expired()) self->sessions.pop_front();
    if (self->sessions.size() > 2 * self->options.max_connections) {
      self->sessions.remove_if([](const auto& w) { return w.expired(); });
    }
    self->sessions.push_back(session);
    session->start();
    self->accept();
  });
}

// The oldest HTTP connection makes way: idle, trickling or waiting, it is not a live view, and
// the newest (a stop) must get in.
void Listener::Impl::make_room() {
  while (!sessions.empty()) {
    auto s = sessions.front().lock();
    sessions.pop_front();
    if (s) {
      s->evict();
      return;
    }
  }
}

void Listener::Impl::shutdown() {
  stopped = true;
  error_code ec;
  if (acceptor) acceptor->close(ec);
  if (retry) retry->cancel();
  for (auto& w : sessions) {
    if (auto s = w.lock()) s->evict();
  }
  sessions.clear();
  for (auto& w : views) {
    if (auto v = w.lock()) v->drop();
  }
  views.clear();
  ioc.stop();
}

Listener::Listener(Handler& handler, ListenerOptions options) : impl_(std::make_unique<Impl>(handler, options)) {}

// The handlers still pending are destroyed with the io_context, not run.
Listener::~Listener() = default;

int Listener::bind(const std::string& host, int port) {
  error_code ec;
  tcp::resolver resolver(impl_->ioc);
  auto found = resolver.resolve(host, std::to_string(port), tcp::resolver::numeric_service, ec);
  if (ec || found.empty()) throw std::runtime_error("cannot listen on " + host + ": " + ec.message());
  const tcp::endpoint at = found.begin()->endpoint();
  tcp::acceptor a(impl_->ioc);
  a.open(at.protocol(), ec);
  // SO_REUSEADDR (a restart need not wait for old connections to time out) but no SO_REUSEPORT:
  // on Linux a second socket cannot then listen on the same address and port.
  if (!ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(at, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    std::string why = "cannot listen on " + host + ":" + std::to_string(port) + ": " + ec.message();
    if (ec == asio::error::address_in_use) why += " (another midas serve, or another program, listens there)";
    throw std::runtime_error(why);
  }
  const int bound = a.local_endpoint().port();
  impl_->acceptor.emplace(std::move(a));
  impl_->retry.emplace(impl_->ioc);
  return bound;
}

void Listener::run() {
  if (!impl_->acceptor) throw std::logic_error("Listener::run before bind");
  impl_->accept();
  for (;;) {
    try {
      impl_->ioc.run();
      return;
    } catch (const std::exception& e) {
      // A handler's failure is that request's, not the server's: keep serving.
      std::fprintf(stderr, "midas serve: %s\n", e.what());
    }
  }
}

void Listener::stop() {
  asio::post(impl_->ioc, [impl = impl_.get()] { impl->shutdown(); });
}

void Listener::post(std::function<void()> task) { asio::post(impl_->ioc, std::move(task)); }

}  // namespace midas::server::net
