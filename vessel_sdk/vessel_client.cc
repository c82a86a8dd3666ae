// VesselClient: the vessel side of the road-test protocol (docs/dds.md,
// "Road-test protocol"; behaviour and ids in docs/vessel-sdk.md).
//
// Threads: DDS listeners only take samples and queue them (an Inbox guarded
// by one mutex); Run() drains the queue in arrival order and calls the
// Handler, so user code always runs on the caller's thread, one call at a
// time, and never inside a Fast DDS callback.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <variant>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "common/error.h"
#include "common/number_format.h"
#include "idl/participant.h"
#include "idl/roadtest.h"
#include "idl/topics.h"
#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/internal/convert.h"

namespace roadtest::vessel_sdk {

std::optional<OwnState> Handler::OnSelfReportedTick(const TickInput& input) {
  (void)input;
  throw internal::SelfReportedTickNotOverridden{};
}

namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;
using idl::Topic;

// After the proctor's SessionAnnounce writer unmatches, samples it wrote just
// before may still be in flight on another listener thread; wait this long
// for them (e.g. the final FINISHED) before declaring the proctor gone.
constexpr std::chrono::milliseconds kProctorGoneGrace{1000};
// Run() wakes at least this often to check its deadlines.
constexpr std::chrono::milliseconds kMaxWait{200};
// HelmCommand is VOLATILE: an answer written before the proctor's reader has
// matched is lost. Receiving a Perception shows the proctor's participant is
// known, but its endpoints match one by one, so the first answer waits (once
// per client, at most this long) for a matched reader.
constexpr std::chrono::milliseconds kFirstAnswerMatchWait{2000};

void WaitForMatchedReader(fdds::DataWriter* writer, std::chrono::milliseconds limit) {
  const auto deadline = Clock::now() + limit;
  fdds::PublicationMatchedStatus st;
  while (writer->get_publication_matched_status(st) == ReturnCode_t::RETCODE_OK &&
         st.current_count == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void Log(const std::string& line) { std::cerr << "roadtest vessel_sdk: " << line << std::endl; }

// The announce reader's matched-writer count changed.
struct AnnounceMatched {
  int32_t current_count = 0;
};
using Event = std::variant<msg::SessionAnnounce, msg::Assignment, msg::Perception, AnnounceMatched>;

// What the listeners hand to Run().
struct Inbox {
  std::mutex mu;
  std::condition_variable cv;
  std::deque<Event> events;
  bool stop = false;

  void Push(Event e) {
    {
      std::lock_guard<std::mutex> lock(mu);
      events.push_back(std::move(e));
    }
    cv.notify_all();
  }
};

// Takes every sample of type T as it arrives and queues it. Listener
// callbacks run on Fast DDS threads and must never throw.
template <typename T>
class QueueingListener : public fdds::DataReaderListener {
 public:
  QueueingListener(Inbox* inbox, bool report_matches) : inbox_(inbox), report_(report_matches) {}

  void on_data_available(fdds::DataReader* reader) override {
    try {
      T sample;
      fdds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) inbox_->Push(Event(sample));
      }
    } catch (const std::exception& e) {
      Log(std::string("dropped a sample in a DDS listener: ") + e.what());
    } catch (...) {
      Log("dropped a sample in a DDS listener: unknown exception");
    }
  }

  void on_subscription_matched(fdds::DataReader* reader,
                               const fdds::SubscriptionMatchedStatus& status) override {
    (void)reader;
    if (!report_) return;
    try {
      inbox_->Push(Event(AnnounceMatched{status.current_count}));
    } catch (...) {
      Log("lost a subscription-matched notification");
    }
  }

 private:
  Inbox* inbox_;
  bool report_;
};

// The scenario the vessel is playing: its assignment was delivered.
struct ActiveScenario {
  uint32_t index = 0;
  std::string scenario_id;
  TruthMode truth_mode = TruthMode::kProctorSimulated;
  std::optional<uint64_t> last_tick;  // the newest tick handed to the Handler
  // The last assessment sent per contact (Rule 7): only changes are sent.
  std::map<std::string, std::pair<bool, AssessedRole>> assessed;
};

}  // namespace

struct VesselClient::Impl {
  VesselIdentity identity;
  ClientOptions options;
  int domain_id = 0;
  idl::NetworkOptions network;  // options or the environment, resolved in Create

  Inbox inbox;
  std::atomic<bool> run_called{false};

  QueueingListener<msg::SessionAnnounce> announce_listener{&inbox, true};
  QueueingListener<msg::Assignment> assignment_listener{&inbox, false};
  QueueingListener<msg::Perception> perception_listener{&inbox, false};

