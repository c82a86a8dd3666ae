#include "evaluator/live_feed.h"

#include <algorithm>
#include <limits>

namespace roadtest::evaluator {
namespace {
// std::push_heap keeps the largest first: "later" is the larger.
bool Later(const auto& x, const auto& y) {
  return x.t_s != y.t_s ? x.t_s > y.t_s : x.order > y.order;
}
}  // namespace

LiveFeed::LiveFeed(EncounterEngine* engine, double window_s)
    : engine_(engine),
      window_s_(std::max(0.0, window_s)),
      released_until_s_(-std::numeric_limits<double>::infinity()) {}

void LiveFeed::Offer(const VesselInfo& info, const State& s, VesselKind kind) {
  const int h = engine_->Handle(info);
  const auto i = static_cast<std::size_t>(h);
  if (i >= infos_.size()) {
    infos_.resize(i + 1);
    latest_t_s_.resize(i + 1, -std::numeric_limits<double>::infinity());
  }
  infos_[i] = info;
  if (s.t_s == latest_t_s_[i]) return;  // a repeat of the latest report
  // (An older report is new when frames come out of order: it is held like
  // any other, and the engine sorts it in or drops it as a duplicate.)
  latest_t_s_[i] = std::max(latest_t_s_[i], s.t_s);
  if (s.t_s < released_until_s_) {  // later than the window allows
    ++late_;
    return;
  }
  held_.push_back({s.t_s, arrivals_++, h, s, kind});
  std::push_heap(held_.begin(), held_.end(), Later<Held, Held>);
}

void LiveFeed::Release(double up_to_t_s, bool all) {
  while (!held_.empty() && (all || held_.front().t_s <= up_to_t_s)) {
    std::pop_heap(held_.begin(), held_.end(), Later<Held, Held>);
    const Held r = held_.back();
    held_.pop_back();
    engine_->Add(r.handle, infos_[static_cast<std::size_t>(r.handle)], r.s, r.kind);
  }
}

void LiveFeed::FrameDone(double frame_t_s) {
  const double cut = frame_t_s - window_s_;
  if (!(cut > released_until_s_)) return;
  Release(cut, false);
  released_until_s_ = cut;
  engine_->AdvanceTo(cut);
}

void LiveFeed::Finish() {
  Release(0.0, true);
  engine_->Finish();
}

}  // namespace roadtest::evaluator
