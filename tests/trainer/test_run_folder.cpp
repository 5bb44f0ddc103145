// The run folder's tables: what evolve writes, series reads back by header name, and bad
// tables give errors that name the file, the line and the column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <vector>

#include "brain/text_io.hpp"
#include "run/compare.hpp"
#include "run_folder/files.hpp"
#include "run_folder/run_folder.hpp"
#include "support/error_of.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fsys = std::filesystem;
using test_support::error_of;

class RunFolder : public ::testing::Test {
 protected:
  fsys::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  test_support::ScratchDir scratch_{"run-folder-test"};
  fsys::path dir_ = scratch_.path();
};

ga::GenerationStats stats(int g) {
  ga::GenerationStats s;
  s.generation = g;
  s.average_fitness = 0.912345678912 - g * 0.01;
  s.best_fitness = 0.25;
  for (std::size_t k = 0; k < s.goal_histogram.size(); ++k) s.goal_histogram[k] = static_cast<int>(k * 3 + g);
  s.average_length = 31.5;
  s.average_rules = 7.25;
  s.average_valid_rules = 3.125;
  s.premise_pool = 40 + g;
  s.consequent_pool = 30;
  s.invalid = g;
  return s;
}

// An output file in a folder that does not exist yet (trainer calibrate --out runs/x.yaml in a
// fresh clone) is written, its folder made, rather than lost after the work that produced it.
TEST_F(RunFolder, AnOutputFilesMissingFolderIsMade) {
  run_folder::write_atomically(dir_ / "new" / "deeper" / "out.txt", "text\n");
  EXPECT_EQ(brain::read_text_file(dir_ / "new" / "deeper" / "out.txt"), "text\n");
  std::ofstream(dir_ / "plain") << "a file";
  EXPECT_NE(error_of([&] {
              run_folder::write_atomically(dir_ / "plain" / "out.txt", "x");
            }).find("plain/out.txt: cannot create"),
            std::string::npos);
}

TEST_F(RunFolder, GenerationsReadBackAsWritten) {
  const std::string csv = run_folder::generations_csv({stats(0), stats(1), stats(2)});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "generation,average_fitness,best_fitness,goals_0,goals_1,goals_2,goals_3,goals_4,goals_5,goals_6,"
            "goals_7,"
            "goals_8,goals_more_than_8,average_length,average_rules,average_valid_rules,premise_pool,"
            "consequent_pool,invalid");
  const auto back = run_folder::read_generations(write("generations.csv", csv));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[2].goal_histogram, stats(2).goal_histogram);
  EXPECT_EQ(back[1].premise_pool, 41);
  EXPECT_EQ(run_folder::generations_csv(back), csv);
}

TEST_F(RunFolder, ColumnsAreFoundByNameNotPosition) {
  write("trials.csv",
        "final_average_fitness,best_goals,trial,best_fitness,generations\n0.75,3,1,0.1666666667,25\n0.8,1,2,"
        "0.5,25\n");
  const auto trials = run_folder::read_trials(dir_);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].trial, 1);
  EXPECT_EQ(trials[0].generations, 25);
  EXPECT_DOUBLE_EQ(trials[0].best_goals, 3);
  EXPECT_DOUBLE_EQ(trials[1].best_fitness, 0.5);
  EXPECT_DOUBLE_EQ(trials[1].final_average_fitness, 0.8);
}

TEST_F(RunFolder, TrialsReadBackAsWritten) {
  const std::vector<run_folder::TrialSummary> rows{{1, 25, 0.083333333333, 6, 0.61}, {2, 12, 1, 0, 0.99}};
  write("trials.csv", run_folder::trials_csv(rows));
  EXPECT_EQ(run_folder::trials_csv(run_folder::read_trials(dir_)), run_folder::trials_csv(rows));
}

TEST_F(RunFolder, BadTablesNameFileLineAndColumn) {
  const auto garbage = write("g.csv", "generation,best_fitness\n0,0.5\n1,zebra\n");
  EXPECT_NE(error_of([&] {
              run_folder::Table::read(garbage).number(1, "best_fitness");
            }).find("g.csv:3: column 'best_fitness': not a number: 'zebra'"),
            std::string::npos);
  const auto missing = write("m.csv", "generation,average_fitness\n0,0.5\n");
  EXPECT_NE(
      error_of([&] { run_folder::read_generations(missing); }).find("column 'best_fitness': no such column"),
      std::string::npos);
  const auto truncated =
      write("t.csv", "trial,generations,best_fitness,best_goals,final_average_fitness\n1,25,0.5\n");
  EXPECT_NE(error_of([&] { run_folder::Table::read(truncated); }).find("t.csv:2: 3 cells, the header has 5"),
            std::string::npos);
  EXPECT_NE(error_of([&] { run_folder::read_trials(dir_ / "nowhere"); }).find("cannot open"),
            std::string::npos);
}