  // Declared after the listeners it refers to, so it is destroyed (and the
  // listeners detached) first.
  std::optional<idl::Participant> dds;
  fdds::DataWriter* join_writer = nullptr;
  fdds::DataWriter* helm_writer = nullptr;
  fdds::DataWriter* state_writer = nullptr;
  fdds::DataWriter* assessment_writer = nullptr;
  fdds::DataReader* announce_reader = nullptr;
  fdds::DataReader* assignment_reader = nullptr;
  fdds::DataReader* perception_reader = nullptr;

  // Protocol state, touched by Run() only.
  Handler* handler = nullptr;
  bool announced = false;  // a SessionAnnounce of the session arrived
  std::optional<msg::SessionAnnounce> announce;
  std::optional<msg::Assignment> pending_assignment;  // ours, not yet delivered
  std::optional<msg::Perception> pending_perception;  // ours, scenario not yet started
  std::optional<ActiveScenario> active;
  std::optional<uint32_t> finished_index;  // the last scenario index announced FINISHED
  bool session_over = false;
  bool helm_match_waited = false;
  std::optional<Clock::time_point> proctor_gone_since;

  std::string Session() const { return "session '" + identity.session + "'"; }

  Status SetUp();
  Status Run(Handler& h);
  Status HandleEvent(const Event& e);
  Status OnAnnounce(const msg::SessionAnnounce& a);
  Status OnAssignment(const msg::Assignment& a);
  Status OnPerception(const msg::Perception& p);
  Status TryStartScenario();
  Status EndScenario();
  Status Answer(const msg::Perception& p);
  Status SendAssessments(const TickInput& input, const std::string& context);

  // Runs one Handler callback; what it throws becomes a Status (and a line
  // on stderr), never an exception out of Run().
  template <typename F>
  Status Guard(const std::string& callback, const std::string& context, F&& f);
};

Status VesselClient::Impl::SetUp() {
  const std::string name = "roadtest-vessel/" + identity.vessel_id;
  try {
    const char* env = std::getenv("ROADTEST_SECURITY");
    const std::string security_dir =
        options.security_dir ? *options.security_dir : (env != nullptr ? env : "");
    dds.emplace(idl::Participant::Options{.domain_id = domain_id,
                                          .session = identity.session,
                                          .name = name,
                                          .network = network,
                                          .security = security_dir.empty()
                                                          ? idl::SecurityFiles{}
                                                          : idl::SecurityFilesIn(security_dir)});
    join_writer = dds->Writer(Topic::kJoin);
    helm_writer = dds->Writer(Topic::kHelmCommand);
    state_writer = dds->Writer(Topic::kVesselState);
    assessment_writer = dds->Writer(Topic::kRiskAssessment);
    announce_reader = dds->Reader(Topic::kSessionAnnounce, &announce_listener);
    assignment_reader = dds->Reader(Topic::kAssignment, &assignment_listener);
    perception_reader = dds->Reader(Topic::kPerception, &perception_listener);
  } catch (const idl::DdsSetupError& e) {
    return Status(StatusCode::kUnavailable, "[roadtest.sdk.103] " + Session() +
                                                ": could not create the " + e.entity() +
                                                " on domain " + std::to_string(domain_id) +
                                                " (network " + idl::Describe(network) + ")");
  } catch (const common::Error& e) {  // the session id, validated in Create already
    return Status(StatusCode::kInvalidArgument, e.what());
  }
  return Status();
}

template <typename F>
Status VesselClient::Impl::Guard(const std::string& callback, const std::string& context, F&& f) {
  std::string what;
  try {
    f();
    return Status();
  } catch (const internal::SelfReportedTickNotOverridden&) {
    Status st(StatusCode::kInvalidArgument,
              "[roadtest.sdk.107] " + Session() + ": " + context +
                  " is self-reported (TRUTH_MODE_SELF_REPORTED) but the Handler does not "
                  "override OnSelfReportedTick");
    Log(st.message());
    return st;
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "an exception that is not a std::exception";
  }
  Status st(StatusCode::kInternal, "[roadtest.sdk.106] " + Session() + ": Handler::" + callback +
                                       " threw for " + context + ": " + what);
  Log(st.message());
  return st;
}

