// roadtest.Vessel: a Python class whose methods are the vessel SDK's Handler
// callbacks (roadtest/vessel_sdk.h), and the SDK's plain data as Python
// classes with the same field names and units.
//
// Threads and the GIL: Vessel.run() creates the VesselClient and calls
// VesselClient::Run() on a thread of its own, with the GIL released; every
// callback takes the GIL to call into Python and gives it back before the
// SDK waits for the next sample. Meanwhile the calling thread wakes every
// 100 ms to let Python run its signal handlers (Ctrl-C: KeyboardInterrupt
// stops the client and is raised from run()).
//
// Errors: an exception raised by a Python callback ends the session
// ([roadtest.sdk.106], kInternal); run() raises roadtest.VesselError with
// the SDK's message, the Python exception as its __cause__. A callback that
// returns the wrong type is a TypeError the same way.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <pybind11/eval.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/python/bindings.h"

namespace roadtest::python {
namespace {

namespace py = pybind11;
namespace sdk = roadtest::vessel_sdk;
using namespace pybind11::literals;

// Calls the Python methods of a roadtest.Vessel object as SDK callbacks.
// Runs on the client's thread; holds the GIL only inside a call.
class PythonHandler : public sdk::Handler {
 public:
  explicit PythonHandler(py::object vessel) : vessel_(std::move(vessel)) {}

  void OnAssignment(const sdk::Assignment& assignment) override {
    Call("on_assignment", [&] { vessel_.attr("on_assignment")(assignment); });
  }

  std::optional<sdk::HelmOrder> OnTick(const sdk::TickInput& input) override {
    std::optional<sdk::HelmOrder> order;
    Call("on_tick", [&] {
      const py::object r = vessel_.attr("on_tick")(input);
      if (r.is_none()) return;
      if (!py::isinstance<sdk::HelmOrder>(r))
        throw py::type_error("Vessel.on_tick returned " + TypeName(r) +
                             "; it must return a roadtest.HelmOrder or None");
      order = r.cast<sdk::HelmOrder>();
    });
    return order;
  }

  std::optional<sdk::OwnState> OnSelfReportedTick(const sdk::TickInput& input) override {
    std::optional<sdk::OwnState> state;
    Call("on_self_reported_tick", [&] {
      const py::object r = vessel_.attr("on_self_reported_tick")(input);
      if (r.is_none()) return;
      if (!py::isinstance<sdk::OwnState>(r))
        throw py::type_error("Vessel.on_self_reported_tick returned " + TypeName(r) +
                             "; it must return a roadtest.OwnState or None");
      state = r.cast<sdk::OwnState>();
    });
    return state;
  }

  std::vector<sdk::RiskAssessment> OnRiskAssessment(const sdk::TickInput& input) override {
    std::vector<sdk::RiskAssessment> out;
    Call("on_risk_assessment", [&] {
      const py::object r = vessel_.attr("on_risk_assessment")(input);
      if (r.is_none()) return;
      if (!py::isinstance<py::list>(r) && !py::isinstance<py::tuple>(r))
        throw py::type_error("Vessel.on_risk_assessment returned " + TypeName(r) +
                             "; it must return a list of roadtest.RiskAssessment");
      for (const py::handle item : r) {
        if (!py::isinstance<sdk::RiskAssessment>(item))
          throw py::type_error("Vessel.on_risk_assessment returned a list holding " +
                               TypeName(item) + "; every item must be a roadtest.RiskAssessment");
        out.push_back(item.cast<sdk::RiskAssessment>());
      }
    });
    return out;
  }

  void OnScenarioEnd(const std::string& scenario_id) override {
    Call("on_scenario_end", [&] { vessel_.attr("on_scenario_end")(scenario_id); });
  }

  // The Python exception that ended the session, if one did (call with the GIL).
  std::optional<py::error_already_set>& pending() { return pending_; }

 private:
  static std::string TypeName(const py::handle& o) {
    return py::str(py::type::handle_of(o).attr("__name__")).cast<std::string>();
  }

