#include "evaluator/encounter.h"

#include <algorithm>
#include <cmath>

#include "evaluator/entry_criteria.h"
#include "evaluator/explanation.h"

namespace roadtest::eval {

struct EncounterEngine::Vessel {
  Track track;
  bool filtered = false;
  bool prev_valid = false;  // state at the previous frame
  Vec2 prev_pos{0.0, 0.0};
  bool cur_valid = false;
  Vec2 cur_pos{0.0, 0.0};
  std::size_t cursor = 0;  // last sample at or before the latest frame (frames only move forward)
  struct Obligation {
    int contact;
    double t_detect, t_end;
    Role role;
  };
  std::vector<Obligation> obligations;
};

struct EncounterEngine::Active {
  int a, b;
  int meeting;
  double t_detect;
  double min_r, t_min;
  double last_r;
  bool opening = false;
  Role role_a = Role::kNone;  // a's role toward b (b has the counterpart)
  double t_entry;
};

namespace {
std::uint64_t PairKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}
std::int64_t CellKey(std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); }
}  // namespace

EncounterEngine::EncounterEngine(const EvalConfig& config, Sink sink)
    : config_(config), sink_(std::move(sink)) {}
EncounterEngine::~EncounterEngine() = default;

std::vector<VesselInfo> EncounterEngine::vessels() const {
  std::vector<VesselInfo> out;
  for (const auto& v : vessels_) out.push_back(v->track.info());
  return out;
}

EncounterEngine::AddStatus EncounterEngine::Add(const VesselInfo& info, const State& s) {
  auto [it, inserted] = index_.try_emplace(info.id, static_cast<int>(vessels_.size()));
  if (inserted) {
    auto v = std::make_unique<Vessel>();
    v->track = Track(info, config_.encounter.max_gap_s);
    const auto& types = config_.encounter.vessel_types;
    v->filtered = !types.empty() && std::find(types.begin(), types.end(), info.type) == types.end();
    vessels_.push_back(std::move(v));
    stats_.vessels = vessels_.size();
  }
  Vessel& v = *vessels_[static_cast<std::size_t>(it->second)];
  if (!inserted) {
    VesselInfo& known = v.track.mutable_info();
    if (known.type.empty() && !info.type.empty()) known.type = info.type;
    if (!known.length_m && info.length_m) known.length_m = info.length_m;
    if (known.name.empty() && !info.name.empty()) known.name = info.name;
  }
  if (v.filtered) return AddStatus::kFiltered;
  if (s.t_s <= last_frame_t_) return AddStatus::kTooLate;
  const bool in_order = v.track.empty() || s.t_s > v.track.back().t_s;
  if (!v.track.InsertSorted(s)) return AddStatus::kDuplicate;
  ++held_samples_;
  stats_.peak_samples = std::max(stats_.peak_samples, held_samples_);
  if (std::isnan(first_t_) || s.t_s < first_t_) {
    if (std::isnan(first_t_))
      first_t_ = s.t_s;
    else if (next_frame_ == 0)
      first_t_ = s.t_s;  // nothing analysed yet: move the origin
  }
  max_t_ = std::max(max_t_, s.t_s);
  return in_order ? AddStatus::kOk : AddStatus::kReordered;
}

void EncounterEngine::AdvanceTo(double t_s) {
  if (std::isnan(first_t_)) return;
  const double target = t_s - config_.encounter.max_gap_s;
  const double step = config_.encounter.step_s;
  while (first_t_ + static_cast<double>(next_frame_) * step <= target) {
    ProcessFrame(first_t_ + static_cast<double>(next_frame_) * step);
    ++next_frame_;
    if (next_frame_ % 64 == 0) Trim(last_frame_t_);
  }
}

