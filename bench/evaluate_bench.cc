// roadtest-bench: throughput and scaling of post-mission evaluation
// (docs/performance.md has the figures and the commands behind them).
//
//   BM_EndToEndCsv/R    TrackCsvReader -> EncounterEngine, the same loop as
//                       `roadtest evaluate` (evaluator/io/driver.h,
//                       StreamTrackCsv), on generated files of R rows (1000
//                       vessels, seed 1); items_per_second = rows/s.
//   BM_EngineScaling/N  engine only, N vessels at 0.04 vessels/km^2 for 600
//                       ticks fed from memory: time per run should grow about
//                       linearly with N (spatial grid, no all-pairs loop).
//   BM_FloorScaling/N   the same rows through the least work any engine that
//                       keeps raw tracks must do (store each sample, read every
//                       vessel and every pair in range each frame): how much of
//                       BM_EngineScaling's growth with N is the memory hierarchy.
//   BM_ParseCsv/R       TrackCsvReader alone; items_per_second = rows/s.
//   BM_WriteJson, BM_WriteCsv, BM_WriteText
//                       the report writers of `roadtest evaluate` (--json,
//                       --csv, the text) on the results of the 10^6-row file
//                       (7748 perspectives), into a stream that discards;
//                       bytes_per_second = report bytes/s.
//
// Generated inputs go to $ROADTEST_BENCH_DIR (default /tmp) as rt-1e6.csv and
// rt-1e7.csv, created once when missing (same bytes as
// `roadtest-gen-traffic --vessels 1000 --rows R --seed 1`).
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <span>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/traffic.h"
#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/io/driver.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"

namespace {

using roadtest::bench::TrafficGenerator;
using roadtest::bench::TrafficOptions;
using roadtest::bench::TrafficRow;
using roadtest::evaluator::EncounterEngine;
using roadtest::evaluator::EncounterResult;
using roadtest::evaluator::EvalConfig;
using roadtest::evaluator::State;
using roadtest::evaluator::Vec2;
using roadtest::evaluator::VesselInfo;

constexpr std::int64_t kFileVessels = 1000;
constexpr double kDensityPerKm2 = 0.04;
constexpr std::int64_t kScalingTicks = 600;

std::string RowsName(std::int64_t rows) {
  int exp = 0;
  std::int64_t r = rows;
  while (r >= 10 && r % 10 == 0) {
    r /= 10;
    ++exp;
  }
  return r == 1 ? "1e" + std::to_string(exp) : std::to_string(rows);
}

// Path of the generated file of `rows` rows, written (atomically) if missing.
std::string TrafficFile(std::int64_t rows) {
  const char* dir = std::getenv("ROADTEST_BENCH_DIR");
  std::string path =
      std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/rt-" + RowsName(rows) + ".csv";
  if (std::filesystem::exists(path)) return path;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error(tmp + ": cannot open for writing");
  const bool ok =
      roadtest::bench::WriteTrafficCsv({.vessels = kFileVessels, .rows = rows, .seed = 1}, f);
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(tmp + ": write error");
  }
  std::filesystem::rename(tmp, path);
  return path;
}

