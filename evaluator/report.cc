#include "evaluator/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <deque>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>
#include <tuple>
#include <unordered_map>

#include "common/json_writer.h"
#include "common/number_format.h"
#include "evaluator/explanation.h"

namespace roadtest::evaluator {
namespace {

using nlohmann::json;

json OrNull(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// printf's "%.*f" (both round exactly), through std::to_chars because the
// reports of a large file format millions of numbers.
std::string Fixed(double v, int decimals) {
  char buf[64];
  if (char* end = common::AppendFixed(buf, buf + sizeof buf, v, decimals)) return {buf, end};
  std::snprintf(buf, sizeof buf, "%.*f", decimals,
                v);  // huge values: printf's truncation as before
  return buf;
}
std::string FixedOr(const std::optional<double>& v, int decimals, const char* none) {
  return v ? Fixed(*v, decimals) : none;
}

std::string Count(std::size_t n, const char* one, const char* many) {
  return common::CountOf(static_cast<long long>(n), one, many);
}

// The UTC instant `t_s` seconds after `utc_start` ("2020-01-01T04:19:48Z"),
// to the second, e.g. "2020-01-01T04:28:52Z"; empty when utc_start does not
// parse.
std::string UtcAt(const std::string& utc_start, double t_s) {
  std::tm tm{};
  if (!strptime(utc_start.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm)) return "";
  const std::time_t t = timegm(&tm) + static_cast<std::time_t>(std::llround(t_s));
  char buf[32];
  std::tm out{};
  gmtime_r(&t, &out);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &out);
  return buf;
}

// A time of the report: "544.5 s", with " (2020-01-01T00:09:04Z)" when the
// input carries absolute time.
std::string TimeOf(const EvaluationRun& run, double t_s) {
  std::string s = Fixed(t_s, 1) + " s";
  if (run.utc_start) {
    const std::string utc = UtcAt(*run.utc_start, t_s);
    if (!utc.empty()) s += " (" + utc + ")";
  }
  return s;
}

// An angle in [lo, lo + 360) printed with `decimals`, wrapped after rounding:
// beta 359.99996 reads "0.0" (not "360.0") and alpha 179.96 reads "-180.0",
// so that the printed value stays in the documented range; no "-0.0".
std::string FixedAngle(double deg, int decimals, double lo) {
  std::string s = Fixed(deg, decimals);
  // Only values within a degree of lo + 360 or of 0 can need either fix
  // (the reports format millions of angles).
  if (deg > lo + 359.0 && s == Fixed(lo + 360.0, decimals)) s = Fixed(lo, decimals);
  if (s.front() == '-' && deg > -1.0 && s.compare(1, std::string::npos, Fixed(0.0, decimals)) == 0)
    s.erase(0, 1);  // alpha -0.00001 reads "0.0"
  return s;
}
std::string Alpha(double deg, int decimals) { return FixedAngle(deg, decimals, -180.0); }
std::string Beta(double deg, int decimals) { return FixedAngle(deg, decimals, 0.0); }

// RFC 4180 quoting where needed.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

VesselSummary Summarize(const std::vector<const EncounterResult*>& rs) {
  VesselSummary s;
  double safety = 0.0, compliance = 0.0;
  for (const EncounterResult* r : rs) {
    ++s.encounters;
    safety += r->safety.score_pct;
    s.min_r_cpa_m = std::min(s.min_r_cpa_m.value_or(r->r_cpa_m), r->r_cpa_m);
    if (r->compliance_pct) {
      ++s.judged;
      compliance += *r->compliance_pct;
      s.min_compliance_pct = std::min(s.min_compliance_pct.value_or(100.0), *r->compliance_pct);
    }
  }
  if (s.encounters) s.mean_safety_pct = safety / s.encounters;
  if (s.judged) s.mean_compliance_pct = compliance / s.judged;
  return s;
}

void SortEncounters(std::vector<EncounterResult>* rs) {
  // The order of a stable sort, found on indices so that each result (about
  // a kilobyte with its strings and penalties) moves once, not log n times.
  std::vector<std::size_t> order(rs->size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [rs](std::size_t i, std::size_t j) {
    const EncounterResult& a = (*rs)[i];
    const EncounterResult& b = (*rs)[j];
    if (a.vessel != b.vessel) return a.vessel < b.vessel;
    if (a.t_detect_s != b.t_detect_s) return a.t_detect_s < b.t_detect_s;
    return a.contact < b.contact;
  });
  // Applied in place, cycle by cycle (no second vector of results): position
  // k takes the result at order[k]; order[k] = k marks it done.
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (order[k] == k) continue;
    EncounterResult first = std::move((*rs)[k]);
    std::size_t j = k;
    while (order[j] != k) {
      const std::size_t from = order[j];
      (*rs)[j] = std::move((*rs)[from]);
      order[j] = j;
      j = from;
    }
    (*rs)[j] = std::move(first);
    order[j] = j;
  }
}

std::size_t CountEncounters(const std::vector<EncounterResult>& rs) {
  std::set<std::tuple<std::string, std::string, int>> seen;
  for (const auto& r : rs)
    seen.emplace(std::min(r.vessel, r.contact), std::max(r.vessel, r.contact), r.meeting);
  return seen.size();
}

void WriteText(const EvaluationRun& run, int verbosity, std::ostream& out) {
  std::size_t judged = 0;
  for (const auto& r : run.encounters) judged += r.compliance_pct ? 1 : 0;
  out << "roadtest evaluate: " << Count(run.vessels.size(), "vessel", "vessels") << ", "
      << Count(CountEncounters(run.encounters), "encounter", "encounters") << " ("
      << Count(run.encounters.size(), "perspective", "perspectives") << ", " << judged
      << " with a rule), preset " << run.config.preset << "\n";
  if (run.utc_start) out << "time 0 = " << *run.utc_start << " UTC\n";
  if (run.ais_resample_s)
    out << (*run.ais_resample_s > 0.0
                ? "AIS reports resampled every " + Fixed(*run.ais_resample_s, 1) + " s"
                : std::string("AIS reports not resampled"))
        << (run.ships_path ? ", ship register " + *run.ships_path
                           : std::string(", no ship register (names, types and lengths as the "
                                         "AIS reports give them)"))
        << "\n";
  for (const auto& w : run.warnings) out << "warning: " << w << "\n";
  if (run.pruned_stationary > 0)
    out << Count(run.pruned_stationary, "encounter", "encounters")
        << " between two vessels that did not move (both at or below "
           "encounter.stationary_speed_mps = "
        << common::FormatNumber(run.config.encounter.stationary_speed_mps)
        << " m/s throughout): counted, not scored\n";

  // Each vessel's perspectives in the order of run.encounters, gathered in
  // one pass (a scan per vessel was vessels x perspectives comparisons).
  std::unordered_map<std::string_view, std::vector<const EncounterResult*>> by_vessel;
  for (const auto& r : run.encounters) by_vessel[r.vessel].push_back(&r);
  std::vector<const EncounterResult*> all;
  for (const VesselReport& v : run.vessels) {
    std::vector<const EncounterResult*> mine;
    if (auto it = by_vessel.find(v.info.id); it != by_vessel.end()) mine = it->second;
    out << "\nvessel " << v.info.id;
    if (!v.info.name.empty() && v.info.name != v.info.id) out << " \"" << v.info.name << "\"";
    out << " (type " << (v.info.type.empty() ? "unknown" : v.info.type) << ", length "
        << (v.info.length_m ? Fixed(*v.info.length_m, 0) + " m" : std::string("unknown")) << ")\n";
    for (const auto& n : v.notes) out << "  note: " << n << "\n";
    for (const EncounterResult* r : mine) {
      all.push_back(r);
      out << "  vs " << r->contact << (r->meeting > 1 ? " #" + std::to_string(r->meeting) : "")
          << "  " << RoleName(r->role)
          << (r->role == Role::kGiveWay || r->role == Role::kStandOn ? " (" + r->rule + ")"
                                                                     : std::string())
          << "  detect " << TimeOf(run, r->t_detect_s) << " at " << Fixed(r->r_detect_m, 0)
          << " m  CPA " << TimeOf(run, r->t_cpa_s) << " " << Fixed(r->r_cpa_m, 0) << " m"
          << (r->cpa_estimate       ? " (estimate, max gap " + Fixed(r->max_gap_s, 0) + " s)"
              : r->cpa_interpolated ? " (interpolated, max gap " + Fixed(r->max_gap_s, 0) + " s)"
                                    : std::string())
          << "  pose alpha " << Alpha(r->pose_cpa.alpha_deg, 1) << " beta "
          << Beta(r->pose_cpa.beta_deg, 1) << "  safety " << Fixed(r->safety.score_pct, 1)
          << "  compliance " << FixedOr(r->compliance_pct, 1, "-") << "  conduct "
          << FixedOr(r->conduct_pct, 1, "-")
          << (r->assessment_pct ? "  rule 7 " + Fixed(*r->assessment_pct, 1) : std::string())
          << (r->complete ? "" : "  (incomplete)") << "\n";
      if (verbosity >= 1) {
        out << "      maneuver: "
            << (r->maneuver.t_maneuver_s
                    ? "first at " + TimeOf(run, *r->maneuver.t_maneuver_s) + ", " +
                          Fixed(r->maneuver.r_maneuver_m.value_or(0), 0) + " m"
                    : std::string("none before CPA"))
            << "; max course change " << Fixed(r->maneuver.max_deviation_deg, 1) << " deg; speed "
            << Fixed(r->maneuver.v0_mps, 2) << " (min " << Fixed(r->maneuver.v_min_mps, 2)
            << ", max " << Fixed(r->maneuver.v_max_mps, 2) << ") m/s; "
            << Count(r->maneuver.turns.size(), "turn", "turns") << "\n";
        out << "      safety: " << r->safety.why << "\n";
        for (const auto& p : r->penalties)
          out << "      - " << p.id << " " << Fixed(p.value, 1) << ": " << p.why << "\n";
        for (const auto& p : r->conduct_penalties)
          out << "      - conduct " << p.id << " " << Fixed(p.value, 1) << ": " << p.why << "\n";
        for (const auto& p : r->assessment_penalties)
          out << "      - rule 7 " << p.id << " " << Fixed(p.value, 1) << ": " << p.why << "\n";
        for (const auto& n : r->notes) out << "      note: " << n << "\n";
      }
      if (verbosity >= 2) {
        for (const auto& t : r->maneuver.turns)
          out << "      turn " << Fixed(t.t_start_s, 1) << "-" << Fixed(t.t_end_s, 1)
              << " s: " << Fixed(t.change_deg, 1) << " deg from " << Fixed(t.range_start_m, 0)
              << " m\n";
        out << "      series (t s, heading deg, speed m/s, range m):\n";
        for (const auto& p : r->series)
          out << "        " << Fixed(p.t_s, 1) << " " << Fixed(p.heading_deg, 1) << " "
              << Fixed(p.speed_mps, 2) << " " << Fixed(p.range_m, 0) << "\n";
      }
    }
    const VesselSummary s = Summarize(mine);
    out << "  summary " << v.info.id << ": "
        << Count(static_cast<std::size_t>(s.encounters), "encounter", "encounters") << ", "
        << s.judged << " with a rule, mean safety " << FixedOr(s.mean_safety_pct, 1, "-")
        << ", mean compliance " << FixedOr(s.mean_compliance_pct, 1, "-") << ", min compliance "
        << FixedOr(s.min_compliance_pct, 1, "-") << "\n";
  }
  const VesselSummary s = Summarize(all);
  out << "\noverall: "
      << Count(static_cast<std::size_t>(s.encounters), "perspective", "perspectives") << ", "
      << s.judged << " with a rule, mean safety " << FixedOr(s.mean_safety_pct, 1, "-")
      << ", mean compliance " << FixedOr(s.mean_compliance_pct, 1, "-") << ", min compliance "
      << FixedOr(s.min_compliance_pct, 1, "-") << ", closest CPA "
      << (s.min_r_cpa_m ? Fixed(*s.min_r_cpa_m, 0) + " m" : std::string("-")) << "\n";
}

void WriteCsv(const EvaluationRun& run, std::ostream& out) {
  out << "vessel,contact,meeting,rule,t_detect,r_detect,alpha_0,beta_0,t_cpa,r_cpa,alpha_cpa,beta_"
         "cpa,t_maneuver,"
         "r_maneuver,course_change_deg,v0,v_min,v_max,turns,safety,compliance,complete,penalties,"
         "max_gap,cpa_interpolated,cpa_estimate,kind,contact_kind,responsibility,conduct,conduct_"
         "penalties\n";
  // Each row is assembled in one string and written at once: a stream
  // insertion per field costs more than the formatting.
  std::string row;
  const auto field = [&row](const std::string& v) {
    row += v;
    row += ',';
  };
  const auto flag = [&row](bool v) { row += v ? "true," : "false,"; };
  const auto ids_of = [](const Penalties& penalties) {
    std::string ids;
    for (const auto& p : penalties)
      ids += (ids.empty() ? "" : ";") + p.id + "=" + Fixed(p.value, 2);
    return ids;
  };
  for (const auto& r : run.encounters) {
    row.clear();
    field(CsvField(r.vessel));
    field(CsvField(r.contact));
    field(std::to_string(r.meeting));
    field(RoleName(r.role));
    field(Fixed(r.t_detect_s, 3));
    field(Fixed(r.r_detect_m, 2));
    field(Alpha(r.pose0.alpha_deg, 3));
    field(Beta(r.pose0.beta_deg, 3));
    field(Fixed(r.t_cpa_s, 3));
    field(Fixed(r.r_cpa_m, 2));
    field(Alpha(r.pose_cpa.alpha_deg, 3));
    field(Beta(r.pose_cpa.beta_deg, 3));
    field(FixedOr(r.maneuver.t_maneuver_s, 3, ""));
    field(FixedOr(r.maneuver.r_maneuver_m, 2, ""));
    field(Fixed(r.maneuver.max_deviation_deg, 3));
    field(Fixed(r.maneuver.v0_mps, 3));
    field(Fixed(r.maneuver.v_min_mps, 3));
    field(Fixed(r.maneuver.v_max_mps, 3));
    field(std::to_string(r.maneuver.turns.size()));
    field(Fixed(r.safety.score_pct, 3));
    field(FixedOr(r.compliance_pct, 3, ""));
    flag(r.complete);
    field(CsvField(ids_of(r.penalties)));
    field(Fixed(r.max_gap_s, 3));
    flag(r.cpa_interpolated);
    flag(r.cpa_estimate);
    field(VesselKindName(r.kinds.own));
    field(VesselKindName(r.kinds.contact));
    field(CsvField(r.rule));
    field(FixedOr(r.conduct_pct, 3, ""));
    row += CsvField(ids_of(r.conduct_penalties));
    row += '\n';
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

namespace {

// The members of the JSON documents, listed once for both ways of writing
// them: Sink is JsonBuilder (a nlohmann::json, for ToJson, the evaluator
// service and the Python module) or JsonStreamer (WriteJson: straight to a
// stream). Members are listed in ascending byte order of their keys, the
// order nlohmann prints and the one common::JsonWriter requires.
class JsonBuilder {
 public:
  explicit JsonBuilder(json* root) : cur_(root) {}
  template <class T>
  void Field(std::string_view key, const T& v) {
    (*cur_)[std::string(key)] = v;
  }
  void Field(std::string_view key, const std::optional<double>& v) {
    (*cur_)[std::string(key)] = OrNull(v);
  }
  void Field(std::string_view key, const std::optional<std::string>& v) {
    (*cur_)[std::string(key)] = v ? json(*v) : json(nullptr);
  }
  template <class F>
  void Object(std::string_view key, F&& members) {
    json* parent = cur_;
    cur_ = &((*parent)[std::string(key)] = json::object());
    members(*this);
    cur_ = parent;
  }
  template <class Items, class F>
  void Array(std::string_view key, const Items& items, F&& members) {
    json* parent = cur_;
    json& arr = (*parent)[std::string(key)] = json::array();
    for (const auto& item : items) {
      json& element = arr.emplace_back(json::object());
      cur_ = &element;
      members(*this, item);
    }
    cur_ = parent;
  }
  template <class Items, class F>
  void LargeArray(std::string_view key, const Items& items, F&& members) {
    Array(key, items, members);
  }

 private:
  json* cur_;
};

class JsonStreamer {
 public:
  /// `parallel`: LargeArray renders half of its blocks on a helper thread.
  explicit JsonStreamer(common::JsonWriter* w, bool parallel = false)
      : w_(*w), parallel_(parallel) {}
  void Field(std::string_view key, double v) {
    w_.Key(key);
    w_.Number(v);
  }
  void Field(std::string_view key, int v) {
    w_.Key(key);
    w_.Int(v);
  }
  void Field(std::string_view key, std::size_t v) {
    w_.Key(key);
    w_.UInt(v);
  }
  void Field(std::string_view key, bool v) {
    w_.Key(key);
    w_.Bool(v);
  }
  void Field(std::string_view key, const char* v) {
    w_.Key(key);
    w_.String(v);
  }
  void Field(std::string_view key, const std::string& v) {
    w_.Key(key);
    w_.String(v);
  }
  void Field(std::string_view key, std::nullptr_t) {
    w_.Key(key);
    w_.Null();
  }
  void Field(std::string_view key, const std::optional<double>& v) {
    w_.Key(key);
    w_.OptionalNumber(v);
  }
  void Field(std::string_view key, const std::optional<std::string>& v) {
    w_.Key(key);
    v ? w_.String(*v) : w_.Null();
  }
  void Field(std::string_view key, const std::vector<std::string>& v) {
    w_.Key(key);
    w_.StringArray(v);
  }
  void Field(std::string_view key, const json& v) {
    w_.Key(key);
    w_.Value(v);
  }
  template <class F>
  void Object(std::string_view key, F&& members) {
    w_.Key(key);
    w_.BeginObject();
    members(*this);
    w_.EndObject();
  }
  template <class Items, class F>
  void Array(std::string_view key, const Items& items, F&& members) {
    w_.Key(key);
    w_.BeginArray();
    for (const auto& item : items) Element(item, members);
    w_.EndArray();
  }
  // Array(key, items, members), the same bytes. When parallel, in blocks of
  // kBlock elements: the even blocks are written here, the odd ones rendered
  // meanwhile by a helper into text and appended in their turn. At most
  // three blocks of text exist at once (two queued, one being rendered), so
  // memory stays bounded. Without a thread to be had, as Array.
  template <class Items, class F>
  void LargeArray(std::string_view key, const Items& items, F&& members) {
    constexpr std::size_t kBlock = 256;
    const std::size_t n = items.size();
    if (!parallel_ || n < 2 * kBlock) {
      Array(key, items, members);
      return;
    }
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    auto render = [&](JsonStreamer& s, std::size_t b) {
      for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i)
        s.Element(items[i], members);
    };
    struct Rendered {
      std::string text;
      std::size_t n;
    };
    struct Shared {
      std::mutex mu;
      std::condition_variable cv;
      std::deque<Rendered> ready;  // under mu, in block order
      std::exception_ptr error;    // under mu: the helper failed
      bool cancel = false;         // under mu: this side stopped early
    } sh;
    const int indent = w_.indent();
    const std::size_t depth = w_.depth() + 1;  // inside the array, once begun
    std::thread helper;
    try {
      helper = std::thread([&] {
        try {
          for (std::size_t b = 1; b < blocks; b += 2) {
            std::ostringstream text;
            {
              common::JsonWriter fw(text, indent, common::JsonWriter::ContinuingArray{depth});
              JsonStreamer fs(&fw);
              render(fs, b);
              fw.Finish();
            }
            std::unique_lock<std::mutex> lock(sh.mu);
            sh.cv.wait(lock, [&] { return sh.cancel || sh.ready.size() < 2; });
            if (sh.cancel) return;
            const std::size_t k = std::min(n, (b + 1) * kBlock) - b * kBlock;
            sh.ready.push_back({std::move(text).str(), k});
            helper_elements_ += k;
            sh.cv.notify_all();
          }
        } catch (...) {
          const std::lock_guard<std::mutex> lock(sh.mu);
          sh.error = std::current_exception();
          sh.cv.notify_all();
        }
      });
    } catch (...) {  // no thread (system_error, bad_alloc): all on this one
      Array(key, items, members);
      return;
    }
    // Whatever way this side leaves (a stream that throws included, from
    // the key on), the helper stops and is joined.
    struct Join {
      Shared& sh;
      std::thread& t;
      ~Join() {
        {
          const std::lock_guard<std::mutex> lock(sh.mu);
          sh.cancel = true;
        }
        sh.cv.notify_all();
        t.join();
      }
    } join{sh, helper};
    w_.Key(key);
    w_.BeginArray();
    for (std::size_t b = 0; b < blocks; ++b) {
      if (b % 2 == 0) {
        render(*this, b);
        continue;
      }
      Rendered r;
      {
        std::unique_lock<std::mutex> lock(sh.mu);
        sh.cv.wait(lock, [&] { return !sh.ready.empty() || sh.error; });
        if (sh.ready.empty()) std::rethrow_exception(sh.error);
        r = std::move(sh.ready.front());
        sh.ready.pop_front();
        sh.cv.notify_all();
      }
      w_.Elements(r.text, r.n);
    }
    w_.EndArray();
  }

  /// Elements of LargeArrays that the helper rendered (0 unless parallel).
  /// Read once every LargeArray has returned.
  std::size_t helper_elements() const { return helper_elements_; }

 private:
  template <class Item, class F>
  void Element(const Item& item, F& members) {
    w_.BeginObject();
    members(*this, item);
    w_.EndObject();
  }

  common::JsonWriter& w_;
  bool parallel_;
  std::size_t helper_elements_ = 0;  // written by the helper, read after its join
};

template <class Sink>
void EncounterMembers(Sink& o, const EncounterResult& r) {
  o.Field("alpha_0", r.pose0.alpha_deg);
  o.Field("alpha_cpa", r.pose_cpa.alpha_deg);
  o.Field("assessment", r.assessment_pct);
  o.Array("assessment_penalties", r.assessment_penalties, [](Sink& p, const Penalty& pen) {
    p.Field("id", pen.id);
    p.Field("value", pen.value);
    p.Field("why", pen.why);
  });
  o.Field("beta_0", r.pose0.beta_deg);
  o.Field("beta_cpa", r.pose_cpa.beta_deg);
  o.Field("complete", r.complete);
  o.Field("compliance", r.compliance_pct);
  o.Field("conduct", r.conduct_pct);
  o.Array("conduct_penalties", r.conduct_penalties, [](Sink& p, const Penalty& pen) {
    p.Field("id", pen.id);
    p.Field("value", pen.value);
    p.Field("why", pen.why);
  });
  o.Field("contact", r.contact);
  o.Field("contact_kind", VesselKindName(r.kinds.contact));
  o.Field("course_change_deg", r.maneuver.max_deviation_deg);
  o.Field("cpa_estimate", r.cpa_estimate);
  o.Field("cpa_interpolated", r.cpa_interpolated);
  o.Field("kind", VesselKindName(r.kinds.own));
  o.Field("max_gap_s", r.max_gap_s);
  o.Field("meeting", r.meeting);
  o.Field("notes", r.notes);
  o.Array("penalties", r.penalties, [](Sink& p, const Penalty& pen) {
    p.Field("id", pen.id);
    p.Field("value", pen.value);
    p.Field("why", pen.why);
  });
  o.Field("predicted_r_cpa_0", r.predicted_r_cpa0_m);
  o.Field("r_cpa", r.r_cpa_m);
  o.Field("r_detect", r.r_detect_m);
  o.Field("r_maneuver", r.maneuver.r_maneuver_m);
  o.Field("r_rule_entry", r.r_entry_m);
  o.Field("responsibility", r.rule);
  o.Field("rule", RoleName(r.role));
  o.Field("safety", r.safety.score_pct);
  o.Object("safety_detail", [&](Sink& d) {
    d.Field("pose", r.safety.pose_pct);
    d.Field("r_eff", r.safety.r_eff_m);
    d.Field("range", r.safety.range_pct);
    d.Field("why", r.safety.why);
  });
  o.Field("stationary", r.maneuver.stationary);
  o.Field("t_cpa", r.t_cpa_s);
  o.Field("t_detect", r.t_detect_s);
  o.Field("t_end", r.t_end_s);
  o.Field("t_maneuver", r.maneuver.t_maneuver_s);
  o.Field("t_rule_entry", r.t_entry_s);
  o.Array("turns", r.maneuver.turns, [](Sink& t, const Turn& turn) {
    t.Field("change_deg", turn.change_deg);
    t.Field("r_start", turn.range_start_m);
    t.Field("t_end", turn.t_end_s);
    t.Field("t_start", turn.t_start_s);
  });
  o.Field("v0", r.maneuver.v0_mps);
  o.Field("v_max", r.maneuver.v_max_mps);
  o.Field("v_min", r.maneuver.v_min_mps);
  o.Field("vessel", r.vessel);
}

// A vessel's summary counts its "encounters"; the run's counts "perspectives"
// (keys in byte order: the count comes first or after min_compliance).
enum class CountKey { kEncounters, kPerspectives };
template <class Sink>
void SummaryMembers(Sink& o, const VesselSummary& s, CountKey count) {
  if (count == CountKey::kEncounters) o.Field("encounters", s.encounters);
  o.Field("judged", s.judged);
  o.Field("mean_compliance", s.mean_compliance_pct);
  o.Field("mean_safety", s.mean_safety_pct);
  o.Field("min_compliance", s.min_compliance_pct);
  if (count == CountKey::kPerspectives) o.Field("perspectives", s.encounters);
}

// The encounters of each vessel of `run`, indexed like run.vessels.
std::vector<std::vector<const EncounterResult*>> EncountersByVessel(const EvaluationRun& run) {
  std::map<std::string_view, std::size_t> index;
  for (std::size_t i = 0; i < run.vessels.size(); ++i) index.emplace(run.vessels[i].info.id, i);
  std::vector<std::vector<const EncounterResult*>> by(run.vessels.size());
  for (const auto& r : run.encounters)
    if (auto it = index.find(r.vessel); it != index.end()) by[it->second].push_back(&r);
  return by;
}

// The document of schema roadtest.evaluation/1 (docs/formats.md).
template <class Sink>
void RunMembers(Sink& o, const EvaluationRun& run) {
  o.Field("config", ToJson(run.config));
  o.LargeArray("encounters", run.encounters, EncounterMembers<Sink>);
  o.Array("inputs", run.inputs, [](Sink& i, const InputFile& f) {
    i.Field("file", f.path);
    i.Field("format", f.format);
  });
  o.Object("options", [&](Sink& p) {
    p.Field("ais_resample_s", run.ais_resample_s);
    p.Field("ships", run.ships_path);
    p.Field("vessels", run.vessel_filter);
  });
  o.Field("schema", "roadtest.evaluation/1");
  std::vector<const EncounterResult*> all;
  all.reserve(run.encounters.size());
  for (const auto& r : run.encounters) all.push_back(&r);
  o.Object("summary", [&](Sink& s) {
    SummaryMembers(s, Summarize(all), CountKey::kPerspectives);
    s.Field("pruned_stationary", static_cast<std::size_t>(run.pruned_stationary));
  });
  o.Field("utc_start", run.utc_start);
  const auto by_vessel = EncountersByVessel(run);
  std::vector<std::size_t> order(run.vessels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  o.Array("vessels", order, [&](Sink& v, std::size_t i) {
    const VesselReport& vr = run.vessels[i];
    v.Field("id", vr.info.id);
    v.Field("length_m", vr.info.length_m);
    v.Field("name", vr.info.name);
    v.Field("notes", vr.notes);
    v.Field("samples", vr.samples);
    v.Object("summary",
             [&](Sink& s) { SummaryMembers(s, Summarize(by_vessel[i]), CountKey::kEncounters); });
    v.Field("type", vr.info.type.empty() ? std::optional<std::string>()
                                         : std::optional<std::string>(vr.info.type));
  });
  o.Field("warnings", run.warnings);
}

}  // namespace

json EncounterToJson(const EncounterResult& r) {
  json j = json::object();
  JsonBuilder b(&j);
  EncounterMembers(b, r);
  return j;
}

json ToJson(const EvaluationRun& run) {
  json j = json::object();
  JsonBuilder b(&j);
  RunMembers(b, run);
  return j;
}

std::size_t WriteJson(const EvaluationRun& run, std::ostream& out, int threads) {
  common::JsonWriter w(out, 2);
  w.BeginObject();
  JsonStreamer s(&w, threads > 1);
  RunMembers(s, run);
  w.EndObject();
  w.Finish();
  out << "\n";
  return s.helper_elements();
}

}  // namespace roadtest::evaluator
