#include <catch2/catch.hpp>

#include <climits>
#include <string>
#include <vector>

#include "lib/osc/messages.h"
#include "tests/support/osc_decode.h"
#include "tests/support/osc_fixture.h"

using namespace depthcap;
using namespace depthcap::osc;
using namespace depthcap::osc::testing;

namespace {

// Bundles (timetag 1) and plain messages (bundle = false) alike.
std::vector<DecodedBundle> DecodeAll(const std::vector<Datagram>& datagrams, size_t limit = 1400) {
  std::vector<DecodedBundle> out;
  for (const Datagram& d : datagrams) {
    CHECK(d.size() < limit);
    out.push_back(DecodePacket(d));
    if (out.back().bundle) CHECK(out.back().timetag == 1);
#if defined(DEPTHCAP_TEST_OSCPACK_PARSER)
    CHECK(DecodeWithOscpack(d) == out.back());  // oscpack's parser reads the same
#endif
  }
  return out;
}

// Every message of the bundles whose address starts with `prefix`, in order.
std::vector<DecodedMessage> Messages(const std::vector<DecodedBundle>& bundles, const std::string& prefix) {
  std::vector<DecodedMessage> out;
  for (const DecodedBundle& b : bundles) {
    for (const DecodedMessage& m : b.messages) {
      if (m.address.rfind(prefix, 0) == 0) out.push_back(m);
    }
  }
  return out;
}

std::vector<std::string> Addresses(const std::vector<DecodedMessage>& messages) {
  std::vector<std::string> out;
  for (const DecodedMessage& m : messages) out.push_back(m.address);
  return out;
}

std::vector<std::string> AllJointNames() {
  std::vector<std::string> out;
  for (size_t j = 0; j < kJointCount; ++j) out.emplace_back(JointName(static_cast<Joint>(j)));
  return out;
}

FrameMessage OneJointFrame(Joint j, Point3 mm, float confidence = 1) {
  FrameMessage m;
  m.users.emplace_back();
  m.users[0].skeleton[j].position = mm;
  m.users[0].skeleton[j].confidence = confidence;
  return m;
}

}  // namespace

TEST_CASE("osc: golden bytes: a bundle with timetag 1, sized elements, padded strings, big-endian values", "[osc]") {
  const std::vector<Datagram> d =
      Encoder(TargetFormat{Profile::kTouchDesigner, Units::kMetres, false, {}}).EncodeEvent(7, UserEvent::kEnter);
  REQUIRE(d.size() == 1);
  const std::string golden(
      "#bundle\0"           // 8
      "\0\0\0\0\0\0\0\x01"  // timetag 1
      "\0\0\0\x14"          // element of 20 bytes
      "/p7/present\0"       // 11 + NUL = 12
      ",f\0\0"              // type tags, padded to 4
      "\x3f\x80\0\0",       // 1.0f
      40);
  CHECK(d[0] == Datagram(golden.begin(), golden.end()));
  // User 258 = 0x102 leaving, in the depthcap profile (it must have entered first).
  const std::string leave("#bundle\0\0\0\0\0\0\0\0\x01\0\0\0\x20/depthcap/user/leave\0\0\0\0,i\0\0\0\0\x01\x02", 52);
  CHECK(Encoder(TargetFormat{}).EncodeEvent(258, UserEvent::kLeave).empty());  // never entered
  Encoder enc{TargetFormat{}};
  enc.EncodeEvent(258, UserEvent::kEnter);
  const std::vector<Datagram> l = enc.EncodeEvent(258, UserEvent::kLeave);
  REQUIRE(l.size() == 1);
  CHECK(l[0] == Datagram(leave.begin(), leave.end()));
}

