// Unit tests of Track's chunked storage (track.h): samples live in chunks of
// 64 from a process-wide pool, so every operation that moves samples between
// chunks or hands chunks back is exercised across chunk boundaries: read-back
// (operator[], iterator, samples()), deep copy, move, TrimBefore, InsertSorted
// into the middle, chunk reuse by many tracks, read-only views (View), and
// TrackCursor == Track::At.
// Every expectation is computed by hand; the arithmetic is in the comment.
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "evaluator/track.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

// The sample a test track holds at time t: every field is a function of t, so
// a sample read back from any slot can be checked against its own time.
State Sample(double t_s) {
  return testing::At(t_s, 3.0 * t_s, -0.5 * t_s, std::fmod(7.0 * t_s, 360.0), 1.0 + t_s / 64.0);
}

// A track with samples at t = t0, t0 + dt, ... (n samples).
Track MakeTrack(std::size_t n, double dt_s = 10.0, double t0_s = 0.0, double max_gap_s = 60.0) {
  Track tr(VesselInfo{.id = "v"}, max_gap_s);
  for (std::size_t k = 0; k < n; ++k) tr.Append(Sample(t0_s + dt_s * static_cast<double>(k)));
  return tr;
}

void ExpectSameState(const State& got, const State& want) {
  EXPECT_EQ(got.t_s, want.t_s);
  EXPECT_EQ(got.pos_m.x(), want.pos_m.x());
  EXPECT_EQ(got.pos_m.y(), want.pos_m.y());
  EXPECT_EQ(got.heading_deg, want.heading_deg);
  EXPECT_EQ(got.speed_mps, want.speed_mps);
  ASSERT_EQ(got.cog_deg.has_value(), want.cog_deg.has_value());
  if (got.cog_deg) {
    EXPECT_EQ(*got.cog_deg, *want.cog_deg);
  }
  ASSERT_EQ(got.sog_mps.has_value(), want.sog_mps.has_value());
  if (got.sog_mps) {
    EXPECT_EQ(*got.sog_mps, *want.sog_mps);
  }
}

// Sample i of `tr` is Sample(t0 + dt * i) for every i, and there are n of them.
void ExpectSamples(const Track& tr, std::size_t n, double dt_s = 10.0, double t0_s = 0.0) {
  ASSERT_EQ(tr.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE("i = " + std::to_string(i));
    ExpectSameState(tr[i], Sample(t0_s + dt_s * static_cast<double>(i)));
  }
}

TEST(TrackStorage, ReadsBackThroughIndexIteratorAndSamplesAcrossChunks) {
  // Confirms 200 samples (chunks of 64: 64 + 64 + 64 + 8) read back unchanged by every accessor.
  const Track tr = MakeTrack(200);
  ExpectSamples(tr, 200);
  // Chunk edges: indices 63 | 64 and 127 | 128 and 191 | 192; t = 10 i.
  EXPECT_EQ(tr[63].t_s, 630.0);
  EXPECT_EQ(tr[64].t_s, 640.0);
  EXPECT_EQ(tr[127].t_s, 1270.0);
  EXPECT_EQ(tr[128].t_s, 1280.0);
  EXPECT_EQ(tr[192].pos_m.x(), 5760.0);  // 3 * 1920
  EXPECT_EQ(tr.front().t_s, 0.0);
  EXPECT_EQ(tr.back().t_s, 1990.0);  // 10 * 199

  std::size_t i = 0;
  for (auto it = tr.begin(); it != tr.end(); ++it, ++i) {
    EXPECT_EQ(it->t_s, 10.0 * static_cast<double>(i));
    EXPECT_EQ((*it).pos_m.y(), -5.0 * static_cast<double>(i));  // -0.5 * 10 i
  }
  EXPECT_EQ(i, 200u);
  EXPECT_EQ(std::distance(tr.begin(), tr.end()), 200);

  i = 0;
  for (const State& s : tr.samples()) {
    EXPECT_EQ(s.t_s, tr[i].t_s);
    EXPECT_EQ(&s, &tr[i]);  // the iterator hands out the stored sample, not a copy
    ++i;
  }
  EXPECT_EQ(i, 200u);

  // Post-increment returns the old position.
  auto it = tr.begin();
  const auto old = it++;
  EXPECT_EQ(old->t_s, 0.0);
  EXPECT_EQ(it->t_s, 10.0);
}

