// The browser view's web server (`roadtest view`, `roadtest run --view`,
// `roadtest evaluator --view`; docs/view.md): an HTTP server on a local
// port that serves the page (HTML, JavaScript and CSS compiled into the
// binary, nothing fetched from elsewhere) and its data. It knows neither DDS
// nor any scoring formula: the evaluator service and the replay builder
// (service/view_replay.h) hand it JSON.
//
// Two kinds of data:
//   * live: a Server-Sent Events stream at /events. Event() messages
//     (scenario starts, trails, alerts, encounter results, verdicts) reach
//     every client in order, and a client that connects late first gets all
//     of them so far; Frame() messages (the vessels' latest states) are
//     "latest wins", sent to each client at most `max_frame_hz` times a
//     second of wall time, so a simulation far faster than real time is
//     decimated while a real-time one at 10 Hz is sent whole.
//   * replay: one JSON document at /replay.json (SetReplay).
//
// Access: bound to 127.0.0.1 by default. Bound to any other address, every
// request must carry the access token (`?token=...`, in the URL that url()
// returns); on a loopback address the Host header must name a loopback
// host, so that a web page elsewhere cannot read the view through DNS
// rebinding. The server is read-only: it has no endpoint that changes
// anything.
//
// Example:
//   ViewServer view({.port = 0});          // any free port
//   spdlog::info("view: {}", view.url());  // http://127.0.0.1:PORT/
//   view.Event("scenario", {{"id", "HO-1"}, ...});
//   view.Frame({{"scenario", "HO-1"}, {"t", 12.5}, {"vessels", ...}});
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace roadtest::service {

struct ViewOptions {
  /// Address to listen on. "127.0.0.1" (default) or "::1": this host only,
  /// no token; anything else (e.g. "0.0.0.0") requires the access token.
  std::string bind = "127.0.0.1";
  int port = 8088;  ///< TCP port; 0 = any free port (port() tells which)
  /// Live frames per second of wall time per client, at most; >= 10.
  double max_frame_hz = 20.0;
  /// Access token; empty: a random one (32 hex digits) when the address is
  /// not loopback, none on loopback.
  std::string token;
  /// "live" (the /events stream) or "replay" (/replay.json); the page asks
  /// /config.json which.
  std::string mode = "live";
  std::string title = "roadtest";  ///< shown in the page's heading
};

class ViewServer {
 public:
  /// Binds and starts serving in a thread of its own. Throws common::Error
  /// view.801 when the address cannot be bound (in use, not an address of
  /// this host), view.802 for a bad option (port outside [0, 65535],
  /// max_frame_hz < 10).
  explicit ViewServer(ViewOptions options);
  /// Ends every stream and stops the server.
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const;
  /// The page's address, with the token when one is required, e.g.
  /// "http://127.0.0.1:8088/" or "http://0.0.0.0:8088/?token=ab12...".
  std::string url() const;

  /// An ordered event every client receives (SSE "event: TYPE").
  void Event(const std::string& type, const nlohmann::json& data);
  /// The latest live frame (SSE "event: frame"); replaces an unsent one.
  void Frame(const nlohmann::json& data);
  /// The replay document served at /replay.json.
  void SetReplay(const nlohmann::json& replay);

  /// Clients connected to /events now.
  std::size_t clients() const;
  /// Events kept for clients that connect later.
  std::size_t events() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// True for "127.0.0.1" (any 127.x.y.z), "::1" and "localhost".
bool IsLoopbackAddress(const std::string& address);

}  // namespace roadtest::service