  // Runs `f` with the GIL. A Python exception is kept for run() to chain and
  // becomes a std::runtime_error for the SDK, which ends Run() with kInternal
  // naming the callback and this message.
  template <typename F>
  void Call(const char* method, F&& f) {
    py::gil_scoped_acquire gil;
    std::string message;
    try {
      f();
      return;
    } catch (py::error_already_set& e) {
      message = std::string("Vessel.") + method + " raised " + TypeName(e.value()) + ": " +
                py::str(e.value()).cast<std::string>();
      pending_.emplace(e);
    } catch (const py::builtin_exception& e) {  // py::type_error above, a cast_error
      e.set_error();
      message = std::string("Vessel.") + method + ": " + e.what();
      pending_ = py::error_already_set();
    }
    throw std::runtime_error(message);
  }

  py::object vessel_;
  std::optional<py::error_already_set> pending_;
};

// The C++ side of a roadtest.Vessel: the client while run() plays a session,
// so that stop() can reach it from another thread.
class Vessel {
 public:
  void Stop() {
    std::lock_guard lock(mu_);
    stop_requested_ = true;
    if (client_) client_->Stop();
  }

  // Plays one session with `self`'s methods as callbacks. Returns when the
  // session's last scenario has finished; raises VesselError otherwise.
  void Run(py::object self, const sdk::VesselIdentity& identity,
           const sdk::ClientOptions& options) {
    std::unique_ptr<sdk::VesselClient> client;
    sdk::Status st;
    {
      py::gil_scoped_release nogil;
      st = sdk::VesselClient::Create(identity, options, &client);
    }
    if (!st.ok()) RaiseStatus(st, nullptr);
    {
      std::lock_guard lock(mu_);
      if (stop_requested_) client->Stop();
      client_ = client.get();
    }
    PythonHandler handler(std::move(self));
    std::optional<py::error_already_set> interrupt;
    {
      py::gil_scoped_release nogil;
      std::mutex done_mu;
      std::condition_variable done_cv;
      bool done = false;
      std::thread player([&] {
        sdk::Status s = client->Run(handler);
        std::lock_guard lock(done_mu);
        st = std::move(s);
        done = true;
        done_cv.notify_all();
      });
      std::unique_lock lock(done_mu);
      while (!done_cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) {
        if (interrupt) continue;
        lock.unlock();
        {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) interrupt.emplace();
        }
        if (interrupt) client->Stop();
        lock.lock();
      }
      lock.unlock();
      player.join();
      {
        std::lock_guard clear(mu_);
        client_ = nullptr;
      }
      client.reset();  // leaves the DDS domain: no GIL needed
    }
    if (interrupt) throw std::move(*interrupt);
    if (!st.ok()) RaiseStatus(st, handler.pending() ? &*handler.pending() : nullptr);
  }

  // roadtest.VesselError(status.ToString()) with .code (the StatusCode name)
  // and, when a callback raised, that exception as __cause__.
  [[noreturn]] static void RaiseStatus(const sdk::Status& st, py::error_already_set* cause) {
    py::object error_type = py::module_::import("roadtest").attr("VesselError");
    py::object error = error_type(st.ToString());
    error.attr("code") = sdk::StatusCodeName(st.code());
    if (cause) {  // the callback's traceback stays with its exception
      if (cause->trace()) PyException_SetTraceback(cause->value().ptr(), cause->trace().ptr());
      PyException_SetCause(error.ptr(), cause->value().inc_ref().ptr());
    }
    PyErr_SetObject(error_type.ptr(), error.ptr());
    throw py::error_already_set();
  }