Status VesselClient::Impl::Run(Handler& h) {
  if (run_called.exchange(true)) {
    return Status(StatusCode::kFailedPrecondition,
                  "[roadtest.sdk.109] " + Session() +
                      ": VesselClient::Run() was already called; a client plays one session");
  }
  Status cancelled(StatusCode::kCancelled,
                   "[roadtest.sdk.110] " + Session() + ": stopped by VesselClient::Stop()");
  {
    std::lock_guard<std::mutex> lock(inbox.mu);
    if (inbox.stop) return cancelled;
  }
  handler = &h;
  msg::Join join = internal::ToJoin(identity);
  if (join_writer->write(&join) != true) {
    return Status(StatusCode::kUnavailable,
                  "[roadtest.sdk.108] " + Session() + ": writing the Join failed");
  }
  const auto join_deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(options.join_timeout_s));
  while (true) {
    std::deque<Event> batch;
    {
      std::unique_lock<std::mutex> lock(inbox.mu);
      Clock::time_point wake = Clock::now() + kMaxWait;
      if (!announced && join_deadline < wake) wake = join_deadline;
      inbox.cv.wait_until(lock, wake, [&] { return inbox.stop || !inbox.events.empty(); });
      if (inbox.stop) return cancelled;
      batch.swap(inbox.events);
    }
    // Act on the newest Perception only (real-time clock: older ticks are
    // superseded; lock-step: there is only ever one outstanding).
    std::map<std::string, uint64_t> newest_tick;
    for (const Event& e : batch) {
      if (const auto* p = std::get_if<msg::Perception>(&e)) {
        uint64_t& n = newest_tick[p->scenario_id()];
        n = std::max(n, p->tick());
      }
    }
    for (const Event& e : batch) {
      if (const auto* p = std::get_if<msg::Perception>(&e)) {
        if (p->tick() < newest_tick[p->scenario_id()]) continue;
      }
      Status st = HandleEvent(e);
      if (!st.ok()) return st;
      if (session_over) return Status();
      std::lock_guard<std::mutex> lock(inbox.mu);
      if (inbox.stop) return cancelled;
    }
    const auto now = Clock::now();
    if (!announced && now >= join_deadline) {
      return Status(StatusCode::kDeadlineExceeded,
                    "[roadtest.sdk.104] " + Session() +
                        ": no SessionAnnounce within join_timeout_s = " +
                        common::FormatNumber(options.join_timeout_s) + " s on domain " +
                        std::to_string(domain_id) + " (network " + idl::Describe(network) +
                        "); is the proctor running this session on this domain?");
    }
    if (proctor_gone_since && now - *proctor_gone_since >= kProctorGoneGrace) {
      std::string where = "between scenarios";
      if (active) where = "during scenario '" + active->scenario_id + "'";
      return Status(StatusCode::kUnavailable, "[roadtest.sdk.105] " + Session() +
                                                  ": the proctor went away " + where +
                                                  " before the session finished");
    }
  }
}

Status VesselClient::Impl::HandleEvent(const Event& e) {
  if (const auto* a = std::get_if<msg::SessionAnnounce>(&e)) return OnAnnounce(*a);
  if (const auto* a = std::get_if<msg::Assignment>(&e)) return OnAssignment(*a);
  if (const auto* p = std::get_if<msg::Perception>(&e)) return OnPerception(*p);
  if (const auto* m = std::get_if<AnnounceMatched>(&e)) {
    if (m->current_count > 0) {
      proctor_gone_since.reset();
    } else if (announced) {
      proctor_gone_since = Clock::now();
    }
  }
  return Status();
}

Status VesselClient::Impl::OnAnnounce(const msg::SessionAnnounce& a) {
  if (a.session_id() != identity.session) return Status();
  announced = true;
  // The reader keeps only the newest announce, so a FINISHED can be replaced
  // by the next scenario's INITIAL before it is taken: a new index ends the
  // scenario in play.
  if (active && active->index != a.scenario_index()) {
    if (Status st = EndScenario(); !st.ok()) return st;
  }
  announce = a;
  if (a.state() == msg::SESSION_STATE_FINISHED) {
    finished_index = a.scenario_index();
    if (active) {
      if (Status st = EndScenario(); !st.ok()) return st;
    }
    if (a.scenario_index() + 1 >= a.scenario_count()) session_over = true;
    return Status();
  }
  return TryStartScenario();
}

Status VesselClient::Impl::OnAssignment(const msg::Assignment& a) {
  if (a.session_id() != identity.session || a.vessel_id() != identity.vessel_id) return Status();
  if (active && a.scenario_id() == active->scenario_id) return Status();  // a repeat
  pending_assignment = a;
  return TryStartScenario();
}