void EncounterEngine::Finish() {
  if (std::isnan(first_t_)) return;
  const double step = config_.encounter.step_s;
  while (first_t_ + static_cast<double>(next_frame_) * step <= max_t_) {
    ProcessFrame(first_t_ + static_cast<double>(next_frame_) * step);
    ++next_frame_;
    if (next_frame_ % 64 == 0) Trim(last_frame_t_);
  }
  if (last_frame_t_ < max_t_) ProcessFrame(max_t_);
  // Close what is still open, in a deterministic order.
  std::vector<std::uint64_t> keys;
  for (const auto& [k, a] : active_) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  for (std::uint64_t k : keys) {
    Active& a = *active_.at(k);
    Close(k, a, last_frame_t_, false, a.opening ? "end of data, past CPA" : "end of data");
  }
  active_.clear();
}

void EncounterEngine::ProcessFrame(double t) {
  ++stats_.frames;
  const double prev_t = last_frame_t_;
  last_frame_t_ = t;
  const double r_detect = config_.ranges_m.detect;
  const double r_end = r_detect + config_.encounter.hysteresis_m;

  for (auto& vp : vessels_) {
    Vessel& v = *vp;
    v.prev_valid = v.cur_valid;
    v.prev_pos = v.cur_pos;
    v.cur_valid = false;
    const Track& tr = v.track;
    if (v.filtered || tr.empty() || t < tr.front().t_s || t > tr.back().t_s) continue;
    // Forward cursor instead of a binary search per vessel and frame; samples
    // are only ever inserted after it (Add rejects times already analysed).
    if (v.cursor >= tr.size()) v.cursor = tr.size() - 1;
    while (v.cursor + 1 < tr.size() && tr[v.cursor + 1].t_s <= t) ++v.cursor;
    const State& a = tr[v.cursor];
    if (a.t_s == t) {
      v.cur_valid = true;
      v.cur_pos = a.pos_m;
    } else if (a.t_s < t && v.cursor + 1 < tr.size() &&
               tr[v.cursor + 1].t_s - a.t_s <= tr.max_gap_s()) {
      const State& b = tr[v.cursor + 1];
      v.cur_valid = true;
      v.cur_pos =
          a.pos_m + (t - a.t_s) / (b.t_s - a.t_s) * (b.pos_m - a.pos_m);  // as Interpolate()
    }
  }

  // 1. Update active encounters; close the finished ones (sorted: deterministic).
  std::vector<std::uint64_t> done;
  for (auto& [key, ap] : active_) {
    Active& a = *ap;
    const Vessel& va = *vessels_[static_cast<std::size_t>(a.a)];
    const Vessel& vb = *vessels_[static_cast<std::size_t>(a.b)];
    if (!va.cur_valid || !vb.cur_valid) {
      done.push_back(key);
      continue;
    }
    const double r = (vb.cur_pos - va.cur_pos).norm();
    a.opening = r > a.last_r;
    a.last_r = r;
    if (r < a.min_r) {
      a.min_r = r;
      a.t_min = t;
    }
    if (a.opening && t > a.t_min && r > r_end) {
      done.push_back(key);
    } else if (a.role_a == Role::kNone && !a.opening) {
      // Alg. 3: keep tracking and evaluate subsequent rule entry.
      a.role_a = RoleAtDetection(va.track, vb.track, t, config_);
      if (a.role_a != Role::kNone) {
        a.t_entry = t;
        SetObligation(a.a, a.b, a.t_detect, a.role_a);
        SetObligation(a.b, a.a, a.t_detect, CounterpartRole(a.role_a));
      }
    }
  }
  std::sort(done.begin(), done.end());
  for (std::uint64_t key : done) {
    Active& a = *active_.at(key);
    const bool gap = !vessels_[static_cast<std::size_t>(a.a)]->cur_valid ||
                     !vessels_[static_cast<std::size_t>(a.b)]->cur_valid;
    if (gap)
      Close(key, a, prev_t, false, a.opening ? "data gap, past CPA" : "data gap");
    else
      Close(key, a, t, true, "opened");
    active_.erase(key);
  }

  // 2. New encounters: pairs within R_detect found through the grid.
  const double cell = r_detect;
  // Grid buffers are members: reused frame after frame without reallocating.
  auto& head = grid_head_;
  auto& next = grid_next_;
  auto& cx = grid_cx_;
  auto& cy = grid_cy_;
  head.clear();
  next.assign(vessels_.size(), -1);
  cx.resize(vessels_.size());
  cy.resize(vessels_.size());
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    const Vessel& v = *vessels_[i];
    if (!v.cur_valid) continue;
    cx[i] = static_cast<std::int64_t>(std::floor(v.cur_pos.x() / cell));
    cy[i] = static_cast<std::int64_t>(std::floor(v.cur_pos.y() / cell));
    auto [it, fresh] = head.try_emplace(CellKey(cx[i], cy[i]), static_cast<int>(i));
    if (!fresh) {
      next[i] = it->second;
      it->second = static_cast<int>(i);
    }
  }
  const double r2 = r_detect * r_detect;
  std::vector<std::pair<int, int>> fresh_pairs;
  auto consider = [&](int a, int b) {
    const int i = std::min(a, b), j = std::max(a, b);
    ++stats_.pair_checks;
    const Vessel& vi = *vessels_[static_cast<std::size_t>(i)];
    const Vessel& vj = *vessels_[static_cast<std::size_t>(j)];
    if ((vj.cur_pos - vi.cur_pos).squaredNorm() > r2) return;
    if (active_.count(PairKey(i, j))) return;
    fresh_pairs.emplace_back(i, j);
  };
  // Half stencil: every pair of neighbouring cells is visited once, from the
  // cell with the smaller (dx, dy) offset, so 4 lookups per occupied cell
  // instead of 9 per vessel.
  static constexpr std::int64_t kHalf[4][2] = {{1, -1}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& [key, first] : head) {
    const std::size_t f = static_cast<std::size_t>(first);
    for (int i = first; i >= 0; i = next[static_cast<std::size_t>(i)])
      for (int j = next[static_cast<std::size_t>(i)]; j >= 0; j = next[static_cast<std::size_t>(j)]) consider(i, j);
    for (const auto& d : kHalf) {
      auto it = head.find(CellKey(cx[f] + d[0], cy[f] + d[1]));
      if (it == head.end()) continue;
      for (int i = first; i >= 0; i = next[static_cast<std::size_t>(i)])
        for (int j = it->second; j >= 0; j = next[static_cast<std::size_t>(j)]) consider(i, j);
    }
  }
  std::sort(fresh_pairs.begin(), fresh_pairs.end());
  for (auto [i, j] : fresh_pairs) {
    Vessel& vi = *vessels_[static_cast<std::size_t>(i)];
    Vessel& vj = *vessels_[static_cast<std::size_t>(j)];
    double t_detect = t;
    if (vi.prev_valid && vj.prev_valid && std::isfinite(prev_t)) {
      // Solve |d0 + u (d1 - d0)| = R_detect for the first u in [0, 1].
      const Vec2 d0 = vj.prev_pos - vi.prev_pos, d1 = vj.cur_pos - vi.cur_pos, w = d1 - d0;
      const double qa = w.squaredNorm(), qb = 2.0 * d0.dot(w), qc = d0.squaredNorm() - r2;
      if (qc > 0.0 && qa > 1e-12) {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
          const double u = std::clamp((-qb - std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0);
          const double cand = prev_t + u * (t - prev_t);
          if (vi.track.At(cand) && vj.track.At(cand)) t_detect = cand;
        }
      }
    }
    const std::uint64_t key = PairKey(i, j);
    auto a = std::make_unique<Active>();
    a->a = i;
    a->b = j;
    a->meeting = ++meetings_[key];
    a->t_detect = t_detect;
    const double r = (vj.cur_pos - vi.cur_pos).norm();
    a->min_r = a->last_r = r;
    a->t_min = t;
    const Role ri = RoleAtDetection(vi.track, vj.track, t_detect, config_);
    a->role_a = ri;
    a->t_entry = t_detect;
    vi.obligations.push_back({j, t_detect, std::numeric_limits<double>::infinity(), ri});
    vj.obligations.push_back(
        {i, t_detect, std::numeric_limits<double>::infinity(), CounterpartRole(ri)});
    active_.emplace(key, std::move(a));
    ++stats_.encounters;
  }
}