TEST_CASE("osc: depthcap profile: enter event, then a frame header, the motion and all 15 joints in metres", "[osc]") {
  Encoder enc(TargetFormat{});
  const std::vector<DecodedBundle> b = DecodeAll(enc.EncodeFrame(FixtureFrame(4, 10)));
  REQUIRE(b.size() == 2);
  REQUIRE(b[0].messages.size() == 1);
  CHECK(b[0].messages[0].address == "/depthcap/user/enter");
  CHECK(b[0].messages[0].tags == "i");
  CHECK(b[0].messages[0].Int(0) == 1);

  const std::vector<DecodedMessage>& m = b[1].messages;
  REQUIRE(m.size() == 2 + kJointCount);
  CHECK(m[0].address == "/depthcap/user/1/frame");
  CHECK(m[0].tags == "iiiii");
  CHECK(m[0].Int(0) == 1004);
  CHECK(m[0].Int(1) == 5);  // 5000000 + 4 * 33333 us = 5 s + 133332 us
  CHECK(m[0].Int(2) == 133332);
  CHECK(m[0].Int(3) == 0);  // part 0 of 1
  CHECK(m[0].Int(4) == 1);
  CHECK(m[1].address == "/depthcap/user/1/motion");
  CHECK(m[1].tags == "issfff");
  CHECK(m[1].Int(0) == 1);
  CHECK(m[1].String(1) == "fixture_motion_1");
  CHECK(m[1].String(2) == "high arm wave");
  CHECK(m[1].Float(3) == Approx(4.0 / 9));
  CHECK(m[1].Float(4) == 0.5f);
  CHECK(m[1].Float(5) == 0.75f);
  for (size_t j = 0; j < kJointCount; ++j) {
    const DecodedMessage& jm = m[2 + j];
    INFO(jm.address);
    CHECK(jm.address == "/depthcap/user/1/joint/" + std::string(JointName(static_cast<Joint>(j))));
    CHECK(jm.tags == "ffff");
    const int ji = static_cast<int>(j);
    CHECK(jm.Float(0) == Approx((100 * ji - 700 + 4) / 1000.0));
    CHECK(jm.Float(1) == Approx((1000 - 50 * ji) / 1000.0));
    CHECK(jm.Float(2) == Approx(2.54));
    CHECK(jm.Float(3) == ((ji + 4) % 5 == 0 ? 0.25f : 1.0f));
  }
  // The user is announced once.
  CHECK(enc.EncodeFrame(FixtureFrame(5, 10)).size() == 1);
}

TEST_CASE("osc: an unmatched user's motion message says so with empty strings and zeros", "[osc]") {
  Encoder enc(TargetFormat{});
  FrameMessage f = FixtureFrame(0, 10);
  f.users[0].motion_name = "stale";  // ignored when not matched
  const std::vector<DecodedMessage> m = Messages(DecodeAll(enc.EncodeFrame(f)), "/depthcap/user/1/motion");
  REQUIRE(m.size() == 1);
  CHECK(m[0].Int(0) == 0);
  CHECK(m[0].String(1).empty());
  CHECK(m[0].String(2).empty());
  CHECK(m[0].Float(3) == 0);
}

TEST_CASE("osc: units: mm as they are, metres, and OSCeleton's normalisation", "[osc]") {
  const FrameMessage f = OneJointFrame(Joint::kHead, {320, -480, 2560});
  auto head = [&](Units u) {
    Encoder enc(TargetFormat{Profile::kDepthcap, u, false, {Joint::kHead}});
    const std::vector<DecodedMessage> m = Messages(DecodeAll(enc.EncodeFrame(f)), "/depthcap/user/1/joint/");
    REQUIRE(m.size() == 1);
    return m[0];
  };
  DecodedMessage mm = head(Units::kMillimetres);
  CHECK(mm.Float(0) == 320.0f);
  CHECK(mm.Float(1) == -480.0f);
  CHECK(mm.Float(2) == 2560.0f);
  DecodedMessage m = head(Units::kMetres);
  CHECK(m.Float(0) == Approx(0.32));
  CHECK(m.Float(1) == Approx(-0.48));
  CHECK(m.Float(2) == Approx(2.56));
  // OSCeleton's picture: x from the image's left (0) to its right (1); our +X is the
  // image's right (the person's right hand), so x grows with X.
  DecodedMessage n = head(Units::kOsceletonNormalised);
  CHECK(n.Float(0) == Approx((1280.0 + 320) / 2560));  // 0.625
  CHECK(n.Float(1) == Approx((960.0 + 480) / 1920));   // 0.75
  CHECK(n.Float(2) == Approx(2560 * 7.8125 / 10000));  // 2.0
}

