// The association trace survives a write/read round trip, and bad files name the line.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/trace_io.hpp"
#include "mot3d/tracker.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace mot3d;

TEST(TraceIo, RoundTripOfARealTrackerTrace) {
  Tracker tracker(kitti_preset());
  const std::string dir = mot3d::test::temp_dir("trace");
  io::TraceWriter w(dir + "/0000.trace.jsonl");
  std::vector<FrameTrace> written;
  for (int f = 0; f < 12; ++f) {
    std::vector<Detection> dets;
    for (int k = 0; k < 3; ++k) {
      if (f == 5 && k == 1) continue;  // a miss
      Detection d;
      d.category = k == 2 ? Category::Pedestrian : Category::Car;
      d.box = {10.0 * k + 0.8 * f, 2.0 * k, 0.8, 4, 1.8, 1.6, 0.1};
      d.score = 1;
      dets.push_back(d);
    }
    FrameTrace t;
    tracker.step(f, 0.1 * f, dets, std::nullopt, &t);
    w.write("0000", t);
    written.push_back(t);
  }
  w.commit();
  const auto back = io::read_trace(dir + "/0000.trace.jsonl");
  ASSERT_EQ(back.size(), written.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(io::trace_line("0000", back[i].trace), io::trace_line("0000", written[i])) << "frame " << i;
  }
  // Something happened worth tracing: births, local matches and a missed frame.
  bool birth = false, local = false, missed = false;
  for (const auto& f : back)
    for (const auto& d : f.trace.decisions) {
      birth |= d.event == TraceEvent::Birth;
      local |= d.event == TraceEvent::LocalMatch;
      missed |= d.event == TraceEvent::Missed;
    }
  EXPECT_TRUE(birth && local && missed);
}

TEST(TraceIo, MalformedLinesNameTheLine) {
  const std::string dir = mot3d::test::temp_dir("tracebad");
  std::ofstream(dir + "/t.jsonl") << "{\"format\":\"mot3d-trace\",\"version\":1}\n{\"sequence\":\"0000\",\"frame\":1}\n";
  try {
    io::read_trace(dir + "/t.jsonl");
    FAIL() << "no error";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("t.jsonl:2:"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/empty.jsonl") << "";
  EXPECT_THROW(io::read_trace(dir + "/empty.jsonl"), io::ParseError);
  EXPECT_THROW(io::trace_event_from_string("teleport"), std::invalid_argument);
}