void EncounterEngine::SetObligation(int v, int contact, double t_detect, Role role) {
  for (auto& ob : vessels_[static_cast<std::size_t>(v)]->obligations)
    if (ob.contact == contact && ob.t_detect == t_detect) ob.role = role;
}

std::string EncounterEngine::OtherObligation(int v, int contact, double t0, double t1) const {
  for (const auto& ob : vessels_[static_cast<std::size_t>(v)]->obligations) {
    if (ob.contact == contact) continue;
    if (!(IsGiveWay(ob.role) || ob.role == Role::kHeadOn)) continue;
    if (ob.t_detect < t1 && ob.t_end > t0) {
      return Sentence("%s duty to %s from t=%.0f s", RoleName(ob.role),
                      vessels_[static_cast<std::size_t>(ob.contact)]->track.info().id.c_str(),
                      ob.t_detect);
    }
  }
  return "";
}

void EncounterEngine::Close(std::uint64_t, Active& a, double t_end, bool complete,
                            const std::string& reason) {
  Vessel& va = *vessels_[static_cast<std::size_t>(a.a)];
  Vessel& vb = *vessels_[static_cast<std::size_t>(a.b)];
  for (auto& ob : va.obligations)
    if (ob.contact == a.b && ob.t_detect == a.t_detect) ob.t_end = t_end;
  for (auto& ob : vb.obligations)
    if (ob.contact == a.a && ob.t_detect == a.t_detect) ob.t_end = t_end;
  if (!(t_end > a.t_detect)) t_end = a.t_detect;
  EncounterWindow w{va.track.info().id,
                    vb.track.info().id,
                    a.meeting,
                    a.t_detect,
                    a.t_entry,
                    t_end,
                    complete || reason.find("past CPA") != std::string::npos,
                    reason};
  sink_(EvaluatePerspective(va.track, vb.track, w, OtherObligation(a.a, a.b, a.t_detect, t_end),
                            config_));
  std::swap(w.vessel_a, w.vessel_b);
  sink_(EvaluatePerspective(vb.track, va.track, w, OtherObligation(a.b, a.a, a.t_detect, t_end),
                            config_));
}