TEST_F(RunFolder, EpisodesOfARepeatedGenerationAreReplaced) {
  robocup::EpisodeLog l;
  l.seed = 42;
  l.fitness = 0.5;
  l.result.goals = 1;
  const fsys::path file = dir_ / "episodes.csv";
  run_folder::write_episodes(file, 0, {{l}, {l}});
  run_folder::write_episodes(file, 1, {{l}, {l}});
  run_folder::write_episodes(file, 1, {{l}, {l}});  // generation 1 played again after a resume
  const run_folder::Table t = run_folder::Table::read(file);
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.integer(1, "generation"), 0);
  EXPECT_EQ(t.integer(2, "generation"), 1);
  EXPECT_EQ(t.integer(3, "individual"), 1);
  EXPECT_EQ(t.text(3, "end"), "time_up");
  EXPECT_EQ(t.seed(3, "seed"), 42u);
}

// A trainer killed while it saved leaves write_atomically's temporary file; a resume removes it
// and nothing else.
TEST_F(RunFolder, AResumeRemovesTheUnfinishedWritesOfAKilledTrainer) {
  fsys::create_directories(dir_ / "trial-01");
  std::ofstream(dir_ / "trial-01" / "checkpoint.txt.tmp.RN1vXy") << "half";
  std::ofstream(dir_ / "trials.csv.tmp.a1B2c3") << "half";
  std::ofstream(dir_ / "trial-01" / "checkpoint.txt") << "whole";
  std::ofstream(dir_ / "notes.tmp.txt") << "a user's";
  run_folder::remove_unfinished_writes(dir_);
  EXPECT_FALSE(fsys::exists(dir_ / "trial-01" / "checkpoint.txt.tmp.RN1vXy"));
  EXPECT_FALSE(fsys::exists(dir_ / "trials.csv.tmp.a1B2c3"));
  EXPECT_TRUE(fsys::exists(dir_ / "trial-01" / "checkpoint.txt"));
  EXPECT_TRUE(fsys::exists(dir_ / "notes.tmp.txt"));
}

// A run of 1.0.0 resumes: its rows keep their cells, with the columns it did not have left empty.
TEST_F(RunFolder, EpisodeLogsOfTheFirstReleaseKeepTheirRowsUnderTheNewColumns) {
  const fsys::path file = dir_ / "episodes.csv";
  std::ofstream(file) << "generation,individual,seed,fitness,goals,kicks,cycles,end,start_x,start_y\n"
                      << "0,0,7,0.5,1,4,90,target_goals,-20,3\n";
  robocup::EpisodeLog l;
  l.result.shots = 2;
  l.result.closest_to_goal = 6.5;
  run_folder::write_episodes(file, 1, {{l}});
  EXPECT_NO_THROW(run_folder::check_episodes(file));
  const run_folder::Table t = run_folder::Table::read(file);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.line(0), "0,0,7,0.5,1,4,90,target_goals,-20,3,,");
  EXPECT_EQ(t.text(0, "shots"), "");
  EXPECT_EQ(t.integer(1, "shots"), 2);
  EXPECT_EQ(t.number(1, "closest"), 6.5);
  std::ofstream(file, std::ios::app) << "2,0,1,0.5,0,0,10,lost,0,0,many,3\n";
  EXPECT_NE(error_of([&] { run_folder::check_episodes(file); }).find("episodes.csv:4: column 'shots'"),
            std::string::npos);
}

