#include "common/log.h"

#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "common/error.h"

namespace roadtest::common {
namespace {

// What %* prints: "component session=S scenario=C", the fields that are set.
struct Context {
  std::mutex mu;
  std::string component, session, scenario;

  std::string Text() {
    std::lock_guard<std::mutex> lock(mu);
    std::string s = component;
    if (!session.empty()) s += " session=" + session;
    if (!scenario.empty()) s += " scenario=" + scenario;
    return s;
  }
};

Context& TheContext() {
  static Context context;
  return context;
}

class ContextFlag : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& /*msg*/, const std::tm& /*tm*/,
              spdlog::memory_buf_t& dest) override {
    const std::string text = TheContext().Text();
    dest.append(text.data(), text.data() + text.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<ContextFlag>();
  }
};

std::unique_ptr<spdlog::formatter> FullFormatter() {
  auto f = std::make_unique<spdlog::pattern_formatter>();
  f->add_flag<ContextFlag>('*').set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] [%*] %v");
  return f;
}

spdlog::level::level_enum SpdlogLevel(LogLevel l) {
  switch (l) {
    case LogLevel::kTrace:
      return spdlog::level::trace;
    case LogLevel::kDebug:
      return spdlog::level::debug;
    case LogLevel::kInfo:
      return spdlog::level::info;
    case LogLevel::kWarn:
      return spdlog::level::warn;
    case LogLevel::kError:
      return spdlog::level::err;
    case LogLevel::kOff:
      break;
  }
  return spdlog::level::off;
}

}  // namespace

void SetUpLogging(const LogOptions& o) {
  const std::optional<LogLevel> level = kLogLevelNames.FromName(o.level);
  if (!level)
    throw Error("usage.408", "--log-level " + o.level + " must be one of " + kLogLevelNames.List());
  {
    Context& c = TheContext();
    std::lock_guard<std::mutex> lock(c.mu);
    c.component = o.component;
    c.session = o.session;
    c.scenario.clear();
  }
  std::vector<spdlog::sink_ptr> sinks;
  auto console = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  if (o.short_console)
    console->set_pattern("%l: %v");
  else
    console->set_formatter(FullFormatter());
  sinks.push_back(console);
  if (!o.file.empty()) {
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::path(o.file).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    try {
      auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(o.file, /*truncate=*/false);
      file->set_formatter(FullFormatter());
      sinks.push_back(file);
    } catch (const spdlog::spdlog_ex& e) {
      throw Error("output.302", o.file + ": cannot write the log file (" + e.what() + ")");
    }
  }
  auto logger = std::make_shared<spdlog::logger>(o.component, sinks.begin(), sinks.end());
  logger->set_level(SpdlogLevel(*level));
  logger->flush_on(spdlog::level::warn);  // what matters reaches the file at once
  spdlog::set_default_logger(std::move(logger));
}

void SetLogScenario(std::string_view scenario_id) {
  Context& c = TheContext();
  std::lock_guard<std::mutex> lock(c.mu);
  c.scenario = scenario_id;
}

void FlushLogs() { spdlog::default_logger()->flush(); }

}  // namespace roadtest::common
