// Writes scenarios/data/canonical-encounters.csv, the small bundled track log
// that scripts/demo evaluates: five pairs, far enough apart not to interact,
// each a canonical encounter, some handled well and some badly.
//   build/bin/roadtest-make-canonical-log > scenarios/data/canonical-encounters.csv
#include <cstdio>
#include <vector>

#include "tests/eval/synthetic.h"

using roadtest::evaluator::testing::Script;
using roadtest::evaluator::testing::Simulate;

int main() {
  const double kSpacing = 40000.0;  // metres between pairs: > 2 x R_detect
  std::vector<Script> s;
  // 1. Head-on, both turn 40 deg to starboard right after detection.
  s.push_back({.id = "headon-a", .heading_deg = 0, .speed_mps = 6, .orders = {{210, 40.0, {}}}});
  s.push_back({.id = "headon-b",
               .y_m = 8000,
               .heading_deg = 180,
               .speed_mps = 6,
               .orders = {{210, 220.0, {}}}});
  // 2. Crossing: give-way turns 60 deg to starboard early and passes astern.
  s.push_back({.id = "cross-giveway",
               .x_m = kSpacing,
               .heading_deg = 0,
               .speed_mps = 6,
               .orders = {{350, 60.0, {}}}});
  s.push_back({.id = "cross-standon",
               .x_m = kSpacing + 6000,
               .y_m = 6000,
               .heading_deg = 270,
               .speed_mps = 6});
  // 3. Overtaking: the faster vessel alters 40 deg to starboard, then resumes.
  s.push_back({.id = "overtaker",
               .x_m = 2 * kSpacing,
               .heading_deg = 0,
               .speed_mps = 9,
               .orders = {{370, 40.0, {}}, {1400, 0.0, {}}}});
  s.push_back(
      {.id = "overtaken", .x_m = 2 * kSpacing, .y_m = 7000, .heading_deg = 0, .speed_mps = 5});
  // 4. Crossing handled badly: a small (12 deg) late turn by the give-way vessel.
  s.push_back({.id = "late-giveway",
               .x_m = 3 * kSpacing,
               .heading_deg = 0,
               .speed_mps = 6,
               .orders = {{700, 12.0, {}}}});
  s.push_back({.id = "late-standon",
               .x_m = 3 * kSpacing + 6000,
               .y_m = 6000,
               .heading_deg = 270,
               .speed_mps = 6});
  // 5. Overtaken vessel that does not stand on: turns 15 deg at t = 600 s.
  s.push_back({.id = "fast-overtaker",
               .x_m = 4 * kSpacing,
               .heading_deg = 0,
               .speed_mps = 9,
               .orders = {{370, 40.0, {}}}});
  s.push_back({.id = "turning-standon",
               .x_m = 4 * kSpacing,
               .y_m = 7000,
               .heading_deg = 0,
               .speed_mps = 5,
               .orders = {{600, 15.0, {}}}});

  std::vector<roadtest::evaluator::Track> tracks;
  for (const auto& sc : s) tracks.push_back(Simulate(sc, 2500, 5.0));
  std::printf("time,id,x,y,heading,speed\n");
  for (std::size_t k = 0; k < tracks[0].size(); ++k)
    for (const auto& t : tracks)
      std::printf("%.1f,%s,%.2f,%.2f,%.2f,%.3f\n", t[k].t_s, t.info().id.c_str(), t[k].pos_m.x(),
                  t[k].pos_m.y(), t[k].heading_deg, t[k].speed_mps);
}