// Delivers the pending assignment once the announce names its scenario (the
// two topics may arrive in either order, and a TRANSIENT_LOCAL assignment of
// an earlier scenario must never start the current one).
Status VesselClient::Impl::TryStartScenario() {
  if (active || !announce || !pending_assignment) return Status();
  if (announce->state() == msg::SESSION_STATE_FINISHED) return Status();
  if (finished_index && *finished_index == announce->scenario_index()) return Status();
  if (pending_assignment->scenario_id() != announce->scenario_id()) return Status();

  const Assignment assignment = internal::ToAssignment(*pending_assignment, *announce);
  pending_assignment.reset();
  active = ActiveScenario{announce->scenario_index(), assignment.scenario_id, assignment.truth_mode,
                          std::nullopt};
  const bool self_reported_vessel = identity.control_mode == ControlMode::kSelfReported;
  if (self_reported_vessel != (assignment.truth_mode == TruthMode::kSelfReported)) {
    Log(Session() + ", scenario '" + assignment.scenario_id + "': the vessel joined with " +
        (self_reported_vessel ? "CONTROL_MODE_SELF_REPORTED" : "CONTROL_MODE_HELM_COMMANDS") +
        " but the assignment's truth mode is " +
        (assignment.truth_mode == TruthMode::kSelfReported ? "TRUTH_MODE_SELF_REPORTED"
                                                           : "TRUTH_MODE_PROCTOR_SIMULATED") +
        "; answering as the assignment asks");
  }
  Status st = Guard("OnAssignment", "scenario '" + assignment.scenario_id + "'",
                    [&] { handler->OnAssignment(assignment); });
  if (!st.ok()) return st;
  if (pending_perception && pending_perception->scenario_id() == active->scenario_id) {
    const msg::Perception p = std::move(*pending_perception);
    pending_perception.reset();
    return Answer(p);
  }
  pending_perception.reset();
  return Status();
}

Status VesselClient::Impl::EndScenario() {
  const std::string id = active->scenario_id;
  active.reset();
  pending_perception.reset();
  return Guard("OnScenarioEnd", "scenario '" + id + "'", [&] { handler->OnScenarioEnd(id); });
}

Status VesselClient::Impl::OnPerception(const msg::Perception& p) {
  if (p.session_id() != identity.session || p.observer_id() != identity.vessel_id) {
    return Status();
  }
  if (active && p.scenario_id() == active->scenario_id) return Answer(p);
  // Perception of a scenario whose assignment is not delivered yet: keep the
  // newest until it is.
  if (!pending_perception || pending_perception->scenario_id() != p.scenario_id() ||
      pending_perception->tick() < p.tick()) {
    pending_perception = p;
  }
  return Status();
}

Status VesselClient::Impl::Answer(const msg::Perception& p) {
  if (active->last_tick && p.tick() <= *active->last_tick) return Status();  // stale or repeat
  active->last_tick = p.tick();
  const TickInput input = internal::ToTickInput(p);
  const std::string context = internal::TickName(input);
  auto write_failed = [&](const char* what) {
    return Status(StatusCode::kUnavailable, "[roadtest.sdk.108] " + Session() + ": writing the " +
                                                what + " for " + context + " failed");
  };
  if (active->truth_mode == TruthMode::kProctorSimulated) {
    std::optional<HelmOrder> order;
    Status st = Guard("OnTick", context, [&] { order = handler->OnTick(input); });
    if (st.ok()) st = SendAssessments(input, context);
    if (!st.ok() || !order) return st;
    msg::HelmCommand cmd;
    st = internal::ToHelmCommand(*order, identity, input, &cmd);
    if (!st.ok()) return st;
    if (!helm_match_waited) {
      WaitForMatchedReader(helm_writer, kFirstAnswerMatchWait);
      helm_match_waited = true;
    }
    if (helm_writer->write(&cmd) != true) return write_failed("HelmCommand");
    return Status();
  }
  std::optional<OwnState> own;
  Status st =
      Guard("OnSelfReportedTick", context, [&] { own = handler->OnSelfReportedTick(input); });
  if (st.ok()) st = SendAssessments(input, context);
  if (!st.ok() || !own) return st;
  msg::VesselState state;
  st = internal::ToVesselState(*own, identity, input, &state);
  if (!st.ok()) return st;
  if (state_writer->write(&state) != true) return write_failed("VesselState");
  return Status();
}

