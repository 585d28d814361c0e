// io/Hotm_Checkpoint and core/Hotm_Signals: a checkpoint read back by global id (in another local order), the
// registered global state, a missing name refused, the newest `keep` files kept, and the signal poll.
#include <gtest/gtest.h>
#include <mpi.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_Signals.hpp"
#include "io/Hotm_Checkpoint.hpp"

namespace {

std::string sharedTempDir(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string dir;
  if (rank == 0) dir = (std::filesystem::temp_directory_path() / ("hotm_ut_checkpoint_" + std::to_string(::getpid()))).string();
  int n = static_cast<int>(dir.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, comm);
  dir.resize(static_cast<std::size_t>(n));
  MPI_Bcast(&dir[0], n, MPI_CHAR, 0, comm);
  return dir;
}

}  // namespace

TEST(Checkpoint, RoundTripByGlobalIdAndKeepsTheNewest) {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string dir = sharedTempDir(comm);
  // Three entities per rank, global ids 10 r + i; two columns (1 and 3 components).
  std::vector<hotm::GO> gid = {10LL * rank, 10LL * rank + 1, 10LL * rank + 2};
  std::vector<double> a = {1.0 + rank, 2.0 + rank, 3.0 + rank}, v(9);
  for (int i = 0; i < 9; ++i) v[i] = 0.1 * i + rank;
  double clock = 1.25e-5;
  long long step = 42;
  std::vector<double> integrals = {3.0, 4.0};
  std::string text = "writer state\nline 2";
  hotm::RestartState st;
  st.addDouble("time", &clock);
  st.addCount("step", &step);
  st.addDoubles("integrals", &integrals);
  st.addText("writer", [&] { return text; }, [&](const std::string& s) { text = s; });
  hotm::CheckpointSet set{"points", gid.size(), gid.data(), {}};
  set.columns.push_back({"a", 1, [&](std::vector<double>& o) { o = a; }, [&](const std::vector<double>& in) { a = in; }});
  set.columns.push_back({"v", 3, [&](std::vector<double>& o) { o = v; }, [&](const std::vector<double>& in) { v = in; }});
  hotm::CheckpointInfo info;
  info.step = step;
  info.time = clock;
  info.ranks = size;
  info.version = "test";
  info.input = "<ParameterList/>";
  for (long long s : {40LL, 41LL, 42LL}) {
    info.step = s;
    hotm::writeCheckpoint(dir, comm, info, st, {set}, 2);
  }
  MPI_Barrier(comm);
  EXPECT_EQ(hotm::latestCheckpoint(dir), dir + "/checkpoint_42.h5");
  EXPECT_FALSE(std::filesystem::exists(dir + "/checkpoint_40.h5"));  // Keep = 2
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint_41.h5"));
  const hotm::CheckpointInfo back = hotm::readCheckpointInfo(dir + "/checkpoint_42.h5");
  EXPECT_EQ(back.step, 42);
  EXPECT_EQ(back.ranks, size);
  EXPECT_EQ(back.input, info.input);

  // Read into another order (reversed ids) after clobbering everything.
  std::vector<hotm::GO> rev(gid.rbegin(), gid.rend());
  std::vector<double> a2, v2;
  hotm::CheckpointSet set2{"points", rev.size(), rev.data(), {}};
  set2.columns.push_back({"a", 1, nullptr, [&](const std::vector<double>& in) { a2 = in; }});
  set2.columns.push_back({"v", 3, nullptr, [&](const std::vector<double>& in) { v2 = in; }});
  clock = 0;
  step = 0;
  integrals.clear();
  text.clear();
  hotm::readCheckpoint(dir + "/checkpoint_42.h5", comm, st, {set2});
  EXPECT_EQ(clock, 1.25e-5);
  EXPECT_EQ(step, 42);
  EXPECT_EQ(integrals, (std::vector<double>{3.0, 4.0}));
  EXPECT_EQ(text, "writer state\nline 2");
  ASSERT_EQ(a2.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a2[i], a[2 - i]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(v2[3 * i + c], v[3 * (2 - i) + c]);
  }

  // A registered column the file does not have: a clear error on every rank.
  hotm::CheckpointSet set3 = set2;
  set3.columns.push_back({"missing", 1, nullptr, [](const std::vector<double>&) {}});
  try {
    hotm::readCheckpoint(dir + "/checkpoint_42.h5", comm, st, {set3});
    ADD_FAILURE() << "a missing column was accepted";
  } catch (const hotm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("column 'missing'"), std::string::npos) << e.what();
  }
  // An entity the file does not have: the mesh differs.
  std::vector<hotm::GO> other = {1000000};
  hotm::CheckpointSet set4{"points", 1, other.data(), {}};
  EXPECT_THROW(hotm::readCheckpoint(dir + "/checkpoint_42.h5", comm, st, {set4}), hotm::Error);
  // A temporary file left by a killed run is not a checkpoint.
  MPI_Barrier(comm);
  if (rank == 0) std::ofstream(dir + "/checkpoint_99.h5.tmp") << "partial";
  MPI_Barrier(comm);
  EXPECT_EQ(hotm::latestCheckpoint(dir), dir + "/checkpoint_42.h5");
  MPI_Barrier(comm);
  if (rank == 0) std::filesystem::remove_all(dir);
}

TEST(Signals, PollIsCollectiveAndStopWins) {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  hotm::installSignalHandlers();
  int sig = 0;
  bool ck = false;
  EXPECT_EQ(hotm::pollSignals(comm, false, &sig, &ck), hotm::SignalRequest::None);
  // SIGUSR1 on rank 0 only: every rank sees the checkpoint request, once.
  if (rank == 0) std::raise(SIGUSR1);
  EXPECT_EQ(hotm::pollSignals(comm, false, &sig, &ck), hotm::SignalRequest::Checkpoint);
  EXPECT_TRUE(ck);
  EXPECT_EQ(hotm::pollSignals(comm, false, &sig, &ck), hotm::SignalRequest::None);
  // The wall-time wish of one rank is everyone's.
  EXPECT_EQ(hotm::pollSignals(comm, rank == 0, &sig, &ck), hotm::SignalRequest::Checkpoint);
  // SIGTERM on the last rank: every rank stops, and knows which signal.
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (rank == size - 1) std::raise(SIGTERM);
  EXPECT_EQ(hotm::pollSignals(comm, true, &sig, &ck), hotm::SignalRequest::Stop);
  EXPECT_EQ(sig, SIGTERM);
  EXPECT_STREQ(hotm::signalName(sig), "SIGTERM");
  hotm::restoreSignalHandlers();
}
