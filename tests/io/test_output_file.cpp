// io::OutputFile's promises (io/output_file.h): nothing existing is overwritten without force, a
// file appears under its final name only when complete, an uncommitted one leaves nothing, a
// resumable one is kept as its partial file, and the temporary files of killed runs are cleared
// by the next run while those of live ones (and the live processes) are left alone.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "io/output_file.h"

namespace {

namespace fs = std::filesystem;

class OutputFileTest : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("vb-output-file-" + std::to_string(getpid()) + "-" +
                                       testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  static void put(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  static std::string get(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  // The temporary name a process with this pid gives the output (io/output_file.cpp's scheme).
  fs::path temp_of(pid_t pid) const { return dir / (".out.h5.part-" + std::to_string(pid)); }

  fs::path dir;
};

TEST_F(OutputFileTest, AnExistingFileIsRefusedWithoutForceAndKeptUntilTheNewOneIsComplete) {
  const fs::path final = dir / "out.h5";
  put(final, "old");
  EXPECT_THROW(io::OutputFile(final, false), std::runtime_error);
  EXPECT_EQ(get(final), "old");
  {
    io::OutputFile f(final, true);
    put(f.temp_path(), "new");
    EXPECT_EQ(get(final), "old");  // written beside it, under another name
    EXPECT_NE(f.temp_path(), final);
    EXPECT_EQ(f.temp_path().parent_path(), final.parent_path());
    f.commit();
  }
  EXPECT_EQ(get(final), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
}

TEST_F(OutputFileTest, AnUncommittedFileLeavesNothingAndTheOldFileUntouched) {
  const fs::path final = dir / "out.h5";
  put(final, "old");
  fs::path temp;
  {
    io::OutputFile f(final, true);
    temp = f.temp_path();
    put(temp, "half");
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(get(final), "old");
}

TEST_F(OutputFileTest, AResumableFileIsKeptAsItsPartialFileAndResumedFromIt) {
  const fs::path final = dir / "out.h5", partial = dir / "out.partial.h5";
  {
    auto f = io::OutputFile::resumable(final, partial, false, false);
    put(f->temp_path(), "checkpoint 1");
    f->keep();
    EXPECT_EQ(f->temp_path(), partial);
  }  // the run stops: the partial file stays, nothing under the final name
  EXPECT_EQ(get(partial), "checkpoint 1");
  EXPECT_FALSE(fs::exists(final));
  EXPECT_THROW(io::OutputFile::resumable(final, partial, false, false), std::runtime_error);  // not started over
  {
    auto f = io::OutputFile::resumable(final, partial, false, true);
    EXPECT_EQ(f->temp_path(), partial);
    put(f->temp_path(), "complete");
    f->commit();
  }
  EXPECT_EQ(get(final), "complete");
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_THROW(io::OutputFile::resumable(dir / "other.h5", dir / "other.partial.h5", true, true), std::runtime_error);
}

TEST_F(OutputFileTest, TheTemporariesOfDeadRunsAreClearedAndThoseOfLiveRunsAndTheRunsLeftAlone) {
  // A dead run: a child that has exited and been reaped.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(waitpid(dead, nullptr, 0), dead);
  // A live run: a child that waits to be stopped (any signal but the test's own ends it).
  const pid_t live = fork();
  if (live == 0) {
    for (;;) pause();
  }
  ASSERT_GT(live, 0);
  put(temp_of(dead), "killed run");
  put(temp_of(live), "running");
  put(dir / ".out.h5.part-x12", "not a pid");
  put(dir / ".other.h5.part-1", "another output's");
  {
    io::OutputFile f(dir / "out.h5", false);
    EXPECT_FALSE(fs::exists(temp_of(dead)));
    EXPECT_TRUE(fs::exists(temp_of(live)));
    EXPECT_TRUE(fs::exists(dir / ".out.h5.part-x12"));
    EXPECT_TRUE(fs::exists(dir / ".other.h5.part-1"));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // a signal sent would have landed
  int status = 0;
  EXPECT_EQ(waitpid(live, &status, WNOHANG), 0) << "the live run was signalled (status " << status << ")";
  kill(live, SIGKILL);
  waitpid(live, nullptr, 0);
}

}  // namespace