// Rule 7: the handler's assessments for this tick, those that changed, each
// checked (an invalid one ends Run() as any invalid answer does) and written
// before the tick's answer.
Status VesselClient::Impl::SendAssessments(const TickInput& input, const std::string& context) {
  std::vector<RiskAssessment> assessments;
  Status st =
      Guard("OnRiskAssessment", context, [&] { assessments = handler->OnRiskAssessment(input); });
  if (!st.ok()) return st;
  for (const RiskAssessment& a : assessments) {
    if (!idl::IsValidId(a.contact_id))
      return Status(StatusCode::kInvalidArgument,
                    "[roadtest.sdk.107] Handler::OnRiskAssessment for " + context +
                        " returned contact_id = '" + a.contact_id +
                        "', which must be 1..64 characters of [A-Za-z0-9._-]");
    if (static_cast<std::uint32_t>(a.role) >
        static_cast<std::uint32_t>(AssessedRole::kRestrictedVisibility))
      return Status(StatusCode::kInvalidArgument,
                    "[roadtest.sdk.107] Handler::OnRiskAssessment for " + context +
                        " returned role = " + std::to_string(static_cast<int>(a.role)) +
                        " for contact '" + a.contact_id + "', which is not an AssessedRole");
    auto [last, fresh] = active->assessed.try_emplace(a.contact_id, a.risk_of_collision, a.role);
    if (!fresh && last->second == std::pair{a.risk_of_collision, a.role}) continue;
    last->second = {a.risk_of_collision, a.role};
    msg::RiskAssessment m;
    m.session_id(identity.session);
    m.scenario_id(input.scenario_id);
    m.observer_id(identity.vessel_id);
    m.contact_id(a.contact_id);
    m.tick(input.tick);
    m.t_s(input.t_s);
    m.risk_of_collision(a.risk_of_collision);
    m.role(static_cast<msg::AssessedRole>(static_cast<std::uint32_t>(a.role)));
    if (assessment_writer->write(&m) != true)
      return Status(StatusCode::kUnavailable, "[roadtest.sdk.108] " + Session() +
                                                  ": writing the RiskAssessment for " + context +
                                                  " failed");
  }
  return Status();
}

// ------------------------------------------------------------ VesselClient

VesselClient::VesselClient(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VesselClient::~VesselClient() = default;

Status VesselClient::Create(const VesselIdentity& identity, const ClientOptions& options,
                            std::unique_ptr<VesselClient>* client) {
  client->reset();
  try {
    // `roadtest run` hands the session over in ROADTEST_SESSION, so a vessel
    // binary runs as a bare command (docs/vessel-sdk.md).
    VesselIdentity resolved = identity;
    if (resolved.session.empty()) {
      if (const char* env = std::getenv("ROADTEST_SESSION")) resolved.session = env;
      if (resolved.session.empty())
        return Status(StatusCode::kInvalidArgument,
                      "[roadtest.sdk.101] VesselIdentity.session is empty and ROADTEST_SESSION "
                      "is not set: give the proctor's session id (roadtest run sets "
                      "ROADTEST_SESSION for the vessel it starts)");
    }
    if (Status st = internal::ValidateIdentity(resolved); !st.ok()) return st;
    int domain = 0;
    if (Status st = internal::ResolveOptions(options, std::getenv("ROADTEST_DOMAIN"), &domain);
        !st.ok()) {
      return st;
    }
    auto impl = std::make_unique<Impl>();
    impl->identity = resolved;
    impl->options = options;
    impl->domain_id = domain;
    if (Status st = internal::ResolveNetwork(options, internal::NetworkEnvironmentOfProcess(),
                                             &impl->network);
        !st.ok()) {
      return st;
    }
    if (Status st = impl->SetUp(); !st.ok()) return st;
    client->reset(new VesselClient(std::move(impl)));
    return Status();
  } catch (const std::exception& e) {
    return Status(StatusCode::kUnavailable, std::string("[roadtest.sdk.103] session '") +
                                                identity.session +
                                                "': DDS setup failed: " + e.what());
  }
}

Status VesselClient::Run(Handler& handler) {
  try {
    return impl_->Run(handler);
  } catch (const std::exception& e) {  // the SDK's own failure; handler failures are sdk.106
    return Status(StatusCode::kInternal, "[roadtest.sdk.111] session '" + impl_->identity.session +
                                             "': internal error of the vessel SDK: " + e.what());
  }
}

void VesselClient::Stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->inbox.mu);
    impl_->inbox.stop = true;
  }
  impl_->inbox.cv.notify_all();
}

const VesselIdentity& VesselClient::identity() const { return impl_->identity; }
int VesselClient::domain_id() const { return impl_->domain_id; }
std::string VesselClient::network() const { return idl::Describe(impl_->network); }

}  // namespace roadtest::vessel_sdk