TEST_CASE("osc: mirroring flips X; joint names stay the person's own", "[osc]") {
  FrameMessage f = OneJointFrame(Joint::kLeftHand, {-300, 100, 2000});
  f.users[0].skeleton[Joint::kRightHand].position = {250, 50, 2100};
  f.users[0].skeleton[Joint::kHead].position = {40, 600, 2200};
  Encoder enc(TargetFormat{Profile::kDepthcap, Units::kMillimetres, true, {}});
  const std::vector<DecodedMessage> m = Messages(DecodeAll(enc.EncodeFrame(f)), "/depthcap/user/1/joint/");
  REQUIRE(m.size() == kJointCount);
  auto find = [&](const std::string& name) {
    for (const DecodedMessage& x : m) {
      if (x.address == "/depthcap/user/1/joint/" + name) return x;
    }
    FAIL("no joint " << name);
    return m[0];
  };
  CHECK(find("l_hand").Float(0) == 300.0f);  // the left hand, X flipped
  CHECK(find("l_hand").Float(1) == 100.0f);
  CHECK(find("l_hand").Float(3) == 1.0f);
  CHECK(find("r_hand").Float(0) == -250.0f);  // the right hand, X flipped
  CHECK(find("r_hand").Float(2) == 2100.0f);
  CHECK(find("head").Float(0) == -40.0f);
  CHECK(find("head").Float(1) == 600.0f);
}

TEST_CASE("osc: a joint subset sends only those joints, in skeleton order, named as sent", "[osc]") {
  FrameMessage f = FixtureFrame(0, 10);
  TargetFormat fmt{
      Profile::kDepthcap, Units::kMillimetres, false, {Joint::kRightHand, Joint::kHead, Joint::kRightHand}};
  std::vector<DecodedMessage> m = Messages(DecodeAll(Encoder(fmt).EncodeFrame(f)), "/depthcap/user/1/joint/");
  CHECK(Addresses(m) == std::vector<std::string>{"/depthcap/user/1/joint/head", "/depthcap/user/1/joint/r_hand"});
  CHECK(m[1].Float(0) == f.users[0].skeleton[Joint::kRightHand].position.x);
  // Mirrored, r_hand is still the right hand, X flipped.
  fmt.mirror = true;
  m = Messages(DecodeAll(Encoder(fmt).EncodeFrame(f)), "/depthcap/user/1/joint/");
  REQUIRE(m.size() == 2);
  CHECK(m[1].address == "/depthcap/user/1/joint/r_hand");
  CHECK(m[1].Float(0) == -f.users[0].skeleton[Joint::kRightHand].position.x);
}

