#include <catch2/catch.hpp>

#include <thread>

#include "app/depthcapd/mailbox.h"

using namespace depthcap;
using namespace depthcap::daemon;
using namespace std::chrono_literals;

namespace {

CapturedFrame Numbered(uint64_t n) {
  CapturedFrame f;
  f.frame.frame_number = n;
  f.arrived = std::chrono::steady_clock::now();
  return f;
}

}  // namespace

TEST_CASE("the newest frame replaces an unconsumed one and the drop is counted", "[daemon][mailbox]") {
  FrameMailbox box;
  CHECK_FALSE(box.Offer(Numbered(1)));
  CHECK(box.Offer(Numbered(2)));
  CHECK(box.Offer(Numbered(3)));
  CHECK(box.dropped() == 2);
  CHECK(box.offered() == 3);
  const auto f = box.Take(0ms);
  REQUIRE(f);
  CHECK(f->frame.frame_number == 3);
  CHECK_FALSE(box.Take(0ms));
}

TEST_CASE("in deterministic mode the producer waits for the consumer: nothing is dropped", "[daemon][mailbox]") {
  FrameMailbox box;
  constexpr uint64_t kFrames = 200;
  std::thread producer([&] {
    for (uint64_t i = 0; i < kFrames; ++i) REQUIRE(box.PutWaiting(Numbered(i)));
  });
  std::vector<uint64_t> got;
  for (int guard = 0; got.size() < kFrames && guard < 100000; ++guard) {
    if (auto f = box.Take(10ms)) got.push_back(f->frame.frame_number);
  }
  producer.join();
  REQUIRE(got.size() == kFrames);
  for (uint64_t i = 0; i < kFrames; ++i) CHECK(got[i] == i);
  CHECK(box.dropped() == 0);
}

TEST_CASE("closing wakes a waiting producer and consumer", "[daemon][mailbox]") {
  FrameMailbox box;
  REQUIRE(box.PutWaiting(Numbered(1)));
  bool put = true;
  std::thread producer([&] { put = box.PutWaiting(Numbered(2)); });
  box.Close();
  producer.join();
  CHECK_FALSE(put);
  CHECK(box.Take(0ms));        // what was in the slot stays takeable
  CHECK_FALSE(box.Take(10s));  // returns at once: closed
  CHECK_FALSE(box.Offer(Numbered(3)));
}

TEST_CASE("a poke ends a wait without a frame", "[daemon][mailbox]") {
  FrameMailbox box;
  std::thread poker([&] { box.Poke(); });
  poker.join();
  CHECK_FALSE(box.Take(10s));
}