TEST(TrackStorage, SamplesInIsTheHalfOpenTimeWindow) {
  // Samples at t = 0, 10, 20, 30 (indices 0-3); the range holds after < t <= up_to.
  Track t({.id = "w"}, 60.0);
  for (double ts : {0.0, 10.0, 20.0, 30.0}) t.Append(State{.t_s = ts});
  auto range = [&](double a, double b) {
    const Track::Range r = t.SamplesIn(a, b);
    return std::pair<std::size_t, std::size_t>{r.first, r.end};
  };
  EXPECT_EQ(range(10.0, 30.0), (std::pair<std::size_t, std::size_t>{2, 4}));  // 20, 30
  EXPECT_EQ(range(5.0, 25.0), (std::pair<std::size_t, std::size_t>{1, 3}));   // 10, 20
  EXPECT_EQ(range(-5.0, 0.0), (std::pair<std::size_t, std::size_t>{0, 1}));   // 0
  EXPECT_EQ(range(30.0, 99.0), (std::pair<std::size_t, std::size_t>{4, 4}));  // none after 30
  EXPECT_EQ(t.SamplesIn(25.0, 5.0).size(), 0u);                               // reversed window
  EXPECT_EQ(Track().SamplesIn(0.0, 10.0).size(), 0u);                         // empty track
}

TEST(TrackStorage, EmptyTrackHasNoSamples) {
  // Confirms an empty track iterates over nothing and has no value anywhere.
  const Track tr;
  EXPECT_TRUE(tr.empty());
  EXPECT_EQ(tr.size(), 0u);
  EXPECT_TRUE(tr.begin() == tr.end());
  EXPECT_FALSE(tr.At(0.0).has_value());
  EXPECT_FALSE(tr.IndexAtOrBefore(0.0).has_value());
}

TEST(TrackStorage, CopyIsDeep) {
  // Confirms a copy owns its own chunks: changing it leaves the original, and vice versa.
  Track original = MakeTrack(200);
  original.mutable_info().name = "orig";

  Track copy(original);
  ExpectSamples(copy, 200);
  EXPECT_EQ(copy.info().id, "v");
  EXPECT_EQ(copy.info().name, "orig");
  EXPECT_EQ(copy.max_gap_s(), 60.0);
  EXPECT_NE(&copy[100], &original[100]);

  // Inserting t = 645 shifts every later sample of the copy one slot up, through
  // the chunk holding index 64..127 and beyond; the original must not move.
  ASSERT_TRUE(copy.InsertSorted(Sample(645.0)));
  copy.Append(Sample(5000.0));
  copy.TrimBefore(1000.0);
  copy.mutable_info().name = "copy";
  ExpectSamples(original, 200);
  EXPECT_EQ(original.info().name, "orig");
  // Copy: 202 samples, TrimBefore(1000) keeps t = 1000 (index 101 after the insert):
  // 202 - 101 = 101 samples, 1000 .. 1990 and 5000.
  ASSERT_EQ(copy.size(), 101u);
  EXPECT_EQ(copy.front().t_s, 1000.0);
  EXPECT_EQ(copy.back().t_s, 5000.0);

  // Copy assignment over a non-empty track, then change the source.
  Track assigned = MakeTrack(70, 1.0, 100000.0);
  assigned = original;
  ExpectSamples(assigned, 200);
  original.TrimBefore(1500.0);
  ASSERT_TRUE(original.InsertSorted(Sample(1505.0)));
  ExpectSamples(assigned, 200);

  // Self-assignment keeps the samples (through a reference: no -Wself-assign-overloaded).
  Track& alias = assigned;
  assigned = alias;
  ExpectSamples(assigned, 200);
}

TEST(TrackStorage, CopyOfATrimmedTrackStartsAtItsFirstSample) {
  // Confirms copying a track whose first sample sits mid-chunk copies just the live samples.
  Track tr = MakeTrack(200);
  tr.TrimBefore(705.0);  // keeps t = 700 (index 70): 200 - 70 = 130 samples, 700 .. 1990
  const Track copy(tr);
  ExpectSamples(copy, 130, 10.0, 700.0);
  // Appending to the copy after a full chunk boundary: 130 + 70 = 200 samples, 700 .. 2690.
  Track grown(copy);
  for (int k = 0; k < 70; ++k) grown.Append(Sample(2000.0 + 10.0 * k));
  ExpectSamples(grown, 200, 10.0, 700.0);
  ExpectSamples(copy, 130, 10.0, 700.0);
}