TEST_CASE("osc: osceleton: /new_user then /new_skel once per user, /lost_user once, as plain messages", "[osc]") {
  Encoder enc(TargetFormat{Profile::kOsceleton, Units::kOsceletonNormalised, false, {}});
  // As OSCeleton sent them: each event a datagram of its own, not in a bundle.
  std::vector<DecodedBundle> b = DecodeAll(enc.EncodeEvent(7, UserEvent::kEnter));
  REQUIRE(b.size() == 2);
  CHECK_FALSE(b[0].bundle);
  CHECK_FALSE(b[1].bundle);
  REQUIRE(Addresses(Messages(b, "/")) == std::vector<std::string>{"/new_user", "/new_skel"});
  CHECK(b[0].messages[0].tags == "i");
  CHECK(b[0].messages[0].Int(0) == 7);
  CHECK(b[1].messages[0].Int(0) == 7);
  CHECK(enc.EncodeEvent(7, UserEvent::kEnter).empty());

  // A frame of a user never announced announces it first; the next frame does not.
  b = DecodeAll(enc.EncodeFrame(FixtureFrame(0, 10)));
  REQUIRE(b.size() == 3);
  CHECK(Addresses({b[0].messages[0], b[1].messages[0]}) == std::vector<std::string>{"/new_user", "/new_skel"});
  CHECK(b[0].messages[0].Int(0) == 1);
  CHECK(b[2].bundle);  // the joints: one bundle per frame, as OSCeleton's
  CHECK(Messages(DecodeAll(enc.EncodeFrame(FixtureFrame(1, 10))), "/new_").empty());

  b = DecodeAll(enc.EncodeEvent(1, UserEvent::kLeave));
  REQUIRE(b.size() == 1);
  CHECK_FALSE(b[0].bundle);
  REQUIRE(b[0].messages.size() == 1);
  CHECK(b[0].messages[0].address == "/lost_user");
  CHECK(b[0].messages[0].Int(0) == 1);
  CHECK(enc.EncodeEvent(1, UserEvent::kLeave).empty());
  CHECK(enc.EncodeEvent(99, UserEvent::kLeave).empty());
  // Back again: announced again.
  CHECK(Messages(DecodeAll(enc.EncodeFrame(FixtureFrame(2, 10))), "/new_user").size() == 1);
}

TEST_CASE("osc: osceleton: /joint sifff with name, user, normalised x y z, joints below 0.5 left out", "[osc]") {
  Encoder enc(TargetFormat{Profile::kOsceleton, Units::kOsceletonNormalised, false, {}});
  const std::vector<DecodedBundle> b = DecodeAll(enc.EncodeFrame(FixtureFrame(2, 10)));
  const std::vector<DecodedMessage> header = Messages(b, "/depthcap/frame");
  REQUIRE(header.size() == 1);
  CHECK(header[0].tags == "iiiiii");
  CHECK(header[0].Int(0) == 1);
  CHECK(header[0].Int(1) == 1002);
  const std::vector<DecodedMessage> joints = Messages(b, "/joint");
  std::vector<std::string> names;
  for (const DecodedMessage& m : joints) {
    CHECK(m.tags == "sifff");
    CHECK(m.Int(1) == 1);
    names.push_back(m.String(0));
    Joint j{};
    REQUIRE(JointFromName(m.String(0), &j));
    const int ji = static_cast<int>(j);
    CHECK(m.Float(2) == Approx((1280.0 + (100 * ji - 700 + 2)) / 2560));
    CHECK(m.Float(3) == Approx((960.0 - (1000 - 50 * ji)) / 1920));
    CHECK(m.Float(4) == Approx(2520 * 7.8125 / 10000));
  }
  // (j + 2) % 5 == 0 at j = 3, 8, 13: l_shoulder, r_hand, r_knee have confidence 0.25.
  std::vector<std::string> expected;
  for (const std::string& n : AllJointNames()) {
    if (n != "l_shoulder" && n != "r_hand" && n != "r_knee") expected.push_back(n);
  }
  CHECK(names == expected);
}

