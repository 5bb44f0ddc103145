// Recording, saving, loading and rendering replays as terminal frames.
#include <gtest/gtest.h>

#include <sstream>

#include "simplesoccer/config.hpp"
#include "simplesoccer/render.hpp"
#include "simplesoccer/replay.hpp"
#include "support.hpp"
#include "support/error_of.hpp"
#include "support/fifo.hpp"
#include "support/scratch_dir.hpp"

namespace ss = simplesoccer;

namespace {

TEST(Replay, RecordsEveryTickWithEvents) {
  const ss::Replay r = ss::play_demo(ss::default_config(), 1, 0, 2);
  ASSERT_FALSE(r.frames.empty());
  EXPECT_EQ(r.frames.front().tick, 0);
  EXPECT_EQ(static_cast<int>(r.frames.size()), r.frames.back().tick + 1);
  EXPECT_EQ(r.teams.size(), 1U);
  int kicks = 0, goals = 0;
  for (const ss::Frame& f : r.frames) {
    kicks += f.kicker >= 0 ? 1 : 0;
    goals += f.goal_for >= 0 ? 1 : 0;
  }
  EXPECT_GT(kicks, 0);
  EXPECT_EQ(goals, r.frames.back().score[0]);
  EXPECT_EQ(r.end_reason, "goal_target");
}

TEST(Replay, TextRoundTripIsExact) {
  const ss::Replay r = ss::play_demo(ss::default_config(), 2, 3, 4);
  std::ostringstream first;
  ss::write_replay(first, r);
  std::istringstream in(first.str());
  const ss::Replay back = ss::read_replay(in, "mem");
  std::ostringstream second;
  ss::write_replay(second, back);
  EXPECT_EQ(first.str(), second.str());
  EXPECT_EQ(back.teams.size(), 5U);
  EXPECT_EQ(back.frames.size(), r.frames.size());
}

TEST(Replay, MalformedInputNamesTheLine) {
  std::istringstream in("simplesoccer-replay 1\nfield 61 31 7 5\nteams W\nframe 0 30 15 0 0 -1 -1 3\n");
  try {
    ss::read_replay(in, "bad.replay");
    FAIL();
  } catch (const ss::ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.replay:4:"), std::string::npos) << e.what();
  }
  std::istringstream truncated(
      "simplesoccer-replay 1\nfield 61 31 7 5\nteams W\nframe 0 30 15 0 0 -1 -1 3 4 0\n");
  EXPECT_THROW(ss::read_replay(truncated, "t"), ss::ReplayError);
  std::istringstream wrong("hello\n");
  EXPECT_THROW(ss::read_replay(wrong, "t"), ss::ReplayError);
}

// A giant field (a viewer would hang drawing it) and an end text that is not a word are
// located errors.
TEST(Replay, HostileFieldsAndEndTextsAreRefused) {
  const auto error = [](const std::string& text) {
    std::istringstream in(text);
    return test_support::error_of([&] { ss::read_replay(in, "hostile.replay"); });
  };
  const std::string frame = "frame 0 30 15 0 0 -1 -1 3 4 0\n";
  EXPECT_NE(error("simplesoccer-replay 1\nfield 100000 100000 7 5\nteams W\n" + frame + "end x\n")
                .find("hostile.replay:2: field out of range"),
            std::string::npos);
  EXPECT_NE(error("simplesoccer-replay 1\nfield 61 31 7 5\nteams W\n" + frame + "end </script>\n")
                .find("hostile.replay:5: the end reason must be a word"),
            std::string::npos);
  EXPECT_EQ(error("simplesoccer-replay 1\nfield 61 31 7 5\nteams W\n" + frame + "end goal_target\n"), "");
}

TEST(Terminal, FrameShowsFieldPlayersAndBall) {
  ss::Game g(ss::default_config(), 1, 1, 1);
  g.place_player(0, {10, 5}, 0.0);
  g.place_player(1, {50, 20}, 180.0);
  g.place_ball({30, 15});
  ss::Recorder rec(g);
  const std::string text = ss::render_frame(rec.finish(), 0, false);
  std::istringstream lines(text);
  std::string status, line;
  std::getline(lines, status);
  EXPECT_NE(status.find("tick 0/0"), std::string::npos) << status;
  EXPECT_NE(status.find("west 0 - 0 east"), std::string::npos);
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 33U);  // 31 rows plus the walls
  for (const auto& row : rows) ASSERT_EQ(row.size(), 63U);
  EXPECT_EQ(rows[0], std::string(63, '#'));
  EXPECT_EQ(rows[1 + 5][1 + 10], 'a');
  EXPECT_EQ(rows[1 + 20][1 + 50], 'A');
  EXPECT_EQ(rows[1 + 15][1 + 30], 'o');
  EXPECT_EQ(rows[1 + 15][0], '[');  // goal mouth rows 12..18
  EXPECT_EQ(rows[1 + 11][0], '#');
  EXPECT_EQ(rows[1 + 12][62], ']');
  EXPECT_EQ(rows[1 + 2][1 + 30], ':');
  const std::string colour = ss::render_frame(rec.replay(), 0, true);
  EXPECT_NE(colour.find("\x1b["), std::string::npos);
}

}  // namespace

namespace {

// The simulator's own readers (replays for watch and html, configurations for demo --config)
// refuse a FIFO or a device at once instead of blocking or reading /dev/zero until memory runs out.
TEST(Replay, AFifoOrADeviceIsRefusedWithoutBlocking) {
  const test_support::ScratchDir dir("replay-fifo");
  const auto fifo = test_support::make_fifo(dir.path());
  for (const std::string& path : {fifo.string(), std::string("/dev/zero")}) {
    const std::string replay =
        test_support::error_without_blocking(fifo, [&] { simplesoccer::load_replay(path); });
    EXPECT_NE(replay.find(path + ": the replay: not a regular file"), std::string::npos) << replay;
    const std::string config =
        test_support::error_without_blocking(fifo, [&] { simplesoccer::load_config(path); });
    EXPECT_NE(config.find(path + ": the configuration file: not a regular file"), std::string::npos)
        << config;
  }
}

}  // namespace
