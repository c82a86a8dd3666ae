#include "service/view_server.h"

#include <httplib.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fstream>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/error.h"
#include "service/view_assets.h"

namespace roadtest::service {
namespace {

using Clock = std::chrono::steady_clock;

// A stream that has sent nothing for this long gets an SSE comment, so that
// a proxy or the browser keeps it open and a closed one is noticed.
constexpr std::chrono::seconds kKeepAlive{10};
// A waiting stream looks at the stop flag at least this often.
constexpr std::chrono::milliseconds kStreamPoll{200};
// Events kept (every client gets every event), in bytes; beyond it further
// trails are dropped (the vessels still move; a warning says so).
constexpr std::size_t kHistoryBytes = 64u << 20;
constexpr double kMinFrameHz = 10.0;
constexpr int kTokenBytes = 16;

std::string SseMessage(const std::string& type, const nlohmann::json& data) {
  // dump() escapes control characters, so the JSON is one line.
  return "event: " + type +
         "\ndata: " + data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n\n";
}

std::string RandomToken() {
  unsigned char b[kTokenBytes];
  std::ifstream r("/dev/urandom", std::ios::binary);
  if (!r.read(reinterpret_cast<char*>(b), sizeof b))
    throw common::Error("view.801", "/dev/urandom: cannot read an access token");
  std::string hex;
  for (unsigned char c : b) {
    char h[3];
    std::snprintf(h, sizeof h, "%02x", c);
    hex += h;
  }
  return hex;
}

// Compares without an early exit, so the time taken tells nothing of the token.
bool SameToken(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

// The host part of a Host header: "[::1]:8088" -> "::1", "localhost:80" -> "localhost".
std::string HostOf(const std::string& host_header) {
  if (!host_header.empty() && host_header.front() == '[') {
    const auto close = host_header.find(']');
    return host_header.substr(1, close == std::string::npos ? std::string::npos : close - 1);
  }
  return host_header.substr(0, host_header.find(':'));
}

}  // namespace

bool IsLoopbackAddress(const std::string& a) {
  return a == "::1" || a == "localhost" || a.rfind("127.", 0) == 0;
}

struct ViewServer::Impl {
  ViewOptions o;
  httplib::Server http;
  std::thread thread;
  int port = 0;
  bool need_token = false;

  mutable std::mutex mu;
  std::condition_variable cv;
  std::deque<std::string> history;  // SSE messages, in order
  std::size_t history_bytes = 0;
  bool history_full = false;
  std::string frame;  // the latest frame message
  std::uint64_t frame_seq = 0;
  std::string replay = "null";
  std::size_t clients = 0;
  bool stopping = false;

  explicit Impl(ViewOptions opts) : o(std::move(opts)) {}

  bool Allowed(const httplib::Request& req, httplib::Response& res) const {
    if (need_token) {
      if (!SameToken(req.get_param_value("token"), o.token)) {
        res.status = 403;
        res.set_content("roadtest view: this address needs the access token in the URL\n",
                        "text/plain");
        return false;
      }
    } else if (!IsLoopbackAddress(HostOf(req.get_header_value("Host")))) {
      res.status = 403;
      res.set_content("roadtest view: served to this host only (Host must be loopback)\n",
                      "text/plain");
      return false;
    }
    return true;
  }

  void Static(const char* path, const char* body, const char* type) {
    http.Get(path, [this, body, type](const httplib::Request& req, httplib::Response& res) {
      if (!Allowed(req, res)) return;
      res.set_content(body, type);
    });
  }

  // One client's stream: every event it has not had, then the latest frame
  // when the rate allows; a keep-alive comment when idle.
  struct Stream {
    std::size_t next = 0;
    std::uint64_t frame_seq = 0;
    Clock::time_point last_frame{}, last_write = Clock::now();
  };

  bool Pump(Stream& st, httplib::DataSink& sink) {
    const auto interval = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / o.max_frame_hz));
    std::string out;
    {
      std::unique_lock<std::mutex> lk(mu);
      auto ready = [&] {
        return stopping || st.next < history.size() ||
               (st.frame_seq != frame_seq && Clock::now() >= st.last_frame + interval);
      };
      auto until = Clock::now() + kStreamPoll;
      if (st.frame_seq != frame_seq) until = std::min(until, st.last_frame + interval);
      cv.wait_until(lk, until, ready);
      if (stopping) return false;
      for (; st.next < history.size(); ++st.next) out += history[st.next];
      const auto now = Clock::now();
      if (st.frame_seq != frame_seq && now >= st.last_frame + interval) {
        out += frame;
        st.frame_seq = frame_seq;
        st.last_frame = now;
      }
    }
    const auto now = Clock::now();
    if (out.empty()) {
      if (now - st.last_write < kKeepAlive) return true;
      out = ": keep-alive\n\n";
    }
    st.last_write = now;
    return sink.write(out.data(), out.size());
  }