TEST_CASE("osc: touchdesigner: one float per /p<id>/<joint>:tx|ty|tz channel, presence and motion channels", "[osc]") {
  Encoder enc(TargetFormat{Profile::kTouchDesigner, Units::kMetres, false, {}});
  CHECK(DecodeAll(enc.EncodeEvent(1, UserEvent::kEnter))[0].messages[0].address == "/p1/present");
  const std::vector<Datagram> d = enc.EncodeFrame(FixtureFrame(6, 10));
  const std::vector<DecodedBundle> b = DecodeAll(d);
  REQUIRE(b.size() >= 2);  // 45 joint channels do not fit in one datagram
  for (const DecodedBundle& x : b) {
    REQUIRE(x.messages.size() >= 2);
    CHECK(x.messages[0].address == "/p1/frame");
    CHECK(x.messages[0].Int(0) == 1006);
    CHECK(x.messages[1].address == "/p1/time");
    CHECK(x.messages[1].Float(0) == Approx(5.199998));
  }
  std::vector<DecodedMessage> all = Messages(b, "/p1/");
  std::vector<std::string> channels;
  for (const DecodedMessage& m : all) {
    if (m.address == "/p1/frame" || m.address == "/p1/time") continue;
    channels.push_back(m.address);
    CHECK(m.tags.size() == 1);
    if (m.address == "/p1/motion") CHECK(m.String(0) == "fixture_motion_0");
    if (m.address == "/p1/action") CHECK(m.String(0) == "high arm wave");
    if (m.address == "/p1/present") CHECK(m.Float(0) == 1.0f);
    if (m.address == "/p1/matched") CHECK(m.Float(0) == 1.0f);
    if (m.address == "/p1/confidence") CHECK(m.Float(0) == 0.75f);
    if (m.address == "/p1/hand_l:tx") CHECK(m.Float(0) == Approx((500 - 700 + 6) / 1000.0));
    if (m.address == "/p1/hand_l:tz") CHECK(m.Float(0) == Approx(2.56));
  }
  std::vector<std::string> expected = {"/p1/present", "/p1/matched", "/p1/progress", "/p1/confidence",
                                       "/p1/cost",    "/p1/motion",  "/p1/action"};
  for (const char* j : {"head", "neck", "torso", "shoulder_l", "elbow_l", "hand_l", "shoulder_r", "elbow_r", "hand_r",
                        "hip_l", "knee_l", "foot_l", "hip_r", "knee_r", "foot_r"}) {
    for (const char* axis : {":tx", ":ty", ":tz"}) expected.push_back(std::string("/p1/") + j + axis);
  }
  CHECK(channels == expected);
  CHECK(DecodeAll(enc.EncodeEvent(1, UserEvent::kLeave))[0].messages[0].Float(0) == 0.0f);
}

TEST_CASE("osc: every datagram stays under the limit: long names, huge user ids, all joints, every profile", "[osc]") {
  FrameMessage f = FixtureFrame(5, 10);
  f.users[0].user_id = INT_MAX;
  f.users[0].motion_name = std::string(5000, 'm');
  f.users[0].action = std::string(3000, 'a');
  f.users.push_back(FixtureFrame(7, 10).users[0]);
  StatusMessage s{29.97, std::string(900, 'c'), std::string(2000, 'd'), 123456, 7, 3600.5};
  for (Profile p : {Profile::kDepthcap, Profile::kOsceleton, Profile::kTouchDesigner}) {
    for (int k = 0; k < 8; ++k) {
      const size_t limit = std::vector<size_t>{576, 700, 1000, 1400}[static_cast<size_t>(k / 2)];
      const bool bundles = k % 2 == 0;
      INFO(ProfileName(p) << " under " << limit << (bundles ? ", bundles" : ", plain messages"));
      TargetFormat fmt{p, Units::kMillimetres, false, {}};
      fmt.max_datagram_bytes = limit;
      fmt.bundles = bundles;
      Encoder enc(fmt);
      const std::vector<DecodedBundle> b = DecodeAll(enc.EncodeFrame(f), limit);
      DecodeAll(enc.EncodeStatus(s), limit);
      // Each user's joints arrive once each, in order, however split.
      for (int user : {INT_MAX, 1}) {
        std::vector<std::string> names;
        for (const DecodedBundle& x : b) {
          for (const DecodedMessage& m : x.messages) {
            const std::string depthcap_prefix = "/depthcap/user/" + std::to_string(user) + "/joint/";
            if (m.address.rfind(depthcap_prefix, 0) == 0) names.push_back(m.address.substr(depthcap_prefix.size()));
            if (m.address == "/joint" && m.Int(1) == user) names.push_back(m.String(0));
            const std::string td = "/p" + std::to_string(user) + "/";
            if (m.address.rfind(td, 0) == 0 && m.address.size() > 3 &&
                m.address.substr(m.address.size() - 3) == ":tx") {
              names.push_back(m.address.substr(td.size(), m.address.size() - td.size() - 3));
            }
          }
        }
        if (p == Profile::kDepthcap) CHECK(names == AllJointNames());
        if (p == Profile::kTouchDesigner) CHECK(names.size() == kJointCount);
        if (p == Profile::kOsceleton) CHECK(names.size() == kJointCount - 3);  // three at 0.25
      }
    }
  }
}