TEST(TrackStorage, MovedFromTrackIsEmptyAndUsable) {
  // Confirms move construction and assignment transfer the samples and leave an empty source.
  Track source = MakeTrack(200);
  Track moved(std::move(source));
  ExpectSamples(moved, 200);
  EXPECT_TRUE(source.empty());  // NOLINT(bugprone-use-after-move): the moved-from state is tested
  EXPECT_EQ(source.size(), 0u);
  EXPECT_TRUE(source.begin() == source.end());
  EXPECT_FALSE(source.At(0.0).has_value());
  // Usable again: 100 new samples at t = 0, 5, ..., 495 cross the first chunk boundary.
  for (int k = 0; k < 100; ++k) source.Append(Sample(5.0 * k));
  ExpectSamples(source, 100, 5.0);
  EXPECT_TRUE(source.InsertSorted(Sample(2.5)));  // t = 2.5 between 0 and 5
  EXPECT_EQ(source.size(), 101u);
  EXPECT_EQ(source[1].t_s, 2.5);

  // Move assignment over a non-empty track (its own chunks go back to the pool).
  Track target = MakeTrack(150, 1.0, 7000.0);
  target = std::move(moved);
  ExpectSamples(target, 200);
  EXPECT_TRUE(moved.empty());  // NOLINT(bugprone-use-after-move)
  for (int k = 0; k < 65; ++k) moved.Append(Sample(k));
  ExpectSamples(moved, 65, 1.0);
  ExpectSamples(target, 200);  // the refilled source does not share chunks with the target

  // Move of a trimmed track keeps its mid-chunk start.
  target.TrimBefore(1234.0);  // keeps t = 1230 (index 123): 200 - 123 = 77 samples
  const Track trimmed(std::move(target));
  ExpectSamples(trimmed, 77, 10.0, 1230.0);
}

TEST(TrackStorage, ViewSharesTheSamplesAndIgnoresLaterAppends) {
  // Confirms a View reads the source's own samples (same addresses, no copy),
  // keeps its size while the source appends past it, survives being moved and
  // destroyed without handing the source's chunks back, and that a copy of a
  // view is an ordinary track of its own.
  Track source = MakeTrack(130);  // t = 0 .. 1290: chunks 0..63, 64..127, 128..129
  source.TrimBefore(655.0);       // keeps t = 650 (index 65): 130 - 65 = 65 samples, mid-chunk
  {
    Track view = source.View();
    EXPECT_TRUE(view.is_view());
    EXPECT_FALSE(source.is_view());
    ExpectSamples(view, 65, 10.0, 650.0);
    EXPECT_EQ(&view[0], &source[0]);
    EXPECT_EQ(&view[64], &source[64]);
    // 70 appends fill the last chunk (slots 2..63) and start a new one: the
    // view still ends at t = 1290, the source at 1290 + 70 * 10 = 1990.
    for (int k = 1; k <= 70; ++k) source.Append(Sample(1290.0 + 10.0 * k));
    ExpectSamples(view, 65, 10.0, 650.0);
    EXPECT_FALSE(view.At(1295.0).has_value());  // past the view's last sample
    EXPECT_TRUE(source.At(1295.0).has_value());
    ASSERT_EQ(source.size(), 135u);
    Track moved(std::move(view));
    EXPECT_TRUE(moved.is_view());
    ExpectSamples(moved, 65, 10.0, 650.0);
    const Track copy(moved);  // NOLINT(performance-unnecessary-copy-initialization): the subject
    EXPECT_FALSE(copy.is_view());
    EXPECT_NE(&copy[0], &source[0]);
    ExpectSamples(copy, 65, 10.0, 650.0);
  }
  // The views are gone; the source's chunks were not handed back: other
  // tracks drawing from the pool now do not overwrite them.
  std::vector<Track> others(8);
  for (Track& t : others) t = MakeTrack(200, 1.0, 1e6);
  ExpectSamples(source, 135, 10.0, 650.0);
}