void EncounterEngine::Trim(double t) {
  std::vector<double> keep(vessels_.size(), t);
  for (const auto& [k, a] : active_) {
    keep[static_cast<std::size_t>(a->a)] =
        std::min(keep[static_cast<std::size_t>(a->a)], a->t_detect);
    keep[static_cast<std::size_t>(a->b)] =
        std::min(keep[static_cast<std::size_t>(a->b)], a->t_detect);
  }
  held_samples_ = 0;
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    Vessel& v = *vessels_[i];
    const std::size_t before = v.track.size();
    v.track.TrimBefore(keep[i]);
    const std::size_t removed = before - v.track.size();
    v.cursor = v.cursor > removed ? v.cursor - removed : 0;
    held_samples_ += v.track.size();
    std::erase_if(v.obligations, [&](const Vessel::Obligation& ob) { return ob.t_end < keep[i]; });
  }
}

std::vector<EncounterResult> EvaluateTracks(const std::vector<Track>& tracks,
                                            const EvalConfig& config) {
  std::vector<EncounterResult> out;
  EvalConfig c = config;
  // The engine re-buffers the samples with encounter.max_gap_s as the gap
  // limit; the input tracks' own limit is not used.
  EncounterEngine engine(c, [&](EncounterResult&& r) { out.push_back(std::move(r)); });
  for (const Track& tr : tracks)
    for (const State& s : tr.samples()) engine.Add(tr.info(), s);
  engine.Finish();
  return out;
}

}  // namespace roadtest::eval