TEST_CASE("osc: a split depthcap frame numbers its parts and repeats the header", "[osc]") {
  TargetFormat fmt;
  fmt.max_datagram_bytes = 576;
  Encoder enc(fmt);
  FrameMessage f = FixtureFrame(4, 10);
  f.users[0].motion_name = std::string(400, 'x');
  std::vector<Datagram> d = enc.EncodeFrame(f);
  d.erase(d.begin());  // the enter event
  const std::vector<DecodedBundle> b = DecodeAll(d, 576);
  REQUIRE(b.size() >= 3);
  for (size_t k = 0; k < b.size(); ++k) {
    const DecodedMessage& h = b[k].messages.at(0);
    CHECK(h.address == "/depthcap/user/1/frame");
    CHECK(h.Int(0) == 1004);
    CHECK(h.Int(3) == static_cast<int32_t>(k));
    CHECK(h.Int(4) == static_cast<int32_t>(b.size()));
  }
  const std::vector<DecodedMessage> motion = Messages(b, "/depthcap/user/1/motion");
  REQUIRE(motion.size() == 1);
  CHECK(motion[0].String(1) == std::string(kMaxStringBytes, 'x'));
}

TEST_CASE("osc: long strings are cut at a UTF-8 character boundary", "[osc]") {
  FrameMessage f = FixtureFrame(4, 10);
  std::string e_acute;
  for (int i = 0; i < 100; ++i) e_acute += "\xC3\xA9";  // 200 bytes, 2 per character
  f.users[0].action = e_acute;
  const std::vector<DecodedMessage> m =
      Messages(DecodeAll(Encoder(TargetFormat{}).EncodeFrame(f)), "/depthcap/user/1/motion");
  REQUIRE(m.size() == 1);
  CHECK(m[0].String(2) == e_acute.substr(0, 126));
}

TEST_CASE("osc: heartbeat: /depthcap/status fssiifiii, counters modulo 2^31, off when asked", "[osc]") {
  const StatusMessage s{29.5, "streaming", "demo.db sha256:ab12",   (uint64_t{1} << 31) + 5, 12, 61.25,
                        42,   3,           (uint64_t{1} << 31) + 17};
  for (Profile p : {Profile::kDepthcap, Profile::kOsceleton}) {
    const std::vector<DecodedBundle> b = DecodeAll(Encoder(TargetFormat{p, Units::kMetres, false, {}}).EncodeStatus(s));
    REQUIRE(b.size() == 1);
    REQUIRE(b[0].messages.size() == 1);
    const DecodedMessage& m = b[0].messages[0];
    CHECK(m.address == "/depthcap/status");
    CHECK(m.tags == "fssiifiii");
    CHECK(m.Float(0) == 29.5f);
    CHECK(m.String(1) == "streaming");
    CHECK(m.String(2) == "demo.db sha256:ab12");
    CHECK(m.Int(3) == 5);
    CHECK(m.Int(4) == 12);
    CHECK(m.Float(5) == 61.25f);
    CHECK(m.Int(6) == 42);  // send errors
    CHECK(m.Int(7) == 3);   // users present
    CHECK(m.Int(8) == 17);  // dropped detections, modulo 2^31
  }
  const std::vector<DecodedBundle> td =
      DecodeAll(Encoder(TargetFormat{Profile::kTouchDesigner, Units::kMetres, false, {}}).EncodeStatus(s));
  REQUIRE(td.size() == 1);
  CHECK(Addresses(td[0].messages) ==
        std::vector<std::string>{"/depthcap/status/fps", "/depthcap/status/streaming", "/depthcap/status/frames",
                                 "/depthcap/status/dropped_frames", "/depthcap/status/uptime",
                                 "/depthcap/status/camera", "/depthcap/status/database", "/depthcap/status/send_errors",
                                 "/depthcap/status/users", "/depthcap/status/dropped_detections"});
  CHECK(td[0].messages[1].Float(0) == 1.0f);
  CHECK(td[0].messages[7].Int(0) == 42);
  CHECK(td[0].messages[8].Int(0) == 3);
  CHECK(td[0].messages[9].Int(0) == 17);
  TargetFormat quiet;
  quiet.heartbeat = false;
  CHECK(Encoder(quiet).EncodeStatus(s).empty());
}