TEST(TrackStorage, RetiredStorageKeepsAnEarlierViewValidUntilReleased) {
  // Confirms TrimBefore(t, &retired) drops the samples from the track as
  // TrimBefore(t) does, but keeps the dropped chunks out of the pool while
  // `retired` lives: a view made before the trim still reads its samples
  // after other tracks have drawn many chunks from the pool. (The pool hands
  // out the chunk returned last first, so a trim that returned them at once
  // would have them overwritten by the first of the other tracks.)
  Track source = MakeTrack(200);  // t = 0 .. 1990: chunks 0..63, 64..127, 128..191, 192..199
  const Track view = source.View();
  const State* const chunk0 = &view[0];  // the two chunks the trim drops
  const State* const chunk1 = &view[64];
  Track::Retired retired;
  EXPECT_TRUE(retired.empty());
  // t = 1285 keeps t = 1280 (index 128): 128 samples and two whole chunks dropped.
  source.TrimBefore(1285.0, &retired);
  EXPECT_FALSE(retired.empty());
  ExpectSamples(source, 72, 10.0, 1280.0);
  {
    std::vector<Track> others(8);
    for (Track& t : others) t = MakeTrack(200, 1.0, 1e6);  // 8 x 4 chunks drawn
    ExpectSamples(view, 200, 10.0, 0.0);
  }
  // Moved, the retired storage still stays out of the pool.
  Track::Retired moved = std::move(retired);
  EXPECT_TRUE(retired.empty());  // NOLINT(bugprone-use-after-move): the moved-from state
  {
    std::vector<Track> others(8);
    for (Track& t : others) t = MakeTrack(200, 1.0, 2e6);
    ExpectSamples(view, 200, 10.0, 0.0);
  }
  // Move-assigned as well.
  Track::Retired assigned;
  assigned = std::move(moved);
  EXPECT_TRUE(moved.empty());  // NOLINT(bugprone-use-after-move): the moved-from state
  EXPECT_EQ(assigned.chunks(), 2u);
  assigned.Release();
  EXPECT_TRUE(assigned.empty());
  // Released, the two chunks are back on top of the pool: the next two
  // chunk-sized tracks get them (the second chunk, put back last, first),
  // and the source, which no longer holds them, is intact.
  const Track a = MakeTrack(64, 1.0, 3e6), b = MakeTrack(64, 1.0, 4e6);
  EXPECT_EQ(&a[0], chunk1);
  EXPECT_EQ(&b[0], chunk0);
  ExpectSamples(source, 72, 10.0, 1280.0);
  ExpectSamples(a, 64, 1.0, 3e6);
  ExpectSamples(b, 64, 1.0, 4e6);
}

TEST(TrackStorage, PrefaultAheadServesTracksFromPreparedStorage) {
  // Confirms tracks fill and refill correctly while a PrefaultAhead is held,
  // that its helper prepares slabs (Track::storage_stats) while any holder
  // lives, nested ones included, and none once the last is gone. One fill is
  // 3 x 100 000 samples of 72 bytes = 21.6 MB, 2.6 slabs of 8 MiB; the fills
  // stay alive, so each needs fresh slabs once the free chunks left by
  // earlier tests (at most a few slabs' worth) are used up.
  auto fill = [](double t0_s) {
    std::vector<Track> tracks(3);
    for (std::size_t k = 0; k < 100000; ++k)
      for (Track& t : tracks) t.Append(Sample(t0_s + static_cast<double>(k)));
    return tracks;
  };
  // ExpectSamples without a trace per sample (1.1 M samples are checked).
  auto expect = [](const std::vector<Track>& tracks, std::size_t n, double t0_s) {
    for (const Track& t : tracks) {
      ASSERT_EQ(t.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        const State want = Sample(t0_s + static_cast<double>(i));
        if (t[i].t_s != want.t_s || t[i].pos_m != want.pos_m ||
            t[i].heading_deg != want.heading_deg)
          FAIL() << "sample " << i << " of a track from t0 = " << t0_s << ": t = " << t[i].t_s;
      }
    }
  };
  std::vector<Track> first, second, third, fourth;
  const Track::StorageStats s0 = Track::storage_stats();
  {
    const Track::PrefaultAhead outer;
    first = fill(0.0);
    {
      const Track::PrefaultAhead inner;  // nested: one helper serves both
      second = fill(1e6);
    }
    const Track::StorageStats s1 = Track::storage_stats();
    EXPECT_GT(s1.prefaulted, s0.prefaulted);
    // The inner holder is gone; the outer one still holds the helper.
    third = fill(2e6);
    const Track::StorageStats s2 = Track::storage_stats();
    EXPECT_GT(s2.slabs, s1.slabs);
    EXPECT_GT(s2.prefaulted, s1.prefaulted);
    for (Track& t : first) t.TrimBefore(50000.0);  // keeps t = 50000: 50 000 samples left
  }
  const Track::StorageStats s3 = Track::storage_stats();
  fourth = fill(3e6);  // no helper: the pool maps what it needs itself
  EXPECT_EQ(Track::storage_stats().prefaulted, s3.prefaulted);
  expect(first, 50000, 50000.0);
  expect(second, 100000, 1e6);
  expect(third, 100000, 2e6);
  expect(fourth, 100000, 3e6);
  {
    const Track::PrefaultAhead again;  // a new helper after the last one stopped
    const std::vector<Track> fifth = fill(4e6);
    expect(fifth, 100000, 4e6);
  }
}