// "min" statistic over repetitions (the warm figure on a noisy machine).
double MinOf(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

struct RunCounts {
  std::size_t rows = 0, results = 0, peak_samples = 0;
  std::uint64_t pair_checks = 0;
};

// Exactly the streaming path of `roadtest evaluate` without -vv
// (evaluator/io/driver.h): no measured series kept.
RunCounts EvaluateCsv(const std::string& path, const EvalConfig& config) {
  roadtest::evaluator::EvaluationRun run;
  const auto st = roadtest::evaluator::io::StreamTrackCsv(path, config, &run, /*series=*/false);
  if (!st) throw std::runtime_error(path + ": out of order");
  return {st->rows, run.encounters.size(), st->peak_samples, st->pair_checks};
}

void BM_EndToEndCsv(benchmark::State& state) {
  const std::string path = TrafficFile(state.range(0));
  const EvalConfig config = roadtest::evaluator::Preset("ship");
  RunCounts c;
  for (auto _ : state) {
    c = EvaluateCsv(path, config);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(c.rows) * state.iterations());
  state.counters["results"] = static_cast<double>(c.results);
  state.counters["peak_samples"] = static_cast<double>(c.peak_samples);
}
// Like the CLI, each repetition starts from a cold track pool only in the
// first run of the process; "min" of three is the warm figure.
BENCHMARK(BM_EndToEndCsv)
    ->Arg(1'000'000)
    ->Arg(10'000'000)
    ->Iterations(1)
    ->Repetitions(3)
    ->ComputeStatistics("min", MinOf)
    ->Unit(benchmark::kSecond);

// In-memory traffic for the scaling case, generated once per vessel count.
struct Traffic {
  std::vector<VesselInfo> infos;
  std::vector<TrafficRow> rows;
};
const Traffic& ScalingTraffic(std::int64_t vessels) {
  static std::map<std::int64_t, Traffic> cache;
  auto [it, fresh] = cache.try_emplace(vessels);
  if (fresh) {
    TrafficGenerator gen(
        {.vessels = vessels, .rows = vessels * kScalingTicks, .density_per_km2 = kDensityPerKm2});
    for (std::int32_t i = 0; i < vessels; ++i)
      it->second.infos.push_back(VesselInfo{.id = gen.id(i)});
    it->second.rows.reserve(static_cast<std::size_t>(vessels * kScalingTicks));
    TrafficRow r;
    while (gen.Next(&r)) it->second.rows.push_back(r);
  }
  return it->second;
}

void BM_EngineScaling(benchmark::State& state) {
  const Traffic& traffic = ScalingTraffic(state.range(0));
  const EvalConfig config = roadtest::evaluator::Preset("ship");
  EncounterEngine::Stats stats;
  std::size_t results = 0;
  for (auto _ : state) {
    results = 0;
    EncounterEngine engine(
        config,
        [&](EncounterResult&& r) {
          benchmark::DoNotOptimize(r);
          ++results;
        },
        EncounterEngine::Options{.series = false, .time_ordered = true});
    // Handles, as the CLI's streaming loop uses them: no id lookup per row.
    std::vector<int> handles;
    for (const VesselInfo& info : traffic.infos) handles.push_back(engine.Handle(info));
    std::size_t n = 0;
    for (const TrafficRow& r : traffic.rows) {
      const State s{.t_s = static_cast<double>(r.t_s),
                    .pos_m = {r.x_m(), r.y_m()},
                    .heading_deg = r.heading_deg(),
                    .speed_mps = r.speed_mps()};
      const auto v = static_cast<std::size_t>(r.vessel);
      engine.Add(handles[v], traffic.infos[v], s);
      if ((++n & 1023) == 0) engine.AdvanceTo(s.t_s);
    }
    engine.Finish();
    stats = engine.stats();
  }
  const auto vessel_ticks = static_cast<double>(traffic.rows.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(traffic.rows.size()) * state.iterations());
  state.counters["vessels"] = static_cast<double>(state.range(0));
  state.counters["results"] = static_cast<double>(results);
  state.counters["pair_checks"] = static_cast<double>(stats.pair_checks);
  state.counters["peak_samples"] = static_cast<double>(stats.peak_samples);
  // Seconds per vessel-tick: flat when the cost is linear in the vessel count.
  state.counters["t_per_vessel_tick"] =
      benchmark::Counter(vessel_ticks * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// The doubling ladder of docs/performance.md (2000 to 16000 vessels) and the
// scaling cases' runs: one iteration per repetition, three repetitions. The
// first pays the page faults of fresh memory (the track pool keeps its memory
// for the process), the others run on warm memory; "min" is the warm cost.
// Run each size in its own process (docs/performance.md) so a smaller case
// does not warm the pool for a larger one.
void DoublingLadder(benchmark::internal::Benchmark* b) {
  b->Arg(2000)->Arg(4000)->Arg(8000)->Arg(16000);
  b->Iterations(1)->Repetitions(3)->ComputeStatistics("min", MinOf)->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_EngineScaling)->Arg(100)->Arg(1000)->Arg(10000)->Apply(DoublingLadder);

// Storage for BM_FloorScaling's tracks: every vessel's 600 samples in a row,
// kept for the process (like the engine's track pool, so that the warm
// repetitions pay no page faults) and advised MADV_HUGEPAGE like that pool.
std::span<State> FloorTracks(std::size_t samples) {
  static std::map<std::size_t, std::span<State>> cache;
  auto [it, fresh] = cache.try_emplace(samples);
  if (fresh) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t bytes = (samples * sizeof(State) + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, bytes);
    if (p == nullptr) throw std::runtime_error("BM_FloorScaling: out of memory");
    (void)::madvise(p, bytes, MADV_HUGEPAGE);  // best effort, as the track pool
    it->second = {static_cast<State*>(p), samples};
  }
  return it->second;
}

// A floor for BM_EngineScaling: the same rows through the least work that an
// engine keeping every vessel's raw samples (to score an encounter when it
// ends) and updating every vessel and every pair in range each frame must do.
// Per row it stores the 80-byte State in its vessel's track; per tick it reads
// every vessel's new position and the range of every pair within R_detect at
// t = 0 (2 per vessel at this density; the engine follows the pairs in range
// now). No grid, no roles, no trimming, no scoring. Its instructions per
// vessel-tick do not depend on N at all, so whatever its t_per_vessel_tick
// gains per doubling is what the memory hierarchy adds, not the algorithm.
void BM_FloorScaling(benchmark::State& state) {
  const Traffic& traffic = ScalingTraffic(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto ticks = static_cast<std::size_t>(kScalingTicks);
  std::vector<Vec2> pos(n, Vec2::Zero());
  for (const TrafficRow& r : traffic.rows) {
    if (r.t_s != 0) break;
    pos[static_cast<std::size_t>(r.vessel)] = {r.x_m(), r.y_m()};
  }
  const double r_detect = roadtest::evaluator::Preset("ship").ranges_m.detect;
  struct Pair {
    std::uint32_t a, b;
    double min_r, last_r;
  };
  std::vector<Pair> pairs;
  for (std::uint32_t a = 0; a < n; ++a)  // setup only: all pairs once
    for (std::uint32_t b = a + 1; b < n; ++b)
      if ((pos[b] - pos[a]).norm() <= r_detect)
        pairs.push_back({a, b, std::numeric_limits<double>::infinity(), 0.0});
  const std::span<State> tracks = FloorTracks(n * ticks);
  double closest = 0.0;
  for (auto _ : state) {
    std::int64_t tick = 0;
    auto frame = [&](std::size_t t) {
      for (std::size_t i = 0; i < n; ++i) pos[i] = tracks[i * ticks + t].pos_m;
      for (Pair& p : pairs) {
        const double r = (pos[p.b] - pos[p.a]).norm();
        p.last_r = r;
        p.min_r = std::min(p.min_r, r);
      }
    };
    for (const TrafficRow& r : traffic.rows) {
      if (r.t_s != tick) {
        frame(static_cast<std::size_t>(tick));
        tick = r.t_s;
      }
      tracks[static_cast<std::size_t>(r.vessel) * ticks + static_cast<std::size_t>(r.t_s)] =
          State{.t_s = static_cast<double>(r.t_s),
                .pos_m = {r.x_m(), r.y_m()},
                .heading_deg = r.heading_deg(),
                .speed_mps = r.speed_mps()};
    }
    frame(static_cast<std::size_t>(tick));
    closest = pairs.empty() ? 0.0 : pairs.front().min_r;
    benchmark::DoNotOptimize(closest);
  }
  state.counters["vessels"] = static_cast<double>(n);
  state.counters["pairs"] = static_cast<double>(pairs.size());
  state.counters["t_per_vessel_tick"] = benchmark::Counter(
      static_cast<double>(traffic.rows.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FloorScaling)->Arg(1000)->Apply(DoublingLadder);

void BM_ParseCsv(benchmark::State& state) {
  const std::string path = TrafficFile(state.range(0));
  std::size_t rows = 0;
  for (auto _ : state) {
    roadtest::evaluator::io::TrackCsvReader reader(path);
    roadtest::evaluator::io::Row row;
    rows = 0;
    while (reader.Next(&row)) {
      benchmark::DoNotOptimize(row.state);
      ++rows;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(rows) * state.iterations());
}
BENCHMARK(BM_ParseCsv)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// A stream buffer that counts and discards: the writers' own cost, no disk.
class CountingBuf : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    ++bytes;
    return traits_type::not_eof(c);
  }
};

// The sorted results of the 10^6-row file, as `roadtest evaluate` reports them.
const roadtest::evaluator::EvaluationRun& ReportRun() {
  static const roadtest::evaluator::EvaluationRun run = [] {
    roadtest::evaluator::EvaluationRun r;
    r.config = roadtest::evaluator::Preset("ship");
    const std::string path = TrafficFile(1'000'000);
    r.inputs.push_back({path, "csv"});
    if (!roadtest::evaluator::io::StreamTrackCsv(path, r.config, &r, /*series=*/false))
      throw std::runtime_error(path + ": out of order");
    roadtest::evaluator::SortEncounters(&r.encounters);
    return r;
  }();
  return run;
}

template <class Write>
void BenchWriter(benchmark::State& state, Write write) {
  const auto& run = ReportRun();
  std::size_t bytes = 0;
  for (auto _ : state) {
    CountingBuf buf;
    std::ostream out(&buf);
    write(run, out);
    bytes = buf.bytes;
    benchmark::DoNotOptimize(bytes);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["perspectives"] = static_cast<double>(run.encounters.size());
}

void BM_WriteJson(benchmark::State& state) {
  BenchWriter(state,
              [](const auto& run, std::ostream& out) { roadtest::evaluator::WriteJson(run, out); });
}
BENCHMARK(BM_WriteJson)->Unit(benchmark::kMillisecond);

void BM_WriteCsv(benchmark::State& state) {
  BenchWriter(state,
              [](const auto& run, std::ostream& out) { roadtest::evaluator::WriteCsv(run, out); });
}
BENCHMARK(BM_WriteCsv)->Unit(benchmark::kMillisecond);

void BM_WriteText(benchmark::State& state) {
  BenchWriter(state, [](const auto& run, std::ostream& out) {
    roadtest::evaluator::WriteText(run, 0, out);
  });
}
BENCHMARK(BM_WriteText)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