TEST_CASE("osc: capture times before the epoch of the camera clock split into floor seconds", "[osc]") {
  FrameMessage f = FixtureFrame(0, 10);
  f.capture_time_us = -1;
  f.frame_number = (uint64_t{1} << 32) + 9;
  const std::vector<DecodedMessage> h =
      Messages(DecodeAll(Encoder(TargetFormat{}).EncodeFrame(f)), "/depthcap/user/1/frame");
  REQUIRE(h.size() == 1);
  CHECK(h[0].Int(0) == 9);
  CHECK(h[0].Int(1) == -1);
  CHECK(h[0].Int(2) == 999999);
}

TEST_CASE("osc: profile and unit names parse, others are named in the error", "[osc]") {
  CHECK(*ParseProfile("depthcap") == Profile::kDepthcap);
  CHECK(*ParseProfile("osceleton") == Profile::kOsceleton);
  CHECK(*ParseProfile("touchdesigner") == Profile::kTouchDesigner);
  CHECK(*ParseUnits("mm") == Units::kMillimetres);
  CHECK(*ParseUnits("m") == Units::kMetres);
  CHECK(*ParseUnits("normalised") == Units::kOsceletonNormalised);
  CHECK(*ParseUnits("normalized") == Units::kOsceletonNormalised);
  const Result<Profile> p = ParseProfile("synapse");
  REQUIRE(!p.ok());
  CHECK(p.status().code() == StatusCode::kInvalidArgument);
  CHECK(p.status().message().find("'synapse'") != std::string::npos);
  const Result<Units> u = ParseUnits("cm");
  REQUIRE(!u.ok());
  CHECK(u.status().message().find("'cm'") != std::string::npos);
  for (Profile x : {Profile::kDepthcap, Profile::kOsceleton, Profile::kTouchDesigner}) {
    CHECK(*ParseProfile(ProfileName(x)) == x);
  }
  for (Units x : {Units::kMillimetres, Units::kMetres, Units::kOsceletonNormalised})
    CHECK(*ParseUnits(UnitsName(x)) == x);
}

TEST_CASE("osc: without bundles every message is a datagram of its own, in the bundles' order", "[osc]") {
  const FrameMessage f = FixtureFrame(4, 10);
  const StatusMessage s{30, "streaming", "demo.db", 5, 0, 2.5, 0};
  for (Profile p : {Profile::kDepthcap, Profile::kOsceleton, Profile::kTouchDesigner}) {
    INFO(ProfileName(p));
    TargetFormat bundled{p, Units::kMetres, false, {}};
    TargetFormat plain = bundled;
    plain.bundles = false;
    Encoder a(bundled), b(plain);
    auto flat = [](const std::vector<DecodedBundle>& bundles) {
      std::vector<DecodedMessage> out;
      for (const DecodedBundle& x : bundles) out.insert(out.end(), x.messages.begin(), x.messages.end());
      return out;
    };
    const std::vector<DecodedBundle> pb = DecodeAll(b.EncodeFrame(f));
    for (const DecodedBundle& x : pb) {
      CHECK_FALSE(x.bundle);
      CHECK(x.messages.size() == 1);
    }
    std::vector<DecodedMessage> from_bundles = flat(DecodeAll(a.EncodeFrame(f)));
    std::vector<DecodedMessage> from_plain = flat(pb);
    if (p == Profile::kTouchDesigner) {
      // Two bundles, each repeating /p1/frame and /p1/time: the plain stream has them once.
      std::vector<DecodedMessage> once;
      size_t headers = 0;
      for (const DecodedMessage& m : from_bundles) {
        const bool header = m.address == "/p1/frame" || m.address == "/p1/time";
        if (!header || ++headers <= 2) once.push_back(m);
      }
      from_bundles = once;
    }
    CHECK(Addresses(from_plain) == Addresses(from_bundles));
    CHECK(from_plain == from_bundles);
    for (const DecodedBundle& x : DecodeAll(b.EncodeStatus(s))) CHECK_FALSE(x.bundle);
    for (const DecodedBundle& x : DecodeAll(b.EncodeEvent(1, UserEvent::kLeave))) CHECK_FALSE(x.bundle);
  }
}