  void Routes() {
    Static("/", kViewIndexHtml, "text/html; charset=utf-8");
    Static("/index.html", kViewIndexHtml, "text/html; charset=utf-8");
    Static("/view.js", kViewJs, "text/javascript; charset=utf-8");
    Static("/view.css", kViewCss, "text/css; charset=utf-8");
    http.Get("/config.json", [this](const httplib::Request& req, httplib::Response& res) {
      if (!Allowed(req, res)) return;
      res.set_content(nlohmann::json{{"mode", o.mode}, {"title", o.title}}.dump(),
                      "application/json");
    });
    http.Get("/replay.json", [this](const httplib::Request& req, httplib::Response& res) {
      if (!Allowed(req, res)) return;
      std::lock_guard<std::mutex> lk(mu);
      res.set_content(replay, "application/json");
    });
    http.Get("/events", [this](const httplib::Request& req, httplib::Response& res) {
      if (!Allowed(req, res)) return;
      auto st = std::make_shared<Stream>();
      {
        std::lock_guard<std::mutex> lk(mu);
        ++clients;
      }
      res.set_header("Cache-Control", "no-store");
      // text/event-stream is never compressed by cpp-httplib, so every
      // event leaves at once.
      res.set_chunked_content_provider(
          "text/event-stream",
          [this, st](std::size_t, httplib::DataSink& sink) { return Pump(*st, sink); },
          [this](bool) {
            std::lock_guard<std::mutex> lk(mu);
            --clients;
          });
    });
  }
};

ViewServer::ViewServer(ViewOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& m = *impl_;
  if (m.o.port < 0 || m.o.port > 65535)
    throw common::Error("view.802",
                        "--view port " + std::to_string(m.o.port) + " must be within [0, 65535]");
  if (!(m.o.max_frame_hz >= kMinFrameHz))
    throw common::Error(
        "view.802", "view frame rate " + std::to_string(m.o.max_frame_hz) + " Hz must be >= 10");
  m.need_token = !IsLoopbackAddress(m.o.bind);
  if (m.need_token && m.o.token.empty()) m.o.token = RandomToken();
  m.http.set_default_headers({{"X-Content-Type-Options", "nosniff"},
                              {"Content-Security-Policy",
                               "default-src 'self'; img-src 'self' data:; frame-ancestors 'none'"},
                              {"Referrer-Policy", "no-referrer"},
                              {"Cache-Control", "no-store"}});
  // SO_REUSEADDR only: cpp-httplib's default, SO_REUSEPORT, would let a
  // second server (another view, or another process of this user) bind
  // the same port and take a share of the connections.
  m.http.set_socket_options([](int sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  m.Routes();
  const std::string host = m.o.bind == "localhost" ? "127.0.0.1" : m.o.bind;
  if (m.o.port == 0) {
    m.port = m.http.bind_to_any_port(host);
  } else {
    m.port = m.http.bind_to_port(host, m.o.port) ? m.o.port : -1;
  }
  if (m.port <= 0)
    throw common::Error("view.801", "cannot listen on " + m.o.bind + ":" +
                                        std::to_string(m.o.port) +
                                        " (in use, or not an address of this host); choose "
                                        "another with --view=PORT or --view-bind");
  m.thread = std::thread([&m] { m.http.listen_after_bind(); });
  // Until it listens, stop() would not reach it (the destructor would then
  // wait for a server that never stops).
  while (!m.http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

ViewServer::~ViewServer() {
  {
    std::lock_guard<std::mutex> lk(impl_->mu);
    impl_->stopping = true;
  }
  impl_->cv.notify_all();
  impl_->http.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int ViewServer::port() const { return impl_->port; }

std::string ViewServer::url() const {
  const std::string& b = impl_->o.bind;
  const std::string host = b.find(':') != std::string::npos ? "[" + b + "]" : b;
  std::string u = "http://" + host + ":" + std::to_string(impl_->port) + "/";
  if (impl_->need_token) u += "?token=" + impl_->o.token;
  return u;
}

void ViewServer::Event(const std::string& type, const nlohmann::json& data) {
  std::string m = SseMessage(type, data);
  {
    std::lock_guard<std::mutex> lk(impl_->mu);
    if (impl_->history_bytes + m.size() > kHistoryBytes && type == "trail") {
      if (!impl_->history_full)
        spdlog::warn("view: {} MiB of events sent; further trails are left out of the view",
                     kHistoryBytes >> 20);
      impl_->history_full = true;
      return;
    }
    impl_->history_bytes += m.size();
    impl_->history.push_back(std::move(m));
  }
  impl_->cv.notify_all();
}

void ViewServer::Frame(const nlohmann::json& data) {
  std::string m = SseMessage("frame", data);
  {
    std::lock_guard<std::mutex> lk(impl_->mu);
    impl_->frame = std::move(m);
    ++impl_->frame_seq;
  }
  impl_->cv.notify_all();
}

void ViewServer::SetReplay(const nlohmann::json& replay) {
  std::string s = replay.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::lock_guard<std::mutex> lk(impl_->mu);
  impl_->replay = std::move(s);
}

std::size_t ViewServer::clients() const {
  std::lock_guard<std::mutex> lk(impl_->mu);
  return impl_->clients;
}

std::size_t ViewServer::events() const {
  std::lock_guard<std::mutex> lk(impl_->mu);
  return impl_->history.size();
}

}  // namespace roadtest::service
