// The association trace survives a write/read round trip, and bad files name the line.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/trace_io.hpp"
#include "mot3d/tracker.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace mot3d;

TEST(TraceIo, RoundTripOfARealTrackerTrace) {
  Tracker tracker(ground_preset());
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
  std::ofstream(dir + "/t.jsonl") << "{\"format\":\"mot3d-trace\",\"version\":2}\n{\"sequence\":\"0000\",\"frame\":1}\n";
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

namespace {

std::string trace_error(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir + "/" + name) << text;
  try {
    io::read_trace(dir + "/" + name);
  } catch (const io::ParseError& e) {
    const std::string what = e.what(), prefix = dir + "/";
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;  // "name:line: ..."
  }
  return "no error";
}

const char* kFrameHead = "{\"sequence\":\"0000\",\"frame\":1,\"time\":0.1,\"tracklets\":[],\"decisions\":[],";

}  // namespace

TEST(TraceIo, OldAndUnknownVersionsAreRejected) {
  const std::string dir = mot3d::test::temp_dir("tracever");
  EXPECT_EQ(trace_error(dir, "v1.jsonl", "{\"format\":\"mot3d-trace\",\"version\":1}\n")
                .rfind("v1.jsonl:1: mot3d-trace version 1 is not supported: this build reads version 2", 0),
            0u);
  EXPECT_EQ(trace_error(dir, "v9.jsonl", "{\"format\":\"mot3d-trace\",\"version\":9}\n").rfind("v9.jsonl:1: mot3d-trace version 9", 0), 0u);
  EXPECT_EQ(trace_error(dir, "none.jsonl", "{\"format\":\"mot3d-trace\"}\n").rfind("none.jsonl:1: mot3d-trace version (none)", 0), 0u);
}

TEST(TraceIo, TypedLabelsAndBlocksAreWrittenByName) {
  FrameTrace t;
  CategoryTrace c;
  c.category = Category::Car;
  c.global.row_labels = {TraceLabel::tracklet(4), TraceLabel::detection(2)};
  c.global.col_labels = {TraceLabel::tracklet(7), TraceLabel::tracklet(4)};
  c.global.entries = {{0, 0, -1, 0, 1, TraceBlock::Merge}, {0, 1, 0, 0, 0.3, TraceBlock::Terminate},
                      {1, 1, -2, 0, 2, TraceBlock::Extend}};
  t.categories.push_back(c);
  const std::string line = io::trace_line("0000", t);
  EXPECT_NE(line.find("\"rows\":[\"t4\",\"d2\"]"), std::string::npos) << line;
  EXPECT_NE(line.find("\"merge\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"terminate\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"extend\""), std::string::npos) << line;
  const std::string dir = mot3d::test::temp_dir("tracetyped");
  {
    io::TraceWriter w(dir + "/0000.trace.jsonl");
    w.write("0000", t);
    w.commit();
  }
  const auto back = io::read_trace(dir + "/0000.trace.jsonl");
  ASSERT_EQ(back.size(), 1u);
  const TraceMatrix& g = back[0].trace.categories.at(0).global;
  EXPECT_EQ(g.row_labels, c.global.row_labels);
  EXPECT_TRUE(g.row_labels[1].is_detection());
  EXPECT_EQ(g.row_labels[1].value, 2);
  EXPECT_EQ(g.entries.at(2).block, TraceBlock::Extend);
  // Bad labels and blocks name the line.
  const std::string head = "{\"format\":\"mot3d-trace\",\"version\":2}\n";
  const std::string matrix_tail = "\"entries\":[],\"assignment\":[],\"gated_out\":0}";
  EXPECT_EQ(trace_error(dir, "lab.jsonl",
                        head + kFrameHead + "\"categories\":[{\"category\":\"Car\",\"local\":{\"rows\":[\"-1\"],\"cols\":[]," +
                            matrix_tail + ",\"global\":{\"rows\":[],\"cols\":[]," + matrix_tail + "}]}\n")
                .rfind("lab.jsonl:2: label '-1' is neither", 0),
            0u);
  EXPECT_EQ(trace_error(dir, "blk.jsonl",
                        head + kFrameHead +
                            "\"categories\":[{\"category\":\"Car\",\"local\":{\"rows\":[\"t1\"],\"cols\":[\"d0\"],"
                            "\"entries\":[[0,0,0,0,0,\"L\"]],\"assignment\":[],\"gated_out\":0},\"global\":{\"rows\":[],\"cols\":[]," +
                            matrix_tail + "}]}\n")
                .rfind("blk.jsonl:2: unknown block 'L'", 0),
            0u);
}

