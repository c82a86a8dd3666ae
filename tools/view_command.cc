#include "tools/view_command.h"

#include <charconv>
#include <chrono>
#include <csignal>
#include <ostream>
#include <thread>

#include "common/error.h"
#include "common/number_format.h"
#include "service/view_replay.h"

namespace roadtest::tools {
namespace {

volatile std::sig_atomic_t g_view_stop = 0;
void OnViewSignal(int) { g_view_stop = 1; }

}  // namespace

std::optional<service::ViewOptions> ViewFlags::Options() const {
  if (!port) return std::nullopt;
  if (!(linger_s >= 0.0))
    throw common::Error("usage.412",
                        "--view-linger " + common::FormatNumber(linger_s) + " must be >= 0 s");
  int p = -1;
  const auto [end, ec] = std::from_chars(port->data(), port->data() + port->size(), p);
  if (ec != std::errc() || end != port->data() + port->size() || p < 0 || p > 65535)
    throw common::Error("usage.414", "--view=" + *port + " must be a TCP port in [0, 65535]");
  return service::ViewOptions{.bind = bind, .port = p};
}

int RunView(const ViewCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.run_dir.empty() == o.evaluation.empty())
      throw common::Error("usage.413",
                          "view needs either RUN_DIR (a `roadtest run --out` folder) or "
                          "--tracks FILE --evaluation JSON");
    if (!o.evaluation.empty() && o.tracks.empty())
      throw common::Error("usage.413", "--evaluation " + o.evaluation +
                                           " needs --tracks FILE (the tracks it was run on)");
    if (!(o.serve_s >= 0.0))
      throw common::Error("usage.412",
                          "--serve-s " + common::FormatNumber(o.serve_s) + " must be >= 0 s");
    const nlohmann::json replay = o.run_dir.empty()
                                      ? service::EvaluationReplay(o.tracks, o.evaluation)
                                      : service::RunReplay(o.run_dir);
    service::ViewServer view(
        {.bind = o.bind, .port = o.port, .mode = "replay", .title = replay.value("title", "")});
    view.SetReplay(replay);
    std::size_t encounters = 0;
    for (const auto& s : replay["scenarios"]) encounters += s["encounters"].size();
    out << "view: " << view.url() << "  (" << replay["scenarios"].size() << " scenario"
        << (replay["scenarios"].size() == 1 ? "" : "s") << ", " << encounters << " encounter"
        << (encounters == 1 ? "" : "s") << "; Ctrl-C ends it)" << std::endl;
    g_view_stop = 0;
    auto old_int = std::signal(SIGINT, OnViewSignal);
    auto old_term = std::signal(SIGTERM, OnViewSignal);
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.serve_s);
    while (!g_view_stop && (o.serve_s <= 0.0 || std::chrono::steady_clock::now() < until))
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

}  // namespace roadtest::tools