TEST(TrackStorage, TrimBeforeAcrossChunkBoundaries) {
  // Confirms TrimBefore drops whole chunks, keeps the last sample at or before t,
  // and leaves At() unchanged at every later time.
  const Track reference = MakeTrack(200);  // t = 0, 10, ..., 1990
  Track tr = reference;

  // Mid-chunk, inside the second chunk: t = 655 -> keep t = 650 (index 65);
  // 65 dropped (one whole chunk handed back), 200 - 65 = 135 left.
  tr.TrimBefore(655.0);
  ExpectSamples(tr, 135, 10.0, 650.0);
  for (double t = 650.0; t <= 2000.0; t += 2.5) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const auto want = reference.At(t);
    const auto got = tr.At(t);
    ASSERT_EQ(got.has_value(), want.has_value());
    if (want) ExpectSameState(*got, *want);
  }
  EXPECT_FALSE(tr.At(649.0).has_value());  // before the kept first sample
  EXPECT_EQ(tr.IndexAtOrBefore(655.0).value(), 0u);

  // Lands exactly on a chunk start: t = 1280 is original index 128, now 128 - 65 = 63;
  // 200 - 128 = 72 left, starting at 1280.
  tr.TrimBefore(1280.0);
  ExpectSamples(tr, 72, 10.0, 1280.0);
  ASSERT_TRUE(tr.At(1285.0).has_value());
  ExpectSameState(*tr.At(1285.0), *reference.At(1285.0));

  // Trimming again at the first sample, or before it, changes nothing.
  tr.TrimBefore(1280.0);
  tr.TrimBefore(0.0);
  ExpectSamples(tr, 72, 10.0, 1280.0);

  // Appending after trims refills the last chunk and opens new ones:
  // 72 + 130 = 202 samples, 1280 .. 1280 + 10 * 201 = 3290.
  for (int k = 0; k < 130; ++k) tr.Append(Sample(2000.0 + 10.0 * k));
  ExpectSamples(tr, 202, 10.0, 1280.0);

  // Beyond the end: only the last sample stays, and the track keeps working.
  tr.TrimBefore(1e9);
  ExpectSamples(tr, 1, 10.0, 3290.0);
  for (int k = 1; k < 100; ++k) tr.Append(Sample(3290.0 + 10.0 * k));
  ExpectSamples(tr, 100, 10.0, 3290.0);
}

TEST(TrackStorage, ChunkSlotTellsWhereTheNextSampleIsAdjacent) {
  // Confirms &tr[i] + 1 == &tr[i + 1] wherever ChunkSlot(i) < 63 (chunks of 64),
  // and that a sample keeps its address and its slot through TrimBefore and
  // InsertSorted (what EncounterEngine's frame cursor relies on).
  ASSERT_EQ(Track::kSamplesPerChunk, 64u);
  Track tr = MakeTrack(200);  // t = 0, 10, ..., 1990: slots 0..63, 0..63, 0..63, 0..7
  auto check_adjacency = [&tr]() {
    for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
      SCOPED_TRACE("i = " + std::to_string(i));
      // (At slot 63 the next chunk may happen to follow in memory too.)
      if (tr.ChunkSlot(i) != 63) {
        EXPECT_EQ(&tr[i] + 1, &tr[i + 1]);
      }
      EXPECT_EQ(tr.ChunkSlot(i + 1), (tr.ChunkSlot(i) + 1) % 64);
    }
  };
  EXPECT_EQ(tr.ChunkSlot(0), 0u);
  EXPECT_EQ(tr.ChunkSlot(63), 63u);
  EXPECT_EQ(tr.ChunkSlot(64), 0u);
  EXPECT_EQ(tr.ChunkSlot(199), 199u - 3 * 64);  // 7
  check_adjacency();

  // The sample at t = 700 (index 70, slot 70 - 64 = 6) before and after a trim at
  // 655 (keeps index 65 on: 700 becomes index 5).
  const State* at700 = &tr[70];
  tr.TrimBefore(655.0);
  EXPECT_EQ(&tr[5], at700);
  EXPECT_EQ(tr[5].t_s, 700.0);
  EXPECT_EQ(tr.ChunkSlot(5), 6u);
  check_adjacency();

  // InsertSorted shifts the later samples by one slot, but index 5 keeps its
  // address (now holding t = 695) and its slot.
  ASSERT_TRUE(tr.InsertSorted(Sample(695.0)));
  EXPECT_EQ(&tr[5], at700);
  EXPECT_EQ(tr[5].t_s, 695.0);
  EXPECT_EQ(tr[6].t_s, 700.0);
  EXPECT_EQ(tr.ChunkSlot(5), 6u);
  check_adjacency();
}