 private:
  std::mutex mu_;
  sdk::VesselClient* client_ = nullptr;
  bool stop_requested_ = false;
};

std::string Fmt(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

// The SDK's enums, VesselIdentity and ClientOptions, field for field.
void BindSetup(py::module_& m) {
  py::exec(R"(
class VesselError(RuntimeError):
    """A road-test session ended in an error: the SDK's Status as text
    ("INTERNAL: [roadtest.sdk.106] ..."), its code name in .code. When a
    Vessel callback raised, that exception is the __cause__."""
    code = ""
)",
           m.attr("__dict__"));
  m.attr("VesselError").attr("__module__") = "roadtest";

  py::enum_<sdk::ControlMode>(m, "ControlMode")
      .value("HELM_COMMANDS", sdk::ControlMode::kHelmCommands)
      .value("SELF_REPORTED", sdk::ControlMode::kSelfReported);
  py::enum_<sdk::TruthMode>(m, "TruthMode")
      .value("PROCTOR_SIMULATED", sdk::TruthMode::kProctorSimulated)
      .value("SELF_REPORTED", sdk::TruthMode::kSelfReported);
  py::enum_<sdk::ClockMode>(m, "ClockMode")
      .value("LOCK_STEP", sdk::ClockMode::kLockStep)
      .value("REAL_TIME", sdk::ClockMode::kRealTime);
  py::enum_<sdk::Network>(m, "Network")
      .value("LOOPBACK", sdk::Network::kLoopback)
      .value("SHM", sdk::Network::kShm)
      .value("DEFAULT", sdk::Network::kDefault)
      .value("UDP", sdk::Network::kUdp);

  py::class_<sdk::VesselIdentity>(m, "VesselIdentity",
                                  "Who the vessel is (roadtest/vessel_sdk.h VesselIdentity). "
                                  "session '' = $ROADTEST_SESSION.")
      .def(py::init([](std::string session, std::string vessel_id, std::string vendor,
                       std::string vessel_name, std::string software_version,
                       std::string vessel_type, double length_m, double max_speed_mps,
                       double max_turn_rate_dps, sdk::ControlMode control_mode) {
             return sdk::VesselIdentity{std::move(session),
                                        std::move(vessel_id),
                                        std::move(vendor),
                                        std::move(vessel_name),
                                        std::move(software_version),
                                        std::move(vessel_type),
                                        length_m,
                                        max_speed_mps,
                                        max_turn_rate_dps,
                                        control_mode};
           }),
           py::kw_only(), "session"_a = "", "vessel_id"_a = "", "vendor"_a = "",
           "vessel_name"_a = "", "software_version"_a = "", "vessel_type"_a = "usv",
           "length_m"_a = 0.0, "max_speed_mps"_a = 0.0, "max_turn_rate_dps"_a = 0.0,
           "control_mode"_a = sdk::ControlMode::kHelmCommands)
      .def_readwrite("session", &sdk::VesselIdentity::session)
      .def_readwrite("vessel_id", &sdk::VesselIdentity::vessel_id)
      .def_readwrite("vendor", &sdk::VesselIdentity::vendor)
      .def_readwrite("vessel_name", &sdk::VesselIdentity::vessel_name)
      .def_readwrite("software_version", &sdk::VesselIdentity::software_version)
      .def_readwrite("vessel_type", &sdk::VesselIdentity::vessel_type)
      .def_readwrite("length_m", &sdk::VesselIdentity::length_m)
      .def_readwrite("max_speed_mps", &sdk::VesselIdentity::max_speed_mps)
      .def_readwrite("max_turn_rate_dps", &sdk::VesselIdentity::max_turn_rate_dps)
      .def_readwrite("control_mode", &sdk::VesselIdentity::control_mode);

  py::class_<sdk::ClientOptions>(m, "ClientOptions",
                                 "How the client reaches the proctor (ClientOptions). "
                                 "domain_id None = $ROADTEST_DOMAIN or 0; network None = "
                                 "$ROADTEST_NETWORK or LOOPBACK; peers, discovery_server None = "
                                 "$ROADTEST_PEERS, $ROADTEST_DISCOVERY_SERVER or none (UDP "
                                 "only); security_dir None = $ROADTEST_SECURITY or none.")
      .def(
          py::init([](std::optional<int> domain_id, std::optional<sdk::Network> network,
                      std::optional<std::string> peers, std::optional<std::string> discovery_server,
                      double join_timeout_s, std::optional<std::string> security_dir) {
            return sdk::ClientOptions{.domain_id = domain_id,
                                      .network = network,
                                      .peers = std::move(peers),
                                      .discovery_server = std::move(discovery_server),
                                      .join_timeout_s = join_timeout_s,
                                      .security_dir = std::move(security_dir)};
          }),
          py::kw_only(), "domain_id"_a = py::none(), "network"_a = py::none(),
          "peers"_a = py::none(), "discovery_server"_a = py::none(), "join_timeout_s"_a = 60.0,
          "security_dir"_a = py::none())
      .def_readwrite("domain_id", &sdk::ClientOptions::domain_id)
      .def_readwrite("network", &sdk::ClientOptions::network)
      .def_readwrite("peers", &sdk::ClientOptions::peers)
      .def_readwrite("discovery_server", &sdk::ClientOptions::discovery_server)
      .def_readwrite("join_timeout_s", &sdk::ClientOptions::join_timeout_s)
      .def_readwrite("security_dir", &sdk::ClientOptions::security_dir);
}

// What the SDK hands the callbacks, and what they return.
void BindScenarioData(py::module_& m) {
  py::class_<sdk::Waypoint>(m, "Waypoint")
      .def(py::init<double, double>(), "x_m"_a = 0.0, "y_m"_a = 0.0)
      .def_readwrite("x_m", &sdk::Waypoint::x_m)
      .def_readwrite("y_m", &sdk::Waypoint::y_m)
      .def("__repr__", [](const sdk::Waypoint& w) {
        return "Waypoint(x_m=" + Fmt(w.x_m) + ", y_m=" + Fmt(w.y_m) + ")";
      });

  py::class_<sdk::Pose>(m, "Pose")
      .def(py::init<double, double, double, double>(), "x_m"_a = 0.0, "y_m"_a = 0.0,
           "heading_deg"_a = 0.0, "speed_mps"_a = 0.0)
      .def_readwrite("x_m", &sdk::Pose::x_m)
      .def_readwrite("y_m", &sdk::Pose::y_m)
      .def_readwrite("heading_deg", &sdk::Pose::heading_deg)
      .def_readwrite("speed_mps", &sdk::Pose::speed_mps)
      .def("__repr__", [](const sdk::Pose& p) {
        return "Pose(x_m=" + Fmt(p.x_m) + ", y_m=" + Fmt(p.y_m) +
               ", heading_deg=" + Fmt(p.heading_deg) + ", speed_mps=" + Fmt(p.speed_mps) + ")";
      });

  py::class_<sdk::EvaluationRanges>(m, "EvaluationRanges",
                                    "The scale the scenario is judged at, m (R_detect, ...).")
      .def_readonly("preset", &sdk::EvaluationRanges::preset)
      .def_readonly("detect_m", &sdk::EvaluationRanges::detect_m)
      .def_readonly("preferred_m", &sdk::EvaluationRanges::preferred_m)
      .def_readonly("minimum_m", &sdk::EvaluationRanges::minimum_m)
      .def_readonly("near_miss_m", &sdk::EvaluationRanges::near_miss_m)
      .def_readonly("collision_m", &sdk::EvaluationRanges::collision_m)
      .def_readonly("visibility_m", &sdk::EvaluationRanges::visibility_m);

  py::class_<sdk::Assignment>(m, "Assignment", "What the vessel must do in one scenario.")
      .def_readonly("scenario_id", &sdk::Assignment::scenario_id)
      .def_readonly("scenario_index", &sdk::Assignment::scenario_index)
      .def_readonly("scenario_count", &sdk::Assignment::scenario_count)
      .def_readonly("clock_mode", &sdk::Assignment::clock_mode)
      .def_readonly("tick_period_s", &sdk::Assignment::tick_period_s)
      .def_readonly("clock_rate", &sdk::Assignment::clock_rate)
      .def_readonly("origin", &sdk::Assignment::origin)
      .def_readonly("time_limit_s", &sdk::Assignment::time_limit_s)
      .def_readonly("start", &sdk::Assignment::start)
      .def_readonly("waypoints", &sdk::Assignment::waypoints)
      .def_readonly("cruise_speed_mps", &sdk::Assignment::cruise_speed_mps)
      .def_readonly("truth_mode", &sdk::Assignment::truth_mode)
      .def_readonly("evaluation", &sdk::Assignment::evaluation);

  py::class_<sdk::OwnState>(m, "OwnState",
                            "The vessel's own state; cog_deg / sog_mps None in an answer to "
                            "on_self_reported_tick = heading_deg / speed_mps.")
      .def(py::init<double, double, double, double, std::optional<double>, std::optional<double>>(),
           "x_m"_a = 0.0, "y_m"_a = 0.0, "heading_deg"_a = 0.0, "speed_mps"_a = 0.0,
           "cog_deg"_a = py::none(), "sog_mps"_a = py::none())
      .def_readwrite("x_m", &sdk::OwnState::x_m)
      .def_readwrite("y_m", &sdk::OwnState::y_m)
      .def_readwrite("heading_deg", &sdk::OwnState::heading_deg)
      .def_readwrite("speed_mps", &sdk::OwnState::speed_mps)
      .def_readwrite("cog_deg", &sdk::OwnState::cog_deg)
      .def_readwrite("sog_mps", &sdk::OwnState::sog_mps);

  py::class_<sdk::Contact>(m, "Contact", "Another vessel as perceived (with sensor noise).")
      .def_readonly("id", &sdk::Contact::id)
      .def_readonly("x_m", &sdk::Contact::x_m)
      .def_readonly("y_m", &sdk::Contact::y_m)
      .def_readonly("heading_deg", &sdk::Contact::heading_deg)
      .def_readonly("speed_mps", &sdk::Contact::speed_mps)
      .def_readonly("range_m", &sdk::Contact::range_m)
      .def_readonly("true_bearing_deg", &sdk::Contact::true_bearing_deg)
      .def_property_readonly(
          "kind", [](const sdk::Contact& c) { return std::string(sdk::VesselKindName(c.kind)); },
          "What the contact is under Rule 18: 'power-driven', 'sailing', 'fishing', "
          "'restricted-maneuverability', 'not-under-command' or 'constrained-by-draught'.")
      .def_readonly("nav_status", &sdk::Contact::nav_status,
                    "AIS navigational status 0-15 (7 engaged in fishing, 15 undefined).")
      .def_readonly("in_sight", &sdk::Contact::in_sight,
                    "Seen (within the visibility); False = detected by radar only (Rule 19).")
      .def_property_readonly(
          "fog_signal",
          [](const sdk::Contact& c) { return std::string(sdk::FogSignalName(c.fog_signal)); },
          "The last fog signal heard from the contact (Rule 35): 'none', 'one-prolonged', "
          "'two-prolonged' or 'prolonged-two-short'.")
      .def_readonly("fog_signal_t_s", &sdk::Contact::fog_signal_t_s,
                    "When that signal was heard, s; None when none was.")
      .def("__repr__", [](const sdk::Contact& c) {
        return "Contact(id='" + c.id + "', range_m=" + Fmt(c.range_m) +
               ", true_bearing_deg=" + Fmt(c.true_bearing_deg) + ")";
      });

  py::class_<sdk::TickInput>(m, "TickInput", "Everything the vessel may know at one tick.")
      .def_readonly("scenario_id", &sdk::TickInput::scenario_id)
      .def_readonly("tick", &sdk::TickInput::tick)
      .def_readonly("t_s", &sdk::TickInput::t_s)
      .def_readonly("own", &sdk::TickInput::own)
      .def_readonly("contacts", &sdk::TickInput::contacts);
}

// roadtest.GeoOrigin: where a scenario's local frame lies on the earth.
void BindGeoOrigin(py::module_& m) {
  py::class_<sdk::GeoOrigin>(m, "GeoOrigin",
                             "WGS84 point of x_m = y_m = 0 (the tangent plane's), degrees")
      .def_readonly("lat_deg", &sdk::GeoOrigin::lat_deg)
      .def_readonly("lon_deg", &sdk::GeoOrigin::lon_deg);
}

// roadtest.HelmOrder: what on_tick returns.
void BindHelmOrder(py::module_& m) {
  py::class_<sdk::HelmOrder>(m, "HelmOrder", "The vessel's order for one tick (compass deg, m/s).")
      .def(py::init([](double heading, double speed, std::string abandon_reason) {
             return sdk::HelmOrder{heading, speed, std::move(abandon_reason)};
           }),
           "desired_heading_deg"_a, "desired_speed_mps"_a, "abandon_reason"_a = "")
      .def_readwrite("desired_heading_deg", &sdk::HelmOrder::desired_heading_deg)
      .def_readwrite("desired_speed_mps", &sdk::HelmOrder::desired_speed_mps)
      .def_readwrite("abandon_reason", &sdk::HelmOrder::abandon_reason,
                     "Non-empty: the vessel abandons the scenario for this reason (INCONCLUSIVE)")
      .def("__repr__", [](const sdk::HelmOrder& o) {
        return "HelmOrder(desired_heading_deg=" + Fmt(o.desired_heading_deg) +
               ", desired_speed_mps=" + Fmt(o.desired_speed_mps) + ")";
      });
}

// roadtest.RiskAssessment: what on_risk_assessment returns (Rule 7).
void BindRiskAssessment(py::module_& m) {
  py::class_<sdk::RiskAssessment>(
      m, "RiskAssessment",
      "Rule 7: the vessel's own assessment of one contact, returned from on_risk_assessment. "
      "role: 'none', 'give-way', 'stand-on', 'head-on' or 'restricted-visibility'.")
      .def(py::init([](std::string contact_id, bool risk, const std::string& role) {
             sdk::RiskAssessment a{.contact_id = std::move(contact_id), .risk_of_collision = risk};
             bool known = false;
             for (auto r : {sdk::AssessedRole::kNone, sdk::AssessedRole::kGiveWay,
                            sdk::AssessedRole::kStandOn, sdk::AssessedRole::kHeadOn,
                            sdk::AssessedRole::kRestrictedVisibility})
               if (role == sdk::AssessedRoleName(r)) {
                 a.role = r;
                 known = true;
               }
             if (!known)
               throw py::value_error("RiskAssessment role = '" + role +
                                     "' must be 'none', 'give-way', 'stand-on', 'head-on' or "
                                     "'restricted-visibility'");
             return a;
           }),
           "contact_id"_a, "risk_of_collision"_a, "role"_a = "none")
      .def_readonly("contact_id", &sdk::RiskAssessment::contact_id)
      .def_readonly("risk_of_collision", &sdk::RiskAssessment::risk_of_collision)
      .def_property_readonly(
          "role",
          [](const sdk::RiskAssessment& a) { return std::string(sdk::AssessedRoleName(a.role)); })
      .def("__repr__", [](const sdk::RiskAssessment& a) {
        return "RiskAssessment(contact_id='" + a.contact_id +
               "', risk_of_collision=" + (a.risk_of_collision ? "True" : "False") + ", role='" +
               sdk::AssessedRoleName(a.role) + "')";
      });
}

// roadtest.Vessel: run() and stop(), and the callbacks' defaults.
void BindVesselClass(py::module_& m) {
  py::class_<Vessel>(m, "Vessel", py::dynamic_attr(),
                     "Subclass it and override on_tick (and, as needed, on_assignment, "
                     "on_self_reported_tick, on_scenario_end); run() plays a road-test session.")
      .def(py::init<>())
      .def(
          "run",
          [](const py::object& self, const sdk::VesselIdentity& identity,
             const std::optional<sdk::ClientOptions>& options) {
            self.cast<Vessel&>().Run(self, identity, options.value_or(sdk::ClientOptions{}));
          },
          "identity"_a, "options"_a = py::none(),
          "Joins the session (identity.session or $ROADTEST_SESSION) and calls this object's "
          "methods until its last scenario has finished. Raises VesselError (with .code) when "
          "the session ends otherwise, KeyboardInterrupt on Ctrl-C.")
      .def("stop", &Vessel::Stop, "Makes run() return (VesselError, code CANCELLED); thread-safe.")
      .def(
          "on_assignment", [](const py::object&, const sdk::Assignment&) {}, "assignment"_a,
          "A new scenario, before its first tick (default: nothing).")
      .def(
          "on_tick",
          [](const py::object& self, const sdk::TickInput&) -> py::object {
            throw py::type_error(
                py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>() +
                " does not override Vessel.on_tick(tick): return a roadtest.HelmOrder (or None "
                "to leave the tick unanswered)");
          },
          "tick"_a, "Proctor-simulated truth: the HelmOrder answering tick, or None.")
      .def(
          "on_self_reported_tick",
          [](const py::object& self, const sdk::TickInput&) -> py::object {
            throw py::type_error(
                py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>() +
                " does not override Vessel.on_self_reported_tick(tick), which a self-reported "
                "scenario needs: return a roadtest.OwnState (or None)");
          },
          "tick"_a, "Self-reported truth: the vessel's own OwnState at tick.t_s, or None.")
      .def(
          "on_risk_assessment", [](const py::object&, const sdk::TickInput&) { return py::list(); },
          "tick"_a,
          "Rule 7, after on_tick for the same tick: a list of roadtest.RiskAssessment (those "
          "that changed are sent; default: none, and Rule 7 is NOT EVALUATED).")
      .def(
          "on_scenario_end", [](const py::object&, const std::string&) {}, "scenario_id"_a,
          "The scenario ended (default: nothing).");
}

}  // namespace

void BindVessel(py::module_& m) {
  BindSetup(m);
  BindGeoOrigin(m);
  BindScenarioData(m);
  BindHelmOrder(m);
  BindRiskAssessment(m);
  BindVesselClass(m);
}

}  // namespace roadtest::python
