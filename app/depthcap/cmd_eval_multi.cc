// depthcap eval-multi: MultiPipeline on two real people at once. Pairs of MSR
// Action3D sequences of the test subjects (2, 4, 6, 8), one person per subject, are
// put side by side at different depths into one generated room (lib/synth/people.h:
// the nearer at its recorded depth, the farther 0.9 m behind it, --gap apart sideways),
// and MultiPipeline runs over (a) each person alone in that room, at the same place,
// and (b) both together. Per person: MPJPE (mm, root-relative and absolute, as
// `depthcap eval` scores it) against their own moved truth, alone and together, and
// the ratio; per pair: id switches, people missed and false people per frame, and
// the height of the room's camera above its floor.
//
// Matching, per frame: each present user with a skeleton is paired with the person
// whose true torso is nearest its torso (one to one, nearest pairs first, within
// kMatchMm); a person with at least kVisiblePixels pixels and no user is missed, a
// user with no person is false. Frames where a person's truth has no torso (MSR's
// own tracker lost them, mostly while bending) judge neither: that person is
// neither scored nor missed, and false people and "both found" count only over the
// frames where both truths have one. Id switches (IdSwitchCounter): the people the
// pipeline's finder returned are the detections, each belonging to the composite
// person it overlaps most (at least half of its pixels; else clutter), and each user
// matched the one the tracker gave it (UserOutput::person).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/enroll_items.h"
#include "app/depthcap/eval/tally.h"
#include "app/depthcap/msr_frames.h"
#include "lib/enroll/enroll.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/features.h"
#include "lib/pipeline/matching_model.h"
#include "lib/pipeline/multi_pipeline.h"
#include "lib/store/load.h"
#include "lib/store/motion.h"
#include "lib/synth/people.h"
#include "lib/synth/room.h"
#include "lib/track/id_switches.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

constexpr const char* kCommand = "eval-multi";
constexpr double kMatchMm = 600;        // a user's torso to a person's, at most
constexpr size_t kVisiblePixels = 150;  // a person with fewer pixels cannot be missed
constexpr double kFarBehindMm = 900;    // the farther person's depth behind the nearer
const std::set<int> kTestSubjects{2, 4, 6, 8}, kDatabaseSubjects{1, 3, 5, 7};

struct Args {
  std::string data, database;
  long pairs = 4, seed = 1, frames = 0;
  long room_frames = 0;  // frames of the empty room each pipeline learns first (0: none, nothing learned)
  double gap_mm = 1100;  // sideways between the two people's floor positions
};

// One sequence's frames and ground truth, in order.
struct Sequence {
  MsrSequence seq;
  std::vector<DepthFrame> frames;
  std::vector<Skeleton> truth;
};

// How one person did under one condition (alone or together).
struct PersonScore {
  PoseTally pose;
  size_t frames = 0;
  size_t no_truth = 0;  // frames whose truth has no torso (MSR's tracker lost the person)
  size_t visible = 0;   // frames with a truth torso and at least kVisiblePixels pixels
  size_t missed = 0;    // of those, frames with no user paired with the person
};

struct PairResult {
  std::array<std::string, 2> names;
  std::array<double, 2> depth_mm{};
  double camera_height_mm = 0;  // above the room's floor
  std::array<PersonScore, 2> alone, together;
  size_t frames = 0, id_switches = 0;
  // Over the frames where both truths have a torso (judged): false people (alone: of
  // both runs), frames with both people paired with a user.
  size_t judged = 0, false_alone = 0, false_together = 0, both_found = 0;
};

bool HasTorso(const Skeleton& s) { return s[Joint::kTorso].confidence > 0; }