TEST_F(RunFolder, DamagedEpisodeLogsAreFoundBeforeAnyPlay) {
  robocup::EpisodeLog l;
  l.seed = 12612740072060474475ull;  // seeds use all 64 bits
  const fsys::path file = dir_ / "episodes.csv";
  run_folder::write_episodes(file, 0, {{l}, {l}});
  EXPECT_NO_THROW(run_folder::check_episodes(file));
  EXPECT_NO_THROW(run_folder::check_episodes(dir_ / "none.csv"));  // a run without episodes yet
  std::ofstream(file, std::ios::app) << "zebra,0,1,0.5,0,0,10,time_up,0,0,0,0\n";
  EXPECT_NE(error_of([&] { run_folder::check_episodes(file); }).find("episodes.csv:4: column 'generation'"),
            std::string::npos);
  run_folder::write_episodes(dir_ / "cut.csv", 0, {{l}});
  std::ofstream(dir_ / "cut.csv", std::ios::app) << "1,0,77,0.5,0\n";  // a truncated row
  EXPECT_NE(error_of([&] { run_folder::check_episodes(dir_ / "cut.csv"); }).find("cut.csv:3: 5 cells"),
            std::string::npos);
}

TEST(TrialDir, IsZeroPadded) {
  EXPECT_EQ(run_folder::trial_dir(3), "trial-03");
  EXPECT_EQ(run_folder::trial_dir(123), "trial-123");
}

TEST(FormatNumber, GeneralAndFixed) {
  EXPECT_EQ(brain::format_number(0.1), "0.10000000000000001");  // 17 digits round-trip
  EXPECT_EQ(brain::format_number(0.123456789, 4), "0.1235");
  EXPECT_EQ(brain::format_number(2.0 / 3, 3, brain::Notation::Fixed), "0.667");
  EXPECT_EQ(brain::format_number(1e300, 0, brain::Notation::Fixed).size(), 301u);  // no fixed-size buffer
}

// trainer compare: two runs' trials side by side, generation by generation.
TEST_F(RunFolder, CompareGivesEachRunsMeanSpreadAndRangeOverItsTrials) {
  const auto trial = [&](const std::string& run, int t, std::vector<double> averages, double best) {
    std::vector<ga::GenerationStats> h;
    for (std::size_t g = 0; g < averages.size(); ++g) {
      h.push_back(stats(static_cast<int>(g)));
      h.back().average_fitness = averages[g];
      h.back().best_fitness = best;
    }
    fsys::create_directories(dir_ / run / run_folder::trial_dir(t));
    write(run + "/" + run_folder::trial_dir(t) + "/generations.csv", run_folder::generations_csv(h));
  };
  trial("random", 1, {1.0, 0.9}, 0.8);
  trial("random", 2, {0.8, 0.7}, 0.6);
  trial("seeded", 1, {0.4, 0.3, 0.2}, 0.1);
  run::CompareOptions o{{(dir_ / "random").string(), (dir_ / "seeded").string()}, (dir_ / "out").string()};
  const auto arms = run::compare(o);
  ASSERT_EQ(arms.size(), 2u);
  ASSERT_EQ(arms[0].size(), 2u);
  EXPECT_EQ(arms[0][0].trials, 2);
  EXPECT_DOUBLE_EQ(arms[0][0].average_mean, 0.9);
  EXPECT_NEAR(arms[0][0].average_sd, 0.141421356, 1e-6);
  EXPECT_DOUBLE_EQ(arms[0][1].average_min, 0.7);
  EXPECT_DOUBLE_EQ(arms[0][1].best_max, 0.8);
  EXPECT_EQ(arms[1].size(), 3u);
  EXPECT_DOUBLE_EQ(arms[1][2].average_mean, 0.2);
  const std::string md = brain::read_text_file(dir_ / "out" / "compare.md");
  EXPECT_NE(md.find("| 0 | 0.9000 ± 0.1414 [0.8000, 1.0000] | 0.7000 ± 0.1414"), std::string::npos) << md;
  EXPECT_NE(md.find("seeded 0.4444"), std::string::npos) << md;  // 0.4 / 0.9
  for (const char* f : {"compare.csv", "average.svg", "best.svg"})
    EXPECT_TRUE(fsys::exists(dir_ / "out" / f)) << f;
  EXPECT_NE(error_of([&] {
              run::compare({{(dir_ / "random").string(), dir_.string()}, (dir_ / "x").string()});
            }).find("not a run folder"),
            std::string::npos);
}

}  // namespace