// Frame numbers, IDs and indices are bounded where they are read: negative frames, IDs or
// detection indices and assignments outside their matrix are refused, naming line and field.
TEST(TraceIo, FieldsOutsideTheirBoundsAreRefused) {
  const std::string dir = mot3d::test::temp_dir("tracebounds");
  const std::string head = "{\"format\":\"mot3d-trace\",\"version\":2}\n";
  const std::string empty_matrix = "{\"rows\":[],\"cols\":[],\"entries\":[],\"assignment\":[],\"gated_out\":0}";
  auto frame = [&](const std::string& frame_no, const std::string& local, const std::string& decisions,
                   const std::string& tracklets = "[]") {
    return head + "{\"sequence\":\"0000\",\"frame\":" + frame_no + ",\"time\":0.1,\"tracklets\":" + tracklets +
           ",\"decisions\":" + decisions + ",\"categories\":[{\"category\":\"Car\",\"local\":" + local +
           ",\"global\":" + empty_matrix + "}]}\n";
  };
  const std::string one_by_one = "{\"rows\":[\"t1\"],\"cols\":[\"d0\"],\"entries\":[[0,0,0,0,0.5,\"local\"]],\"assignment\":[[0,0]],"
                                 "\"gated_out\":0}";
  const std::string birth = "[{\"event\":\"birth\",\"category\":\"Car\",\"track\":1,\"other\":-1,\"det\":0,\"position\":0,\"size\":0}]";
  EXPECT_EQ(trace_error(dir, "ok.jsonl", frame("3", one_by_one, birth)), "no error");
  EXPECT_EQ(trace_error(dir, "frame.jsonl", frame("-3", one_by_one, birth)),
            "frame.jsonl:2: 'frame' = -3 is outside [0, 1000000]");
  EXPECT_EQ(trace_error(dir, "asg.jsonl",
                        frame("3", "{\"rows\":[\"t1\"],\"cols\":[\"d0\"],\"entries\":[],\"assignment\":[[0,-1]],\"gated_out\":0}", birth)),
            "asg.jsonl:2: 'assignment column' = -1 is outside [0, 0]");
  EXPECT_EQ(trace_error(dir, "asg2.jsonl",
                        frame("3", "{\"rows\":[\"t1\"],\"cols\":[\"d0\"],\"entries\":[],\"assignment\":[[1,0]],\"gated_out\":0}", birth)),
            "asg2.jsonl:2: 'assignment row' = 1 is outside [0, 0]");
  EXPECT_EQ(trace_error(dir, "gated.jsonl",
                        frame("3", "{\"rows\":[],\"cols\":[],\"entries\":[],\"assignment\":[],\"gated_out\":-2}", birth)),
            "gated.jsonl:2: 'gated_out' = -2 is outside [0, 2147483647]");
  std::string bad_det = birth;
  bad_det.replace(bad_det.find("\"det\":0"), 7, "\"det\":-5");
  EXPECT_EQ(trace_error(dir, "det.jsonl", frame("3", one_by_one, bad_det)), "det.jsonl:2: 'det' = -5 is outside [-1, 2147483647]");
  std::string bad_track = birth;
  bad_track.replace(bad_track.find("\"track\":1"), 9, "\"track\":-1");
  EXPECT_EQ(trace_error(dir, "track.jsonl", frame("3", one_by_one, bad_track)),
            "track.jsonl:2: 'track' = -1 is outside [0, 1000000000]");
}