TEST(TrackStorage, InsertSortedIntoTheMiddleAcrossAChunkBoundary) {
  // Confirms a middle insert shifts the later samples across chunks in order and a duplicate
  // time is rejected without changing anything.
  // 128 samples at t = 0, 2, ..., 254: exactly two full chunks.
  Track tr = MakeTrack(128, 2.0);
  // t = 125 belongs between 124 (index 62) and 126 (index 63): it goes to index 63 and the
  // samples 63..127 move one slot up, 63 -> 64 across the chunk boundary, 127 -> 128 into a
  // new third chunk.
  ASSERT_TRUE(tr.InsertSorted(Sample(125.0)));
  ASSERT_EQ(tr.size(), 129u);
  ExpectSameState(tr[62], Sample(124.0));
  ExpectSameState(tr[63], Sample(125.0));
  ExpectSameState(tr[64], Sample(126.0));
  ExpectSameState(tr[128], Sample(254.0));
  // At the very front (index 0) and right before the last sample.
  ASSERT_TRUE(tr.InsertSorted(Sample(-1.0)));
  ASSERT_TRUE(tr.InsertSorted(Sample(253.0)));
  ASSERT_EQ(tr.size(), 131u);
  EXPECT_EQ(tr[0].t_s, -1.0);
  EXPECT_EQ(tr[129].t_s, 253.0);
  EXPECT_EQ(tr[130].t_s, 254.0);

  // Every sample is still the one for its time, in strictly increasing order.
  for (std::size_t i = 0; i < tr.size(); ++i) {
    SCOPED_TRACE("i = " + std::to_string(i));
    ExpectSameState(tr[i], Sample(tr[i].t_s));
    if (i > 0) {
      EXPECT_LT(tr[i - 1].t_s, tr[i].t_s);
    }
  }

  // Duplicates of a middle sample (126), an inserted one (125, now the first sample of the
  // second chunk) and the last one (254): rejected, nothing moves.
  State dup = Sample(126.0);
  dup.pos_m = Vec2(999.0, 999.0);
  EXPECT_FALSE(tr.InsertSorted(dup));
  dup.t_s = 125.0;
  EXPECT_FALSE(tr.InsertSorted(dup));
  dup.t_s = 254.0;
  EXPECT_FALSE(tr.InsertSorted(dup));
  ASSERT_EQ(tr.size(), 131u);
  // -1, 0, 2, ..., 124 (63 samples: index 1..63), 125 at 64, 126 at 65.
  ExpectSameState(tr[64], Sample(125.0));
  ExpectSameState(tr[65], Sample(126.0));
  ExpectSameState(tr[130], Sample(254.0));

  // Into a trimmed track whose first sample sits mid-chunk: TrimBefore(101) keeps t = 100.
  // Before: -1, 0..124 even (index 1..63), 125, 126..254 even; t = 100 is index 51.
  tr.TrimBefore(101.0);
  // 131 - 51 = 80: 100..124 even (13), 125, 126..252 even (64), 253, 254.
  ASSERT_EQ(tr.size(), 80u);
  ASSERT_TRUE(tr.InsertSorted(Sample(101.0)));
  ASSERT_EQ(tr.size(), 81u);
  EXPECT_EQ(tr[0].t_s, 100.0);
  ExpectSameState(tr[1], Sample(101.0));
  ExpectSameState(tr[2], Sample(102.0));
  ExpectSameState(tr[80], Sample(254.0));
  for (std::size_t i = 1; i < tr.size(); ++i) EXPECT_LT(tr[i - 1].t_s, tr[i].t_s);
}