namespace {

// trainer compare reads run folders as the run-folder reader does: a header-only history, a value
// no run writes (NaN, infinities, negative or above-1 fitness, a generation out of its place) is
// an error naming the file, line and column; names with a comma or a bar keep both tables whole.
class CompareInput : public RunFolder {};

TEST_F(CompareInput, BadHistoriesAreLocatedErrorsAndNamesKeepTheTablesWhole) {
  const std::string good = run_folder::generations_csv({stats(0), stats(1)});
  const std::string header = good.substr(0, good.find('\n') + 1);
  const auto run_with = [&](const std::string& run, const std::string& csv) {
    fsys::create_directories(dir_ / run / run_folder::trial_dir(1));
    write(run + "/" + run_folder::trial_dir(1) + "/generations.csv", csv);
    return (dir_ / run).string();
  };
  const std::string ok = run_with("ok", good);
  const auto error = [&](const std::string& csv) {
    const std::string bad = run_with("bad", csv);
    return error_of([&] { run::compare({{ok, bad}, (dir_ / "out").string()}); });
  };
  EXPECT_NE(error(header).find("generations.csv: no generation"), std::string::npos);
  const auto with = [&](int column, const std::string& value) {  // row 2 (generation 1), one cell replaced
    std::vector<std::string> lines;
    std::istringstream in(good);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::vector<std::string> cells;
    std::istringstream row(lines[2]);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    cells[static_cast<std::size_t>(column)] = value;
    std::string joined;
    for (const std::string& c : cells) joined += (joined.empty() ? "" : ",") + c;
    return lines[0] + "\n" + lines[1] + "\n" + joined + "\n";
  };
  for (const auto& [column, value, name] :
       std::vector<std::tuple<int, std::string, std::string>>{{1, "nan", "average_fitness"},
                                                              {1, "-inf", "average_fitness"},
                                                              {2, "-0.5", "best_fitness"},
                                                              {2, "1.5", "best_fitness"},
                                                              {0, "2000000000000", "generation"},
                                                              {0, "5", "generation"},
                                                              {3, "-7", "goals_0"}}) {
    const std::string e = error(with(column, value));
    EXPECT_NE(e.find("generations.csv:3: column '" + name + "'"), std::string::npos) << value << ": " << e;
  }

  const std::string comma = run_with("a,b", good), bar = run_with("c|d", good);
  run::compare({{comma, bar}, (dir_ / "names").string()});
  const std::string csv = brain::read_text_file(dir_ / "names" / "compare.csv");
  EXPECT_NE(csv.find("\n\"a,b\",0,"), std::string::npos) << csv;
  const std::string md = brain::read_text_file(dir_ / "names" / "compare.md");
  EXPECT_NE(md.find("| generation | a,b average | a,b best | c\\|d average | c\\|d best |"),
            std::string::npos)
      << md;
}

}  // namespace

namespace {

// Run-folder writes never follow a planted link: a `.lock` that is a link is refused, a link at
// the old temporary's name (X.tmp) is never opened, a link in an output's place is refused, and
// a resume refuses a folder holding a link; the link's target is untouched every time.
TEST_F(RunFolder, WritesNeverFollowSymbolicLinks) {
  const fsys::path victim = write("victim", "precious\n");
  fsys::create_directories(dir_ / "run" / "trial-01");
  fsys::create_symlink(victim, dir_ / "run" / ".lock");
  EXPECT_NE(error_of([&] { run_folder::FolderLock lock(dir_ / "run"); }).find("it is a symbolic link"),
            std::string::npos);
  fsys::create_symlink(victim, dir_ / "run" / "trials.csv.tmp");
  run_folder::write_atomically(dir_ / "run" / "trials.csv", "trial\n");
  EXPECT_EQ(brain::read_text_file(dir_ / "run" / "trials.csv"), "trial\n");
  fsys::create_symlink(victim, dir_ / "run" / "trial-01" / "checkpoint.txt");
  EXPECT_NE(error_of([&] {
              run_folder::write_atomically(dir_ / "run" / "trial-01" / "checkpoint.txt", "x");
            }).find("checkpoint.txt: is a symbolic link; refused"),
            std::string::npos);
  EXPECT_NE(error_of([&] { run_folder::refuse_links(dir_ / "run"); }).find("a symbolic link in a run folder"),
            std::string::npos);
  EXPECT_EQ(brain::read_text_file(victim), "precious\n");
  std::vector<std::string> left;  // no temporary is left behind
  for (const auto& f : fsys::directory_iterator(dir_ / "run"))
    if (f.path().filename().string().find(".tmp.") != std::string::npos) left.push_back(f.path().string());
  EXPECT_TRUE(left.empty()) << left.front();
}

}  // namespace