uint64_t Mix(uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The model the daemon builds from a database with its default [matching] features.
std::shared_ptr<const MatchingModel> BuildModel(MotionDatabase db) {
  ModelOptions options;
  options.features = MatchingFeatureSpec();
  return MatchingModel::Build(std::move(db), options);
}

// Enrolls the database subjects' sequences in memory, as `depthcap db enroll --msr`
// does (ground-truth skeletons, default descriptor parameters).
Result<MotionDatabase> EnrollDatabase(const std::string& dir) {
  Result<std::vector<MsrSequence>> seqs = ListMsrSequences(dir, kDatabaseSubjects);
  if (!seqs.ok()) return seqs.status();
  MotionDatabase db;
  EnrollOptions options;
  options.params = db.params;
  std::vector<EnrollItem> items;
  for (const MsrSequence& s : *seqs) items.push_back(MsrItem(s));
  EnrollSink sink;
  sink.relabel = [](size_t i, MotionLabel* label) {
    char uuid[64];  // fixed per sequence, so that the identity is the same every run
    std::snprintf(uuid, sizeof uuid, "%08zx-0000-4000-8000-%012llx", i, static_cast<unsigned long long>(Mix(i) >> 16));
    label->uuid = uuid;
  };
  sink.put = [&db](Motion motion) {
    db.motions.push_back(std::move(motion));
    return Status::Ok();
  };
  DEPTHCAP_RETURN_IF_ERROR(EnrollEach(items, options, std::string(kCommand) + " enroll", sink));
  db.identity = DatabaseIdentity(db.params, db.motions);
  return db;
}

Result<std::shared_ptr<const MatchingModel>> LoadModel(const Args& a) {
  Result<MotionDatabase> db = a.database.empty() ? EnrollDatabase(a.data) : LoadMotionDatabase(a.database);
  if (!db.ok()) return db.status();
  std::fprintf(stderr, "%s: database %s: %zu motions, %zu frames\n", kCommand,
               a.database.empty() ? "of subjects 1,3,5,7" : a.database.c_str(), db->motions.size(), db->frame_count());
  return BuildModel(std::move(*db));
}

bool ReadSequence(const MsrSequence& seq, long max_frames, Sequence* out) {
  out->seq = seq;
  return ForEachMsrFrame(kCommand, seq, 1, [&](const DepthFrame& f, const Skeleton& t) {
    if (max_frames > 0 && out->frames.size() >= static_cast<size_t>(max_frames)) return;
    out->frames.push_back(f);
    out->truth.push_back(t);
  });
}

// Pair p of the run: two sequences of two different test subjects.
std::array<const MsrSequence*, 2> ChoosePair(const std::map<int, std::vector<MsrSequence>>& by_subject, uint64_t seed,
                                             long p) {
  std::vector<int> subjects;
  for (const auto& [s, list] : by_subject) subjects.push_back(s);
  const uint64_t h = Mix(seed * 1000003ULL + static_cast<uint64_t>(p));
  const size_t n = subjects.size();
  const size_t first = h % n, second = (first + 1 + (h >> 16) % (n - 1)) % n;
  const std::vector<MsrSequence>& a = by_subject.at(subjects[first]);
  const std::vector<MsrSequence>& b = by_subject.at(subjects[second]);
  return {&a[Mix(h + 1) % a.size()], &b[Mix(h + 2) % b.size()]};
}

// The frame a person is placed by: of the first 5 frames with any pixel, the one
// with the most; null when no frame has one.
const DepthFrame* ReferenceFrame(const Sequence& s) {
  const DepthFrame* best = nullptr;
  size_t best_count = 0, seen = 0;
  for (const DepthFrame& f : s.frames) {
    const size_t n =
        static_cast<size_t>(std::count_if(f.depth_mm.begin(), f.depth_mm.end(), [](uint16_t z) { return z != 0; }));
    if (n == 0) continue;
    if (n > best_count) best = &f, best_count = n;
    if (++seen == 5) break;
  }
  return best;
}

// The room of a pair and each person's move: person 0 nearer, at its recorded depth.
// REQUIRES: ReferenceFrame() of each person is not null.
struct Staging {
  RoomSpec room;
  std::array<Point3, 2> move;
  std::array<double, 2> depth_mm{};
};
// The camera stands where the nearer person's recording puts it: at the height above
// their lowest points that the room's pitch gives with the camera at height 0 (as
// CompositePerson), so that they stand on the floor.
Staging Stage(const std::array<Sequence, 2>& people, double gap_mm, uint32_t seed) {
  Staging st;
  const double side = (Mix(seed) & 1) ? 1.0 : -1.0;
  RoomSpec probe;  // the pitch as drawn for this seed (the placement needs it), height 0
  probe = RandomRoom(seed, 0, 0);
  probe.camera_height_mm = 0;
  const DepthFrame &ref0 = *ReferenceFrame(people[0]), &ref1 = *ReferenceFrame(people[1]);
  FloorSpot spot0 = PersonFloorSpot(ref0, probe);
  probe.camera_height_mm = -spot0.lowest_mm;  // the floor under person 0's feet, as CompositePerson
  spot0 = PersonFloorSpot(ref0, probe);
  const FloorSpot spot1 = PersonFloorSpot(ref1, probe);
  const std::array<FloorPosition, 2> at{FloorPosition{-side * gap_mm / 2, spot0.z_mm},
                                        FloorPosition{side * gap_mm / 2, spot0.z_mm + kFarBehindMm}};
  st.room = RoomForPeople(seed, at);
  st.room.camera_pitch_deg = probe.camera_pitch_deg;
  st.room.camera_height_mm = probe.camera_height_mm;
  st.move = {FloorMove(spot0, at[0].x_mm, at[0].z_mm), FloorMove(spot1, at[1].x_mm, at[1].z_mm)};
  st.depth_mm = {at[0].z_mm, at[1].z_mm};
  return st;
}

// Pairs present users with people (see the file comment): per person the index into
// out.users, or -1.
std::vector<int> MatchUsers(const MultiOutput& out, const std::vector<Skeleton>& truth) {
  struct Pair {
    double d;
    size_t person, user;
  };
  std::vector<Pair> pairs;
  for (size_t p = 0; p < truth.size(); ++p) {
    const JointState& t = truth[p][Joint::kTorso];
    if (t.confidence <= 0) continue;
    for (size_t u = 0; u < out.users.size(); ++u) {
      const PipelineOutput& o = out.users[u].frame;
      if (!o.user_present || !o.has_skeleton) continue;
      const Point3 a = o.skeleton[Joint::kTorso].position, b = t.position;
      const double d = std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
      if (d <= kMatchMm) pairs.push_back({d, p, u});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
  std::vector<int> user_of(truth.size(), -1);
  std::vector<bool> taken(out.users.size(), false);
  for (const Pair& pr : pairs) {
    if (user_of[pr.person] >= 0 || taken[pr.user]) continue;
    user_of[pr.person] = static_cast<int>(pr.user);
    taken[pr.user] = true;
  }
  return user_of;
}

// Scores one frame of one condition; returns the users paired with nobody.
size_t ScoreFrame(const MultiOutput& out, const PeopleComposite& c, std::span<PersonScore> scores,
                  std::vector<int>* user_of) {
  *user_of = MatchUsers(out, c.skeletons);
  for (size_t p = 0; p < scores.size(); ++p) {
    PersonScore& s = scores[p];
    ++s.frames;
    if (!HasTorso(c.skeletons[p])) {
      ++s.no_truth;
      continue;
    }
    const bool visible = c.truth[p].count() >= kVisiblePixels;
    s.visible += visible;
    const int u = (*user_of)[p];
    if (u < 0) {
      s.missed += visible;
      continue;
    }
    s.pose.Add(out.users[static_cast<size_t>(u)].frame.skeleton, c.skeletons[p]);
  }
  size_t present = 0, matched = 0;
  for (const UserOutput& u : out.users) present += u.frame.user_present && u.frame.has_skeleton;
  for (int u : *user_of) matched += u >= 0;
  return present - matched;
}

// The frame's detections' true people (by mask overlap) and the users' detections.
Status CountIdSwitches(const MultiOutput& out, const FoundPeople& found, const PeopleComposite& c,
                       IdSwitchCounter* counter) {
  std::vector<int> truth_person(found.people.size(), kNoPerson);
  for (size_t i = 0; i < found.people.size(); ++i) {
    const Mask& m = found.people[i].mask;
    size_t best = 0;
    for (size_t p = 0; p < c.truth.size(); ++p) {
      size_t overlap = 0;
      for (size_t k = 0; k < m.data.size(); ++k) overlap += m.data[k] && c.truth[p].data[k];
      if (overlap > best && 2 * overlap >= m.count()) best = overlap, truth_person[i] = static_cast<int>(p);
    }
  }
  TrackerFrame tf;
  for (const UserOutput& u : out.users) {
    if (!u.frame.user_present) continue;
    TrackedUser t;
    t.id = u.user_id;
    t.matched = u.person;  // the found person the tracker gave this user
    tf.users.push_back(t);
  }
  return counter->AddFrame(truth_person, tf);
}

// A pipeline as the daemon runs it (PipelineOptions' defaults, 4 users; the empty room
// learned from `room_frames` frames); `last`, when given, receives what its finder
// returned for the latest frame.
std::unique_ptr<MultiPipeline> NewPipeline(std::shared_ptr<const MatchingModel> model, long room_frames,
                                           FoundPeople* last) {
  PeopleFinder finder = FindPeople;
  if (last) {
    finder = [last](const DepthFrame& f, const SegmenterOptions& o, int max_people) {
      *last = FindPeople(f, o, max_people);
      return *last;
    };
  }
  PipelineOptions options;
  options.background.learn_frames = static_cast<int>(room_frames);
  return std::make_unique<MultiPipeline>(options, 4, std::move(model), finder);
}

// Shows each pipeline `frames` frames of the pair's room with nobody in it, each
// with its own sensor noise (as a camera started in an empty room).
void ShowEmptyRoom(const Staging& st, const DepthFrame& like, long frames, uint32_t seed,
                   std::span<MultiPipeline* const> pipelines) {
  for (long t = 0; t < frames; ++t) {
    const uint32_t fs =
        static_cast<uint32_t>(Mix((static_cast<uint64_t>(seed) << 32) ^ (0x5eedULL << 20) ^ static_cast<uint64_t>(t)));
    DepthFrame room = RenderRoom(st.room, like.intrinsics, like.width, like.height, fs);
    for (MultiPipeline* p : pipelines) p->Process(room);
  }
}

Status RunPair(const std::array<Sequence, 2>& people, double gap_mm, long room_frames, uint32_t seed,
               std::shared_ptr<const MatchingModel> model, PairResult* r) {
  const Staging st = Stage(people, gap_mm, seed);
  FoundPeople found;
  std::unique_ptr<MultiPipeline> together = NewPipeline(model, room_frames, &found);
  std::array<std::unique_ptr<MultiPipeline>, 2> alone{NewPipeline(model, room_frames, nullptr),
                                                      NewPipeline(model, room_frames, nullptr)};
  const std::array<MultiPipeline*, 3> all{together.get(), alone[0].get(), alone[1].get()};
  ShowEmptyRoom(st, people[0].frames.front(), room_frames, seed, all);
  IdSwitchCounter ids;
  const size_t n = std::min(people[0].frames.size(), people[1].frames.size());
  std::vector<int> user_of;
  for (size_t t = 0; t < n; ++t) {
    const uint32_t fs = static_cast<uint32_t>(Mix((static_cast<uint64_t>(seed) << 32) | t));
    std::array<PersonPlacement, 2> place;
    for (size_t k = 0; k < 2; ++k) place[k] = {&people[k].frames[t], &people[k].truth[t], st.move[k]};
    const PeopleComposite both = CompositePeople(place, st.room, fs);
    const MultiOutput out = together->Process(both.frame);
    const bool judged = HasTorso(both.skeletons[0]) && HasTorso(both.skeletons[1]);
    const size_t false_together = ScoreFrame(out, both, r->together, &user_of);
    if (judged) {
      ++r->judged;
      r->false_together += false_together;
      r->both_found += user_of[0] >= 0 && user_of[1] >= 0;
    }
    if (Status s = CountIdSwitches(out, found, both, &ids); !s.ok()) return s;
    for (size_t k = 0; k < 2; ++k) {
      const PeopleComposite one = CompositePeople({&place[k], 1}, st.room, fs);
      const size_t false_alone = ScoreFrame(alone[k]->Process(one.frame), one, {&r->alone[k], 1}, &user_of);
      if (judged) r->false_alone += false_alone;
    }
  }
  r->frames = n;
  r->id_switches = ids.switches();
  r->depth_mm = st.depth_mm;
  r->camera_height_mm = st.room.camera_height_mm;
  for (size_t k = 0; k < 2; ++k) r->names[k] = people[k].seq.name();
  return Status::Ok();
}

double Ratio(double a, double b) { return b > 0 ? a / b : 0; }
double PerFrame(size_t x, size_t frames) { return frames ? static_cast<double>(x) / static_cast<double>(frames) : 0; }

void PrintTable(const std::vector<PairResult>& results) {
  std::printf("%-4s %-12s %6s %6s %9s %9s %6s %9s %9s %8s %8s %7s %7s %4s %5s\n", "pair", "person", "z m", "frames",
              "root alone", "root both", "ratio", "abs alone", "abs both", "miss/f 1", "miss/f 2", "false/f", "both%",
              "idsw", "cam m");
  for (size_t i = 0; i < results.size(); ++i) {
    const PairResult& r = results[i];
    for (size_t k = 0; k < 2; ++k) {
      const PersonScore &a = r.alone[k], &b = r.together[k];
      std::printf("%-4zu %-12s %6.2f %6zu %9.1f %9.1f %6.3f %9.1f %9.1f %8.3f %8.3f", i + 1, r.names[k].c_str(),
                  r.depth_mm[k] / 1000, r.frames, a.pose.mpjpe_root(), b.pose.mpjpe_root(),
                  Ratio(b.pose.mpjpe_root(), a.pose.mpjpe_root()), a.pose.mpjpe_abs(), b.pose.mpjpe_abs(),
                  PerFrame(a.missed, a.visible), PerFrame(b.missed, b.visible));
      if (k == 0) {
        std::printf(" %7.3f %7.1f %4zu %5.2f\n", PerFrame(r.false_together, r.judged),
                    100 * PerFrame(r.both_found, r.judged), r.id_switches, r.camera_height_mm / 1000);
      } else {
        std::printf("\n");
      }
    }
  }
}

void PrintSummary(const std::vector<PairResult>& results) {
  PoseTally alone, together;
  size_t frames = 0, judged = 0, visible_alone = 0, visible_together = 0, missed_alone = 0, missed_together = 0,
         false_alone = 0, false_together = 0, both = 0, switches = 0;
  double worst = 0;
  for (const PairResult& r : results) {
    for (size_t k = 0; k < 2; ++k) {
      alone.Merge(r.alone[k].pose), together.Merge(r.together[k].pose);
      missed_alone += r.alone[k].missed, missed_together += r.together[k].missed;
      visible_alone += r.alone[k].visible, visible_together += r.together[k].visible;
      worst = std::max(worst, Ratio(r.together[k].pose.mpjpe_root(), r.alone[k].pose.mpjpe_root()));
    }
    frames += r.frames, judged += r.judged, false_alone += r.false_alone, false_together += r.false_together;
    both += r.both_found, switches += r.id_switches;
  }
  const double ratio = Ratio(together.mpjpe_root(), alone.mpjpe_root());
  std::printf(
      "eval-multi: %zu pairs, %zu frames: MPJPE root-relative alone %.1f mm, together %.1f mm, ratio %.3f (worst "
      "person %.3f; target <= 1.10: %s); absolute %.1f / %.1f mm; scored %ld / %ld person-frames; both found in "
      "%.1f%% of %zu frames with both truths; id switches %zu; missed per visible person-frame %.3f alone, %.3f "
      "together; false people per frame %.3f alone (both runs), %.3f together\n",
      results.size(), frames, alone.mpjpe_root(), together.mpjpe_root(), ratio, worst,
      ratio <= 1.10 ? "met" : "not met", alone.mpjpe_abs(), together.mpjpe_abs(), alone.frames, together.frames,
      100 * PerFrame(both, judged), judged, switches, PerFrame(missed_alone, visible_alone),
      PerFrame(missed_together, visible_together), PerFrame(false_alone, judged), PerFrame(false_together, judged));
}

// Whether to run; *code is the exit code when not (0 after --help, 2 on bad arguments).
bool ParseArgs(const std::vector<std::string>& args, Args* a, int* code) {
  ArgParser p(kCommand, args);
  a->data = p.Option("--data", "");
  a->pairs = p.IntOption("--pairs", 4);
  a->seed = p.IntOption("--seed", 1);
  a->database = p.Option("--database", "");
  a->frames = p.IntOption("--frames", 0);
  a->gap_mm = p.DoubleOption("--gap", 1100);
  a->room_frames = p.IntOption("--room-frames", 0);
  if (p.HelpRequested()) {
    std::printf(
        "usage: depthcap eval-multi --data DIR [--pairs N] [--seed S] [--database DB] [--frames F] [--gap MM]\n"
        "                           [--room-frames R]\n"
        "  DIR: an MSR Action3D folder. N pairs (default 4) of sequences of two different test\n"
        "  subjects (2, 4, 6, 8; chosen by seed S, default 1), put side by side in one generated\n"
        "  room, the second %.1f m behind the first and MM (default 1100) mm to the side of it\n"
        "  (smaller: the nearer hides more of the farther); MultiPipeline (the daemon's defaults, 4 users)\n"
        "  on each person alone in that room and on both together. Per person: MPJPE (mm,\n"
        "  root-relative and absolute) alone and together and their ratio, people missed per\n"
        "  frame; per pair: false people per frame, frames with both found, id switches.\n"
        "  DB: a motion database for the matcher; default: subjects 1, 3, 5, 7 enrolled in memory\n"
        "  (about 30 s). F: at most F frames of each pair (default 0: all). R: the pipelines first\n"
        "  learn the empty room from R frames of it (the daemon's [camera] learn_room_frames;\n"
        "  default 0: no room learned).\n",
        kFarBehindMm / 1000);
    *code = 0;
    return false;
  }
  if (a->data.empty()) p.Error("--data DIR is required");
  if (a->pairs <= 0) p.Error("--pairs must be positive");
  if (a->seed < 0) p.Error("--seed must not be negative");
  if (a->frames < 0) p.Error("--frames must not be negative");
  if (a->room_frames < 0 || a->room_frames > 300) p.Error("--room-frames must be 0..300");
  if (!(a->gap_mm >= 0 && a->gap_mm <= 3000)) p.Error("--gap must be 0..3000 mm");
  *code = 2;
  return p.Finish(0, 0);
}

int Fail(const Status& s) {
  std::fprintf(stderr, "depthcap %s: %s\n", kCommand, s.ToString().c_str());
  return 1;
}

int RunEvalMulti(const std::vector<std::string>& args) {
  Args a;
  int code = 0;
  if (!ParseArgs(args, &a, &code)) return code;
  Result<std::vector<MsrSequence>> test = ListMsrSequences(a.data, kTestSubjects);
  if (!test.ok()) return Fail(test.status());
  std::map<int, std::vector<MsrSequence>> by_subject;
  for (const MsrSequence& s : *test) by_subject[s.subject].push_back(s);
  if (by_subject.size() < 2) return Fail(Status::NotFound(a.data + ": fewer than two test subjects"));
  Result<std::shared_ptr<const MatchingModel>> model = LoadModel(a);
  if (!model.ok()) return Fail(model.status());
  std::vector<PairResult> results;
  Progress progress(kCommand, static_cast<size_t>(a.pairs));
  for (long p = 0; p < a.pairs; ++p) {
    const std::array<const MsrSequence*, 2> chosen = ChoosePair(by_subject, static_cast<uint64_t>(a.seed), p);
    progress.Update(static_cast<size_t>(p), chosen[0]->name() + " + " + chosen[1]->name());
    std::array<Sequence, 2> people;
    for (size_t k = 0; k < 2; ++k)
      if (!ReadSequence(*chosen[k], a.frames, &people[k])) return 1;
    for (size_t k = 0; k < 2; ++k)
      if (!ReferenceFrame(people[k])) return Fail(Status::NotFound(chosen[k]->name() + ": no frame with a person"));
    PairResult r;
    const uint32_t seed = static_cast<uint32_t>(Mix(static_cast<uint64_t>(a.seed) * 7919 + static_cast<uint64_t>(p)));
    if (Status s = RunPair(people, a.gap_mm, a.room_frames, seed, *model, &r); !s.ok()) return Fail(s);
    results.push_back(std::move(r));
  }
  progress.Finish();
  PrintTable(results);
  PrintSummary(results);
  return 0;
}

const CommandRegistration kEvalMulti{
    kCommand, "--data DIR [--pairs N] [--seed S] [--database DB] [--frames F] [--gap MM] [--room-frames R]",
    "MultiPipeline on two MSR people at once in a generated room: MPJPE alone vs together, id switches", RunEvalMulti,
    Help::kOwn};

}  // namespace
}  // namespace depthcap::app