TEST(TrackStorage, ManyTracksReuseChunksWithoutSharingThem) {
  // Confirms chunks handed back by destroyed or trimmed tracks are reused without two live
  // tracks ever sharing one: round-robin appends interleave the tracks' chunks in the pool,
  // and more than one 8 MiB slab of chunks is live at once (a pool refill).
  constexpr std::size_t kTracks = 24;
  std::vector<Track> keep;  // alive for the whole test
  auto keep_t0 = [](std::size_t v) { return 1e6 * static_cast<double>(v + 1); };
  for (std::size_t v = 0; v < 4; ++v) keep.push_back(MakeTrack(150, 1.0, keep_t0(v)));

  for (int round = 0; round < 12; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    std::vector<Track> tracks(kTracks);
    const auto n = static_cast<std::size_t>(100 + 13 * round);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t v = 0; v < kTracks; ++v)
        tracks[v].Append(Sample(1000.0 * static_cast<double>(v) + static_cast<double>(k)));
    // Trim half of them mid-way, returning chunks while the others still grow.
    for (std::size_t v = 0; v < kTracks; v += 2)
      tracks[v].TrimBefore(1000.0 * static_cast<double>(v) + 70.0);
    for (std::size_t v = 0; v < kTracks; ++v)
      tracks[v].Append(Sample(1000.0 * static_cast<double>(v) + static_cast<double>(n)));
    for (std::size_t v = 0; v < kTracks; ++v) {
      SCOPED_TRACE("track " + std::to_string(v));
      const double t0 = 1000.0 * static_cast<double>(v);
      // Even tracks: TrimBefore(t0 + 70) keeps t0 + 70 (index 70), so 70 of the n are
      // dropped; plus the one appended after: n - 70 + 1. Odd tracks: n + 1.
      if (v % 2 == 0)
        ExpectSamples(tracks[v], n + 1 - 70, 1.0, t0 + 70.0);
      else
        ExpectSamples(tracks[v], n + 1, 1.0, t0);
    }
  }
  for (std::size_t v = 0; v < keep.size(); ++v) ExpectSamples(keep[v], 150, 1.0, keep_t0(v));

  // One large batch: 2000 tracks x 65 samples = 2 chunks each = 4000 chunks live at once,
  // more than an 8 MiB slab holds (8 MiB / (64 * 88 B) = 1489 chunks for an 88-byte State).
  auto many_t0 = [](std::size_t v) { return 100.0 * static_cast<double>(v); };
  std::vector<Track> many;
  many.reserve(2000);
  for (std::size_t v = 0; v < 2000; ++v) many.push_back(MakeTrack(65, 1.0, many_t0(v)));
  for (std::size_t v = 0; v < many.size(); v += 97) ExpectSamples(many[v], 65, 1.0, many_t0(v));
  for (std::size_t v = 0; v < many.size(); ++v) {
    // Spot check every track in both of its chunks: index 0 and 64.
    ASSERT_EQ(many[v][0].t_s, many_t0(v));
    ASSERT_EQ(many[v][64].t_s, many_t0(v) + 64.0);
  }
  many.clear();
  for (std::size_t v = 0; v < keep.size(); ++v) ExpectSamples(keep[v], 150, 1.0, keep_t0(v));
}

// A track with a gap: 100 samples at t = 0, 2, ..., 198, then (62 s later, > max_gap 30)
// 60 samples at t = 260, 263, ..., 437, and a last one exactly max_gap later at 467 (not a
// gap). 161 samples: chunk edges at index 64 and 128, the gap between index 99 and 100.
// Headings wrap through 0; COG on even and SOG on every third sample only, so interpolation
// sometimes has them and sometimes not.
Track GappyTrack() {
  Track tr(VesselInfo{.id = "gappy"}, 30.0);
  auto add = [&tr](double t, int k) {
    State s = testing::At(t, 10.0 * std::sin(0.1 * k), 4.0 * t,
                          std::fmod(37.0 * static_cast<double>(k), 360.0), 3.0 + 0.01 * k);
    if (k % 2 == 0) s.cog_deg = std::fmod(355.0 + 3.0 * static_cast<double>(k), 360.0);
    if (k % 3 == 0) s.sog_mps = 2.0 + 0.5 * std::cos(0.2 * k);
    tr.Append(s);
  };
  for (int k = 0; k < 100; ++k) add(2.0 * k, k);
  for (int k = 0; k < 60; ++k) add(260.0 + 3.0 * k, 100 + k);
  add(467.0, 160);
  return tr;
}

