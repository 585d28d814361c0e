// The run directory's guarantees (io/Hotm_RunDirectory.hpp): a previous run is untouched until the new run is
// committed (after its first output), then replaced whole; a run that fails before leaves it as it was; the
// marker's lock stops a second run; the write path stays valid after the swap; spellings of one path are one
// directory. Each rank works in its own scratch directory (the class is rank-0 code, not collective).
#include <gtest/gtest.h>
#include <mpi.h>
#include <sys/file.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Hotm_Error.hpp"
#include "io/Hotm_RunDirectory.hpp"

namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path dir;
  Scratch() {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    std::string t = (fs::temp_directory_path() / ("hotm_ut_rundir_" + std::to_string(rank) + "_XXXXXX")).string();
    dir = ::mkdtemp(&t[0]);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// A previous HOTM run: the marker and one result.
void previousRun(const fs::path& p) {
  fs::create_directory(p);
  write(p / ".hotm_run", "written by HOTM\n");
  write(p / "fields.xmf", "previous\n");
}

TEST(RunDirectory, NormalisesSpellings) {
  Scratch s;
  const std::string want = (fs::canonical(s.dir) / "out").string();
  for (const std::string& v : {"out", "out/", "out//", "./out", "out/.", "sub/../out"})
    EXPECT_EQ(hotm::normaliseRunDirectory((s.dir / v).string()), want) << v;
}

TEST(RunDirectory, PreviousRunUntouchedUntilCommitThenReplaced) {
  Scratch s;
  const fs::path p = s.dir / "out";
  previousRun(p);
  {
    hotm::RunDirectory rd;
    const std::string w = rd.stage((p.string() + "/"), true);
    EXPECT_NE(w, fs::canonical(p).string());
    write(fs::path(w) / "fields.xmf", "new\n");
    EXPECT_EQ(read(p / "fields.xmf"), "previous\n");  // staged beside it, not in it
    rd.commit();
    EXPECT_EQ(read(p / "fields.xmf"), "new\n");
    write(fs::path(w) / "later.txt", "after the swap\n");  // the write path leads into the run
    EXPECT_EQ(read(p / "later.txt"), "after the swap\n");
  }
  EXPECT_TRUE(fs::exists(p / ".hotm_run"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(s.dir)) entries += e.path().filename() == "out" ? 0 : 1;
  EXPECT_EQ(entries, 0) << "the staging link and the previous run are gone";
}

TEST(RunDirectory, FailureBeforeCommitLeavesPreviousRun) {
  Scratch s;
  const fs::path p = s.dir / "out";
  previousRun(p);
  {
    hotm::RunDirectory rd;
    const std::string w = rd.stage(p.string(), true);
    write(fs::path(w) / "fields.xmf", "half a run\n");
  }  // destroyed uncommitted: a run that failed before its first output
  EXPECT_EQ(read(p / "fields.xmf"), "previous\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(s.dir)) entries += e.path().filename() == "out" ? 0 : 1;
  EXPECT_EQ(entries, 0);
}

TEST(RunDirectory, NewDirectoryAppearsOnlyAtCommit) {
  Scratch s;
  const fs::path p = s.dir / "new_run";
  hotm::RunDirectory rd;
  rd.stage(p.string(), false);
  EXPECT_FALSE(fs::exists(p));
  rd.commit();
  EXPECT_TRUE(fs::is_directory(p));
  EXPECT_TRUE(fs::exists(p / ".hotm_run"));
}

TEST(RunDirectory, SecondRunIntoALockedDirectoryStops) {
  Scratch s;
  const fs::path p = s.dir / "out";
  hotm::RunDirectory first;
  first.stage(p.string(), false);
  first.commit();  // running, lock held
  hotm::InputContext ctx{"in.xml", {"HOTM", "Output"}};
  try {
    hotm::checkRunDirectory(p.string(), true, ctx);
    FAIL() << "a locked run directory was accepted";
  } catch (const hotm::Error& e) {
    EXPECT_EQ(e.code(), hotm::ExitCode::Output);
    EXPECT_NE(std::string(e.what()).find("another HOTM run is writing into it"), std::string::npos) << e.what();
  }
  hotm::RunDirectory second;
  EXPECT_THROW(second.stage(p.string(), true), hotm::Error);
}

TEST(RunDirectory, StaleStagingOfAKilledRunIsCleared) {
  Scratch s;
  const fs::path p = s.dir / "out";
  previousRun(p);
  // What a run killed before its first output leaves: the staging directory with an unlocked marker.
  const fs::path stale = s.dir / ".out.hotm_new";
  previousRun(stale);
  hotm::InputContext ctx{"in.xml", {"HOTM", "Output"}};
  EXPECT_NO_THROW(hotm::checkRunDirectory(p.string(), true, ctx));
  hotm::RunDirectory rd;
  rd.stage(p.string(), true);
  rd.commit();
  EXPECT_FALSE(fs::exists(p / "fields.xmf"));  // replaced by the new (empty) run
}

TEST(RunDirectory, RefusesTheWorkingDirectoryAndTheInputsDirectory) {
  Scratch s;
  const fs::path sub = s.dir / "inputs";
  fs::create_directory(sub);
  write(sub / "in.xml", "<ParameterList/>");
  hotm::InputContext ctx{"in.xml", {"HOTM", "Output"}};
  EXPECT_THROW(hotm::checkRunDirectory(fs::current_path().string(), true, ctx), hotm::Error);
  EXPECT_THROW(hotm::checkRunDirectory(fs::current_path().parent_path().string(), true, ctx), hotm::Error);
  EXPECT_THROW(hotm::checkRunDirectory(sub.string() + "/.", true, ctx, (sub / "in.xml").string()), hotm::Error);
  EXPECT_NO_THROW(hotm::checkRunDirectory((s.dir / "beside").string(), false, ctx, (sub / "in.xml").string()));
}

TEST(RunDirectory, OutputNamesArePlainFileNames) {
  hotm::InputContext ctx{"in.xml", {"HOTM", "Output", "x"}};
  for (const std::string& good : {"fields", "probes-1", "T.line_2"}) EXPECT_NO_THROW(hotm::checkOutputName(good, ctx)) << good;
  for (const std::string& bad : std::vector<std::string>{"", "../x", "a/b", "a&b", "a<b", ".x", "run", "TIME_HISTORY", "checkpoint", std::string(65, 'f')})
    EXPECT_THROW(hotm::checkOutputName(bad, ctx), hotm::InputError) << bad;
}

}  // namespace

namespace {

TEST(RunDirectory, AdoptLocksAnExistingRun) {
  Scratch s;
  const fs::path p = s.dir / "out";
  previousRun(p);
  hotm::RunDirectory a;
  EXPECT_EQ(a.adopt(p.string() + "/"), fs::canonical(p).string());
  hotm::RunDirectory b;
  EXPECT_THROW(b.adopt(p.string()), hotm::Error);  // held by a
  hotm::RunDirectory c;
  EXPECT_THROW(c.adopt((s.dir / "not_a_run").string()), hotm::Error);
  EXPECT_EQ(read(p / "fields.xmf"), "previous\n");
}

}  // namespace