TEST_CASE("osc: EncodeLeaveAll says every announced user left, once, and the next frame enters again", "[osc]") {
  for (Profile p : {Profile::kDepthcap, Profile::kOsceleton, Profile::kTouchDesigner}) {
    INFO(ProfileName(p));
    Encoder enc(TargetFormat{p, Units::kMetres, false, {}});
    CHECK(enc.EncodeLeaveAll().empty());  // nobody announced
    FrameMessage f = FixtureFrame(0, 10);
    f.users.push_back(f.users[0]);
    f.users[1].user_id = 2;
    enc.EncodeFrame(f);
    const std::vector<DecodedMessage> leaves = Messages(DecodeAll(enc.EncodeLeaveAll()), "/");
    REQUIRE(leaves.size() == 2);
    if (p == Profile::kDepthcap) {
      CHECK(Addresses(leaves) == std::vector<std::string>{"/depthcap/user/leave", "/depthcap/user/leave"});
      CHECK(leaves[0].Int(0) == 1);
      CHECK(leaves[1].Int(0) == 2);
    } else if (p == Profile::kOsceleton) {
      CHECK(Addresses(leaves) == std::vector<std::string>{"/lost_user", "/lost_user"});
    } else {
      CHECK(Addresses(leaves) == std::vector<std::string>{"/p1/present", "/p2/present"});
      CHECK(leaves[0].Float(0) == 0.0f);
    }
    CHECK(enc.EncodeLeaveAll().empty());
    const std::vector<DecodedBundle> again = DecodeAll(enc.EncodeFrame(FixtureFrame(1, 10)));
    const std::string enter = p == Profile::kDepthcap    ? "/depthcap/user/enter"
                              : p == Profile::kOsceleton ? "/new_user"
                                                         : "/p1/present";
    REQUIRE(!again.empty());
    CHECK(again[0].messages[0].address == enter);
  }
}

TEST_CASE("osc: the datagram limit is kept within 576..9000 bytes", "[osc]") {
  FrameMessage f = FixtureFrame(2, 10);
  TargetFormat big{Profile::kTouchDesigner, Units::kMetres, false, {}};
  big.max_datagram_bytes = 100000;
  CHECK(Encoder(big).format().max_datagram_bytes == kMaxMaxDatagramBytes);
  // 9000 bytes hold the whole touchdesigner frame (two datagrams at 1400).
  std::vector<Datagram> d = Encoder(big).EncodeFrame(f);
  CHECK(d.size() == 2);  // the enter event and one frame datagram
  for (const Datagram& x : d) CHECK(x.size() < kMaxMaxDatagramBytes);
  TargetFormat small = big;
  small.max_datagram_bytes = 10;
  CHECK(Encoder(small).format().max_datagram_bytes == kMinMaxDatagramBytes);
}

TEST_CASE("osc: the osceleton profile's own units are OSCeleton's normalised ones", "[osc]") {
  CHECK(DefaultUnits(Profile::kOsceleton) == Units::kOsceletonNormalised);
  CHECK(DefaultUnits(Profile::kDepthcap) == Units::kMetres);
  CHECK(DefaultUnits(Profile::kTouchDesigner) == Units::kMetres);
}