TEST(TrackCursor, AtAndPosAtEqualTrackAtOnAFineGrid) {
  // Confirms the cursor gives exactly Track::At (every field, and nullopt in the gap and
  // outside both ends) at every point of a fine increasing grid.
  const Track tr = GappyTrack();
  ASSERT_EQ(tr.size(), 161u);
  TrackCursor at_cursor(tr, -10.0), pos_cursor(tr, -10.0), both_cursor(tr, -10.0);
  int nullopts = 0, values = 0;
  // t = -10 + 0.25 j, j = 0 .. 1960 (up to 480): multiples of 0.25 are exact, so the
  // grid hits every sample time exactly.
  for (int j = 0; j <= 1960; ++j) {
    const double t = -10.0 + 0.25 * j;
    SCOPED_TRACE("t = " + std::to_string(t));
    const std::optional<State> want = tr.At(t);
    const std::optional<State> got = at_cursor.At(t);
    ASSERT_EQ(got.has_value(), want.has_value());
    Vec2 pos(-1.0, -1.0);
    ASSERT_EQ(pos_cursor.PosAt(t, &pos), want.has_value());
    Vec2 pos2(-1.0, -1.0);
    ASSERT_EQ(both_cursor.PosAt(t, &pos2), want.has_value());
    const std::optional<State> got2 = both_cursor.At(t);  // same t again: allowed
    ASSERT_EQ(got2.has_value(), want.has_value());
    if (!want) {
      ++nullopts;
      EXPECT_EQ(pos.x(), -1.0);  // untouched where there is no value
      continue;
    }
    ++values;
    ExpectSameState(*got, *want);
    ExpectSameState(*got2, *want);
    EXPECT_EQ(pos.x(), want->pos_m.x());
    EXPECT_EQ(pos.y(), want->pos_m.y());
    EXPECT_EQ(pos2.x(), want->pos_m.x());
    EXPECT_EQ(pos2.y(), want->pos_m.y());
  }
  // nullopt: t < 0 (j = 0..39: 40 points), 198 < t < 260 (198.25 .. 259.75: 61.5 / 0.25 + 1
  // = 247 points), t > 467 (467.25 .. 480: 12.75 / 0.25 + 1 = 52 points) -> 339 of 1961.
  // (437 .. 467 is exactly max_gap_s = 30 apart: interpolated, no nullopt.)
  EXPECT_EQ(nullopts, 40 + 247 + 52);
  EXPECT_EQ(values, 1961 - 339);
}

TEST(TrackCursor, StartedInsideTheTrackAndAcrossTheGap) {
  // Confirms a cursor started mid-track (in the gap) agrees with Track::At from there on,
  // and that Spans/NextAfter see the gap.
  const Track tr = GappyTrack();
  TrackCursor c(tr, 230.0);  // in the gap: at sample t = 198 (index 99)
  EXPECT_FALSE(c.Spans(230.0));
  EXPECT_EQ(c.NextAfter(230.0), 260.0);  // first sample after the gap
  for (double t = 230.0; t <= 470.0; t += 0.125) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const auto want = tr.At(t);
    const auto got = c.At(t);
    ASSERT_EQ(got.has_value(), want.has_value());
    if (want) ExpectSameState(*got, *want);
  }
  EXPECT_TRUE(std::isinf(c.NextAfter(470.0)));  // past the last sample (467)

  TrackCursor d(tr, 150.0);
  EXPECT_TRUE(d.Spans(151.0));           // 150 .. 152, 2 s <= 30 s
  EXPECT_EQ(d.NextAfter(151.0), 152.0);  // next sample after 151
  d.Seek(198.5);                         // to the sample at 198 (index 99)
  EXPECT_FALSE(d.Spans(198.5));          // 198 .. 260 is a 62 s gap
  d.Seek(450.0);
  EXPECT_TRUE(d.Spans(450.0));  // 437 .. 467 is exactly max_gap_s apart: no gap
  // 467 is the last sample: it is a value at 467 and nothing after.
  ASSERT_TRUE(d.At(467.0).has_value());
  EXPECT_EQ(d.At(467.0)->t_s, 467.0);
  EXPECT_FALSE(d.At(467.0001).has_value());
}

TEST(TrackCursor, OnAnEmptyTrackHasNoValue) {
  // Confirms the cursor on an empty track returns nullopt / false and +inf.
  const Track tr;
  TrackCursor c(tr, 0.0);
  Vec2 p(7.0, 7.0);
  EXPECT_FALSE(c.At(0.0).has_value());
  EXPECT_FALSE(c.PosAt(1.0, &p));
  EXPECT_EQ(p.x(), 7.0);
  EXPECT_FALSE(c.Spans(1.0));
  EXPECT_TRUE(std::isinf(c.NextAfter(1.0)));
}

}  // namespace
}  // namespace roadtest::evaluator
